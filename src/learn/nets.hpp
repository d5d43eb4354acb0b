// learn (internal, LibTorch): the networks, the minibatch shuffle and the compute threads.
// Included by the learn layer's own .cpp files (through learn/learner_core.hpp) and by the test
// support's LibTorch probe (tests/support/learn_probe.cpp); nothing else outside src/learn sees
// LibTorch. The update's losses are learn/loss_grad.hpp (plain arrays).
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <span>
#include <vector>

namespace starling::learn {

// Orthogonal initialisation (Saxe et al. 2014) as torch.nn.init.orthogonal_, but drawing from
// the given generator so runs are reproducible without touching the global one: W = gain * Q of
// the QR decomposition of a standard normal matrix, with Q's columns sign-fixed by diag(R).
void orthogonal_init(torch::Tensor& weight, double gain, torch::Generator& gen);

// tanh through fast_tanh.hpp's kernels (float32 or bfloat16; a few float ULPs from std::tanh),
// differentiable (dy/dx = 1 - y^2) when grad mode is on and x requires grad.
torch::Tensor fast_tanh(const torch::Tensor& x);

// The taped passes of the update (ppo_epochs, CoPO's meta step): fewer, larger kernels than
// autograd's graph through the MLP. acts[l] = the input of hidden layer l in `compute` dtype (the
// network's input, then the tanh outputs); head_in = the last tanh output, in float32, which
// the head reads.
struct MlpTape {
  std::vector<torch::Tensor> acts;
  torch::Tensor head_in;
};

// tanh MLP in -> hidden (x layers) -> out, orthogonal init: hidden layers gain sqrt(2), output
// layer `head_gain`, biases 0 (the "PPO implementation details" recipe). Modules fc1..fcN, head.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, int hidden, int out, double head_gain, torch::Generator& gen, int layers = 2);
  // Hidden layers in `compute` dtype, the head in float32. Without autograd (inference, and
  // always with a tape) the last tanh writes float32 (in bf16: not rounded to bfloat16) and the
  // head runs in head_kernels.hpp; with autograd it is LibTorch ops throughout, the reference the
  // taped passes are tested against. With a tape it keeps what backward_taped needs.
  torch::Tensor forward(const torch::Tensor& x, MlpTape* tape = nullptr);
  // The backward of a taped forward by hand: adds d loss / d parameter into the parameters'
  // .grad (defined tensors, e.g. views of the learner's flat buffer) given d loss / d output,
  // the same arithmetic as autograd through forward().
  void backward_taped(const MlpTape& tape, const torch::Tensor& d_out);
  // The same backward without the parameters' gradients: d loss / d pre-activation of every
  // hidden layer (dz[l], rows x hidden, in `compute` dtype; dz[l] multiplies tape.acts[l] into
  // fc[l]'s weight gradient), given d loss / d output. CoPO's meta step runs it once per update
  // over the whole rollout (copo_meta.hpp).
  std::vector<torch::Tensor> backward_data(const MlpTape& tape, const torch::Tensor& d_out);
  std::vector<torch::nn::Linear> fc;  // the hidden layers, fc[0] = fc1
  torch::nn::Linear head{nullptr};
  // Dtype of the hidden layers' GEMMs and tanh (kBFloat16: Precision::Bf16). The parameters stay
  // float32 (cast per forward, so gradients reach them in float32) and the head runs in float32.
  torch::Dtype compute = torch::kFloat32;

 private:
  // Without autograd (inference) the bf16 casts of each hidden layer's weight and bias are kept
  // until a parameter changes: keyed by the parameter's storage and version counter, which every
  // in-place change bumps (copy_, a checkpoint's load, and the learner's Adam step explicitly).
  struct CastCache {
    torch::Tensor w, b;
    const void* wp = nullptr;
    const void* bp = nullptr;
    std::int64_t wv = -1, bv = -1;
  };
  std::vector<CastCache> cast_cache_;
  std::pair<torch::Tensor, torch::Tensor> hidden_params(std::size_t layer);
  // d loss / d last hidden pre-activation from d loss / d output (the head's backward fused with
  // the last tanh's), adding the head's parameter gradients into dw and db.
  torch::Tensor head_backward(const MlpTape& tape, const torch::Tensor& d_out, float* dw, float* db);
};
TORCH_MODULE(Mlp);

// Diagonal Gaussian policy: mean = MLP(obs) (head gain 0.01, so initial means are ~0), and a
// state-independent log-std parameter vector (SPEC 5), initialised to init_log_std.
struct GaussianPolicyImpl : torch::nn::Module {
  GaussianPolicyImpl(int obs_dim, int hidden, int action_dim, double init_log_std, torch::Generator& gen,
                     int layers = 2);
  torch::Tensor mean(const torch::Tensor& obs) { return net->forward(obs); }
  // The backward of a taped forward of net: adds d/dparameter into the .grads given d loss /
  // d mean [rows, action_dim] and d loss / d log_std (one per action dimension).
  void backward_taped(const MlpTape& tape, const torch::Tensor& d_mean, std::span<const double> d_log_std);
  Mlp net{nullptr};
  torch::Tensor log_std;
};
TORCH_MODULE(GaussianPolicy);

// A value network: MLP(in) -> 1 (head gain 1.0), returned as [batch].
struct ValueNetImpl : torch::nn::Module {
  ValueNetImpl(int in, int hidden, torch::Generator& gen, int layers = 2);
  torch::Tensor forward(const torch::Tensor& x) { return net->forward(x).squeeze(-1); }
  Mlp net{nullptr};
};
TORCH_MODULE(ValueNet);

// One epoch's minibatches: a random permutation of 0..n-1 split into k = max(1, round(n / size))
// contiguous chunks whose sizes differ by at most one (so there is never a tiny tail minibatch).
std::vector<torch::Tensor> minibatch_indices(std::int64_t n, std::int64_t size, torch::Generator& gen);

// Sets LibTorch's intra-op threads and, when LibTorch runs on OpenBLAS, OpenBLAS's own pool
// (torch::set_num_threads leaves it alone: an OpenBLAS pthreads build then starts one thread per
// core for every large enough sgemm and spins them in sched_yield between calls). n >= 1.
// Once per process (the learner's construction calls it): glibc keeps freed blocks of up to 32 MB
// in the heap instead of returning them to the kernel. Every update allocates and frees the same
// large tensors (CoPO's meta step keeps its rollout-wide passes, about 25 MB each at 24k rows);
// returned and faulted in again they cost 2.6x the page faults and 14% of a copo update
// (bench/learn_update_bench). The heap then holds the largest update's memory for the run.
void keep_freed_memory();

void set_compute_threads(int n);

// A tensor view of a float array [rows, cols] (copied, so the caller's buffer may change).
torch::Tensor to_tensor(const float* data, std::int64_t rows, std::int64_t cols);
torch::Tensor to_tensor(const float* data, std::int64_t n);

}  // namespace starling::learn
