// learn: networks, PPO loss terms, and the probe entry points that expose them to tests.
#include "learn/nets.hpp"

#include "core/errors.hpp"
#include "learn/fast_tanh.hpp"
#include "learn/flat_adam.hpp"
#include "learn/head_kernels.hpp"
#include "learn/loss_grad.hpp"
#include "learn/probe.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <dlfcn.h>

#include <chrono>
#include <cstring>
#include <cmath>
#include <optional>
#include <numbers>
#include <string>

namespace starling::learn {

void orthogonal_init(torch::Tensor& weight, double gain, torch::Generator& gen) {
  torch::NoGradGuard no_grad;
  const std::int64_t rows = weight.size(0);
  const std::int64_t cols = weight.numel() / rows;
  torch::Tensor flat = torch::randn({rows, cols}, gen, torch::kFloat32);
  if (rows < cols) flat = flat.t();
  auto [q, r] = at::linalg_qr(flat);
  q = q * torch::sign(torch::diagonal(r, 0, -2, -1));
  if (rows < cols) q = q.t();
  weight.view({rows, cols}).copy_(q * gain);
}

namespace {

// tanh of a contiguous float32 or bfloat16 tensor through fast_tanh.hpp's kernels.
torch::Tensor tanh_values(const torch::Tensor& x) {
  const torch::Tensor in = x.contiguous();
  torch::Tensor out = torch::empty_like(in);
  const auto n = static_cast<std::size_t>(in.numel());
  if (in.scalar_type() == torch::kFloat32) {
    tanh_f32(in.data_ptr<float>(), out.data_ptr<float>(), n);
  } else if (in.scalar_type() == torch::kBFloat16) {
    static_assert(sizeof(c10::BFloat16) == sizeof(std::uint16_t));
    tanh_bf16(reinterpret_cast<const std::uint16_t*>(in.data_ptr<c10::BFloat16>()),
              reinterpret_cast<std::uint16_t*>(out.data_ptr<c10::BFloat16>()), n);
  } else {
    throw SimulationError("fast tanh: unsupported dtype " + std::string(c10::toString(in.scalar_type())));
  }
  return out;
}

// y = tanh(x) with the derivative from the output, dy/dx = 1 - y^2 (LibTorch's tanh_backward).
struct FastTanh : torch::autograd::Function<FastTanh> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x) {
    torch::Tensor y = tanh_values(x);
    ctx->save_for_backward({y});
    return y;
  }
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grad) {
    const torch::Tensor y = ctx->get_saved_variables()[0];
    return {at::tanh_backward(grad[0], y)};
  }
};

}  // namespace

torch::Tensor fast_tanh(const torch::Tensor& x) {
  if (torch::GradMode::is_enabled() && x.requires_grad()) return FastTanh::apply(x);
  return tanh_values(x);
}

MlpImpl::MlpImpl(int in, int hidden, int out, double head_gain, torch::Generator& gen, int layers) {
  for (int l = 0; l < layers; ++l) {
    fc.push_back(register_module("fc" + std::to_string(l + 1), torch::nn::Linear(l == 0 ? in : hidden, hidden)));
  }
  head = register_module("head", torch::nn::Linear(hidden, out));
  const double hidden_gain = std::sqrt(2.0);
  for (auto& layer : fc) orthogonal_init(layer->weight, hidden_gain, gen);
  orthogonal_init(head->weight, head_gain, gen);
  torch::NoGradGuard no_grad;
  for (auto& layer : fc) layer->bias.zero_();
  head->bias.zero_();
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x, MlpTape* tape) {
  std::optional<torch::NoGradGuard> no_grad;
  if (tape) {
    no_grad.emplace();
    tape->acts.clear();
  }
  torch::Tensor h = x.to(compute);
  if (torch::GradMode::is_enabled()) {
    // Differentiable (the autograd reference of the taped passes): LibTorch ops throughout.
    for (std::size_t l = 0; l < fc.size(); ++l) {
      const auto [w, b] = hidden_params(l);
      h = fast_tanh(torch::linear(h, w, b));
    }
    return head->forward(h.to(torch::kFloat32));
  }
  // Inference and the taped update: the last tanh writes float32 straight for the head, whose
  // skinny product runs in head_kernels.hpp.
  for (std::size_t l = 0; l < fc.size(); ++l) {
    if (tape) tape->acts.push_back(h);
    const auto [w, b] = hidden_params(l);
    const torch::Tensor z = torch::linear(h, w, b).contiguous();
    if (l + 1 == fc.size() && compute == torch::kBFloat16) {
      h = torch::empty(z.sizes(), z.options().dtype(torch::kFloat32));
      tanh_bf16_to_f32(reinterpret_cast<const std::uint16_t*>(z.data_ptr<c10::BFloat16>()), h.data_ptr<float>(),
                       static_cast<std::size_t>(z.numel()));
    } else {
      h = tanh_values(z);
    }
  }
  if (tape) tape->head_in = h;
  const std::int64_t rows = h.size(0), width = h.size(1), outs = head->weight.size(0);
  torch::Tensor out = torch::empty({rows, outs}, h.options());
  head_forward(h.data_ptr<float>(), head->weight.data_ptr<float>(), head->bias.data_ptr<float>(),
               static_cast<std::size_t>(rows), static_cast<std::size_t>(width), static_cast<std::size_t>(outs),
               out.data_ptr<float>());
  return out;
}

