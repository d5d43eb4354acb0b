// learn: the PPO minibatch losses and their gradients with respect to the networks' outputs,
// written by hand over plain arrays (no LibTorch, no autograd). The update's taped passes
// (nets.hpp) take these gradients back through the MLPs, so a minibatch step builds no autograd
// graph and runs no small tensor ops for its losses (profiling copo: autograd's engine and the
// losses' ~60 kernels were a fifth of the update).
//
// Each gradient is LibTorch autograd's of the same loss written with tensors (the reference
// implementations in tests/support/learn_reference.hpp; ppo_loss_test compares them), including
// autograd's conventions:
// min and max split the gradient evenly at a tie, and clamp passes it at its bounds.
//
// Rows are samples of one minibatch; log_std.size() action dimensions per row, row-major.
// Sums and means accumulate in double; the per-row arithmetic is float, as the tensors' is.
#pragma once

#include <span>

namespace starling::learn {

// What the clipped surrogate reports besides its gradient.
struct PolicyTerm {
  double loss = 0;           // -J
  double clip_fraction = 0;  // mean_r (|ratio_r - 1| > clip)
  double approx_kl = 0;      // mean_r ((ratio_r - 1) - log ratio_r)
  double dual_clip_fraction = 0;  // mean_r (A_r < 0 and the dual clip held the term at dual_clip A_r)
};

// The one log-prob of the learning layer. A row's diagonal Gaussian log-density from its
// standardised deviations z_j = (a_j - mean_j) / sigma_j, accumulated in float dimension by
// dimension:
//   sum_j (-z_j^2 / 2 - log_std_j - log(2 pi) / 2)
// gaussian_log_prob below computes z from actions and means; the learner's sampling
// (Learner::act) passes its noise, the z it drew.
float gaussian_log_density(std::span<const float> z, std::span<const float> log_std);

// Diagonal Gaussian log-probabilities of the rows of `actions` under means `mean` and log
// standard deviations `log_std` (one per action dimension), gaussian_log_density of
//   z_rj = (a_rj - mean_rj) exp(-log_std_j)
void gaussian_log_prob(std::span<const float> mean, std::span<const float> actions, std::span<const float> log_std,
                       std::span<float> logp);
// Its backward: given d_logp (d something / d logp_r), writes d/dmean = d_logp_r z_rj / sigma_j into
// d_mean (overwritten) and adds d/dlog_std = sum_r d_logp_r (z_rj^2 - 1) to d_log_std.
void gaussian_log_prob_backward(std::span<const float> mean, std::span<const float> actions,
                                std::span<const float> log_std, std::span<const float> d_logp,
                                std::span<float> d_mean, std::span<double> d_log_std);

// The Gaussian's entropy, sum_j (log_std_j + (1 + log(2 pi)) / 2); its gradient with respect to
// each log_std_j is 1.
double gaussian_entropy(std::span<const float> log_std);

// The log-ratio past which clipped_surrogate_grad caps a sample's ratio (exp(20) = 4.9e8, far past
// any clip): float's exp overflows at 88.7.
inline constexpr float kMaxLogRatio = 20.0f;

// The clipped surrogate objective of one minibatch (Schulman et al. 2017), dual-clipped (Ye et
// al. 2020, "Mastering complex control in MOBA games with deep RL"):
//   ratio_r = exp(min(logp_r - logp_ref_r, kMaxLogRatio)), no gradient through the cap
//   o_r     = min(ratio_r A_r, clamp(ratio_r, 1 - clip, 1 + clip) A_r)
//   J       = mean_r w_r (A_r < 0 and dual_clip > 0 ? max(o_r, dual_clip A_r) : o_r)
// with w_r = weights[r], or 1 when `weights` is empty. The dual clip bounds what a sample with a
// negative advantage and a ratio past dual_clip (> 1) can do: its term is the constant
// dual_clip A_r and its gradient 0. dual_clip <= 0 is the plain clipped surrogate. Writes
// coef * dJ/dlogp into d_logp.
PolicyTerm clipped_surrogate_grad(std::span<const float> logp, std::span<const float> logp_ref,
                                  std::span<const float> advantages, std::span<const float> weights, double clip,
                                  double dual_clip, double coef, std::span<float> d_logp);

// The analytic KL divergence KL(pi_ref || pi) of two diagonal Gaussians per row, averaged over the
// rows (RLlib's PPO penalty, DiagGaussian.kl):
//   KL_r = sum_j (ls_j - ls_ref_j + (exp(2 ls_ref_j) + (mean_ref_rj - mean_rj)^2) / (2 exp(2 ls_j)) - 1/2)
// Adds coef * dKL/dmean to d_mean and coef * dKL/dlog_std to d_log_std (KL = the rows' mean).
// Returns the mean KL.
double gaussian_kl_grad(std::span<const float> mean_ref, std::span<const float> log_std_ref, std::span<const float> mean,
                        std::span<const float> log_std, double coef, std::span<float> d_mean,
                        std::span<double> d_log_std);

// The clipped value loss (PPO2 / CleanRL):
//   L = 0.5 mean_r max((v_r - R_r)^2, (v_old_r + clamp(v_r - v_old_r, -vf_clip, vf_clip) - R_r)^2)
// or 0.5 mean_r (v_r - R_r)^2 when vf_clip <= 0. Writes coef * dL/dv into d_v (overwritten).
// Returns L.
double clipped_value_loss_grad(std::span<const float> v, std::span<const float> v_old,
                               std::span<const float> returns, double vf_clip, double coef, std::span<float> d_v);

// CoPO's LCF meta-gradient loss of one minibatch (docs/learning.md section 3, CoPO facts 2.6)
// for the LCF parameters p = [atanh(mean), log std]:
//   mean  = clamp(tanh(p0), -(1 - 1e-6), 1 - 1e-6),  std = exp(clamp(p1, -20, 2))
//   phi_s = (mean + std eps_s) pi / 2
//   L     = -c mean_s ((cos(phi_s) A_own_s + sin(phi_s) A_nb_s - mixed_mean) / mixed_std)
// Writes dL/dp into d_params (overwritten). Returns L.
double lcf_loss_grad(std::span<const float, 2> params, std::span<const float> eps, std::span<const float> adv_own,
                     std::span<const float> adv_nb, double mixed_mean, double mixed_std, double c,
                     std::span<double, 2> d_params);

// out = (x - mean(x)) / (std(x) + 1e-8) with the population standard deviation: the per-minibatch
// advantage normalisation. out may alias x.
void normalize(std::span<const float> x, std::span<float> out);

}  // namespace starling::learn
