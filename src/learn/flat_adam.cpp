// learn: flat optimiser arithmetic (flat_adam.hpp).
#include "learn/flat_adam.hpp"

#include <cmath>

namespace starling::learn {

double sum_squares(const float* x, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += static_cast<double>(x[i]) * static_cast<double>(x[i]);
  return s;
}

void scale(float* x, std::size_t n, double s) {
  const auto f = static_cast<float>(s);
  for (std::size_t i = 0; i < n; ++i) x[i] *= f;
}

void adam_step(float* p, const float* g, float* m, float* v, std::size_t n, double lr, double beta1, double beta2,
               double eps, std::int64_t step) {
  const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(step));
  const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(step));
  // The scalars as LibTorch's float kernels receive them.
  const auto b1 = static_cast<float>(beta1), c1 = static_cast<float>(1.0 - beta1);
  const auto b2 = static_cast<float>(beta2), c2 = static_cast<float>(1.0 - beta2);
  const auto sqrt_bc2 = static_cast<float>(std::sqrt(bc2));
  const auto e = static_cast<float>(eps), step_size = static_cast<float>(lr / bc1);
  for (std::size_t i = 0; i < n; ++i) {
    m[i] = m[i] * b1 + c1 * g[i];
    v[i] = v[i] * b2 + c2 * g[i] * g[i];
    const float denom = std::sqrt(v[i]) / sqrt_bc2 + e;
    p[i] -= step_size * (m[i] / denom);
  }
}

}  // namespace starling::learn
