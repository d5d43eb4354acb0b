// learn: the learner's facade (learn/learner.hpp) and LearnerDef's check (PpoDef's and LcfDef's
// come from their settings tables, learn/settings.cpp). The state behind the facade and the jobs done on it are in files of their own
// (learner_core.hpp lists them): construction, the PPO update, inference, checkpoints; an
// algorithm's own state and update in its file.
#include "learn/learner.hpp"

#include "core/errors.hpp"
#include "learn/learner_core.hpp"

#include <algorithm>
#include <cmath>

namespace starling::learn {

void LearnerDef::validate() const {
  if (obs_dim < 1) throw InputError("learner: obs_dim must be >= 1");
  if (torch_threads < 0) throw InputError("learner: torch_threads must be >= 0");
  ppo.validate();
  lcf.validate();
}

Learner::Learner(const LearnerDef& def) : impl_(std::make_unique<Impl>(def)) {}
Learner::~Learner() = default;

const LearnerDef& Learner::def() const { return impl_->def; }
int Learner::obs_dim() const { return impl_->def.obs_dim; }
int Learner::policy_dim() const { return impl_->policy_dim; }
int Learner::critic_dim() const { return impl_->critic_dim; }
int Learner::heads() const { return impl_->heads; }

std::vector<double> Learner::gammas() const {
  std::vector<double> g = impl_->spec->gammas(impl_->def.ppo, impl_->def.lcf);
  return g;
}

void Learner::update_normaliser(std::span<const float> raw, int rows, std::span<const std::uint8_t> mask) {
  if (impl_->def.ppo.normalize_obs) impl_->norm.update(raw, rows, mask);
}

void Learner::normalise(std::span<const float> raw, int rows, std::span<float> out) const {
  if (impl_->def.ppo.normalize_obs) {
    impl_->norm.apply(raw, rows, out);
  } else if (out.data() != raw.data()) {
    std::copy_n(raw.data(), static_cast<std::size_t>(rows) * static_cast<std::size_t>(impl_->def.obs_dim), out.data());
  }
}

const RunningNorm& Learner::normaliser() const { return impl_->norm; }

void Learner::copy_weights_from(const Learner& other) {
  torch::NoGradGuard no_grad;
  auto copy = [](const torch::nn::Module& from, torch::nn::Module& to) {
    const auto src = from.parameters();
    auto dst = to.parameters();
    for (std::size_t k = 0; k < src.size(); ++k) dst[k].copy_(src[k]);
  };
  copy(*other.impl_->policy, *impl_->policy);
  for (std::size_t h = 0; h < impl_->value_nets.size(); ++h) copy(*other.impl_->value_nets[h], *impl_->value_nets[h]);
  if (impl_->algorithm_state) impl_->algorithm_state->copy_weights_from(*other.impl_->algorithm_state);
}

void Learner::set_normaliser(const RunningNorm& norm) {
  impl_->norm.set_state(norm.count(), norm.mean(), norm.var());
}

LcfDist Learner::lcf() const { return impl_->algorithm_state ? impl_->algorithm_state->lcf() : LcfDist{}; }

std::array<double, 2> Learner::lcf_parameters() const {
  return impl_->algorithm_state ? impl_->algorithm_state->lcf_parameters() : std::array<double, 2>{};
}

UpdateStats Learner::update(const Rollout& rollout, int iteration, double progress) {
  if (rollout.policy_dim() != impl_->policy_dim || rollout.critic_dim() != impl_->critic_dim ||
      rollout.heads() != impl_->heads) {
    throw SimulationError("Learner::update: rollout layout does not match the learner");
  }
  // The calling thread's LibTorch / OpenBLAS thread count (OpenMP's is per thread: an update on
  // the trainer's worker thread would otherwise start one OpenMP thread per core).
  if (impl_->def.torch_threads > 0) set_compute_threads(impl_->def.torch_threads);
  if (rollout.size() == 0) {
    UpdateStats empty;
    const LcfDist d = lcf();
    empty.lcf_mean = d.mean;
    empty.lcf_std = d.std;
    return empty;
  }
  return impl_->spec->update(*impl_, rollout, iteration, progress);
}

void Learner::save(const std::string& path, const std::string& extra) const { impl_->save(path, extra); }
std::string Learner::load(const std::string& path) { return impl_->load(path); }

}  // namespace starling::learn

namespace starling {

std::string torch_version() { return TORCH_VERSION; }

}  // namespace starling
