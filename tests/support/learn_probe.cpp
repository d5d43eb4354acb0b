// tests/support: the learning layer's probes (learn_probe.hpp) and the autograd reference of its
// update's hand-written gradients. Test support only: compiled into starling_learn_probe, never
// into the production library.
#include "support/learn_probe.hpp"

#include "core/errors.hpp"
#include "learn/copo_meta.hpp"
#include "learn/flat_adam.hpp"
#include "learn/loss_grad.hpp"
#include "learn/nets.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>
#include <numbers>
#include <string>

namespace starling::learn {
namespace reference {

// The PPO losses as LibTorch tensor expressions: the autograd reference the update's
// hand-written gradients (src/learn/loss_grad.hpp) are compared with.
//
// log N(a; mean, diag(exp(log_std))^2) summed over action dimensions: [batch].
//   sum_j [ -(a_j - mu_j)^2 / (2 sigma_j^2) - log sigma_j - log(2 pi) / 2 ]
torch::Tensor diag_gaussian_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std,
                                     const torch::Tensor& action) {
  const double half_log_2pi = 0.5 * std::log(2.0 * std::numbers::pi);
  const torch::Tensor z = (action - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - half_log_2pi).sum(-1);
}

// PPO clipped surrogate (Schulman et al. 2017), as a loss to minimise:
//   ratio = exp(logp_new - logp_old),  loss = -mean(w min(ratio A, clip(ratio, 1-c, 1+c) A))
// (w = 1 without weights; dual_clip > 0: where A < 0 the term is max(min(...), dual_clip A)),
// with its diagnostics (detached): clip_fraction = mean(|ratio - 1| > c),
// approx_kl = mean((ratio - 1) - log ratio).
struct Surrogate {
  torch::Tensor loss, clip_fraction, approx_kl;
};
Surrogate clipped_surrogate(const torch::Tensor& logp_new, const torch::Tensor& logp_old,
                            const torch::Tensor& advantages, double clip, const torch::Tensor& weights,
                            double dual_clip) {
  const torch::Tensor log_ratio = logp_new - logp_old;
  const torch::Tensor ratio = torch::exp(log_ratio);
  const torch::Tensor unclipped = ratio * advantages;
  const torch::Tensor clipped = torch::clamp(ratio, 1.0 - clip, 1.0 + clip) * advantages;
  Surrogate out;
  torch::Tensor objective = torch::min(unclipped, clipped);
  if (dual_clip > 0.0) objective = torch::where(advantages < 0, torch::max(objective, dual_clip * advantages), objective);
  out.loss = -(weights.defined() ? weights * objective : objective).mean();
  torch::NoGradGuard no_grad;
  out.clip_fraction = ((ratio - 1.0).abs() > clip).to(torch::kFloat32).mean();
  out.approx_kl = ((ratio - 1.0) - log_ratio).mean();
  return out;
}

// Clipped value loss: 0.5 mean(max((v - R)^2, (v_old + clip(v - v_old, -vf_clip, vf_clip) - R)^2)),
// unclipped when vf_clip <= 0.
torch::Tensor clipped_value_loss(const torch::Tensor& v, const torch::Tensor& v_old,
                                 const torch::Tensor& returns, double vf_clip) {
  const torch::Tensor unclipped = (v - returns).pow(2);
  if (vf_clip <= 0.0) return 0.5 * unclipped.mean();
  const torch::Tensor v_clipped = v_old + torch::clamp(v - v_old, -vf_clip, vf_clip);
  const torch::Tensor clipped = (v_clipped - returns).pow(2);
  return 0.5 * torch::max(unclipped, clipped).mean();
}

}  // namespace reference

