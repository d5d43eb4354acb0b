// learn (internal, LibTorch): the learner's checkpoints. save() writes everything the learner
// owns (networks, optimiser moments, the algorithm's own state, normaliser, RNG, KL weight) plus
// the caller's opaque text into a torch archive sealed with the integrity trailer
// (checkpoint_file.hpp), through a temporary file and a rename; load() verifies every byte first
// and refuses a file of another algorithm, observation size or network shape, naming it.
#include "learn/learner_core.hpp"

#include "core/errors.hpp"
#include "learn/checkpoint_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace starling::learn {
namespace {

constexpr const char* kFormat = "starling-learner-1";

}  // namespace

void LearnerCore::save(const std::string& path, const std::string& extra) const {
  torch::serialize::OutputArchive ar;
  ar.write("format", c10::IValue(std::string(kFormat)));
  ar.write("algorithm", c10::IValue(std::string(to_string(def.algorithm))));
  ar.write("obs_dim", c10::IValue(static_cast<std::int64_t>(def.obs_dim)));
  ar.write("hidden", c10::IValue(static_cast<std::int64_t>(def.ppo.hidden)));
  ar.write("layers", c10::IValue(static_cast<std::int64_t>(def.ppo.layers)));
  torch::serialize::OutputArchive pa;
  policy->save(pa);
  ar.write("policy", pa);
  for (int h = 0; h < heads; ++h) {
    torch::serialize::OutputArchive va;
    value_nets[static_cast<std::size_t>(h)]->save(va);
    ar.write("value" + std::to_string(h), va);
  }
  torch::serialize::OutputArchive oa;
  const_cast<LearnerCore*>(this)->moments_to_optimizer();
  optimizer->save(oa);
  ar.write("optimizer", oa);
  if (algorithm_state) algorithm_state->save(ar);  // the algorithm's own records (CoPO: lcf_params, lcf_optimizer)
  ar.write("norm_count", c10::IValue(norm.count()));
  ar.write("norm_mean", torch::tensor(norm.mean(), torch::kFloat64), true);
  ar.write("norm_var", torch::tensor(norm.var(), torch::kFloat64), true);
  ar.write("rng", gen.get_state(), true);
  ar.write("kl_coeff", c10::IValue(kl_coeff));
  ar.write("extra", c10::IValue(extra));
  const std::string tmp = path + ".tmp";
  // A failed write is a failure of the run (SimulationError: the run row ends 'failed'), never
  // bad input, and leaves no temporary file behind.
  const auto fail = [&](const std::string& why) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw SimulationError(why);
  };
  if (std::filesystem::is_directory(path)) fail("cannot write checkpoint " + path + ": it is a directory");
  // The archive, then the integrity trailer (checkpoint_file.hpp) that load() checks first.
  std::ostringstream archive;
  try {
    ar.save_to(archive);
  } catch (const c10::Error& e) {
    fail("cannot write checkpoint " + tmp + ": " + e.what_without_backtrace());
  }
  {
    const std::string sealed = seal_checkpoint(std::move(archive).str());
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(sealed.data(), static_cast<std::streamsize>(sealed.size()));
    out.close();
    if (!out) fail("cannot write checkpoint " + tmp + " (disk full, or no permission?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail("cannot rename checkpoint " + tmp + " to " + path + ": " + ec.message());
}

std::string LearnerCore::load(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw InputError("checkpoint " + path + " is a directory; pass the checkpoint file in it (latest-<algo>.ckpt)");
  }
  if (!std::filesystem::is_regular_file(path)) throw InputError("checkpoint " + path + " does not exist");
  try {
    // Every byte is checked (trailer checksum, every record's CRC-32) before torch reads any.
    const std::string bytes = read_verified_checkpoint(path);
    torch::serialize::InputArchive ar;
    ar.load_from(bytes.data(), bytes.size());
    c10::IValue v;
    if (!ar.try_read("format", v) || !v.isString() || v.toStringRef() != kFormat) {
      throw InputError("checkpoint " + path + " is not a Starling learner checkpoint (" + kFormat + ")");
    }
    ar.read("algorithm", v);
    const std::string algo = v.toStringRef();
    ar.read("obs_dim", v);
    const std::int64_t obs = v.toInt();
    ar.read("hidden", v);
    const std::int64_t hidden = v.toInt();
    // Checkpoints written before the depth was a setting hold two hidden layers.
    const std::int64_t layers = ar.try_read("layers", v) ? v.toInt() : 2;
    if (algo != to_string(def.algorithm) || obs != def.obs_dim || hidden != def.ppo.hidden || layers != def.ppo.layers) {
      throw InputError("checkpoint " + path + " is for algorithm " + algo + ", obs size " + std::to_string(obs) +
                       ", hidden " + std::to_string(hidden) + ", layers " + std::to_string(layers) + "; this run is " +
                       std::string(to_string(def.algorithm)) + ", obs size " + std::to_string(def.obs_dim) +
                       ", hidden " + std::to_string(def.ppo.hidden) + ", layers " + std::to_string(def.ppo.layers) +
                       " (pass the checkpoint's --algo, --hidden and --layers)");
    }
    torch::serialize::InputArchive pa;
    ar.read("policy", pa);
    policy->load(pa);
    for (int h = 0; h < heads; ++h) {
      torch::serialize::InputArchive va;
      ar.read("value" + std::to_string(h), va);
      value_nets[static_cast<std::size_t>(h)]->load(va);
    }
    torch::serialize::InputArchive oa;
    ar.read("optimizer", oa);
    optimizer->load(oa);
    flatten();  // loading replaced the parameters' storage
    moments_from_optimizer();
    if (algorithm_state) algorithm_state->load(ar);
    ar.read("norm_count", v);
    const double count = v.toDouble();
    torch::Tensor mean, var;
    ar.read("norm_mean", mean, true);
    ar.read("norm_var", var, true);
    mean = mean.contiguous();
    var = var.contiguous();
    norm.set_state(count, std::vector<double>(mean.data_ptr<double>(), mean.data_ptr<double>() + mean.numel()),
                   std::vector<double>(var.data_ptr<double>(), var.data_ptr<double>() + var.numel()));
    torch::Tensor rng;
    ar.read("rng", rng, true);
    gen.set_state(rng);
    // The KL penalty's adapted weight (checkpoints before it: the configured initial one).
    kl_coeff = ar.try_read("kl_coeff", v) ? v.toDouble() : def.ppo.kl_coeff;
    ar.read("extra", v);
    return v.toStringRef();
  } catch (const c10::Error& e) {
    throw InputError("checkpoint " + path + " is corrupt or unreadable: " + e.what_without_backtrace());
  }
}

}  // namespace starling::learn
