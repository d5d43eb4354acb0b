// learn: flat optimiser arithmetic (flat_adam.hpp).
//
// Compiled with -fno-math-errno (std::sqrt becomes one instruction, so the Adam loop vectorises:
// with errno it stayed scalar, 3 ns per parameter) and -ffp-contract=off (no fused multiply-adds),
// and each loop is built once per instruction set (target_clones). Every operation is an IEEE
// add, multiply, divide or square root in a fixed order, so every clone gives the same bits.
#include "learn/flat_adam.hpp"

#include <cmath>

namespace starling::learn {

namespace {
constexpr std::size_t kLanes = 8;  // dot's independent partial sums
}

__attribute__((target_clones("avx512f", "avx2", "default"))) double dot(const float* x, const float* y, std::size_t n) {
  // Partial sums by i mod 8 (independent, so they vectorise without reassociation), combined
  // pairwise in a fixed order.
  double acc[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) acc[k] += static_cast<double>(x[i + k]) * static_cast<double>(y[i + k]);
  }
  for (std::size_t k = 0; i < n; ++i, ++k) acc[k] += static_cast<double>(x[i]) * static_cast<double>(y[i]);
  return ((acc[0] + acc[4]) + (acc[2] + acc[6])) + ((acc[1] + acc[5]) + (acc[3] + acc[7]));
}

double sum_squares(const float* x, std::size_t n) { return dot(x, x, n); }

__attribute__((target_clones("avx512f", "avx2", "default"))) void scale(float* x, std::size_t n, double s) {
  const auto f = static_cast<float>(s);
  for (std::size_t i = 0; i < n; ++i) x[i] *= f;
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void adam_step(
    float* __restrict p, const float* __restrict g, float* __restrict m, float* __restrict v, std::size_t n,
    double lr, double beta1, double beta2, double eps, std::int64_t step) {
  const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(step));
  const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(step));
  // The scalars as LibTorch's float kernels receive them.
  const auto b1 = static_cast<float>(beta1), c1 = static_cast<float>(1.0 - beta1);
  const auto b2 = static_cast<float>(beta2), c2 = static_cast<float>(1.0 - beta2);
  const auto sqrt_bc2 = static_cast<float>(std::sqrt(bc2));
  const auto e = static_cast<float>(eps), step_size = static_cast<float>(lr / bc1);
  for (std::size_t i = 0; i < n; ++i) {
    const float mi = m[i] * b1 + c1 * g[i];
    const float vi = v[i] * b2 + c2 * g[i] * g[i];
    m[i] = mi;
    v[i] = vi;
    const float denom = std::sqrt(vi) / sqrt_bc2 + e;
    p[i] -= step_size * (mi / denom);
  }
}

}  // namespace starling::learn
