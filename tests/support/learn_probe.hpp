// tests/support: plain-C++ entry points into the learning layer's LibTorch code, for tests that
// must not compile LibTorch headers (built as the starling_learn_probe library, tests/CMakeLists.txt:
// test support, not part of the production library). Each one runs the very function the learner
// uses (src/learn/nets.hpp, loss_grad.hpp, flat_adam.hpp), converting std::vector in and out; the
// losses (clipped_surrogate ... gaussian_log_prob) are the update's hand-written ones. The
// compare_* functions differentiate them a second time by autograd through their LibTorch tensor
// reference, which lives here, in learn_probe.cpp.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace starling::learn::probe {

struct SurrogateValues {
  double loss = 0, clip_fraction = 0, approx_kl = 0, dual_clip_fraction = 0;
};
// weights: decoupled PPO's per-sample behaviour weights (empty: plain PPO); dual_clip <= 0: off.
SurrogateValues clipped_surrogate(std::span<const float> logp_new, std::span<const float> logp_old,
                                  std::span<const float> advantages, double clip, std::span<const float> weights = {},
                                  double dual_clip = 0.0);
double clipped_value_loss(std::span<const float> v, std::span<const float> v_old,
                          std::span<const float> returns, double vf_clip);
std::vector<float> normalize_advantages(std::span<const float> advantages);

// The minibatches one update epoch would draw from n = advantages.size() samples with the given
// minibatch size and seed, each holding its normalised advantages.
std::vector<std::vector<float>> minibatch_advantages(std::span<const float> advantages, int minibatch,
                                                     std::uint64_t seed);

// Diagonal Gaussian log-prob of each row of action [rows * dim] under mean [rows * dim] and a
// shared log_std [dim]; and its entropy.
std::vector<float> gaussian_log_prob(std::span<const float> mean, std::span<const float> log_std,
                                     std::span<const float> action, int dim);
double gaussian_entropy(std::span<const float> log_std);

// The gradient d/dx sum(upstream * fast_tanh(x)) as autograd computes it through the learner's
// tanh (src/learn/nets.hpp fast_tanh), in float32.
std::vector<float> fast_tanh_gradient(std::span<const float> x, std::span<const float> upstream);

// Seeded minibatch losses (rows samples, 2 action dimensions; some advantages zero, some value
// ties v == v_old) differentiated twice: by hand (loss_grad.hpp, as the update runs them) and by
// autograd through their tensor reference (learn_probe.cpp: diag_gaussian_log_prob,
// clipped_surrogate, clipped_value_loss). The largest differences of the losses, the diagnostics and the gradients
// with respect to the means, the log-stds and the values; the gradients' magnitudes; and which
// fractions of the rows the policy and value clips cut (so a test can see both branches ran).
struct LossGradComparison {
  double policy_loss_diff = 0, clip_fraction_diff = 0, approx_kl_diff = 0;
  double mean_grad_diff = 0, mean_grad_scale = 0, log_std_grad_diff = 0, log_std_grad_scale = 0;
  double value_loss_diff = 0, value_grad_diff = 0, value_grad_scale = 0;
  double clip_fraction = 0, value_clip_fraction = 0, dual_clip_fraction = 0;
};
LossGradComparison compare_loss_gradients(int rows, double clip, double vf_clip, bool weighted, std::uint64_t seed,
                                          double dual_clip = 0.0);

// CoPO's LCF loss of `rows` seeded samples (noise, own and neighbourhood advantages, c = 0.7)
// at LCF parameters (p0, p1): by hand (loss_grad.hpp lcf_loss_grad, as the meta step runs it)
// and by autograd through the same expression written with LibTorch tensors. The losses and the
// gradient with respect to p, both ways.
struct LcfGradComparison {
  double loss_hand = 0, loss_autograd = 0;
  double grad_hand[2] = {}, grad_autograd[2] = {};
};
LcfGradComparison compare_lcf_gradient(int rows, double p0, double p1, std::uint64_t seed);

// `steps` Adam steps on seeded parameters [n] with seeded gradients, once with flat_adam.hpp's
// adam_step and once with torch::optim::Adam (lr, eps as given): the largest difference of the
// parameters afterwards, and their largest change from the start.
struct AdamComparison {
  double max_diff = 0, max_change = 0;
};
AdamComparison compare_adam(int n, int steps, double lr, double eps, std::uint64_t seed);

// A seeded MLP (in -> hidden x layers -> out) on `rows` seeded inputs, differentiated twice for
// sum(c * output) (seeded c): by autograd through MlpImpl::forward, and by the update's taped
// forward and hand-written backward (src/learn/nets.hpp MlpImpl::forward with a tape, MlpImpl::backward_taped). Returns the
// largest differences of the outputs and of every parameter's gradient, and their magnitudes.
struct TapeComparison {
  double output_diff = 0, grad_diff = 0, output_scale = 0, grad_scale = 0;
};
TapeComparison compare_taped_mlp(int in, int hidden, int layers, int out, int rows, bool bf16, std::uint64_t seed);

// CoPO's meta-step inner product c = <g_new, g_old> of one seeded minibatch (copo_meta.hpp): by
// LcfInnerProducts (one pass of each policy over all `rows`, then the minibatch's parameter-
// gradient products), and by autograd: g_new = grad of J_global = mean(w min(r A, clip(r) A))
// through the new policy's differentiable forward, g_old = grad of mean(log pi_old) through the
// old one's, c = sum of their elementwise products. Two seeded policies (obs 5, hidden 16,
// `layers` hidden layers, their heads perturbed so the means are not ~0), seeded actions, a
// reference log-prob near the new policy's (so the clip cuts some rows and not others), seeded
// advantages normalised over the minibatch, the clip, optional behaviour weights and dual clip. Also the
// fraction of the minibatch's rows the clip cut, and the sum of the products' magnitudes (the
// scale rounding errors are relative to: c is a sum of terms of both signs). The autograd side
// always runs in float32, the exact value a bfloat16 pass approximates.
struct LcfInnerComparison {
  double fast = 0, autograd = 0, clip_fraction = 0, scale = 0;
};
LcfInnerComparison compare_lcf_inner_products(int rows, int minibatch, int layers, bool bf16, bool weighted,
                                              double clip, double dual_clip, std::uint64_t seed);

// Weights of a freshly initialised network, layer by layer (row-major [out, in]).
struct Layer {
  int out = 0, in = 0;
  std::vector<float> weight, bias;
};
// kind: "policy" (GaussianPolicy, 2 outputs) or "value" (ValueNet).
std::vector<Layer> initial_layers(const char* kind, int in, int hidden, std::uint64_t seed);
std::vector<float> policy_initial_log_std(int in, int hidden, double init_log_std, std::uint64_t seed);

}  // namespace starling::learn::probe
