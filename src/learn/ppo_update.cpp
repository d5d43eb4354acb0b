// learn (internal, LibTorch): the PPO update every algorithm's update is written with: a finished
// rollout as tensors (Batch, with the proximal log-probs and the KL reference), the clipped
// surrogate of a minibatch, one optimiser step over the flat buffers, PpoDef::epochs passes over
// shuffled minibatches (taped forward passes, the losses' gradients from loss_grad.hpp, the
// backward by hand), and ppo_update, the whole update of the single-critic algorithms.
#include "learn/algorithm.hpp"
#include "learn/flat_adam.hpp"
#include "learn/learner_core.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace starling::learn {
namespace {

// Running means of the per-minibatch diagnostics.
struct Meter {
  double policy_loss = 0, value_loss = 0, entropy = 0, approx_kl = 0, clip_fraction = 0, dual_clip_fraction = 0, kl = 0;
  double policy_grad_norm = 0, value_grad_norm = 0;
  int n = 0;
  void add(const PolicyTerm& s, double value_loss_v, double entropy_v, double pg_norm, double vg_norm, double kl_v) {
    kl += kl_v;
    policy_loss += s.loss;
    value_loss += value_loss_v;
    entropy += entropy_v;
    approx_kl += s.approx_kl;
    clip_fraction += s.clip_fraction;
    dual_clip_fraction += s.dual_clip_fraction;
    policy_grad_norm += pg_norm;
    value_grad_norm += vg_norm;
    ++n;
  }
  void write(UpdateStats& out) const {
    const double k = n > 0 ? 1.0 / n : 0.0;
    out.policy_loss = policy_loss * k;
    out.value_loss = value_loss * k;
    out.entropy = entropy * k;
    out.approx_kl = approx_kl * k;
    out.clip_fraction = clip_fraction * k;
    out.dual_clip_fraction = dual_clip_fraction * k;
    out.kl = kl * k;
    out.policy_grad_norm = policy_grad_norm * k;
    out.value_grad_norm = value_grad_norm * k;
    out.minibatches = n;
  }
};

}  // namespace

std::pair<double, double> LearnerCore::step(int iteration, const std::function<void()>& fill) {
  flat.grads.zero_();
  fill();
  // Every gradient was added into the flat buffer (the grads are views of it); nothing may have
  // replaced a view.
  float* g = flat.grads.data_ptr<float>();
  {
    std::int64_t at = 0;
    for (const auto& t : flat.tensors) {
      if (t.grad().data_ptr() != static_cast<void*>(g + at)) {
        throw SimulationError("learner: a gradient left the flat buffer in training iteration " + std::to_string(iteration));
      }
      at += t.numel();
    }
  }
  const auto np = static_cast<std::size_t>(flat.policy_numel);
  const auto nv = static_cast<std::size_t>(flat.grads.numel()) - np;
  // The joint norms are finite exactly when every gradient entry is: one check instead of a
  // pass over every gradient. Clipping only rescales gradients, so throwing here still leaves
  // every parameter unchanged.
  const double pg = std::sqrt(sum_squares(g, np));
  const double vg = std::sqrt(sum_squares(g + np, nv));
  if (!std::isfinite(pg)) throw SimulationError("non-finite policy gradient in training iteration " + std::to_string(iteration));
  if (!std::isfinite(vg)) throw SimulationError("non-finite value gradient in training iteration " + std::to_string(iteration));
  const double max_norm = def.ppo.max_grad_norm;
  if (max_norm > 0.0 && pg > max_norm) scale(g, np, max_norm / (pg + 1e-6));
  if (max_norm > 0.0 && vg > max_norm) scale(g + np, nv, max_norm / (vg + 1e-6));
  // The parameters change in place through their buffer (no autograd graph holds them).
  ++flat.step;
  adam_step(flat.params.data_ptr<float>(), g, flat.exp_avg.data_ptr<float>(), flat.exp_avg_sq.data_ptr<float>(),
            static_cast<std::size_t>(flat.params.numel()), flat.lr, 0.9, 0.999, def.ppo.adam_eps, flat.step);
  // As an in-place op would: the version counters tell autograd (and the inference cast cache,
  // nets.hpp) that the parameters changed.
  for (const auto& t : flat.tensors) torch::autograd::impl::bump_version(t);
  return {pg, vg};
}

