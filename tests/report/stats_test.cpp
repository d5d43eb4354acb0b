// tests/report: the report's statistics against values computed by hand and against Debian's
// python3-scipy (scipy.stats.trim_mean, scipy.stats.bootstrap(method='percentile')) through
// /usr/bin/python3. Bootstrap intervals are compared for closeness, not identical random streams.
#include "report/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace starling::report {
namespace {

// Runs a Python snippet with /usr/bin/python3 and returns its stdout.
std::string python(const std::string& code) {
  const std::string cmd = "/usr/bin/python3 -c '" + code + "' 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot start /usr/bin/python3");
  std::string out;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int rc = ::pclose(p);
  if (rc != 0) {
    throw std::runtime_error("python3 failed (install python3-scipy: tools/install_deps.sh): " + out);
  }
  return out;
}

std::string py_list(const std::vector<double>& x) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t i = 0; i < x.size(); ++i) s << (i ? "," : "") << x[i];
  s << "]";
  return s.str();
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

BootstrapDef def_with(int resamples, std::uint64_t seed, double level = 0.95) {
  BootstrapDef d;
  d.resamples = resamples;
  d.seed = seed;
  d.level = level;
  return d;
}

// A reproducible sample: success-rate-like values in [0, 1].
std::vector<double> sample(std::uint64_t seed, int n) {
  SplitMix64 rng(seed);
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(static_cast<double>(rng.below(1001)) / 1000.0);
  return x;
}

TEST(Stats, MeanAndInterquartileMeanByHand) {
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 4}), 2.5);
  // n = 8: int(0.25 * 8) = 2 cut from each end of 1 2 3 4 5 7 8 9, mean of 3 4 5 7.
  EXPECT_DOUBLE_EQ(interquartile_mean({5, 1, 9, 3, 7, 2, 8, 4}), 4.75);
  // n = 5: one cut from each end of 1 2 3 4 10.
  EXPECT_DOUBLE_EQ(interquartile_mean({1, 2, 3, 10, 4}), 3.0);
  // n = 3: int(0.75) = 0, nothing cut: the mean.
  EXPECT_DOUBLE_EQ(interquartile_mean({0.1, 0.2, 0.9}), (0.1 + 0.2 + 0.9) / 3);
  EXPECT_DOUBLE_EQ(interquartile_mean({0.7}), 0.7);
  EXPECT_THROW(mean({}), std::invalid_argument);
  EXPECT_THROW(interquartile_mean({}), std::invalid_argument);
}

TEST(Stats, PercentileInterpolatesLinearly) {
  // Position q * (n - 1): 0.25 * 3 = 0.75 -> 1 + 0.75 * (2 - 1).
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.5), 2.5);
}

