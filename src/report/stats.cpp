// report: mean, IQM, percentile bootstrap (stratified and paired); see stats.hpp.
#include "report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace starling::report {

namespace {
void require_values(const std::vector<double>& x, const char* what) {
  if (x.empty()) throw std::invalid_argument(std::string(what) + " of an empty sample");
}
}  // namespace

double mean(const std::vector<double>& x) {
  require_values(x, "mean");
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double interquartile_mean(std::vector<double> x) {
  require_values(x, "interquartile mean");
  std::sort(x.begin(), x.end());
  const std::size_t cut = x.size() / 4;  // int(0.25 * n), as scipy
  double sum = 0.0;
  for (std::size_t i = cut; i < x.size() - cut; ++i) sum += x[i];
  return sum / static_cast<double>(x.size() - 2 * cut);
}

double percentile(std::vector<double> x, double q) {
  require_values(x, "percentile");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("percentile outside [0, 1]");
  std::sort(x.begin(), x.end());
  const double pos = q * static_cast<double>(x.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return x[lo] + (x[hi] - x[lo]) * frac;
}

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::below(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("SplitMix64::below(0)");
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // draws >= limit would bias small values
  std::uint64_t r;
  do {
    r = next();
  } while (r >= limit);
  return r % n;
}

std::uint64_t stream_seed(std::uint64_t bootstrap_seed, const std::string& key) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : key) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  SplitMix64 mix(h ^ bootstrap_seed);
  return mix.next();
}

Interval stratified_bootstrap(const std::vector<std::vector<double>>& strata, const Statistic& statistic,
                              const BootstrapDef& def) {
  if (strata.empty()) throw std::invalid_argument("bootstrap over no strata");
  for (const auto& s : strata) require_values(s, "bootstrap");
  if (def.resamples < 1) throw std::invalid_argument("bootstrap needs at least one resample");
  if (!(def.level > 0.0 && def.level < 1.0)) throw std::invalid_argument("bootstrap level outside (0, 1)");
  SplitMix64 rng(def.seed);
  std::vector<std::vector<double>> sample(strata.size());
  std::vector<double> stats(static_cast<std::size_t>(def.resamples));
  for (double& stat : stats) {
    for (std::size_t k = 0; k < strata.size(); ++k) {
      const auto& from = strata[k];
      auto& to = sample[k];
      to.resize(from.size());
      for (double& v : to) v = from[rng.below(from.size())];
    }
    stat = statistic(sample);
  }
  const double tail = (1.0 - def.level) / 2.0;
  return {percentile(stats, tail), percentile(stats, 1.0 - tail)};
}

double pooled_mean(const std::vector<std::vector<double>>& strata) {
  std::vector<double> all;
  for (const auto& s : strata) all.insert(all.end(), s.begin(), s.end());
  return mean(all);
}

double pooled_interquartile_mean(const std::vector<std::vector<double>>& strata) {
  std::vector<double> all;
  for (const auto& s : strata) all.insert(all.end(), s.begin(), s.end());
  return interquartile_mean(std::move(all));
}

Summary summarize(const std::vector<double>& x, const BootstrapDef& def) {
  Summary s;
  s.n = static_cast<int>(x.size());
  s.mean = mean(x);
  s.iqm = interquartile_mean(x);
  s.ci = stratified_bootstrap({x}, pooled_mean, def);
  s.iqm_ci = stratified_bootstrap({x}, pooled_interquartile_mean, def);
  return s;
}

Paired paired_difference(const std::vector<std::pair<std::uint64_t, double>>& treated,
                         const std::vector<std::pair<std::uint64_t, double>>& control, const BootstrapDef& def) {
  std::map<std::uint64_t, double> base;
  for (const auto& [seed, v] : control) base[seed] = v;
  std::map<std::uint64_t, double> diff;
  for (const auto& [seed, v] : treated) {
    if (const auto it = base.find(seed); it != base.end()) diff[seed] = v - it->second;
  }
  Paired p;
  if (diff.empty()) return p;
  std::vector<double> d;
  for (const auto& [seed, v] : diff) {
    p.seeds.push_back(seed);
    d.push_back(v);
  }
  p.difference = summarize(d, def);
  return p;
}

namespace {
void require_same_size(const std::vector<double>& scores, const std::vector<std::uint8_t>& positive, const char* what) {
  if (scores.size() != positive.size()) throw std::invalid_argument(std::string(what) + ": one label per score");
}
}  // namespace

std::vector<RocPoint> roc_points(const std::vector<double>& scores, const std::vector<std::uint8_t>& positive) {
  require_same_size(scores, positive, "roc_points");
  std::vector<std::pair<double, bool>> v;
  v.reserve(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i) v.emplace_back(scores[i], positive[i] != 0);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const auto p = static_cast<double>(std::count_if(v.begin(), v.end(), [](const auto& x) { return x.second; }));
  const double n = static_cast<double>(v.size()) - p;
  std::vector<RocPoint> out{{std::numeric_limits<double>::infinity(), 0.0, 0.0}};
  double tp = 0, fp = 0;
  for (std::size_t k = 0; k < v.size();) {
    const double t = v[k].first;
    for (; k < v.size() && v[k].first == t; ++k) (v[k].second ? tp : fp) += 1;
    out.push_back({t, p > 0 ? tp / p : 0.0, n > 0 ? fp / n : 0.0});
  }
  return out;
}

std::vector<RocPoint> thinned(const std::vector<RocPoint>& roc, double resolution) {
  std::vector<RocPoint> out;
  for (std::size_t i = 0; i < roc.size(); ++i) {
    const bool ends = i == 0 || i + 1 == roc.size();
    if (ends || std::fabs(roc[i].tpr - out.back().tpr) >= resolution || std::fabs(roc[i].fpr - out.back().fpr) >= resolution) {
      out.push_back(roc[i]);
    }
  }
  return out;
}

double roc_auc(const std::vector<double>& scores, const std::vector<std::uint8_t>& positive) {
  require_same_size(scores, positive, "roc_auc");
  std::vector<std::pair<double, bool>> v;
  v.reserve(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i) v.emplace_back(scores[i], positive[i] != 0);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Walking up the scores: each positive beats the negatives below its tie group, ties count half.
  double u = 0, negatives_below = 0, p = 0;
  for (std::size_t k = 0; k < v.size();) {
    double pos = 0, neg = 0;
    const double t = v[k].first;
    for (; k < v.size() && v[k].first == t; ++k) (v[k].second ? pos : neg) += 1;
    u += pos * negatives_below + 0.5 * pos * neg;
    negatives_below += neg;
    p += pos;
  }
  if (p == 0 || negatives_below == 0) return std::numeric_limits<double>::quiet_NaN();
  return u / (p * negatives_below);
}

double threshold_catching(const std::vector<double>& positives, double share) {
  if (!(share > 0 && share <= 1)) throw std::invalid_argument("threshold_catching: share outside (0, 1]");
  if (positives.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = positives;
  std::sort(v.begin(), v.end(), std::greater<>());
  // The k-th largest flags at least k positives (ties flag more): the smallest k with k >= share x n.
  auto k = static_cast<std::size_t>(std::ceil(share * static_cast<double>(v.size()) - 1e-9));
  k = std::clamp<std::size_t>(k, 1, v.size());
  return v[k - 1];
}

double share_at_or_above(const std::vector<double>& x, double t) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(std::count_if(x.begin(), x.end(), [&](double v) { return v >= t; })) / static_cast<double>(x.size());
}

}  // namespace starling::report