Batch LearnerCore::tensors(const Rollout& ro) {
  Batch b;
  b.n = static_cast<std::int64_t>(ro.size());
  b.obs = to_tensor(ro.policy_obs().data(), b.n, policy_dim);
  b.critic_obs = to_tensor(ro.critic_obs().data(), b.n, critic_dim);
  b.actions = to_tensor(ro.actions().data(), b.n, kActionDim);
  b.logp_old = to_tensor(ro.logp().data(), b.n);
  b.lcf = to_tensor(ro.lcf().data(), b.n);
  const bool kl = kl_coeff > 0.0;
  if (def.decoupled || kl) {
    torch::NoGradGuard no_grad;
    // The same log-probability arithmetic as the update's (loss_grad.hpp), so both round alike.
    if (def.decoupled) b.logp_prox = torch::empty({b.n}, torch::kFloat32);
    if (kl) b.mean_ref = torch::empty({b.n, kActionDim}, torch::kFloat32);
    const torch::Tensor log_std = policy->log_std.detach().contiguous();
    if (kl) b.log_std_ref.assign(log_std.data_ptr<float>(), log_std.data_ptr<float>() + kActionDim);
    constexpr std::int64_t kChunk = 4096;
    for (std::int64_t start = 0; start < b.n; start += kChunk) {
      const std::int64_t len = std::min(kChunk, b.n - start);
      const torch::Tensor m = policy->mean(b.obs.narrow(0, start, len)).contiguous();
      const auto rows = static_cast<std::size_t>(len);
      if (kl) b.mean_ref.narrow(0, start, len).copy_(m);
      if (!def.decoupled) continue;
      gaussian_log_prob(span_of(m), span_of(b.actions).subspan(start * kActionDim, rows * kActionDim), span_of(log_std),
                        mutable_span_of(b.logp_prox).subspan(start, rows));
    }
  }
  if (def.decoupled) {
    torch::NoGradGuard no_grad;
    // Truncated at max_behaviour_weight: a sample the behaviour policy found far less likely than
    // the proximal one (a poisoned car's recorded action deep in the tail) weighs no more than it.
    b.behaviour_weight = torch::exp(torch::clamp_max(b.logp_prox - b.logp_old, std::log(def.ppo.max_behaviour_weight)));
  }
  for (int h = 0; h < heads; ++h) {
    b.values.push_back(to_tensor(ro.values(h).data(), b.n));
    b.returns.push_back(to_tensor(ro.returns(h).data(), b.n));
    b.advantages.push_back(to_tensor(ro.advantages(h).data(), b.n));
  }
  return b;
}

void gather_rows(const torch::Tensor& src, std::span<const std::int64_t> idx, std::size_t width, std::vector<float>& out) {
  const float* p = src.data_ptr<float>();
  out.resize(idx.size() * width);
  for (std::size_t r = 0; r < idx.size(); ++r) {
    for (std::size_t k = 0; k < width; ++k) out[r * width + k] = p[static_cast<std::size_t>(idx[r]) * width + k];
  }
}

PolicyTerm LearnerCore::surrogate(const Batch& b, std::span<const std::int64_t> idx, const torch::Tensor& mean,
                                  std::span<const float> advantages, double coef, torch::Tensor& d_mean,
                                  std::span<double> d_log_std) {
  gather_rows(b.actions, idx, kActionDim, gathered.actions);
  gather_rows(b.logp_prox.defined() ? b.logp_prox : b.logp_old, idx, 1, gathered.logp_ref);
  if (b.behaviour_weight.defined()) {
    gather_rows(b.behaviour_weight, idx, 1, gathered.weights);
  } else {
    gathered.weights.clear();
  }
  const torch::Tensor m = mean.contiguous();
  const torch::Tensor ls = policy->log_std.detach();
  const std::span<const float> mean_v = span_of(m), log_std = span_of(ls);
  gathered.logp.resize(idx.size());
  gathered.d_logp.resize(idx.size());
  gaussian_log_prob(mean_v, gathered.actions, log_std, gathered.logp);
  const PolicyTerm term = clipped_surrogate_grad(gathered.logp, gathered.logp_ref, advantages, gathered.weights,
                                                 def.ppo.clip, def.ppo.dual_clip, coef, gathered.d_logp);
  d_mean = torch::empty_like(m);
  gaussian_log_prob_backward(mean_v, gathered.actions, log_std, gathered.d_logp, mutable_span_of(d_mean), d_log_std);
  return term;
}

