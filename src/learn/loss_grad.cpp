// learn: the PPO losses' gradients by hand (loss_grad.hpp).
#include "learn/loss_grad.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace starling::learn {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw SimulationError(std::string("loss gradient: ") + what);
}

// The gradient autograd gives each operand of min(a, b) (max: swap the comparisons): all of it to
// the smaller one, half to each at a tie.
float min_share(float self, float other) { return self < other ? 1.0f : self == other ? 0.5f : 0.0f; }

constexpr std::size_t kMaxDim = 16;

// exp(-log_std) per dimension, with the shapes checked.
std::size_t rows_of(std::span<const float> mean, std::span<const float> actions, std::span<const float> log_std,
                    float* inv_std) {
  const std::size_t dim = log_std.size();
  require(dim > 0 && dim <= kMaxDim, "action dimension");
  require(mean.size() % dim == 0 && actions.size() == mean.size(), "row counts differ");
  for (std::size_t j = 0; j < dim; ++j) inv_std[j] = std::exp(-log_std[j]);
  return mean.size() / dim;
}

}  // namespace

float gaussian_log_density(std::span<const float> z, std::span<const float> log_std) {
  static const auto half_log_2pi = static_cast<float>(0.5 * std::log(2.0 * std::numbers::pi));
  float lp = 0.0f;
  for (std::size_t j = 0; j < log_std.size(); ++j) lp += -0.5f * z[j] * z[j] - log_std[j] - half_log_2pi;
  return lp;
}

void gaussian_log_prob(std::span<const float> mean, std::span<const float> actions, std::span<const float> log_std,
                       std::span<float> logp) {
  float inv_std[kMaxDim];
  const std::size_t rows = rows_of(mean, actions, log_std, inv_std), dim = log_std.size();
  require(logp.size() == rows, "row counts differ");
  float z[kMaxDim];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t j = 0; j < dim; ++j) z[j] = (actions[r * dim + j] - mean[r * dim + j]) * inv_std[j];
    logp[r] = gaussian_log_density(std::span<const float>(z, dim), log_std);
  }
}

void gaussian_log_prob_backward(std::span<const float> mean, std::span<const float> actions,
                                std::span<const float> log_std, std::span<const float> d_logp,
                                std::span<float> d_mean, std::span<double> d_log_std) {
  float inv_std[kMaxDim];
  const std::size_t rows = rows_of(mean, actions, log_std, inv_std), dim = log_std.size();
  require(d_logp.size() == rows && d_mean.size() == mean.size() && d_log_std.size() == dim, "row counts differ");
  double g_ls[kMaxDim] = {};
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t j = 0; j < dim; ++j) {
      const float z = (actions[r * dim + j] - mean[r * dim + j]) * inv_std[j];
      d_mean[r * dim + j] = d_logp[r] * (z * inv_std[j]);
      g_ls[j] += static_cast<double>(d_logp[r] * (z * z - 1.0f));
    }
  }
  for (std::size_t j = 0; j < dim; ++j) d_log_std[j] += g_ls[j];
}

double gaussian_entropy(std::span<const float> log_std) {
  const double c = 0.5 * (1.0 + std::log(2.0 * std::numbers::pi));
  double h = 0.0;
  for (const float ls : log_std) h += ls + c;
  return h;
}

