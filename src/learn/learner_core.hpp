// learn (internal, LibTorch): the learner's state (networks, optimisers, normaliser, RNG, and an
// algorithm's own state beside them) and the PPO pieces every algorithm's update is written with.
// Who owns what:
//   learner_core.cpp  this state's construction, the lr schedule, the flat parameter buffers and
//                     their conversion to and from torch's Adam state
//   ppo_update.cpp    the PPO update (Batch, surrogate, step, ppo_epochs, ppo_update)
//   inference.cpp     acting, log-probs, values, a rollout's completion (the facade's inference)
//   learner_io.cpp    checkpoint save and load
//   learner.cpp       the facade (learn/learner.hpp) over these
//   copo.cpp          CoPO's LCF state (an AlgorithmState) and its meta step
//   copo_meta.cpp     the meta step's inner products (copo_meta.hpp, also used by the test probe)
// Included only by those files (copo_meta.hpp's users: copo.cpp and the test probe,
// tests/support/learn_probe.cpp); nothing else outside src/learn sees it.
#pragma once

#include "learn/learner.hpp"
#include "learn/loss_grad.hpp"
#include "learn/nets.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace starling::learn {

constexpr int kActionDim = 2;

struct LearnerCore;

// An algorithm's learner state beyond PPO's (CoPO: the LCF parameters, their optimiser and the
// collecting policy's copy, copo.cpp), made by AlgorithmSpec::make_state when the learner is
// built and owned by it: saved into and loaded from its checkpoints, and copied into an acting
// copy of the learner (--overlap) with the networks.
class AlgorithmState {
 public:
  virtual ~AlgorithmState() = default;
  virtual void save(torch::serialize::OutputArchive& ar) const = 0;
  virtual void load(torch::serialize::InputArchive& ar) = 0;  // c10::Error on a missing record
  virtual void copy_weights_from(const AlgorithmState& other) = 0;
  virtual LcfDist lcf() const = 0;                        // the LCF distribution
  virtual std::array<double, 2> lcf_parameters() const = 0;  // its trained parameters
};

// out[r * width + k] = src[idx[r] * width + k] for k < width: a minibatch's rows of a contiguous
// float32 tensor [n] (width 1) or [n, width].
void gather_rows(const torch::Tensor& src, std::span<const std::int64_t> idx, std::size_t width, std::vector<float>& out);

// A contiguous float32 tensor's elements, and a minibatch index tensor's, as spans.
inline std::span<const float> span_of(const torch::Tensor& t) {
  return {t.data_ptr<float>(), static_cast<std::size_t>(t.numel())};
}
inline std::span<float> mutable_span_of(torch::Tensor& t) {
  return {t.data_ptr<float>(), static_cast<std::size_t>(t.numel())};
}
inline std::span<const std::int64_t> span_of_index(const torch::Tensor& idx) {
  return {idx.data_ptr<std::int64_t>(), static_cast<std::size_t>(idx.numel())};
}

// A finished rollout as tensors (copies).
struct Batch {
  torch::Tensor obs, critic_obs, actions, logp_old, lcf;
  // LearnerDef::decoupled: log pi_prox(a|s) of the policy at the update's start, and the
  // behaviour weights exp(logp_prox - logp_old); undefined otherwise.
  torch::Tensor logp_prox, behaviour_weight;
  // PpoDef::kl_coeff > 0: the policy's means [n, 2] and log-std at the update's start, the
  // reference of the KL penalty (the proximal policy under --overlap, else the behaviour policy).
  torch::Tensor mean_ref;
  std::vector<float> log_std_ref;
  std::vector<torch::Tensor> values, returns, advantages;  // per head
  std::int64_t n = 0;
};

