// learn (internal, LibTorch): the networks (orthogonal init, the tanh MLP with its taped
// forward and hand-written backward, the Gaussian policy, the value net), the minibatch
// shuffle, the compute threads and float arrays as tensors (learn/nets.hpp). The autograd
// reference of the update's gradients is test support (tests/support/learn_probe.cpp).
#include "learn/nets.hpp"

#include "core/errors.hpp"
#include "learn/fast_tanh.hpp"
#include "learn/head_kernels.hpp"

#include <dlfcn.h>
#include <malloc.h>

#include <cstring>
#include <mutex>
#include <cmath>
#include <optional>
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

torch::Tensor MlpImpl::head_backward(const MlpTape& tape, const torch::Tensor& d_out, float* dw, float* db) {
  const torch::Tensor d = d_out.contiguous();
  const torch::Tensor& x = tape.head_in;
  const auto rows = static_cast<std::size_t>(x.size(0)), width = static_cast<std::size_t>(x.size(1));
  const auto outs = static_cast<std::size_t>(head->weight.size(0));
  torch::Tensor dz = torch::empty(x.sizes(), x.options().dtype(compute));  // d loss / d last pre-activation
  if (compute == torch::kBFloat16) {
    head_tanh_backward_bf16(x.data_ptr<float>(), d.data_ptr<float>(), head->weight.data_ptr<float>(), rows, width, outs,
                            dw, db, reinterpret_cast<std::uint16_t*>(dz.data_ptr<c10::BFloat16>()));
  } else {
    head_tanh_backward(x.data_ptr<float>(), d.data_ptr<float>(), head->weight.data_ptr<float>(), rows, width, outs, dw,
                       db, dz.data_ptr<float>());
  }
  return dz;
}

std::vector<torch::Tensor> MlpImpl::backward_data(const MlpTape& tape, const torch::Tensor& d_out) {
  torch::NoGradGuard no_grad;
  std::vector<float> dw(static_cast<std::size_t>(head->weight.numel())), db(static_cast<std::size_t>(head->bias.numel()));
  std::vector<torch::Tensor> dz(fc.size());
  dz.back() = head_backward(tape, d_out, dw.data(), db.data());  // the head's gradients are not wanted
  for (std::size_t l = fc.size() - 1; l > 0; --l) {
    dz[l - 1] = at::tanh_backward(torch::mm(dz[l], hidden_params(l).first), tape.acts[l]);
  }
  return dz;
}

void MlpImpl::backward_taped(const MlpTape& tape, const torch::Tensor& d_out) {
  torch::NoGradGuard no_grad;
  torch::Tensor dz = head_backward(tape, d_out, head->weight.mutable_grad().data_ptr<float>(),
                                   head->bias.mutable_grad().data_ptr<float>());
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

void keep_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Fixing either threshold turns glibc's dynamic one off: both are set (32 MB is the largest
    // mmap threshold glibc takes on 64-bit; blocks above it are still mapped and unmapped).
    ::mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    ::mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  });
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

}  // namespace starling::learn