namespace probe {
namespace {

torch::Tensor vec(std::span<const float> x) { return to_tensor(x.data(), static_cast<std::int64_t>(x.size())); }

std::vector<float> out_vec(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

torch::Generator make_gen(std::uint64_t seed) { return at::detail::createCPUGenerator(seed); }

void add_layer(std::vector<Layer>& out, const torch::nn::Linear& lin) {
  Layer layer;
  layer.out = static_cast<int>(lin->weight.size(0));
  layer.in = static_cast<int>(lin->weight.size(1));
  layer.weight = out_vec(lin->weight);
  layer.bias = out_vec(lin->bias);
  out.push_back(std::move(layer));
}

}  // namespace

SurrogateValues clipped_surrogate(std::span<const float> logp_new, std::span<const float> logp_old,
                                  std::span<const float> advantages, double clip, std::span<const float> weights,
                                  double dual_clip) {
  std::vector<float> d_logp(logp_new.size());
  const PolicyTerm s = clipped_surrogate_grad(logp_new, logp_old, advantages, weights, clip, dual_clip, 1.0, d_logp);
  return {s.loss, s.clip_fraction, s.approx_kl, s.dual_clip_fraction};
}

double clipped_value_loss(std::span<const float> v, std::span<const float> v_old,
                          std::span<const float> returns, double vf_clip) {
  std::vector<float> d_v(v.size());
  return clipped_value_loss_grad(v, v_old, returns, vf_clip, 1.0, d_v);
}

std::vector<float> normalize_advantages(std::span<const float> advantages) {
  std::vector<float> out(advantages.size());
  normalize(advantages, out);
  return out;
}

std::vector<std::vector<float>> minibatch_advantages(std::span<const float> advantages, int minibatch,
                                                     std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  std::vector<std::vector<float>> out;
  for (const auto& idx : minibatch_indices(static_cast<std::int64_t>(advantages.size()), minibatch, gen)) {
    std::vector<float> mb;
    for (std::int64_t k = 0; k < idx.numel(); ++k) mb.push_back(advantages[static_cast<std::size_t>(idx[k].item<std::int64_t>())]);
    normalize(mb, mb);
    out.push_back(std::move(mb));
  }
  return out;
}

std::vector<float> gaussian_log_prob(std::span<const float> mean, std::span<const float> log_std,
                                     std::span<const float> action, int dim) {
  if (log_std.size() != static_cast<std::size_t>(dim)) throw InputError("gaussian_log_prob: log_std needs dim entries");
  std::vector<float> out(mean.size() / static_cast<std::size_t>(dim));
  learn::gaussian_log_prob(mean, action, log_std, out);
  return out;
}

LossGradComparison compare_loss_gradients(int rows, double clip, double vf_clip, bool weighted, std::uint64_t seed,
                                          double dual_clip) {
  torch::Generator gen = make_gen(seed);
  const torch::Tensor mean = torch::randn({rows, 2}, gen, torch::kFloat32);
  const torch::Tensor log_std = torch::tensor({-0.3f, 0.2f});
  const torch::Tensor actions = mean + 0.8 * torch::randn({rows, 2}, gen, torch::kFloat32);
  // Reference log-probs 0.3 nats around the new ones: ratios on both sides of the clip range.
  const torch::Tensor logp_ref =
      (reference::diag_gaussian_log_prob(mean, log_std, actions) + 0.3 * torch::randn({rows}, gen, torch::kFloat32)).contiguous();
  torch::Tensor adv = torch::randn({rows}, gen, torch::kFloat32);
  adv.index_put_({torch::arange(0, rows, 7)}, 0.0f);  // some zero advantages
  const torch::Tensor w = weighted ? torch::rand({rows}, gen, torch::kFloat32) * 2.0 : torch::Tensor{};
  const torch::Tensor v = torch::randn({rows}, gen, torch::kFloat32);
  torch::Tensor v_old = (v + 0.4 * torch::randn({rows}, gen, torch::kFloat32)).contiguous();
  v_old.index_put_({torch::arange(0, rows, 5)}, v.index({torch::arange(0, rows, 5)}));  // ties: v == v_old
  const torch::Tensor ret = torch::randn({rows}, gen, torch::kFloat32);
  const double coef = -1.3, vcoef = 0.7;

  // Autograd through the tensor reference.
  const torch::Tensor mean_a = mean.clone().set_requires_grad(true), ls_a = log_std.clone().set_requires_grad(true);
  const reference::Surrogate sur = reference::clipped_surrogate(reference::diag_gaussian_log_prob(mean_a, ls_a, actions), logp_ref, adv, clip, w, dual_clip);
  (-coef * sur.loss).backward();  // coef * J, J = -loss
  const torch::Tensor v_a = v.clone().set_requires_grad(true);
  const torch::Tensor vl = reference::clipped_value_loss(v_a, v_old, ret, vf_clip);
  (vcoef * vl).backward();

  // By hand, as the update runs them.
  const auto sp = [](const torch::Tensor& t) { return std::span<const float>(t.data_ptr<float>(), static_cast<std::size_t>(t.numel())); };
  const auto n = static_cast<std::size_t>(rows);
  std::vector<float> logp(n), d_logp(n), d_mean(2 * n), d_v(n);
  double d_ls[2] = {};
  learn::gaussian_log_prob(sp(mean), sp(actions), sp(log_std), logp);
  const PolicyTerm term = clipped_surrogate_grad(logp, sp(logp_ref), sp(adv), w.defined() ? sp(w) : std::span<const float>{},
                                                 clip, dual_clip, coef, d_logp);
  gaussian_log_prob_backward(sp(mean), sp(actions), sp(log_std), d_logp, d_mean, d_ls);
  const double vloss = clipped_value_loss_grad(sp(v), sp(v_old), sp(ret), vf_clip, vcoef, d_v);

  LossGradComparison r;
  const torch::Tensor dm = torch::from_blob(d_mean.data(), {rows, 2}, torch::kFloat32);
  const torch::Tensor dv = torch::from_blob(d_v.data(), {rows}, torch::kFloat32);
  r.policy_loss_diff = std::abs(term.loss - sur.loss.item<double>());
  r.clip_fraction_diff = std::abs(term.clip_fraction - sur.clip_fraction.item<double>());
  r.approx_kl_diff = std::abs(term.approx_kl - sur.approx_kl.item<double>());
  r.mean_grad_diff = (dm - mean_a.grad()).abs().max().item<double>();
  r.mean_grad_scale = mean_a.grad().abs().max().item<double>();
  for (int j = 0; j < 2; ++j) {
    r.log_std_grad_diff = std::max(r.log_std_grad_diff, std::abs(d_ls[j] - ls_a.grad()[j].item<double>()));
    r.log_std_grad_scale = std::max(r.log_std_grad_scale, std::abs(ls_a.grad()[j].item<double>()));
  }
  r.value_loss_diff = std::abs(vloss - vl.item<double>());
  r.value_grad_diff = (dv - v_a.grad()).abs().max().item<double>();
  r.value_grad_scale = v_a.grad().abs().max().item<double>();
  r.clip_fraction = term.clip_fraction;
  r.dual_clip_fraction = term.dual_clip_fraction;
  r.value_clip_fraction = vf_clip > 0 ? ((v - v_old).abs() > vf_clip).to(torch::kFloat32).mean().item<double>() : 0.0;
  return r;
}

double gaussian_entropy(std::span<const float> log_std) {
  return learn::gaussian_entropy(log_std);
}

std::vector<float> fast_tanh_gradient(std::span<const float> x, std::span<const float> upstream) {
  const torch::Tensor xt = vec(x).set_requires_grad(true);
  const torch::Tensor loss = (learn::fast_tanh(xt) * vec(upstream)).sum();
  loss.backward();
  return out_vec(xt.grad());
}

LcfGradComparison compare_lcf_gradient(int rows, double p0, double p1, std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  const torch::Tensor eps = torch::randn({rows}, gen, torch::kFloat32);
  const torch::Tensor own = torch::randn({rows}, gen, torch::kFloat32);
  const torch::Tensor nb = torch::randn({rows}, gen, torch::kFloat32);
  const double mixed_mean = 0.1, mixed_std = 1.7, c = 0.7;
  const torch::Tensor p = torch::tensor({static_cast<float>(p0), static_cast<float>(p1)}).set_requires_grad(true);
  const torch::Tensor mean = torch::clamp(torch::tanh(p[0]), -1 + 1e-6, 1 - 1e-6);
  const torch::Tensor sd = torch::exp(torch::clamp(p[1], -20.0, 2.0));
  const torch::Tensor phi = (mean + sd * eps) * (std::numbers::pi / 2.0);
  const torch::Tensor loss = -c * ((torch::cos(phi) * own + torch::sin(phi) * nb - mixed_mean) / mixed_std).mean();
  loss.backward();
  LcfGradComparison r;
  r.loss_autograd = loss.item<double>();
  r.grad_autograd[0] = p.grad()[0].item<double>();
  r.grad_autograd[1] = p.grad()[1].item<double>();
  const torch::Tensor pd = p.detach().contiguous();
  const auto sp = [](const torch::Tensor& t) { return std::span<const float>(t.data_ptr<float>(), static_cast<std::size_t>(t.numel())); };
  r.loss_hand = lcf_loss_grad(std::span<const float, 2>(pd.data_ptr<float>(), 2), sp(eps), sp(own), sp(nb), mixed_mean,
                              mixed_std, c, r.grad_hand);
  return r;
}

AdamComparison compare_adam(int n, int steps, double lr, double eps, std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  const torch::Tensor start = torch::randn({n}, gen, torch::kFloat32);
  std::vector<torch::Tensor> grads;
  for (int s = 0; s < steps; ++s) grads.push_back(torch::randn({n}, gen, torch::kFloat32) * (1.0 + s));
  torch::Tensor p = start.clone().set_requires_grad(true);
  torch::optim::Adam adam({p}, torch::optim::AdamOptions(lr).eps(eps));
  std::vector<float> q(start.data_ptr<float>(), start.data_ptr<float>() + n), m(static_cast<std::size_t>(n)),
      v(static_cast<std::size_t>(n));
  for (int s = 0; s < steps; ++s) {
    p.mutable_grad() = grads[static_cast<std::size_t>(s)].clone();
    adam.step();
    adam_step(q.data(), grads[static_cast<std::size_t>(s)].data_ptr<float>(), m.data(), v.data(),
              static_cast<std::size_t>(n), lr, 0.9, 0.999, eps, s + 1);
  }
  AdamComparison r;
  const torch::Tensor mine = torch::from_blob(q.data(), {n}, torch::kFloat32);
  r.max_diff = (mine - p.detach()).abs().max().item<double>();
  r.max_change = (p.detach() - start).abs().max().item<double>();
  return r;
}

TapeComparison compare_taped_mlp(int in, int hidden, int layers, int out, int rows, bool bf16, std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  Mlp net(in, hidden, out, 1.0, gen, layers);
  if (bf16) net->compute = torch::kBFloat16;
  const torch::Tensor x = torch::randn({rows, in}, gen, torch::kFloat32);
  const torch::Tensor c = torch::randn({rows, out}, gen, torch::kFloat32);
  auto grads = [&] {
    std::vector<torch::Tensor> g;
    for (auto& p : net->parameters()) g.push_back(p.grad().clone());
    return g;
  };
  for (auto& p : net->parameters()) p.mutable_grad() = torch::zeros_like(p);
  const torch::Tensor y_auto = net->forward(x);
  (y_auto * c).sum().backward();
  const std::vector<torch::Tensor> g_auto = grads();
  for (auto& p : net->parameters()) p.mutable_grad().zero_();
  MlpTape tape;
  const torch::Tensor y_tape = net->forward(x, &tape);
  net->backward_taped(tape, c);  // d sum(c * y) / d y = c
  const std::vector<torch::Tensor> g_tape = grads();
  TapeComparison r;
  r.output_diff = (y_tape - y_auto.detach()).abs().max().item<double>();
  r.output_scale = y_auto.detach().abs().max().item<double>();
  for (std::size_t i = 0; i < g_auto.size(); ++i) {
    r.grad_diff = std::max(r.grad_diff, (g_tape[i] - g_auto[i]).abs().max().item<double>());
    r.grad_scale = std::max(r.grad_scale, g_auto[i].abs().max().item<double>());
  }
  return r;
}

LcfInnerComparison compare_lcf_inner_products(int rows, int minibatch, int layers, bool bf16, bool weighted,
                                              double clip, double dual_clip, std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  constexpr int kObs = 5, kHidden = 16;
  GaussianPolicy pol(kObs, kHidden, 2, -0.3, gen, layers), old(kObs, kHidden, 2, -0.5, gen, layers);
  {
    torch::NoGradGuard no_grad;
    for (GaussianPolicy* p : {&pol, &old}) {
      for (auto& t : (*p)->parameters()) t.add_(0.3 * torch::randn(t.sizes(), gen, torch::kFloat32));
      if (bf16) (*p)->net->compute = torch::kBFloat16;
    }
  }
  const torch::Tensor obs = torch::randn({rows, kObs}, gen, torch::kFloat32);
  const torch::Tensor actions = torch::randn({rows, 2}, gen, torch::kFloat32);
  torch::Tensor logp_ref;
  {
    torch::NoGradGuard no_grad;
    logp_ref = (reference::diag_gaussian_log_prob(pol->mean(obs), pol->log_std, actions) +
                0.3 * torch::randn({rows}, gen, torch::kFloat32))
                   .contiguous();
  }
  const torch::Tensor weights = weighted ? (0.5 + torch::rand({rows}, gen, torch::kFloat32)).contiguous() : torch::Tensor();
  const torch::Tensor adv = torch::randn({rows}, gen, torch::kFloat32);
  const torch::Tensor idx = torch::randperm(rows, gen, torch::kLong).slice(0, 0, minibatch).contiguous();
  std::vector<float> adv_mb = out_vec(adv.index_select(0, idx));
  normalize(adv_mb, adv_mb);
  LcfInnerComparison r;
  {
    // A learner core whose policy is `pol` (its weights copied in) and a batch of these rows:
    // decoupled (reference log-probs and behaviour weights) when weighted, plain PPO otherwise.
    LearnerDef def;
    def.obs_dim = kObs;
    def.ppo.hidden = kHidden;
    def.ppo.layers = layers;
    def.ppo.clip = clip;
    def.ppo.dual_clip = dual_clip;
    def.precision = bf16 ? Precision::Bf16 : Precision::Fp32;
    LearnerCore core(def);
    {
      torch::NoGradGuard no_grad;
      const auto src = pol->parameters();
      auto dst = core.policy->parameters();
      for (std::size_t k = 0; k < src.size(); ++k) dst[k].copy_(src[k]);
    }
    Batch b;
    b.n = rows;
    b.obs = obs;
    b.actions = actions;
    if (weighted) {
      b.logp_prox = logp_ref;
      b.behaviour_weight = weights;
    } else {
      b.logp_old = logp_ref;
    }
    LcfInnerProducts fast(core, *old, b);
    r.fast = fast({idx.data_ptr<std::int64_t>(), static_cast<std::size_t>(minibatch)}, adv_mb);
  }
  // Autograd through the differentiable forwards, in float32 (the exact value a bfloat16 pass
  // approximates).
  for (GaussianPolicy* p : {&pol, &old}) (*p)->net->compute = torch::kFloat32;
  const torch::Tensor obs_mb = obs.index_select(0, idx), act_mb = actions.index_select(0, idx);
  const torch::Tensor logp_new = reference::diag_gaussian_log_prob(pol->mean(obs_mb), pol->log_std, act_mb);
  const reference::Surrogate sur =
      reference::clipped_surrogate(logp_new, logp_ref.index_select(0, idx), vec(adv_mb), clip,
                                   weighted ? weights.index_select(0, idx) : torch::Tensor(), dual_clip);
  const std::vector<torch::Tensor> g_new = torch::autograd::grad({-sur.loss}, pol->parameters());
  const torch::Tensor logp_old = reference::diag_gaussian_log_prob(old->mean(obs_mb), old->log_std, act_mb);
  const std::vector<torch::Tensor> g_old = torch::autograd::grad({logp_old.mean()}, old->parameters());
  for (std::size_t k = 0; k < g_new.size(); ++k) {
    const torch::Tensor prod = g_new[k].to(torch::kDouble) * g_old[k].to(torch::kDouble);
    r.autograd += prod.sum().item<double>();
    r.scale += prod.abs().sum().item<double>();
  }
  r.clip_fraction = sur.clip_fraction.item<double>();
  return r;
}

std::vector<Layer> initial_layers(const char* kind, int in, int hidden, std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  std::vector<Layer> out;
  Mlp net{nullptr};
  if (std::string(kind) == "policy") {
    net = GaussianPolicy(in, hidden, 2, 0.0, gen)->net;
  } else if (std::string(kind) == "value") {
    net = ValueNet(in, hidden, gen)->net;
  } else {
    throw InputError(std::string("unknown network kind ") + kind);
  }
  for (const auto& layer : net->fc) add_layer(out, layer);
  add_layer(out, net->head);
  return out;
}

std::vector<float> policy_initial_log_std(int in, int hidden, double init_log_std, std::uint64_t seed) {
  torch::Generator gen = make_gen(seed);
  return out_vec(GaussianPolicy(in, hidden, 2, init_log_std, gen)->log_std);
}

}  // namespace probe
}  // namespace starling::learn
