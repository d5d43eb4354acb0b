// learn: the hidden layers' activation, tanh, as one vectorised pass (no LibTorch here).
//
// LibTorch 1.13 evaluates tanh with SLEEF's 1-ULP kernel, which costs as much as the layer's
// bf16 GEMM: profiling the PPO update showed tanh at 14% of a training run's CPU time. This is
// the rational approximation Eigen uses for float tanh (a 13/6 minimax rational function on the
// input clamped to +-7.9053, x itself below |x| < 4e-4), whose error is a few float ULPs:
//   tanh(x) ~ x P(x^2) / Q(x^2),  deg P = 6, deg Q = 3
// NaN stays NaN (so the learner's finiteness checks still see a poisoned batch) and +-inf give +-1.
// The kernels are compiled for AVX-512, AVX2 and baseline x86-64 and picked at load time.
#pragma once

#include <cstddef>
#include <cstdint>

namespace starling::learn {

// out[i] = tanh(in[i]) for i < n; in and out may be the same array.
void tanh_f32(const float* in, float* out, std::size_t n);

// The same on bfloat16 bit patterns: each input widened to float (exact), tanh in float, then
// rounded to the nearest bfloat16 (ties to even), as LibTorch rounds float to bfloat16.
void tanh_bf16(const std::uint16_t* in, std::uint16_t* out, std::size_t n);

// tanh of bfloat16 inputs kept in float (not rounded): the last hidden layer, whose output feeds
// the float32 head.
void tanh_bf16_to_f32(const std::uint16_t* in, float* out, std::size_t n);

}  // namespace starling::learn
