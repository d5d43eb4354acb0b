// learn: copo, Coordinated Policy Optimisation (Peng et al. 2021), all of it in this file.
//   policy input   obs + (lcf + 1) / 2, the agent's local coordination factor, drawn once per
//                  agent-episode from N(mean, std) clipped to [-1, 1] (the trainer draws it)
//   value heads    own reward (gamma), neighbourhood reward = mean of the neighbours' rewards,
//                  self excluded, 0 if none (gamma), global reward = mean over all rows that acted
//                  (gamma_global); three value nets on the policy obs
//   update         PPO on cos(phi) A_own + sin(phi) A_nb (phi = lcf * pi / 2, learn::copo_mix),
//                  the three heads' value losses summed; then the LCF meta-gradient step
//   state          the LCF parameters [atanh(mean), log std], their Adam optimiser and a copy of
//                  the policy that collected the rollout (LcfState, the learner's); the LCF draws'
//                  random generator (LcfDraws, the trainer's); both checkpointed
// docs/learning.md section 3 states every formula and where it differs from CoPO.
#include "learn/algorithm.hpp"
#include "learn/copo_meta.hpp"
#include "learn/flat_adam.hpp"
#include "learn/learner_core.hpp"
#include "learn/loss_grad.hpp"
#include "learn/ppo_math.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>

namespace starling::learn {
namespace {

// The learner's side of CoPO: the LCF distribution's parameters and optimiser, and the policy
// that collected the rollout (the meta-gradient differentiates through it).
class LcfState final : public AlgorithmState {
 public:
  explicit LcfState(LearnerCore& core)
      : params(torch::tensor({std::atanh(core.def.lcf.init_mean), std::log(core.def.lcf.init_std)}, torch::kFloat32)
                   .set_requires_grad(true)),
        old_policy(core.policy_dim, core.def.ppo.hidden, kActionDim, core.def.ppo.init_log_std, core.gen,
                   core.def.ppo.layers),
        optimizer(std::vector<torch::Tensor>{params}, torch::optim::AdamOptions(core.def.lcf.lr)) {
    if (core.def.precision == Precision::Bf16) old_policy->net->compute = torch::kBFloat16;
  }

  torch::Tensor mean() const { return torch::clamp(torch::tanh(params[0]), -1 + 1e-6, 1 - 1e-6); }
  torch::Tensor std_dev() const { return torch::exp(torch::clamp(params[1], -20.0, 2.0)); }

  void save(torch::serialize::OutputArchive& ar) const override {
    ar.write("lcf_params", params.detach().clone(), /*is_buffer=*/true);
    torch::serialize::OutputArchive la;
    optimizer.save(la);
    ar.write("lcf_optimizer", la);
  }
  void load(torch::serialize::InputArchive& ar) override {
    torch::Tensor t;
    ar.read("lcf_params", t, true);
    {
      torch::NoGradGuard no_grad;
      params.copy_(t);
    }
    torch::serialize::InputArchive la;
    ar.read("lcf_optimizer", la);
    optimizer.load(la);
  }
  void copy_weights_from(const AlgorithmState& other) override {
    torch::NoGradGuard no_grad;
    params.copy_(static_cast<const LcfState&>(other).params);
  }
  LcfDist lcf() const override {
    torch::NoGradGuard no_grad;
    return {mean().item<double>(), std_dev().item<double>()};
  }
  std::array<double, 2> lcf_parameters() const override {
    const torch::Tensor p = params.detach();
    return {p[0].item<double>(), p[1].item<double>()};
  }

  torch::Tensor params;  // [tanh^-1(mean), log std]
  GaussianPolicy old_policy;
  mutable torch::optim::Adam optimizer;  // save() is const; torch's Adam::save is not
};

std::unique_ptr<AlgorithmState> make_lcf_state(LearnerCore& core) { return std::make_unique<LcfState>(core); }

// The trainer's side: each agent-episode's LCF, drawn from N(mean, std) clipped to [-1, 1] with a
// generator of its own (seeded by the run's seed), the policy seeing (lcf + 1) / 2.
class LcfDraws final : public EpisodeInput {
 public:
  explicit LcfDraws(std::uint64_t seed) : rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}
  float draw(const Learner& learner, bool deterministic) override {
    const LcfDist dist = learner.lcf();
    if (deterministic) return static_cast<float>(dist.mean);
    std::normal_distribution<double> normal(0.0, 1.0);
    return static_cast<float>(std::clamp(dist.mean + dist.std * normal(rng_), -1.0, 1.0));
  }
  float feature(float value) const override { return (value + 1.0f) / 2.0f; }
  void write(std::ostream& out) const override { out << rng_; }
  void read(std::istream& in) override { in >> rng_; }

