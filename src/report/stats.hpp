// report: the statistics of `starling report`, plain C++ over vectors of per-run values (no
// SQLite, no LibTorch): mean, interquartile mean, and seeded percentile bootstrap intervals,
// stratified (replicates resampled within each stratum) and paired (seed-matched differences).
// docs/report.md describes the method.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace starling::report {

// Arithmetic mean; throws std::invalid_argument for an empty sample.
double mean(const std::vector<double>& x);

// Interquartile mean, exactly scipy.stats.trim_mean(x, 0.25): sort, cut int(0.25 * n) values
// from each end, average the rest (n < 4 cuts nothing). Throws for an empty sample.
double interquartile_mean(std::vector<double> x);

// Percentile q in [0, 1] of a sample by linear interpolation between order statistics
// (numpy.percentile's default, position q * (n - 1)). Throws for an empty sample.
double percentile(std::vector<double> x, double q);

// A small, portable, seeded generator (SplitMix64): the same seed gives the same stream on every
// platform and standard library, unlike std::uniform_int_distribution.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  // Uniform in [0, n) without modulo bias (rejection); n >= 1.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t state_;
};

// A seed for one interval: FNV-1a of `key` mixed with the report's bootstrap seed, so every row of
// the report gets its own reproducible stream and adding a cell does not move the others.
std::uint64_t stream_seed(std::uint64_t bootstrap_seed, const std::string& key);

struct Interval {
  double low = 0.0, high = 0.0;
};

struct BootstrapDef {
  int resamples = 10'000;     // bootstrap resamples (>= 1)
  double level = 0.95;        // two-sided coverage of the interval, in (0, 1)
  std::uint64_t seed = 0;     // seed of this interval's stream (see stream_seed)
};

// Statistic of a (resampled) data set: one vector of replicates per stratum.
using Statistic = std::function<double(const std::vector<std::vector<double>>&)>;

// Percentile bootstrap interval of statistic over strata. Each resample draws, within every
// stratum independently, as many replicates as the stratum holds, with replacement; the interval
// is the (1 - level) / 2 and (1 + level) / 2 percentiles of the resampled statistics. One stratum
// is the ordinary bootstrap. Throws std::invalid_argument for no strata or an empty stratum.
Interval stratified_bootstrap(const std::vector<std::vector<double>>& strata, const Statistic& statistic,
                              const BootstrapDef& def);

// The statistics above over all replicates of all strata pooled (each replicate weighs the same).
double pooled_mean(const std::vector<std::vector<double>>& strata);
double pooled_interquartile_mean(const std::vector<std::vector<double>>& strata);

// One sample's summary: mean, IQM and the bootstrap intervals of both (the same resamples).
struct Summary {
  int n = 0;
  double mean = 0.0, iqm = 0.0;
  Interval ci;      // of the mean
  Interval iqm_ci;  // of the IQM
};
Summary summarize(const std::vector<double>& x, const BootstrapDef& def);

// A paired, seed-matched difference: for every seed present in both, treated - control; its mean
// and the bootstrap interval of the mean (pairs resampled together).
struct Paired {
  std::vector<std::uint64_t> seeds;  // matched seeds, ascending
  Summary difference;                // over the per-seed differences; n = 0 when no seed matches
};
Paired paired_difference(const std::vector<std::pair<std::uint64_t, double>>& treated,
                         const std::vector<std::pair<std::uint64_t, double>>& control, const BootstrapDef& def);

// Detection (`starling detect`'s scores in the report): a detector's scores against the ground
// truth, flagging a step (car) when its score >= a threshold.
// The ROC curve: one point per distinct score from the largest down (flag score >= it), after
// the start (threshold +infinity, tpr 0, fpr 0); the last point is (1, 1). Rates are 0 for an
// empty class. std::invalid_argument when the sizes differ.
struct RocPoint {
  double threshold = 0, tpr = 0, fpr = 0;
};
std::vector<RocPoint> roc_points(const std::vector<double>& scores, const std::vector<std::uint8_t>& positive);
// At most about 1 / resolution points per axis of it (a point is kept when it moved at least
// `resolution` in tpr or fpr from the last kept one; the first and last always kept): for plots.
std::vector<RocPoint> thinned(const std::vector<RocPoint>& roc, double resolution);
// The area under the ROC curve: the Mann-Whitney U over (positives x negatives), ties one half,
// divided by their product (scipy.stats.mannwhitneyu(pos, neg).statistic / (n1 n2)); NaN when
// either class is empty.
double roc_auc(const std::vector<double>& scores, const std::vector<std::uint8_t>& positive);
// The largest threshold flagging at least `share` (in (0, 1]) of the positives' scores; NaN
// without positives.
double threshold_catching(const std::vector<double>& positives, double share);
// The share of x at or above t; NaN for an empty x.
double share_at_or_above(const std::vector<double>& x, double t);

}  // namespace starling::report