void LearnerCore::ppo_epochs(const Batch& b, const torch::Tensor& advantage, int iteration, UpdateStats& out) {
  Meter meter;
  std::vector<float> adv;
  for (int epoch = 0; epoch < def.ppo.epochs; ++epoch) {
    for (const torch::Tensor& idx : minibatch_indices(b.n, def.ppo.minibatch, gen)) {
      const std::span<const std::int64_t> rows = span_of_index(idx);
      gather_rows(advantage, rows, 1, adv);
      if (def.ppo.normalize_advantages) normalize(adv, adv);
      // The networks run taped (no autograd); the losses' gradients with respect to their
      // outputs come from loss_grad.hpp and go back through the taped passes by hand.
      const torch::Tensor mean = policy->net->forward(b.obs.index_select(0, idx), &policy_tape);
      double d_log_std[kActionDim] = {};
      torch::Tensor d_mean;
      const PolicyTerm s = surrogate(b, rows, mean, adv, -1.0, d_mean, d_log_std);
      // RLlib's KL penalty: kl_coeff x KL(pi_ref || pi) of the minibatch's rows.
      double kl = 0.0;
      if (kl_coeff > 0.0) {
        gather_rows(b.mean_ref, rows, kActionDim, gathered.mean_ref);
        kl = gaussian_kl_grad(gathered.mean_ref, b.log_std_ref, span_of(mean), span_of(policy->log_std.detach()), kl_coeff,
                              mutable_span_of(d_mean), d_log_std);
      }
      const torch::Tensor cobs = b.critic_obs.index_select(0, idx);
      double vloss = 0.0;
      value_tapes.resize(static_cast<std::size_t>(heads));
      std::vector<torch::Tensor> d_values(static_cast<std::size_t>(heads));
      for (int h = 0; h < heads; ++h) {
        const auto k = static_cast<std::size_t>(h);
        const torch::Tensor v = value_nets[k]->net->forward(cobs, &value_tapes[k]).contiguous();
        gather_rows(b.values[k], rows, 1, gathered.v_old);
        gather_rows(b.returns[k], rows, 1, gathered.returns);
        d_values[k] = torch::empty_like(v);
        vloss += clipped_value_loss_grad(span_of(v), gathered.v_old, gathered.returns, def.ppo.vf_clip, def.ppo.vf_coef,
                                         mutable_span_of(d_values[k]));
      }
      // The entropy enters the loss as -entropy_coef times it; d entropy / d log_std_j = 1.
      const double entropy = gaussian_entropy(span_of(policy->log_std.detach()));
      for (int j = 0; j < kActionDim; ++j) d_log_std[j] -= def.ppo.entropy_coef;
      const double loss = s.loss + kl_coeff * kl + def.ppo.vf_coef * vloss - def.ppo.entropy_coef * entropy;
      if (!std::isfinite(loss)) throw SimulationError("non-finite loss in training iteration " + std::to_string(iteration));
      const auto [pg, vg] = step(iteration, [&] {
        policy->backward_taped(policy_tape, d_mean, d_log_std);
        for (std::size_t k = 0; k < d_values.size(); ++k) value_nets[k]->net->backward_taped(value_tapes[k], d_values[k]);
      });
      meter.add(s, vloss, entropy, pg, vg, kl);
    }
  }
  meter.write(out);
  // RLlib's update_kl: the weight follows the update's mean KL towards kl_target.
  out.kl_coeff = kl_coeff;
  if (kl_coeff > 0.0) {
    if (out.kl > 2.0 * def.ppo.kl_target) {
      kl_coeff *= 1.5;
    } else if (out.kl < 0.5 * def.ppo.kl_target) {
      kl_coeff *= 0.5;
    }
  }
}

UpdateStats ppo_update(LearnerCore& core, const Rollout& ro, int iteration, double progress) {
  const Batch b = core.tensors(ro);
  UpdateStats out;
  out.samples = ro.size();
  out.explained_variance = explained_variance(ro.values(0), ro.returns(0));
  core.set_lr(progress);
  core.ppo_epochs(b, b.advantages[0], iteration, out);
  return out;
}

}  // namespace starling::learn
