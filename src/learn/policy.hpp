// learn: a trained policy outside training. Loads a checkpoint written by `starling train` (the
// policy network, its observation normaliser, CoPO's LCF) and acts on raw env observations as
// `starling eval` does: normalised, the LCF's mean as CoPO's extra input, actions clipped to
// [-1, 1] as the env executes them. Python's starling.Policy. No LibTorch header here.
#pragma once

#include "learn/precision.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace starling::learn {

// The network's shape (algorithm, observation size, hidden width, depth) and whether its run
// normalised observations are read from the checkpoint (checkpoint_info.hpp); these are what it
// does not say.
struct PolicyDef {
  double obs_clip = 10.0;     // --obs-clip of the run (read only when the run normalised)
  Precision precision = Precision::Fp32;
  std::uint64_t seed = 0;     // the action samples' generator (act with deterministic = false)
};

class Policy {
 public:
  // InputError naming the file: missing, corrupt, or not a learner checkpoint.
  explicit Policy(const std::string& checkpoint, const PolicyDef& def = {});
  ~Policy();
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;

  const std::string& algorithm() const;  // the checkpoint's ("ippo", "ippo-local", "mfpo", "copo")
  int obs_dim() const;
  std::optional<std::uint64_t> seed() const;  // the training run's seed, when the checkpoint records it
  std::array<float, 2> log_std() const;       // the policy's state-independent log-std

  // Actions [rows * 2] (steering, acceleration), in [-1, 1], for raw observations [rows * obs_dim]:
  // the policy's mean when deterministic, else a sample of N(mean, std). CoPO's LCF input is its
  // distribution's mean either way. InputError when the spans' sizes do not fit rows.
  void act(std::span<const float> obs, int rows, std::span<float> actions, bool deterministic = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling::learn
