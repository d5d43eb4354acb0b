// learn: reads a checkpoint's own description (its algorithm) from the torch archive.
#include "learn/checkpoint_info.hpp"

#include "core/errors.hpp"
#include "learn/checkpoint_file.hpp"
#include "learn/learner.hpp"
#include "learn/trainer.hpp"

#include <torch/serialize.h>

#include <filesystem>

namespace starling::learn {

namespace {

// Opens the checkpoint at path once (integrity checks, format, a known algorithm) and hands its
// archive and algorithm to `read`; every message names the file.
template <class Read>
auto with_checkpoint(const std::string& path, Read&& read) {
  if (std::filesystem::is_directory(path)) {
    throw InputError("checkpoint " + path + " is a directory; pass the checkpoint file in it (latest-<algo>.ckpt)");
  }
  if (!std::filesystem::is_regular_file(path)) throw InputError("checkpoint " + path + " does not exist");
  const std::string bytes = read_verified_checkpoint(path);
  try {
    torch::serialize::InputArchive ar;
    ar.load_from(bytes.data(), bytes.size());
    c10::IValue v;
    // The format name Learner::save writes (learner_io.cpp, kFormat).
    if (!ar.try_read("format", v) || !v.isString() || v.toStringRef() != "starling-learner-1") {
      throw InputError("checkpoint " + path + " is not a Starling learner checkpoint (starling-learner-1)");
    }
    if (!ar.try_read("algorithm", v) || !v.isString()) {
      throw InputError("checkpoint " + path + " names no algorithm");
    }
    const std::string algo = v.toStringRef();
    try {
      parse_algorithm(algo);
    } catch (const InputError&) {
      throw InputError("checkpoint " + path + " is for algorithm '" + algo + "', which this build does not know");
    }
    return read(ar, algo);
  } catch (const c10::Error& e) {
    throw InputError("checkpoint " + path + " is corrupt or unreadable: " + e.what_without_backtrace());
  }
}

// The trainer's state, as Learner::save writes it (learner.cpp, "extra"): the run's seed.
std::optional<std::uint64_t> seed_of(torch::serialize::InputArchive& ar) {
  c10::IValue v;
  if (!ar.try_read("extra", v) || !v.isString()) return std::nullopt;
  return trainer_state_seed(v.toStringRef());
}

}  // namespace

std::string checkpoint_algorithm(const std::string& path) {
  return with_checkpoint(path, [](torch::serialize::InputArchive&, const std::string& algo) { return algo; });
}

std::optional<std::uint64_t> checkpoint_seed(const std::string& path) {
  return with_checkpoint(path, [](torch::serialize::InputArchive& ar, const std::string&) { return seed_of(ar); });
}

CheckpointShape checkpoint_shape(const std::string& path) {
  return with_checkpoint(path, [](torch::serialize::InputArchive& ar, const std::string& algo) {
    CheckpointShape shape;
    shape.algorithm = algo;
    c10::IValue v;
    // The records Learner::save writes (learner_io.cpp); before the depth was a setting: 2 layers.
    ar.read("obs_dim", v);
    shape.obs_dim = static_cast<int>(v.toInt());
    ar.read("hidden", v);
    shape.hidden = static_cast<int>(v.toInt());
    shape.layers = ar.try_read("layers", v) ? static_cast<int>(v.toInt()) : 2;
    ar.read("norm_count", v);
    shape.normalised = v.toDouble() > 0;
    shape.seed = seed_of(ar);
    return shape;
  });
}

}  // namespace starling::learn
