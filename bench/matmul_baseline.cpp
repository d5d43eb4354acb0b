// bench: the dense-compute baseline of the learning benchmarks (matmul_baseline.hpp).
#include "matmul_baseline.hpp"

#include "core/errors.hpp"
#include "learn/nets.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>

namespace starling::bench {

using learn::set_compute_threads;

double matmul_seconds(int rows, int inner, int cols, int reps, int threads, bool bf16) {
  if (threads > 0) set_compute_threads(threads);
  torch::NoGradGuard no_grad;
  torch::Generator gen = at::detail::createCPUGenerator(1);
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

}  // namespace starling::bench
