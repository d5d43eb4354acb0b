// learn: the shared policy, its value network(s) and their update, for any registered victim
// algorithm (SPEC 5; learn/algorithm.hpp: each algorithm describes its policy input, critic
// input, value heads and update in a file of its own). Plain C++ facade (pimpl): LibTorch stays
// inside the learn layer's .cpp files (learner_core.hpp is the internal side).
// docs/learning.md documents every setting, its default and where it differs from CoPO / RLlib.
#pragma once

#include "learn/algorithm.hpp"
#include "learn/precision.hpp"
#include "learn/ppo_math.hpp"
#include "learn/rollout.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace starling::learn {

struct LearnerDef {
  Algorithm algorithm;          // a registered algorithm (learn/algorithm.hpp); default ippo
  int obs_dim = 91;             // the environment's observation size (without the CoPO LCF)
  PpoDef ppo;
  LcfDef lcf;
  std::uint64_t seed = 0;       // network init, action sampling, minibatch shuffles, LCF samples
  int torch_threads = 1;        // torch::set_num_threads; 0 = leave LibTorch's default
  Precision precision = Precision::Fp32;  // compute dtype of the hidden layers (learn/precision.hpp)
  // Decoupled PPO (Hilton et al. 2021), for rollouts collected by an older policy (TrainDef::overlap):
  // the clip is centred on the policy at the update's start (the "proximal" policy) instead of
  // the behaviour policy that collected, and each sample's surrogate is weighted by
  // pi_prox / pi_behaviour. With the behaviour policy equal to the proximal one it is plain PPO.
  bool decoupled = false;
  void validate() const;        // InputError
};

class Learner {
 public:
  explicit Learner(const LearnerDef& def);
  ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  const LearnerDef& def() const;
  int obs_dim() const;     // environment observation
  int policy_dim() const;  // obs_dim (+1 for copo)
  int critic_dim() const;  // policy_dim, or 2 * obs_dim + 2 for mfpo
  int heads() const;       // 1, or 3 for copo (own, neighbourhood, global)
  std::vector<double> gammas() const;  // per head

  // Observation normaliser over the environment obs (identity when ppo.normalize_obs is off).
  void update_normaliser(std::span<const float> raw, int rows, std::span<const std::uint8_t> mask);
  void normalise(std::span<const float> raw, int rows, std::span<float> out) const;
  const RunningNorm& normaliser() const;

  // Inference under NoGradGuard over a whole batch: obs [rows * policy_dim].
  // Samples a ~ N(mean, std) (unclipped; deterministic = the mean) and its log-prob.
  void act(std::span<const float> obs, int rows, std::span<float> actions, std::span<float> logp,
           bool deterministic = false);
  void log_prob(std::span<const float> obs, std::span<const float> actions, int rows,
                std::span<float> logp) const;
  void policy_mean(std::span<const float> obs, int rows, std::span<float> mean) const;
  std::array<float, 2> log_std() const;
  // critic_obs [rows * critic_dim] -> out [rows * heads], head-minor.
  void values(std::span<const float> critic_obs, int rows, std::span<float> out) const;

  // CoPO's LCF distribution (mean = tanh(param0), std = exp(clamp(param1, -20, 2))).
  LcfDist lcf() const;
  std::array<double, 2> lcf_parameters() const;

  // Overlapped training (TrainDef::overlap): an acting copy of the learner takes its networks
  // and LCF parameters (weights only; the copy's normaliser, RNG and optimisers stay its own),
  // and the learner takes the acting copy's normaliser before it saves a checkpoint.
  void copy_weights_from(const Learner& other);
  void set_normaliser(const RunningNorm& norm);

  // Finishes a collected rollout: evaluates its pending values (every transition's critic input
  // and the pending bootstraps, in batches of up to 4096 rows, with the value nets as they are
  // now) and computes every head's advantages and returns (Rollout::finish with gammas() and
  // PpoDef::lambda).
  void complete(Rollout& rollout) const;

  // One PPO update (and for copo the LCF meta step) on a finished rollout. progress in [0, 1] is
  // the fraction of the run done (lr annealing). Throws SimulationError naming `iteration` on a
  // non-finite loss or gradient, before any parameter is changed by that minibatch.
  UpdateStats update(const Rollout& rollout, int iteration, double progress);

  // Checkpoints: everything the learner owns (networks, optimisers, normaliser, LCF, RNG state)
  // plus `extra`, an opaque string of the caller's state. Written to path + ".tmp", then renamed,
  // as the torch archive plus an integrity trailer (checkpoint_file.hpp). load() verifies the
  // trailer and every zip record's CRC-32 first, rejects a file of another algorithm or
  // observation size, or a corrupt one, with InputError naming the file, and returns extra.
  void save(const std::string& path, const std::string& extra) const;
  std::string load(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling::learn

namespace starling {

// The LibTorch version this build links, for RunInfo::torch_version.
std::string torch_version();

}  // namespace starling
