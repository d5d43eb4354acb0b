// learn (internal, LibTorch): the learner's state (networks, optimisers, LCF, normaliser, RNG)
// and the PPO pieces every algorithm's update is written with. Included only by learner.cpp and
// by the algorithm files whose update needs LibTorch (copo.cpp); the facade is learn/learner.hpp.
#pragma once

#include "learn/learner.hpp"
#include "learn/nets.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace starling::learn {

constexpr int kActionDim = 2;

// Throws SimulationError("non-finite <what> in training iteration N") unless every entry is finite.
void require_finite(const torch::Tensor& t, const std::string& what, int iteration);

// A finished rollout as tensors (copies).
struct Batch {
  torch::Tensor obs, critic_obs, actions, logp_old, lcf;
  std::vector<torch::Tensor> values, returns, advantages;  // per head
  std::int64_t n = 0;
};

struct LearnerCore {
  LearnerDef def;
  const AlgorithmSpec* spec;
  int policy_dim = 0, critic_dim = 0, heads = 1;
  torch::Generator gen;
  GaussianPolicy policy{nullptr};
  GaussianPolicy old_policy{nullptr};  // uses_lcf: the policy that collected the rollout
  std::vector<ValueNet> value_nets;    // [heads]
  std::unique_ptr<torch::optim::Adam> optimizer;
  torch::Tensor lcf_params;            // [tanh^-1(mean), log std] (trained when uses_lcf)
  std::unique_ptr<torch::optim::Adam> lcf_optimizer;
  RunningNorm norm;

  explicit LearnerCore(const LearnerDef& d);

  std::vector<torch::Tensor> value_params() const;
  torch::Tensor lcf_mean() const;  // clamp(tanh(param0), +-(1 - 1e-6))
  torch::Tensor lcf_std() const;   // exp(clamp(param1, -20, 2))
  void set_lr(double progress);    // the lr schedule (PpoDef::lr_anneal)
  Batch tensors(const Rollout& ro) const;

  // One optimiser step on a minibatch loss: finiteness checks, separate gradient-norm clips of
  // the policy and of the value nets. Returns the two norms before clipping.
  std::pair<double, double> step(const torch::Tensor& loss, int iteration);

  // PpoDef::epochs passes over shuffled minibatches: the clipped surrogate on `advantage` (one
  // entry per sample, normalised per minibatch when PpoDef::normalize_advantages) plus vf_coef
  // times the sum of every head's clipped value loss, minus entropy_coef times the entropy.
  // Writes the means of the losses and diagnostics into out.
  void ppo_epochs(const Batch& b, const torch::Tensor& advantage, int iteration, UpdateStats& out);
};

}  // namespace starling::learn