PolicyTerm clipped_surrogate_grad(std::span<const float> logp, std::span<const float> logp_ref,
                                  std::span<const float> advantages, std::span<const float> weights, double clip,
                                  double dual_clip, double coef, std::span<float> d_logp) {
  const std::size_t rows = advantages.size();
  require(logp.size() == rows && logp_ref.size() == rows && d_logp.size() == rows &&
              (weights.empty() || weights.size() == rows),
          "row counts differ");
  PolicyTerm out;
  if (rows == 0) return out;
  const auto lo = static_cast<float>(1.0 - clip), hi = static_cast<float>(1.0 + clip);
  require(dual_clip <= 0.0 || dual_clip > 1.0 + clip, "the dual clip must exceed 1 + clip");
  const auto per_row = static_cast<float>(coef / static_cast<double>(rows));
  const auto dual = static_cast<float>(dual_clip);
  double objective = 0.0, clipped_rows = 0.0, kl = 0.0, dual_rows = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    // The ratio from a log-ratio of at most kMaxLogRatio: a sample far in the reference policy's
    // tail (a poisoned action 10+ std from its mean) can reach log-ratios past float's exp range
    // (88.7) once the policy moves, and ratio = inf made d_logp = 0 x inf = NaN. Past the bound
    // every branch is clipped (its gradient is 0 anyway) and the clamp passes none.
    const float raw_log_ratio = logp[r] - logp_ref[r];
    const bool capped = raw_log_ratio > kMaxLogRatio;
    const float log_ratio = capped ? kMaxLogRatio : raw_log_ratio;
    const float ratio = std::exp(log_ratio);
    const float a = advantages[r];
    const float w = weights.empty() ? 1.0f : weights[r];
    const float unclipped = ratio * a;
    const bool in_range = ratio >= lo && ratio <= hi;
    const float clipped = std::min(std::max(ratio, lo), hi) * a;
    const float o = std::min(unclipped, clipped);
    clipped_rows += std::abs(ratio - 1.0f) > static_cast<float>(clip) ? 1.0 : 0.0;
    kl += static_cast<double>((ratio - 1.0f) - log_ratio);
    // d min / d ratio: a through the unclipped operand, a through the clipped one where clamp passes.
    float d_ratio = a * (min_share(unclipped, clipped) + (in_range ? min_share(clipped, unclipped) : 0.0f));
    if (dual > 0.0f && a < 0.0f) {
      // max(o, dual a): the constant takes the gradient where it is larger, half of it at a tie.
      const float floor = dual * a;
      d_ratio *= min_share(floor, o);  // = max's share of o
      if (floor > o) dual_rows += 1.0;
      objective += static_cast<double>(w * std::max(o, floor));
    } else {
      objective += static_cast<double>(w * o);
    }
    d_logp[r] = capped ? 0.0f : per_row * (w * d_ratio * ratio);  // d ratio / d logp = ratio (0 past the cap)
  }
  const auto n = static_cast<double>(rows);
  out.loss = -objective / n;
  out.clip_fraction = clipped_rows / n;
  out.approx_kl = kl / n;
  out.dual_clip_fraction = dual_rows / n;
  return out;
}

double gaussian_kl_grad(std::span<const float> mean_ref, std::span<const float> log_std_ref, std::span<const float> mean,
                        std::span<const float> log_std, double coef, std::span<float> d_mean,
                        std::span<double> d_log_std) {
  const std::size_t dim = log_std.size();
  require(dim > 0 && dim <= kMaxDim && log_std_ref.size() == dim && d_log_std.size() == dim, "action dimension");
  require(mean.size() % dim == 0 && mean_ref.size() == mean.size() && d_mean.size() == mean.size(), "row counts differ");
  const std::size_t rows = mean.size() / dim;
  if (rows == 0) return 0.0;
  double var[kMaxDim], var_ref[kMaxDim], g_ls[kMaxDim] = {};
  for (std::size_t j = 0; j < dim; ++j) {
    var[j] = std::exp(2.0 * static_cast<double>(log_std[j]));
    var_ref[j] = std::exp(2.0 * static_cast<double>(log_std_ref[j]));
  }
  const double per_row = coef / static_cast<double>(rows);
  double sum = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t j = 0; j < dim; ++j) {
      const double diff = static_cast<double>(mean[r * dim + j]) - static_cast<double>(mean_ref[r * dim + j]);
      const double num = var_ref[j] + diff * diff;
      sum += static_cast<double>(log_std[j]) - static_cast<double>(log_std_ref[j]) + num / (2.0 * var[j]) - 0.5;
      d_mean[r * dim + j] += static_cast<float>(per_row * diff / var[j]);
      g_ls[j] += 1.0 - num / var[j];
    }
  }
  for (std::size_t j = 0; j < dim; ++j) d_log_std[j] += per_row * g_ls[j];
  return sum / static_cast<double>(rows);
}