 private:
  std::mt19937_64 rng_;
};

std::unique_ptr<EpisodeInput> make_lcf_draws(std::uint64_t seed) { return std::make_unique<LcfDraws>(seed); }

std::vector<double> copo_gammas(const PpoDef& ppo, const LcfDef& lcf) { return {ppo.gamma, ppo.gamma, lcf.gamma_global}; }

void copo_rewards(const StepView& step, std::span<float> out, std::vector<float>& nb) {
  nb.resize(step.reward.size());
  neighbour_mean_rewards(step.reward, step.acted, step.offsets, step.rows, nb, step.mix);
  const float global = global_mean_reward(step.reward, step.acted, step.mix);
  for (std::size_t k = 0; k < step.reward.size(); ++k) {
    out[3 * k] = step.reward[k];
    out[3 * k + 1] = nb[k];
    out[3 * k + 2] = global;
  }
}

UpdateStats copo_update(LearnerCore& core, const Rollout& ro, int iteration, double progress) {
  LcfState& lcf = static_cast<LcfState&>(*core.algorithm_state);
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
    auto dst = lcf.old_policy->parameters();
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
  // c = <g_new, g_old> per minibatch from one pass of each policy over the rollout (copo_meta.hpp):
  // both policies stay fixed through the meta step.
  std::optional<LcfInnerProducts> inner;
  if (def.lcf.iters > 0 && b.n > 0) {
    inner.emplace(core, *lcf.old_policy, b);
  }
  std::vector<float> adv_global, adv_own, adv_nb;
  double grad_value_sum = 0.0;
  int meta_steps = 0;
  for (int it = 0; it < def.lcf.iters; ++it) {
    for (const torch::Tensor& idx : minibatch_indices(b.n, lcf_mb, core.gen)) {
      const std::span<const std::int64_t> rows = span_of_index(idx);
      gather_rows(b.advantages[2], rows, 1, adv_global);
      if (def.ppo.normalize_advantages) normalize(adv_global, adv_global);
      const double c = (*inner)(rows, adv_global);
      if (!std::isfinite(c)) {
        throw SimulationError("non-finite LCF meta-gradient in training iteration " + std::to_string(iteration));
      }
      // The LCF step (loss_grad.hpp lcf_loss_grad): fresh reparameterisation noise per sample, as
      // CoPO's rsample, then one Adam step on the two LCF parameters.
      const torch::Tensor eps = torch::randn({idx.size(0)}, core.gen, torch::kFloat32);
      gather_rows(b.advantages[0], rows, 1, adv_own);
      gather_rows(b.advantages[1], rows, 1, adv_nb);
      const torch::Tensor lcf_p = lcf.params.detach().contiguous();
      double d_lcf[2] = {};
      const double lcf_loss = lcf_loss_grad(span_of(lcf_p).first<2>(), span_of(eps), adv_own, adv_nb, mixed_mean,
                                            mixed_std, c, d_lcf);
      if (!std::isfinite(lcf_loss)) throw SimulationError("non-finite LCF loss in training iteration " + std::to_string(iteration));
      if (!std::isfinite(d_lcf[0]) || !std::isfinite(d_lcf[1])) {
        throw SimulationError("non-finite LCF gradient in training iteration " + std::to_string(iteration));
      }
      lcf.params.mutable_grad() = torch::tensor({static_cast<float>(d_lcf[0]), static_cast<float>(d_lcf[1])});
      lcf.optimizer.step();
      grad_value_sum += c;
      ++meta_steps;
    }
  }
  out.lcf_grad_value = meta_steps > 0 ? grad_value_sum / meta_steps : 0.0;
  out.lcf_mean = lcf.mean().item<double>();
  out.lcf_std = lcf.std_dev().item<double>();
  return out;
}

}  // namespace

const AlgorithmSpec& copo_algorithm() {
  static const AlgorithmSpec spec{
      .name = "copo",
      .summary = "own, neighbourhood and global value heads; advantage cos(phi) A_own + sin(phi) A_nb; LCF meta step",
      .uses_neighbourhoods = true,
      .heads = 3,
      .gammas = copo_gammas,
      .rewards = copo_rewards,
      .critic_dim = policy_sized_critic,
      .critic_input = nullptr,
      .update = copo_update,
      .make_state = make_lcf_state,
      .episode_input = make_lcf_draws,
  };
  return spec;
}

}  // namespace starling::learn