void MlpImpl::backward_taped(const MlpTape& tape, const torch::Tensor& d_out) {
  torch::NoGradGuard no_grad;
  const torch::Tensor d = d_out.contiguous();
  const torch::Tensor& x = tape.head_in;
  const auto rows = static_cast<std::size_t>(x.size(0)), width = static_cast<std::size_t>(x.size(1));
  const auto outs = static_cast<std::size_t>(head->weight.size(0));
  torch::Tensor dz = torch::empty(x.sizes(), x.options().dtype(compute));  // d loss / d last pre-activation
  float* dw = head->weight.mutable_grad().data_ptr<float>();
  float* db = head->bias.mutable_grad().data_ptr<float>();
  if (compute == torch::kBFloat16) {
    head_tanh_backward_bf16(x.data_ptr<float>(), d.data_ptr<float>(), head->weight.data_ptr<float>(), rows, width, outs,
                            dw, db, reinterpret_cast<std::uint16_t*>(dz.data_ptr<c10::BFloat16>()));
  } else {
    head_tanh_backward(x.data_ptr<float>(), d.data_ptr<float>(), head->weight.data_ptr<float>(), rows, width, outs, dw,
                       db, dz.data_ptr<float>());
  }
  for (std::size_t l = fc.size(); l-- > 0;) {
    fc[l]->weight.mutable_grad().add_(torch::mm(dz.t(), tape.acts[l]));
    fc[l]->bias.mutable_grad().add_(dz.sum(0));
    // Through layer l to the tanh output of layer l - 1 (the forward's cast of W, from the cache).
    if (l > 0) dz = at::tanh_backward(torch::mm(dz, hidden_params(l).first), tape.acts[l]);
  }
}

std::pair<torch::Tensor, torch::Tensor> MlpImpl::hidden_params(std::size_t layer) {
  const torch::Tensor& w = fc[layer]->weight;
  const torch::Tensor& b = fc[layer]->bias;
  if (compute == torch::kFloat32) return {w, b};
  if (torch::GradMode::is_enabled()) return {w.to(compute), b.to(compute)};  // differentiable casts
  if (cast_cache_.size() != fc.size()) cast_cache_.assign(fc.size(), CastCache{});
  CastCache& c = cast_cache_[layer];
  if (c.wp != w.data_ptr() || c.wv != w._version() || c.bp != b.data_ptr() || c.bv != b._version() ||
      c.w.scalar_type() != compute) {
    c.w = w.to(compute);
    c.b = b.to(compute);
    c.wp = w.data_ptr();
    c.bp = b.data_ptr();
    c.wv = w._version();
    c.bv = b._version();
  }
  return {c.w, c.b};
}

GaussianPolicyImpl::GaussianPolicyImpl(int obs_dim, int hidden, int action_dim, double init_log_std,
                                       torch::Generator& gen, int layers)
    : net(register_module("net", Mlp(obs_dim, hidden, action_dim, 0.01, gen, layers))),
      log_std(register_parameter("log_std", torch::full({action_dim}, init_log_std))) {}

void GaussianPolicyImpl::backward_taped(const MlpTape& tape, const torch::Tensor& d_mean,
                                        std::span<const double> d_log_std) {
  net->backward_taped(tape, d_mean);
  float* g = log_std.mutable_grad().data_ptr<float>();
  for (std::size_t j = 0; j < d_log_std.size(); ++j) g[j] += static_cast<float>(d_log_std[j]);
}