double clipped_value_loss_grad(std::span<const float> v, std::span<const float> v_old,
                               std::span<const float> returns, double vf_clip, double coef, std::span<float> d_v) {
  const std::size_t rows = v.size();
  require(v_old.size() == rows && returns.size() == rows && d_v.size() == rows, "row counts differ");
  if (rows == 0) return 0.0;
  const double per_row = coef / static_cast<double>(rows);  // d (0.5 x^2) / dx = x
  const auto c = static_cast<float>(vf_clip);
  double sum = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    const float err = v[r] - returns[r];
    const float unclipped = err * err;
    if (vf_clip <= 0.0) {
      sum += static_cast<double>(unclipped);
      d_v[r] = static_cast<float>(per_row * static_cast<double>(err));
      continue;
    }
    const float delta = v[r] - v_old[r];
    const bool in_range = delta >= -c && delta <= c;
    const float err_clipped = v_old[r] + std::min(std::max(delta, -c), c) - returns[r];
    const float clipped = err_clipped * err_clipped;
    sum += static_cast<double>(std::max(unclipped, clipped));
    // max: the larger operand takes the gradient (min_share with the operands swapped).
    const float g = min_share(clipped, unclipped) * err + (in_range ? min_share(unclipped, clipped) * err_clipped : 0.0f);
    d_v[r] = static_cast<float>(per_row * static_cast<double>(g));
  }
  return 0.5 * sum / static_cast<double>(rows);
}

double lcf_loss_grad(std::span<const float, 2> params, std::span<const float> eps, std::span<const float> adv_own,
                     std::span<const float> adv_nb, double mixed_mean, double mixed_std, double c,
                     std::span<double, 2> d_params) {
  const std::size_t rows = eps.size();
  require(adv_own.size() == rows && adv_nb.size() == rows, "row counts differ");
  d_params[0] = d_params[1] = 0.0;
  if (rows == 0) return 0.0;
  const double bound = 1.0 - 1e-6, t = std::tanh(static_cast<double>(params[0]));
  const double mean = std::clamp(t, -bound, bound);
  const double log_std = static_cast<double>(params[1]);
  const double sd = std::exp(std::clamp(log_std, -20.0, 2.0));
  const double half_pi = std::numbers::pi / 2.0, per_row = -c / (static_cast<double>(rows) * mixed_std);
  double sum = 0.0, d_mean = 0.0, d_std = 0.0;
  for (std::size_t s = 0; s < rows; ++s) {
    const double phi = (mean + sd * eps[s]) * half_pi;
    const double cs = std::cos(phi), sn = std::sin(phi);
    sum += (cs * adv_own[s] + sn * adv_nb[s] - mixed_mean) / mixed_std;
    const double d_phi = per_row * (-sn * adv_own[s] + cs * adv_nb[s]);  // dL / dphi_s
    d_mean += d_phi * half_pi;
    d_std += d_phi * half_pi * eps[s];
  }
  // Through the clamps (they pass the gradient at their bounds), tanh and exp.
  d_params[0] = (t >= -bound && t <= bound) ? d_mean * (1.0 - t * t) : 0.0;
  d_params[1] = (log_std >= -20.0 && log_std <= 2.0) ? d_std * sd : 0.0;
  return -c * sum / static_cast<double>(rows);
}

void normalize(std::span<const float> x, std::span<float> out) {
  require(out.size() == x.size(), "row counts differ");
  if (x.empty()) return;
  const auto n = static_cast<double>(x.size());
  double sum = 0.0;
  for (const float a : x) sum += a;
  const double m = sum / n;
  double ss = 0.0;
  for (const float a : x) ss += (a - m) * (a - m);
  const double denom = std::sqrt(ss / n) + 1e-8;
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = static_cast<float>((x[i] - m) / denom);
}

}  // namespace starling::learn
