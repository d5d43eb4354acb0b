// learn (internal, LibTorch): the inner products of CoPO's LCF meta step (copo.cpp), computed from
// one pass over the rollout instead of two forward and backward passes per minibatch.
//
// For each meta minibatch B the step needs c(B) = <g_new, g_old> over the policy's parameters,
//   g_new = grad_theta J_global(B),   J_global = mean_B(min(r A_g, clip(r) A_g))   (the new policy)
//   g_old = grad_theta mean_B(log pi_old(a|s))                                    (the collecting one)
// Both policies stay fixed through the meta step, and every row's contribution to either
// gradient is linear in that row's d loss / d mean: the row's d logp (s_r for J_global, which
// depends on B through the advantages' normalisation and the clip; 1/|B| for g_old) times
// q_r = d logp_r / d mean_r = (a_r - mu_r) / sigma^2, which does not. So once per update, for each
// policy: the taped forward of every row and the backward of q through the hidden layers
// (MlpImpl::backward_data: u_l,r, the row's d logp / d pre-activation of layer l). A minibatch
// then costs only the parameter-gradient products, per hidden layer l
//   G_l = sum_{r in B} (s_r u_l,r) x acts_l,r
// for both policies (and the heads' and log-std's small terms), and c = sum <G_new, G_old>.
// The result equals the per-minibatch passes up to floating-point rounding (copo_meta_test checks
// it against autograd). Memory: per policy and row, the hidden layers' inputs and pre-activation
// gradients and the head's input (about 4.5 KB per row at 2 x 256 in float32).
#pragma once

#include "learn/learner_core.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace starling::learn {

class LcfInnerProducts {
 public:
  // One taped forward and one backward of d logp / d mean per policy (core.policy, the new one,
  // and old_policy) over every row of b. The minibatches' surrogate is core.surrogate's (its clip,
  // dual clip, reference log-probs and behaviour weights); core and b must outlive this.
  LcfInnerProducts(LearnerCore& core, GaussianPolicyImpl& old_policy, const Batch& b);
  // c(B) for the minibatch `rows` (indices into b), with its global advantages as the surrogate
  // uses them (normalised by the caller when PpoDef::normalize_advantages).
  double operator()(std::span<const std::int64_t> rows, std::span<const float> advantages);

 private:
  struct Pass {
    GaussianPolicyImpl* policy = nullptr;
    MlpTape tape;                   // every row's hidden-layer inputs and the head's input
    torch::Tensor mean;             // [n, 2]
    std::vector<torch::Tensor> u;   // [layers] of [n, hidden]: d logp / d pre-activation
  };
  static Pass run(GaussianPolicyImpl& policy, const Batch& b);
  // The parameter gradients of a minibatch whose rows' d logp are d_logp (d_mean = d_logp q):
  // per hidden layer the weight and the bias, then the head's weight and bias.
  std::vector<torch::Tensor> gradients(const Pass& p, const torch::Tensor& idx, const torch::Tensor& d_logp,
                                       const torch::Tensor& d_mean) const;

  LearnerCore& core_;
  const Batch& b_;
  Pass new_, old_;
  std::vector<float> d_logp_old_;  // one minibatch's 1 / |B|
};

}  // namespace starling::learn