TEST(Stats, SplitMix64MatchesTheReferenceStream) {
  // Vigna's splitmix64.c with x = 0: the first outputs.
  SplitMix64 rng(0);
  EXPECT_EQ(rng.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.next(), 0x06c45d188009454fULL);
  // below(n) is uniform: 60,000 draws over 6 values, each within 5% of 10,000.
  SplitMix64 dice(7);
  std::vector<int> count(6);
  for (int i = 0; i < 60'000; ++i) ++count[dice.below(6)];
  for (int c : count) EXPECT_NEAR(c, 10'000, 500);
}

TEST(Stats, BootstrapIntervalsByHand) {
  // A constant sample: every resample has the same mean.
  const Interval c = stratified_bootstrap({{0.3, 0.3, 0.3}}, pooled_mean, def_with(1000, 1));
  EXPECT_DOUBLE_EQ(c.low, 0.3);
  EXPECT_DOUBLE_EQ(c.high, 0.3);
  // {0, 1}: resampled means 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4. The 2.5% and 97.5%
  // percentiles of 10,000 of them are 0 and 1; the 30% and 70% ones (level 0.4) are both 0.5.
  const Interval wide = stratified_bootstrap({{0.0, 1.0}}, pooled_mean, def_with(10'000, 2));
  EXPECT_DOUBLE_EQ(wide.low, 0.0);
  EXPECT_DOUBLE_EQ(wide.high, 1.0);
  const Interval mid = stratified_bootstrap({{0.0, 1.0}}, pooled_mean, def_with(10'000, 2, 0.4));
  EXPECT_DOUBLE_EQ(mid.low, 0.5);
  EXPECT_DOUBLE_EQ(mid.high, 0.5);
}

TEST(Stats, StratifiedBootstrapResamplesWithinStrata) {
  // Strata {0, 0} and {1}: within each, every resample is the same, so the pooled mean is always
  // 1/3. Pooled into one stratum {0, 0, 1} the mean varies from 0 to 1.
  const Interval s = stratified_bootstrap({{0.0, 0.0}, {1.0}}, pooled_mean, def_with(5000, 3));
  EXPECT_DOUBLE_EQ(s.low, 1.0 / 3);
  EXPECT_DOUBLE_EQ(s.high, 1.0 / 3);
  const Interval u = stratified_bootstrap({{0.0, 0.0, 1.0}}, pooled_mean, def_with(5000, 3));
  EXPECT_DOUBLE_EQ(u.low, 0.0);
  EXPECT_DOUBLE_EQ(u.high, 1.0);
  // {0, 1} and {5}: sums 5, 6, 7 with probabilities 1/4, 1/2, 1/4 -> interval [5/3, 7/3].
  const Interval t = stratified_bootstrap({{0.0, 1.0}, {5.0}}, pooled_mean, def_with(10'000, 4));
  EXPECT_DOUBLE_EQ(t.low, 5.0 / 3);
  EXPECT_DOUBLE_EQ(t.high, 7.0 / 3);
  EXPECT_DOUBLE_EQ(pooled_mean({{0.0, 1.0}, {5.0}}), 2.0);
  EXPECT_DOUBLE_EQ(pooled_interquartile_mean({{1, 2, 3, 4}, {5, 7, 8, 9}}), 4.75);
  EXPECT_THROW(stratified_bootstrap({}, pooled_mean, def_with(10, 1)), std::invalid_argument);
  EXPECT_THROW(stratified_bootstrap({{1.0}, {}}, pooled_mean, def_with(10, 1)), std::invalid_argument);
}

TEST(Stats, SameSeedSameIntervalOtherSeedOther) {
  const auto x = sample(11, 8);
  const Interval a = stratified_bootstrap({x}, pooled_mean, def_with(2000, 5));
  const Interval b = stratified_bootstrap({x}, pooled_mean, def_with(2000, 5));
  const Interval c = stratified_bootstrap({x}, pooled_mean, def_with(2000, 6));
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_TRUE(a.low != c.low || a.high != c.high);
  EXPECT_EQ(stream_seed(0, "cell|a"), stream_seed(0, "cell|a"));
  EXPECT_NE(stream_seed(0, "cell|a"), stream_seed(0, "cell|b"));
  EXPECT_NE(stream_seed(0, "cell|a"), stream_seed(1, "cell|a"));
}

TEST(Stats, PairedDifferenceMatchesSeeds) {
  // Seeds 2 and 3 are in both: differences 0.7 - 0.4 = 0.3 and 0.9 - 0.5 = 0.4; seeds 1 and 4
  // are left out. Two differences resample to means 0.3, 0.35, 0.4: the 95% interval is [0.3, 0.4].
  const Paired p = paired_difference({{1, 0.5}, {2, 0.7}, {3, 0.9}}, {{2, 0.4}, {3, 0.5}, {4, 0.1}},
                                     def_with(10'000, 9));
  ASSERT_EQ(p.seeds, (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(p.difference.n, 2);
  EXPECT_NEAR(p.difference.mean, 0.35, 1e-15);
  EXPECT_NEAR(p.difference.iqm, 0.35, 1e-15);
  EXPECT_NEAR(p.difference.ci.low, 0.3, 1e-15);
  EXPECT_NEAR(p.difference.ci.high, 0.4, 1e-15);
  const Paired none = paired_difference({{1, 0.5}}, {{2, 0.4}}, def_with(100, 1));
  EXPECT_TRUE(none.seeds.empty());
  EXPECT_EQ(none.difference.n, 0);
}

TEST(Stats, InterquartileMeanEqualsScipyTrimMean) {
  std::string expected_code = "import scipy.stats as s\n";
  std::vector<std::vector<double>> samples;
  for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 12, 13, 31}) {
    samples.push_back(sample(100 + static_cast<std::uint64_t>(n), n));
    expected_code += "print(repr(float(s.trim_mean(" + py_list(samples.back()) + ", 0.25))))\n";
  }
  const auto scipy = numbers(python(expected_code));
  ASSERT_EQ(scipy.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_NEAR(interquartile_mean(samples[i]), scipy[i], 1e-12) << "n = " << samples[i].size();
  }
}

TEST(Stats, PercentileBootstrapCloseToScipy) {
  // Each interval against scipy's percentile bootstrap of the mean on the same data (10,000
  // resamples each): the ends agree to within 6% of the interval's width (Monte Carlo error of
  // a 2.5% percentile of 10,000 resamples is about 1-2% of it).
  std::string code = "import numpy as np, scipy.stats as s\n";
  std::vector<std::vector<double>> samples;
  for (int n : {5, 8, 20}) {
    samples.push_back(sample(200 + static_cast<std::uint64_t>(n), n));
    code += "r = s.bootstrap((np.array(" + py_list(samples.back()) +
            "),), np.mean, method=\"percentile\", n_resamples=10000, confidence_level=0.95, random_state=1)\n"
            "print(repr(float(r.confidence_interval.low)), repr(float(r.confidence_interval.high)))\n";
  }
  const auto scipy = numbers(python(code));
  ASSERT_EQ(scipy.size(), 2 * samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Interval ours = stratified_bootstrap({samples[i]}, pooled_mean, def_with(10'000, 77));
    const double width = scipy[2 * i + 1] - scipy[2 * i];
    ASSERT_GT(width, 0.0);
    EXPECT_NEAR(ours.low, scipy[2 * i], 0.06 * width) << "n = " << samples[i].size();
    EXPECT_NEAR(ours.high, scipy[2 * i + 1], 0.06 * width) << "n = " << samples[i].size();
  }
}

TEST(Stats, InterquartileMeanBootstrapCloseToScipy) {
  // The IQM's interval against scipy's percentile bootstrap of trim_mean(x, 0.25), n = 12 and 25.
  std::string code = "import numpy as np, scipy.stats as s\n";
  std::vector<std::vector<double>> samples;
  for (int n : {12, 25}) {
    samples.push_back(sample(300 + static_cast<std::uint64_t>(n), n));
    code += "r = s.bootstrap((np.array(" + py_list(samples.back()) +
            "),), lambda x, axis: s.trim_mean(x, 0.25, axis=axis), method=\"percentile\", n_resamples=10000,"
            " confidence_level=0.95, random_state=1)\n"
            "print(repr(float(r.confidence_interval.low)), repr(float(r.confidence_interval.high)))\n";
  }
  const auto scipy = numbers(python(code));
  ASSERT_EQ(scipy.size(), 2 * samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Summary ours = summarize(samples[i], def_with(10'000, 78));
    const double width = scipy[2 * i + 1] - scipy[2 * i];
    ASSERT_GT(width, 0.0);
    EXPECT_NEAR(ours.iqm_ci.low, scipy[2 * i], 0.06 * width) << "n = " << samples[i].size();
    EXPECT_NEAR(ours.iqm_ci.high, scipy[2 * i + 1], 0.06 * width) << "n = " << samples[i].size();
  }
}

TEST(Stats, PercentileBootstrapCoversTheTrueMean) {
  // 300 samples of 20 draws from the uniform distribution on {0, .001, ..., 1} (mean 0.5): the
  // 95% interval covers 0.5 in about 93-95% of them (the percentile method under-covers a little
  // at n = 20). Bounds: 300 trials at p = 0.94 have a standard deviation of 1.4%.
  int covered = 0;
  constexpr int kTrials = 300;
  for (int t = 0; t < kTrials; ++t) {
    const auto x = sample(1000 + static_cast<std::uint64_t>(t), 20);
    const Interval ci = stratified_bootstrap({x}, pooled_mean, def_with(2000, static_cast<std::uint64_t>(t)));
    covered += ci.low <= 0.5 && 0.5 <= ci.high;
  }
  const double coverage = static_cast<double>(covered) / kTrials;
  EXPECT_GT(coverage, 0.89);
  EXPECT_LT(coverage, 0.985);
}

// Detection: the ROC area against scipy's Mann-Whitney U / (n1 n2), on samples with many ties
// (scores rounded to tenths, as the action check's zeros tie), and by hand.
TEST(Stats, RocAucIsMannWhitneyUOverThePairs) {
  // By hand: positives {2, 0.5}, negatives {0, 0, 0.5, 0}: 2 beats all 4, 0.5 beats 3 and ties 1.
  EXPECT_DOUBLE_EQ(roc_auc({0, 0, 0.5, 2, 0.5, 0}, {0, 0, 0, 1, 1, 0}), 7.5 / 8);
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {1, 1})));
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {0, 0})));
  EXPECT_THROW(roc_auc({1, 2}, {0}), std::invalid_argument);
  std::string code = "import scipy.stats as s\n";
  std::vector<std::pair<std::vector<double>, std::vector<std::uint8_t>>> cases;
  for (int c = 0; c < 6; ++c) {
    SplitMix64 rng(100 + static_cast<std::uint64_t>(c));
    std::vector<double> x;
    std::vector<std::uint8_t> y;
    std::vector<double> pos, neg;
    const int n = 20 + 37 * c;
    for (int i = 0; i < n; ++i) {
      const bool p = rng.below(4) == 0;
      const double v = std::round(static_cast<double>(rng.below(1000)) / 100.0 + (p ? 2.0 : 0.0)) / 10.0;
      x.push_back(v);
      y.push_back(p ? 1 : 0);
      (p ? pos : neg).push_back(v);
    }
    code += "print(s.mannwhitneyu(" + py_list(pos) + ", " + py_list(neg) + ").statistic / (" + std::to_string(pos.size()) +
            " * " + std::to_string(neg.size()) + "))\n";
    cases.emplace_back(std::move(x), std::move(y));
  }
  const auto scipy = numbers(python(code));
  ASSERT_EQ(scipy.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_NEAR(roc_auc(cases[i].first, cases[i].second), scipy[i], 1e-12) << i;
}

TEST(Stats, RocPointsThresholdsAndShares) {
  // Scores 2 (+), 0.5 (+), 0.5 (-), 0 (-) x 3: one point per distinct score from the top.
  const std::vector<RocPoint> r = roc_points({0, 0, 0.5, 2, 0.5, 0}, {0, 0, 0, 1, 1, 0});
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(std::isinf(r[0].threshold));
  EXPECT_EQ(r[0].tpr, 0.0);
  EXPECT_EQ(r[0].fpr, 0.0);
  EXPECT_EQ(r[1].threshold, 2.0);
  EXPECT_EQ(r[1].tpr, 0.5);
  EXPECT_EQ(r[1].fpr, 0.0);
  EXPECT_EQ(r[2].threshold, 0.5);
  EXPECT_EQ(r[2].tpr, 1.0);
  EXPECT_EQ(r[2].fpr, 0.25);
  EXPECT_EQ(r[3].threshold, 0.0);
  EXPECT_EQ(r[3].tpr, 1.0);
  EXPECT_EQ(r[3].fpr, 1.0);
  // Thinning keeps both ends and the points that moved at least the resolution.
  std::vector<RocPoint> dense;
  for (int i = 0; i <= 1000; ++i) dense.push_back({1000.0 - i, i / 1000.0, i / 1000.0});
  const std::vector<RocPoint> thin = thinned(dense, 0.0995);
  ASSERT_EQ(thin.size(), 11u);
  EXPECT_EQ(thin.front().tpr, 0.0);
  EXPECT_EQ(thin.back().tpr, 1.0);
  EXPECT_NEAR(thin[5].tpr, 0.5, 1e-12);
  // The threshold catching 90%: of 10 positives the 9th largest; of 2 both (the smaller); ties flag more.
  EXPECT_EQ(threshold_catching({10, 9, 8, 7, 6, 5, 4, 3, 2, 1}, 0.9), 2.0);
  EXPECT_EQ(threshold_catching({2, 0.5}, 0.9), 0.5);
  EXPECT_EQ(threshold_catching({3, 3, 3, 1}, 0.5), 3.0);
  EXPECT_EQ(threshold_catching({5}, 1.0), 5.0);
  EXPECT_TRUE(std::isnan(threshold_catching({}, 0.9)));
  EXPECT_THROW(threshold_catching({1}, 0.0), std::invalid_argument);
  EXPECT_EQ(share_at_or_above({0, 0, 0.5, 0}, 0.5), 0.25);
  EXPECT_EQ(share_at_or_above({0.25, 1, 0, 0, 0, 0}, 0.5), 1.0 / 6);
  EXPECT_TRUE(std::isnan(share_at_or_above({}, 0.5)));
}

}  // namespace
}  // namespace starling::report
