// learn: GAE, the per-head rewards, the MFPO critic input, the CoPO mix and the normaliser (ppo_math.hpp).
#include "learn/ppo_math.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace starling::learn {

void gae_linked(std::span<const float> rewards, std::span<const float> values,
                std::span<const float> bootstrap, std::span<const int> next, double gamma,
                double lambda, std::span<float> advantages_out) {
  const std::size_t n = rewards.size();
  if (values.size() != n || bootstrap.size() != n || next.size() != n || advantages_out.size() != n) {
    throw SimulationError("gae_linked: arrays of different lengths");
  }
  for (std::size_t k = n; k-- > 0;) {
    const int nx = next[k];
    double next_value = 0.0;
    double next_adv = 0.0;
    if (nx >= 0) {
      if (static_cast<std::size_t>(nx) <= k || static_cast<std::size_t>(nx) >= n) {
        throw SimulationError("gae_linked: successor " + std::to_string(nx) + " of transition " +
                              std::to_string(k) + " is not stored after it");
      }
      next_value = values[static_cast<std::size_t>(nx)];
      next_adv = advantages_out[static_cast<std::size_t>(nx)];
    } else {
      next_value = bootstrap[k];
    }
    const double delta = rewards[k] + gamma * next_value - values[k];
    advantages_out[k] = static_cast<float>(delta + gamma * lambda * next_adv);
  }
}

std::vector<float> gae_sequence(std::span<const float> rewards, std::span<const float> values,
                                std::span<const std::uint8_t> terminated,
                                std::span<const std::uint8_t> truncated,
                                std::span<const float> bootstrap_values, double gamma, double lambda) {
  const std::size_t n = rewards.size();
  std::vector<float> bootstrap(n, 0.0f);
  std::vector<int> next(n, -1);
  for (std::size_t t = 0; t < n; ++t) {
    const bool last = t + 1 == n;
    if (terminated[t]) continue;  // no bootstrap, trajectory ends
    if (truncated[t] || last) {
      bootstrap[t] = bootstrap_values[t];  // V(final obs) or V(current obs) at the cut
      continue;
    }
    next[t] = static_cast<int>(t + 1);
  }
  std::vector<float> adv(n);
  gae_linked(rewards, values, bootstrap, next, gamma, lambda, adv);
  return adv;
}

namespace {

// Calls fn(neighbour_row) for each acting neighbour of row (of the `mix` rows when given).
template <class Fn>
void for_each_acting_neighbour(int row, std::span<const std::uint8_t> acted, std::span<const int> offsets,
                               std::span<const int> rows, std::span<const std::uint8_t> mix, Fn&& fn) {
  for (int k = offsets[row]; k < offsets[row + 1]; ++k) {
    const int nb = rows[static_cast<std::size_t>(k)];
    if (nb != row && acted[nb] && (mix.empty() || mix[nb])) fn(nb);
  }
}

void check_mix(std::size_t capacity, std::span<const std::uint8_t> mix, const char* who) {
  if (!mix.empty() && mix.size() != capacity) throw SimulationError(std::string(who) + ": mix must have one entry per row");
}

void check_csr(std::size_t capacity, std::span<const int> offsets, const char* who) {
  if (offsets.size() != capacity + 1) {
    throw SimulationError(std::string(who) + ": neighbour_offsets must have capacity + 1 entries");
  }
}

}  // namespace

void local_mean_rewards(std::span<const float> reward, std::span<const std::uint8_t> acted,
                        std::span<const int> offsets, std::span<const int> rows,
                        std::span<float> out, std::span<const std::uint8_t> mix) {
  check_csr(reward.size(), offsets, "local_mean_rewards");
  check_mix(reward.size(), mix, "local_mean_rewards");
  for (std::size_t r = 0; r < reward.size(); ++r) {
    out[r] = 0.0f;
    if (!acted[r]) continue;
    double sum = reward[r];
    int count = 1;
    for_each_acting_neighbour(static_cast<int>(r), acted, offsets, rows, mix, [&](int nb) {
      sum += reward[nb];
      ++count;
    });
    out[r] = static_cast<float>(sum / count);
  }
}

void neighbour_mean_rewards(std::span<const float> reward, std::span<const std::uint8_t> acted,
                            std::span<const int> offsets, std::span<const int> rows,
                            std::span<float> out, std::span<const std::uint8_t> mix) {
  check_csr(reward.size(), offsets, "neighbour_mean_rewards");
  check_mix(reward.size(), mix, "neighbour_mean_rewards");
  for (std::size_t r = 0; r < reward.size(); ++r) {
    out[r] = 0.0f;
    if (!acted[r]) continue;
    double sum = 0.0;
    int count = 0;
    for_each_acting_neighbour(static_cast<int>(r), acted, offsets, rows, mix, [&](int nb) {
      sum += reward[nb];
      ++count;
    });
    out[r] = count > 0 ? static_cast<float>(sum / count) : 0.0f;
  }
}

