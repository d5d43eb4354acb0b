// learn (internal, LibTorch): the learner's state (learner_core.hpp) as it is built (networks
// orthogonally initialised from the seeded generator, the optimiser, the algorithm's own state),
// the lr schedule, the flat parameter and gradient buffers the update steps in place, and the
// conversion of their Adam moments to and from torch's Adam state (the checkpoint format).
#include "learn/learner_core.hpp"

#include "core/errors.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>

namespace starling::learn {

LearnerCore::LearnerCore(const LearnerDef& d)
    : def(d), spec(&d.algorithm.spec()), gen(at::detail::createCPUGenerator(d.seed)) {
  def.validate();
  keep_freed_memory();
  if (def.torch_threads > 0) set_compute_threads(def.torch_threads);
  policy_dim = def.obs_dim + (spec->episode_input ? 1 : 0);
  critic_dim = spec->critic_dim(def.obs_dim, policy_dim);
  heads = spec->heads;
  policy = GaussianPolicy(policy_dim, def.ppo.hidden, kActionDim, def.ppo.init_log_std, gen, def.ppo.layers);
  std::vector<torch::Tensor> all = policy->parameters();
  for (int h = 0; h < heads; ++h) {
    value_nets.push_back(ValueNet(critic_dim, def.ppo.hidden, gen, def.ppo.layers));
    for (auto& p : value_nets.back()->parameters()) all.push_back(p);
  }
  optimizer = std::make_unique<torch::optim::Adam>(
      all, torch::optim::AdamOptions(def.ppo.lr).eps(def.ppo.adam_eps));
  // The algorithm's own state next (CoPO's draws its copy of the policy from gen here).
  if (spec->make_state) algorithm_state = spec->make_state(*this);
  flat.tensors = all;
  flat.lr = def.ppo.lr;
  kl_coeff = def.ppo.kl_coeff;
  flatten();
  norm = RunningNorm(def.obs_dim, def.ppo.obs_clip);
  if (def.precision == Precision::Bf16) {
    policy->net->compute = torch::kBFloat16;
    for (auto& v : value_nets) v->net->compute = torch::kBFloat16;
  }
}

void LearnerCore::set_lr(double progress) {
  flat.lr = def.ppo.lr_anneal ? def.ppo.lr * std::max(0.0, 1.0 - progress) : def.ppo.lr;
  for (auto& group : optimizer->param_groups()) {
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(flat.lr);
  }
}

void LearnerCore::flatten() {
  torch::NoGradGuard no_grad;
  std::int64_t n = 0;
  for (const auto& t : flat.tensors) n += t.numel();
  if (!flat.params.defined() || flat.params.numel() != n) {
    flat.params = torch::empty({n}, torch::kFloat32);
    flat.grads = torch::zeros({n}, torch::kFloat32);
    flat.exp_avg = torch::zeros({n}, torch::kFloat32);
    flat.exp_avg_sq = torch::zeros({n}, torch::kFloat32);
  }
  flat.policy_numel = 0;
  for (const auto& t : policy->parameters()) flat.policy_numel += t.numel();
  std::int64_t at = 0;
  for (auto& t : flat.tensors) {
    const std::int64_t k = t.numel();
    torch::Tensor slot = flat.params.narrow(0, at, k).view(t.sizes());
    if (slot.data_ptr() != t.data_ptr()) {
      slot.copy_(t);
      t.set_data(slot);
    }
    t.mutable_grad() = flat.grads.narrow(0, at, k).view(t.sizes());
    at += k;
  }
}

void LearnerCore::moments_to_optimizer() {
  if (flat.step == 0) return;  // as torch's Adam: no state before its first step
  std::int64_t at = 0;
  for (const auto& t : flat.tensors) {
    const std::int64_t k = t.numel();
    auto state = std::make_unique<torch::optim::AdamParamState>();
    state->step(flat.step);
    state->exp_avg(flat.exp_avg.narrow(0, at, k).view(t.sizes()).clone());
    state->exp_avg_sq(flat.exp_avg_sq.narrow(0, at, k).view(t.sizes()).clone());
    optimizer->state()[c10::guts::to_string(t.unsafeGetTensorImpl())] = std::move(state);
    at += k;
  }
}

void LearnerCore::moments_from_optimizer() {
  torch::NoGradGuard no_grad;
  flat.step = 0;
  flat.exp_avg.zero_();
  flat.exp_avg_sq.zero_();
  std::int64_t at = 0;
  for (const auto& t : flat.tensors) {
    const std::int64_t k = t.numel();
    const auto it = optimizer->state().find(c10::guts::to_string(t.unsafeGetTensorImpl()));
    if (it != optimizer->state().end()) {
      const auto& state = static_cast<const torch::optim::AdamParamState&>(*it->second);
      if (flat.step != 0 && state.step() != flat.step) {
        throw InputError("checkpoint: the optimiser's parameters hold different step counts");
      }
      flat.step = state.step();
      flat.exp_avg.narrow(0, at, k).copy_(state.exp_avg().reshape({k}));
      flat.exp_avg_sq.narrow(0, at, k).copy_(state.exp_avg_sq().reshape({k}));
    }
    at += k;
  }
}

}  // namespace starling::learn
