// learn (internal, LibTorch): the learner's inference, under InferenceMode over whole batches:
// sampling actions and their log-probs (Learner::act), the log-probs of given actions
// (Learner::log_prob), the policy's means and log-std, the value heads, and a collected
// rollout's completion (its pending values in large batches, then GAE per head).
#include "learn/learner_core.hpp"

#include <algorithm>

namespace starling::learn {

void Learner::act(std::span<const float> obs, int rows, std::span<float> actions, std::span<float> logp,
                  bool deterministic) {
  c10::InferenceMode inference;  // cheaper than NoGradGuard: no autograd or version tracking
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {rows, impl_->policy_dim}, torch::kFloat32);
  const torch::Tensor mean = impl_->policy->mean(x).contiguous();  // [rows, 2]
  // The sample a = mean + std z and its log-prob from z itself (loss_grad.hpp
  // gaussian_log_density, the arithmetic of every log-prob) in plain loops: at 38 rows a LibTorch
  // op costs more than its arithmetic.
  const torch::Tensor log_std = impl_->policy->log_std.detach().contiguous();
  const torch::Tensor std_dev = torch::exp(log_std);
  const float* m = mean.data_ptr<float>();
  const float* sd = std_dev.data_ptr<float>();
  const auto n = static_cast<std::size_t>(rows);
  torch::Tensor noise;
  if (!deterministic) noise = torch::randn({rows, kActionDim}, impl_->gen, torch::kFloat32);
  const float* z = deterministic ? nullptr : noise.data_ptr<float>();
  constexpr auto dims = static_cast<std::size_t>(kActionDim);
  const float zero[dims] = {};
  for (std::size_t r = 0; r < n; ++r) {
    const float* zr = z ? z + r * dims : zero;
    for (std::size_t j = 0; j < dims; ++j) {
      const std::size_t k = r * dims + j;
      actions[k] = z ? m[k] + sd[j] * zr[j] : m[k];
    }
    logp[r] = gaussian_log_density(std::span<const float>(zr, dims), span_of(log_std));
  }
}

void Learner::log_prob(std::span<const float> obs, std::span<const float> actions, int rows,
                       std::span<float> logp) const {
  c10::InferenceMode inference;  // cheaper than NoGradGuard: no autograd or version tracking
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {rows, impl_->policy_dim}, torch::kFloat32);
  const torch::Tensor mean = impl_->policy->mean(x).contiguous();
  const torch::Tensor log_std = impl_->policy->log_std.detach().contiguous();
  const auto n = static_cast<std::size_t>(rows);
  gaussian_log_prob(span_of(mean), actions.first(n * kActionDim), span_of(log_std), logp.first(n));
}

void Learner::policy_mean(std::span<const float> obs, int rows, std::span<float> mean) const {
  c10::InferenceMode inference;  // cheaper than NoGradGuard: no autograd or version tracking
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {rows, impl_->policy_dim}, torch::kFloat32);
  const torch::Tensor m = impl_->policy->mean(x).contiguous();
  std::copy_n(m.data_ptr<float>(), m.numel(), mean.data());
}

std::array<float, 2> Learner::log_std() const {
  const torch::Tensor s = impl_->policy->log_std.detach();
  return {s[0].item<float>(), s[1].item<float>()};
}

void Learner::values(std::span<const float> critic_obs, int rows, std::span<float> out) const {
  c10::InferenceMode inference;
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(critic_obs.data()), {rows, impl_->critic_dim}, torch::kFloat32);
  if (impl_->heads == 1) {
    const torch::Tensor v = impl_->value_nets[0]->forward(x).contiguous();
    std::copy_n(v.data_ptr<float>(), v.numel(), out.data());
    return;
  }
  std::vector<torch::Tensor> cols;
  for (auto& v : impl_->value_nets) cols.push_back(v->forward(x));
  const torch::Tensor all = torch::stack(cols, 1).contiguous();  // [rows, heads]
  std::copy_n(all.data_ptr<float>(), all.numel(), out.data());
}

void Learner::complete(Rollout& rollout) const {
  if (rollout.values_pending()) {
    if (impl_->def.torch_threads > 0) set_compute_threads(impl_->def.torch_threads);  // the calling thread's
    const auto cd = static_cast<std::size_t>(impl_->critic_dim), h = static_cast<std::size_t>(impl_->heads);
    auto evaluate = [&](std::span<const float> obs, std::size_t rows) {
      std::vector<float> out(rows * h);
      constexpr std::size_t kChunk = 4096;
      for (std::size_t start = 0; start < rows; start += kChunk) {
        const std::size_t n = std::min(kChunk, rows - start);
        values(obs.subspan(start * cd, n * cd), static_cast<int>(n), std::span<float>(out).subspan(start * h, n * h));
      }
      return out;
    };
    const std::vector<float> v = evaluate(rollout.critic_obs(), rollout.size());
    const std::vector<float> boot = evaluate(rollout.bootstrap_critic_obs(), rollout.bootstrap_count());
    rollout.set_values(v, boot);
  }
  rollout.finish(gammas(), impl_->def.ppo.lambda);
}

}  // namespace starling::learn
