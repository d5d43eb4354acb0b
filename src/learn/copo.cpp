// learn: copo, Coordinated Policy Optimisation (Peng et al. 2021), all of it in this file.
//   policy input   obs + (lcf + 1) / 2, the agent's local coordination factor, drawn once per
//                  agent-episode from N(mean, std) clipped to [-1, 1] (the trainer draws it)
//   value heads    own reward (gamma), neighbourhood reward = mean of the neighbours' rewards,
//                  self excluded, 0 if none (gamma), global reward = mean over all rows that acted
//                  (gamma_global); three value nets on the policy obs
//   update         PPO on cos(phi) A_own + sin(phi) A_nb (phi = lcf * pi / 2, learn::copo_mix),
//                  the three heads' value losses summed; then the LCF meta-gradient step
// docs/learning.md section 3 states every formula and where it differs from CoPO.
#include "learn/algorithm.hpp"
#include "learn/flat_adam.hpp"
#include "learn/learner_core.hpp"
#include "learn/loss_grad.hpp"
#include "learn/ppo_math.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starling::learn {
namespace {

std::vector<double> copo_gammas(const PpoDef& ppo, const LcfDef& lcf) { return {ppo.gamma, ppo.gamma, lcf.gamma_global}; }

void copo_rewards(const StepView& step, std::span<float> out, std::vector<float>& nb) {
  nb.resize(step.reward.size());
  neighbour_mean_rewards(step.reward, step.acted, step.offsets, step.rows, nb);
  const float global = global_mean_reward(step.reward, step.acted);
  for (std::size_t k = 0; k < step.reward.size(); ++k) {
    out[3 * k] = step.reward[k];
    out[3 * k + 1] = nb[k];
    out[3 * k + 2] = global;
  }
}

UpdateStats copo_update(LearnerCore& core, const Rollout& ro, int iteration, double progress) {
  const Batch b = core.tensors(ro);
  const LearnerDef& def = core.def;
  UpdateStats out;
  out.samples = ro.size();
  out.explained_variance = explained_variance(ro.values(0), ro.returns(0));
  core.set_lr(progress);

  // Local coordination: each sample's advantage mixes own and neighbourhood advantages with
  // the LCF its agent drew for this agent-episode.
  std::vector<float> mixed_v(ro.size());
  copo_mix(ro.advantages(0), ro.advantages(1), ro.lcf(), mixed_v);
  const torch::Tensor mixed = to_tensor(mixed_v.data(), b.n);
  const double mixed_mean = mixed.mean().item<double>();
  const double mixed_std = std::max(1e-4, mixed.std(/*unbiased=*/false).item<double>());

  // Keep the policy that collected the data: the meta-gradient differentiates through it.
  {
    torch::NoGradGuard no_grad;
    const auto src = core.policy->parameters();
    auto dst = core.old_policy->parameters();
    for (std::size_t k = 0; k < src.size(); ++k) dst[k].copy_(src[k]);
  }

  core.ppo_epochs(b, mixed, iteration, out);

  // Global coordination (CoPO facts 2.6): for each minibatch,
  //   g_new = grad_theta J_global(new pi),  J_global = mean(min(r A_g, clip(r) A_g)),
  //   g_old = grad_theta mean(log pi_old(a|s)),  c = <g_new, g_old>,
  //   lcf_loss = -c * mean((cos(phi') A_own + sin(phi') A_nb - mixed_mean) / mixed_std),
  // with phi' = (lcf_mean + lcf_std * eps) * pi / 2 reparameterised (fresh eps per sample, as
  // CoPO's rsample), and one Adam step on the LCF parameters. Minimising lcf_loss raises the
  // first-order change of J_global caused by the PPO step that the LCF distribution weights.
  const std::int64_t lcf_mb = def.lcf.minibatch > 0 ? def.lcf.minibatch : def.ppo.minibatch;
  // The two gradients come from the taped passes (nets.hpp) and loss_grad.hpp like the PPO
  // step's: g_new lands in the policy's slice of the flat gradient buffer (parameter order =
  // old_policy->parameters() order, the same class), g_old in the old policy's own .grads.
  const auto old_params = core.old_policy->parameters();
  for (auto p : old_params) {
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
  }
  std::int64_t old_numel = 0;
  for (const auto& p : old_params) old_numel += p.numel();
  if (old_numel != core.flat.policy_numel) throw SimulationError("copo: the old policy's parameters do not match the policy's");
  MlpTape tape_new, tape_old;
  std::vector<float> adv_global, adv_own, adv_nb, d_logp_old;
  double grad_value_sum = 0.0;
  int meta_steps = 0;
  for (int it = 0; it < def.lcf.iters; ++it) {
    for (const torch::Tensor& idx : minibatch_indices(b.n, lcf_mb, core.gen)) {
      const std::span<const std::int64_t> rows = span_of_index(idx);
      const torch::Tensor obs = b.obs.index_select(0, idx);
      gather_rows(b.advantages[2], rows, 1, adv_global);
      if (def.ppo.normalize_advantages) normalize(adv_global, adv_global);
      // g_new = grad J_global: the surrogate's gradient with coef +1, through the new policy.
      core.flat.grads.zero_();
      const torch::Tensor mean_new = core.policy->net->forward(obs, &tape_new);
      double d_ls_new[kActionDim] = {};
      torch::Tensor d_mean_new;
      core.surrogate(b, rows, mean_new, adv_global, 1.0, d_mean_new, d_ls_new);
      core.policy->backward_taped(tape_new, d_mean_new, d_ls_new);
      // g_old = grad mean(log pi_old(a|s)) through the policy that collected the data.
      for (auto p : old_params) p.mutable_grad().zero_();
      const torch::Tensor mean_old = core.old_policy->net->forward(obs, &tape_old).contiguous();
      torch::Tensor d_mean_old = torch::empty_like(mean_old);
      double d_ls_old[kActionDim] = {};
      d_logp_old.assign(rows.size(), 1.0f / static_cast<float>(rows.size()));  // d mean / d logp_r
      // The minibatch's actions as surrogate() gathered them.
      gaussian_log_prob_backward(span_of(mean_old), core.gathered.actions, span_of(core.old_policy->log_std.detach()),
                                 d_logp_old, mutable_span_of(d_mean_old), d_ls_old);
      core.old_policy->backward_taped(tape_old, d_mean_old, d_ls_old);
      // c = <g_new, g_old> over the policy's parameters, tensor by tensor (same order, same shapes).
      double c = 0.0;
      {
        const float* g_new = core.flat.grads.data_ptr<float>();
        std::size_t at = 0;
        for (const auto& p : old_params) {
          const auto k = static_cast<std::size_t>(p.numel());
          c += dot(g_new + at, p.grad().data_ptr<float>(), k);
          at += k;
        }
      }
      if (!std::isfinite(c)) {
        throw SimulationError("non-finite LCF meta-gradient in training iteration " + std::to_string(iteration));
      }
      // The LCF step (loss_grad.hpp lcf_loss_grad): fresh reparameterisation noise per sample, as
      // CoPO's rsample, then one Adam step on the two LCF parameters.
      const torch::Tensor eps = torch::randn({idx.size(0)}, core.gen, torch::kFloat32);
      gather_rows(b.advantages[0], rows, 1, adv_own);
      gather_rows(b.advantages[1], rows, 1, adv_nb);
      const torch::Tensor lcf_p = core.lcf_params.detach().contiguous();
      double d_lcf[2] = {};
      const double lcf_loss = lcf_loss_grad(span_of(lcf_p).first<2>(), span_of(eps), adv_own, adv_nb, mixed_mean,
                                            mixed_std, c, d_lcf);
      if (!std::isfinite(lcf_loss)) throw SimulationError("non-finite LCF loss in training iteration " + std::to_string(iteration));
      if (!std::isfinite(d_lcf[0]) || !std::isfinite(d_lcf[1])) {
        throw SimulationError("non-finite LCF gradient in training iteration " + std::to_string(iteration));
      }
      core.lcf_params.mutable_grad() = torch::tensor({static_cast<float>(d_lcf[0]), static_cast<float>(d_lcf[1])});
      core.lcf_optimizer->step();
      grad_value_sum += c;
      ++meta_steps;
    }
  }
  out.lcf_grad_value = meta_steps > 0 ? grad_value_sum / meta_steps : 0.0;
  out.lcf_mean = core.lcf_mean().item<double>();
  out.lcf_std = core.lcf_std().item<double>();
  return out;
}

}  // namespace

const AlgorithmSpec& copo_algorithm() {
  static const AlgorithmSpec spec{
      .name = "copo",
      .summary = "own, neighbourhood and global value heads; advantage cos(phi) A_own + sin(phi) A_nb; LCF meta step",
      .uses_neighbourhoods = true,
      .uses_lcf = true,
      .heads = 3,
      .gammas = copo_gammas,
      .rewards = copo_rewards,
      .critic_dim = policy_sized_critic,
      .critic_input = nullptr,
      .update = copo_update,
  };
  return spec;
}

}  // namespace starling::learn
