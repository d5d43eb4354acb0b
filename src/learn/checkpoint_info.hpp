// learn: what a checkpoint says about itself, read without building a learner, so `starling eval`
// can take the algorithm from the checkpoint instead of asking for it. No LibTorch header here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace starling::learn {

// The algorithm ("ippo", "ippo-local", "mfpo", "copo") of the checkpoint at path, after the same
// integrity checks as Learner::load (trailer, every record's CRC-32). InputError naming the file
// when it is missing, corrupt, not a Starling learner checkpoint or of an unknown algorithm.
std::string checkpoint_algorithm(const std::string& path);

// The seed of the run that trained the checkpoint at path (`starling eval` evaluates with it unless
// given --seed), after the same checks; nullopt for a checkpoint written before it was recorded
// (trainer state older than starling-trainer-3).
std::optional<std::uint64_t> checkpoint_seed(const std::string& path);

// The shape of the checkpoint's learner, as its run was given it: what a learner that loads it
// must be built with (Learner::load refuses another), and its run's seed, after the same checks,
// from one read of the file.
struct CheckpointShape {
  std::string algorithm;
  int obs_dim = 0, hidden = 0, layers = 0;
  bool normalised = false;  // the run normalised observations (--obs-norm): its normaliser saw data
  std::optional<std::uint64_t> seed;  // as checkpoint_seed
};
CheckpointShape checkpoint_shape(const std::string& path);

}  // namespace starling::learn
