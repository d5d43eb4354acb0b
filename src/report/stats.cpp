// report: mean, IQM, percentile bootstrap (stratified and paired); see stats.hpp.
#include "report/stats.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace starling::report