ValueNetImpl::ValueNetImpl(int in, int hidden, torch::Generator& gen, int layers)
    : net(register_module("net", Mlp(in, hidden, 1, 1.0, gen, layers))) {}

torch::Tensor diag_gaussian_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std,
                                     const torch::Tensor& action) {
  const double half_log_2pi = 0.5 * std::log(2.0 * std::numbers::pi);
  const torch::Tensor z = (action - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - half_log_2pi).sum(-1);
}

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

torch::Tensor clipped_value_loss(const torch::Tensor& v, const torch::Tensor& v_old,
                                 const torch::Tensor& returns, double vf_clip) {
  const torch::Tensor unclipped = (v - returns).pow(2);
  if (vf_clip <= 0.0) return 0.5 * unclipped.mean();
  const torch::Tensor v_clipped = v_old + torch::clamp(v - v_old, -vf_clip, vf_clip);
  const torch::Tensor clipped = (v_clipped - returns).pow(2);
  return 0.5 * torch::max(unclipped, clipped).mean();
}

torch::Tensor normalize_advantages(const torch::Tensor& advantages) {
  const torch::Tensor mean = advantages.mean();
  const torch::Tensor std = advantages.std(/*unbiased=*/false);
  return (advantages - mean) / (std + 1e-8);
}

std::vector<torch::Tensor> minibatch_indices(std::int64_t n, std::int64_t size, torch::Generator& gen) {
  std::vector<torch::Tensor> out;
  if (n <= 0) return out;
  const std::int64_t k = std::max<std::int64_t>(1, std::llround(static_cast<double>(n) / static_cast<double>(size)));
  const torch::Tensor perm = torch::randperm(n, gen, torch::kLong);
  std::int64_t start = 0;
  for (std::int64_t i = 0; i < k; ++i) {
    const std::int64_t len = n / k + (i < n % k ? 1 : 0);
    out.push_back(perm.slice(0, start, start + len));
    start += len;
  }
  return out;
}

void set_compute_threads(int n) {
  torch::set_num_threads(n);
  // Looked up at run time: the symbol exists only when the process loaded OpenBLAS (LibTorch's
  // BLAS here); with MKL or another BLAS this is a no-op and set_num_threads covers it.
  using SetThreads = void (*)(int);
  if (void* f = ::dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) {
    SetThreads set_threads;
    static_assert(sizeof set_threads == sizeof f);
    std::memcpy(&set_threads, &f, sizeof f);
    set_threads(n);
  }
}

torch::Tensor to_tensor(const float* data, std::int64_t rows, std::int64_t cols) {
  return torch::from_blob(const_cast<float*>(data), {rows, cols}, torch::kFloat32).clone();
}

torch::Tensor to_tensor(const float* data, std::int64_t n) {
  return torch::from_blob(const_cast<float*>(data), {n}, torch::kFloat32).clone();
}

// ------------------------------------------------------------------------------------------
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
      (diag_gaussian_log_prob(mean, log_std, actions) + 0.3 * torch::randn({rows}, gen, torch::kFloat32)).contiguous();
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
  const Surrogate sur = learn::clipped_surrogate(diag_gaussian_log_prob(mean_a, ls_a, actions), logp_ref, adv, clip, w, dual_clip);
  (-coef * sur.loss).backward();  // coef * J, J = -loss
  const torch::Tensor v_a = v.clone().set_requires_grad(true);
  const torch::Tensor vl = learn::clipped_value_loss(v_a, v_old, ret, vf_clip);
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

double matmul_seconds(int rows, int inner, int cols, int reps, int threads, bool bf16) {
  if (threads > 0) set_compute_threads(threads);
  torch::NoGradGuard no_grad;
  torch::Generator gen = make_gen(1);
  const auto dtype = bf16 ? torch::kBFloat16 : torch::kFloat32;
  const torch::Tensor a = torch::randn({rows, inner}, gen, torch::kFloat32).to(dtype);
  const torch::Tensor b = torch::randn({inner, cols}, gen, torch::kFloat32).to(dtype);
  torch::Tensor c = torch::mm(a, b);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < reps; ++k) c = torch::mm(a, b);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!std::isfinite(c.sum().item<double>())) throw SimulationError("matmul baseline produced non-finite values");
  return s;
}

}  // namespace probe
}  // namespace starling::learn
