// learn: a trained policy outside training (learn/policy.hpp), over the Learner facade.
#include "learn/policy.hpp"

#include "core/errors.hpp"
#include "learn/checkpoint_info.hpp"
#include "learn/learner.hpp"

#include <algorithm>
#include <vector>

namespace starling::learn {

namespace {

LearnerDef learner_def(const CheckpointShape& shape, const PolicyDef& def) {
  LearnerDef d;
  d.algorithm = parse_algorithm(shape.algorithm);
  d.obs_dim = shape.obs_dim;
  d.ppo.hidden = shape.hidden;
  d.ppo.layers = shape.layers;
  d.ppo.normalize_obs = shape.normalised;
  d.ppo.obs_clip = def.obs_clip;
  d.precision = def.precision;
  d.seed = def.seed;
  d.torch_threads = 1;
  d.validate();
  return d;
}

}  // namespace

struct Policy::Impl {
  explicit Impl(const std::string& checkpoint, const PolicyDef& def)
      : shape(checkpoint_shape(checkpoint)), learner(learner_def(shape, def)) {
    learner.load(checkpoint);
    const AlgorithmSpec& spec = learner.def().algorithm.spec();
    if (spec.episode_input) {
      // CoPO: the LCF's mean, as eval's deterministic draw gives every agent.
      auto lcf = spec.episode_input(def.seed);
      extra = lcf->feature(lcf->draw(learner, true));
      has_extra = true;
    }
  }
  CheckpointShape shape;
  Learner learner;
  bool has_extra = false;
  float extra = 0.0f;
  std::vector<float> input, logp;
};

Policy::Policy(const std::string& checkpoint, const PolicyDef& def) : impl_(std::make_unique<Impl>(checkpoint, def)) {}
Policy::~Policy() = default;

const std::string& Policy::algorithm() const { return impl_->shape.algorithm; }
int Policy::obs_dim() const { return impl_->shape.obs_dim; }
std::optional<std::uint64_t> Policy::seed() const { return impl_->shape.seed; }
std::array<float, 2> Policy::log_std() const { return impl_->learner.log_std(); }

void Policy::act(std::span<const float> obs, int rows, std::span<float> actions, bool deterministic) {
  const int d = impl_->shape.obs_dim;
  if (rows < 0 || obs.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(d)) {
    throw InputError("Policy.act: " + std::to_string(obs.size()) + " observation values are not " + std::to_string(rows) +
                     " rows of the checkpoint's " + std::to_string(d));
  }
  if (actions.size() != static_cast<std::size_t>(rows) * 2) {
    throw InputError("Policy.act: room for " + std::to_string(actions.size()) + " action values, need " +
                     std::to_string(rows * 2));
  }
  if (rows == 0) return;
  const int pd = impl_->learner.policy_dim();
  const auto n = static_cast<std::size_t>(rows);
  std::vector<float> norm(obs.size());
  impl_->learner.normalise(obs, rows, norm);
  impl_->input.assign(n * static_cast<std::size_t>(pd), 0.0f);
  for (std::size_t r = 0; r < n; ++r) {
    std::copy_n(norm.begin() + static_cast<std::ptrdiff_t>(r * static_cast<std::size_t>(d)), d,
                impl_->input.begin() + static_cast<std::ptrdiff_t>(r * static_cast<std::size_t>(pd)));
    if (impl_->has_extra) impl_->input[r * static_cast<std::size_t>(pd) + static_cast<std::size_t>(d)] = impl_->extra;
  }
  impl_->logp.resize(n);
  impl_->learner.act(impl_->input, rows, actions, impl_->logp, deterministic);
  for (float& a : actions) a = std::clamp(a, -1.0f, 1.0f);  // what the env executes (as the trainer clips)
}

}  // namespace starling::learn