float global_mean_reward(std::span<const float> reward, std::span<const std::uint8_t> acted,
                         std::span<const std::uint8_t> mix) {
  check_mix(reward.size(), mix, "global_mean_reward");
  double sum = 0.0;
  int count = 0;
  for (std::size_t r = 0; r < reward.size(); ++r) {
    if (!acted[r] || (!mix.empty() && !mix[r])) continue;
    sum += reward[r];
    ++count;
  }
  return count > 0 ? static_cast<float>(sum / count) : 0.0f;
}

void mfpo_critic_input(std::span<const float> obs, int obs_dim, std::span<const float> actions,
                       std::span<const std::uint8_t> acted, std::span<const int> offsets,
                       std::span<const int> rows, std::span<float> out) {
  const std::size_t capacity = acted.size();
  const std::size_t d = static_cast<std::size_t>(obs_dim);
  const std::size_t cd = static_cast<std::size_t>(mfpo_critic_dim(obs_dim));
  check_csr(capacity, offsets, "mfpo_critic_input");
  if (obs.size() < capacity * d || actions.size() < capacity * 2 || out.size() < capacity * cd) {
    throw SimulationError("mfpo_critic_input: buffers too small");
  }
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(capacity * cd), 0.0f);
  std::vector<double> sum(d + 2);
  for (std::size_t r = 0; r < capacity; ++r) {
    if (!acted[r]) continue;
    float* o = out.data() + r * cd;
    std::copy_n(obs.data() + r * d, d, o);
    std::fill(sum.begin(), sum.end(), 0.0);
    int count = 0;
    for_each_acting_neighbour(static_cast<int>(r), acted, offsets, rows, {}, [&](int nb) {
      const float* x = obs.data() + static_cast<std::size_t>(nb) * d;
      for (std::size_t j = 0; j < d; ++j) sum[j] += x[j];
      sum[d] += actions[static_cast<std::size_t>(nb) * 2];
      sum[d + 1] += actions[static_cast<std::size_t>(nb) * 2 + 1];
      ++count;
    });
    if (count == 0) continue;
    for (std::size_t j = 0; j < d + 2; ++j) o[d + j] = static_cast<float>(sum[j] / count);
  }
}

void copo_mix(std::span<const float> adv_own, std::span<const float> adv_nb,
              std::span<const float> lcf, std::span<float> out) {
  for (std::size_t k = 0; k < adv_own.size(); ++k) {
    const double phi = lcf[k] * std::numbers::pi / 2.0;
    out[k] = static_cast<float>(std::cos(phi) * adv_own[k] + std::sin(phi) * adv_nb[k]);
  }
}

double explained_variance(std::span<const float> prediction, std::span<const float> target) {
  const std::size_t n = target.size();
  if (n == 0) return 0.0;
  double mt = 0.0, md = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mt += target[k];
    md += target[k] - prediction[k];
  }
  mt /= static_cast<double>(n);
  md /= static_cast<double>(n);
  double vt = 0.0, vd = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = target[k] - mt;
    const double b = target[k] - prediction[k] - md;
    vt += a * a;
    vd += b * b;
  }
  if (vt <= 0.0) return 0.0;
  return 1.0 - vd / vt;
}

RunningNorm::RunningNorm(int dim, double clip, double eps)
    : clip_(clip), eps_(eps), mean_(static_cast<std::size_t>(dim), 0.0),
      var_(static_cast<std::size_t>(dim), 1.0) {}

void RunningNorm::update(std::span<const float> x, int rows, std::span<const std::uint8_t> mask) {
  const std::size_t d = mean_.size();
  std::vector<double> bmean(d, 0.0), bm2(d, 0.0);
  double n = 0.0;
  // Welford over the batch, then Chan's parallel combination with the running moments.
  for (int r = 0; r < rows; ++r) {
    if (!mask.empty() && !mask[static_cast<std::size_t>(r)]) continue;
    n += 1.0;
    const float* row = x.data() + static_cast<std::size_t>(r) * d;
    for (std::size_t j = 0; j < d; ++j) {
      const double delta = row[j] - bmean[j];
      bmean[j] += delta / n;
      bm2[j] += delta * (row[j] - bmean[j]);
    }
  }
  if (n == 0.0) return;
  const double total = count_ + n;
  for (std::size_t j = 0; j < d; ++j) {
    const double delta = bmean[j] - mean_[j];
    const double m2 = var_[j] * count_ + bm2[j] + delta * delta * count_ * n / total;
    mean_[j] += delta * n / total;
    var_[j] = m2 / total;
  }
  count_ = total;
}

void RunningNorm::apply(std::span<const float> x, int rows, std::span<float> out) const {
  const std::size_t d = mean_.size();
  for (std::size_t k = 0; k < static_cast<std::size_t>(rows) * d; ++k) {
    const std::size_t j = k % d;
    const double z = (x[k] - mean_[j]) / std::sqrt(var_[j] + eps_);
    out[k] = static_cast<float>(std::clamp(z, -clip_, clip_));
  }
}

void RunningNorm::set_state(double count, std::vector<double> mean, std::vector<double> var) {
  if (mean.size() != mean_.size() || var.size() != var_.size()) {
    throw InputError("observation normaliser state of dimension " + std::to_string(mean.size()) +
                     ", expected " + std::to_string(mean_.size()));
  }
  count_ = count;
  mean_ = std::move(mean);
  var_ = std::move(var);
}

}  // namespace starling::learn
