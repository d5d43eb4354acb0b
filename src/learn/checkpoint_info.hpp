// learn: what a checkpoint says about itself, read without building a learner, so `starling eval`
// can take the algorithm from the checkpoint instead of asking for it. No LibTorch header here.
#pragma once

#include <string>

namespace starling::learn {

// The algorithm ("ippo", "ippo-local", "mfpo", "copo") of the checkpoint at path, after the same
// integrity checks as Learner::load (trailer, every record's CRC-32). InputError naming the file
// when it is missing, corrupt, not a Starling learner checkpoint or of an unknown algorithm.
std::string checkpoint_algorithm(const std::string& path);

}  // namespace starling::learn