// Every parameter the optimiser trains (the policy's, then each value net's) as views into one
// float32 buffer, their gradients as views into another, and Adam's moments beside them
// (flat_adam.hpp). torch::optim::Adam stays the checkpoint format of the moments: save() writes
// them into its per-parameter state and load() reads them back.
struct FlatParams {
  std::vector<torch::Tensor> tensors;   // the parameters, in optimiser order
  torch::Tensor params, grads, exp_avg, exp_avg_sq;  // [n]
  std::int64_t policy_numel = 0;        // policy parameters come first
  std::int64_t step = 0;                // Adam steps taken
  double lr = 0;                        // the current learning rate (set_lr)
};

struct LearnerCore {
  LearnerDef def;
  const AlgorithmSpec* spec;
  int policy_dim = 0, critic_dim = 0, heads = 1;
  torch::Generator gen;
  GaussianPolicy policy{nullptr};
  std::vector<ValueNet> value_nets;    // [heads]
  std::unique_ptr<torch::optim::Adam> optimizer;  // checkpoint format of the moments (FlatParams)
  FlatParams flat;
  MlpTape policy_tape;                 // ppo_epochs' scratch: the taped passes of one minibatch
  std::vector<MlpTape> value_tapes;
  struct Gathered {                    // the per-row inputs of one minibatch's losses
    std::vector<float> actions, logp, d_logp, logp_ref, weights, v_old, returns, mean_ref;
  } gathered;
  std::unique_ptr<AlgorithmState> algorithm_state;  // AlgorithmSpec::make_state's (null: PPO's state only)
  RunningNorm norm;
  double kl_coeff = 0;                 // the adaptive KL penalty's current weight (PpoDef::kl_coeff at start)

  explicit LearnerCore(const LearnerDef& d);

  void set_lr(double progress);    // the lr schedule (PpoDef::lr_anneal)
  // Points every trained parameter and its gradient at the flat buffers, copying the current
  // values in (after construction, and after a checkpoint's load replaced the tensors' storage).
  void flatten();
  void moments_to_optimizer();     // flat moments -> torch Adam state (before saving)
  void moments_from_optimizer();   // torch Adam state -> flat moments (after loading)
  Batch tensors(const Rollout& ro);  // decoupled: also the proximal log-probs (a forward pass)

  // The clipped surrogate of minibatch `idx` (loss_grad.hpp) for the new policy's means [rows, 2]
  // and advantages: around logp_old (plain PPO) or, decoupled, around logp_prox with each
  // sample's min(...) weighted by its behaviour weight. Writes coef * dJ/dmean into d_mean
  // (a [rows, 2] float32 tensor it allocates) and adds coef * dJ/dlog_std to d_log_std.
  // Leaves the minibatch's actions in gathered.actions.
  PolicyTerm surrogate(const Batch& b, std::span<const std::int64_t> idx, const torch::Tensor& mean,
                       std::span<const float> advantages, double coef, torch::Tensor& d_mean,
                       std::span<double> d_log_std);

  // One optimiser step: zeroes the flat gradient buffer, lets `fill` add every gradient into it
  // (the taped backward passes and the log-std terms), then checks finiteness, clips the policy's
  // and the value nets' gradient norms separately and takes the Adam step. Returns the two norms
  // before clipping.
  std::pair<double, double> step(int iteration, const std::function<void()>& fill);

  // PpoDef::epochs passes over shuffled minibatches: the clipped surrogate on `advantage` (one
  // entry per sample, normalised per minibatch when PpoDef::normalize_advantages) plus vf_coef
  // times the sum of every head's clipped value loss, minus entropy_coef times the entropy.
  // Writes the means of the losses and diagnostics into out.
  void ppo_epochs(const Batch& b, const torch::Tensor& advantage, int iteration, UpdateStats& out);

  // Checkpoints (learner_io.cpp): Learner::save / Learner::load.
  void save(const std::string& path, const std::string& extra) const;
  std::string load(const std::string& path);
};

// The facade's state (learn/learner.hpp keeps it behind a pointer).
struct Learner::Impl : LearnerCore {
  using LearnerCore::LearnerCore;
};

}  // namespace starling::learn
