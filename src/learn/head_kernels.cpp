// learn: the heads' kernels (head_kernels.hpp), 16 lanes at a time with a scalar tail.
#include "learn/head_kernels.hpp"

#include "learn/lanes.hpp"

namespace starling::learn {
namespace {

using namespace lanes;

[[gnu::always_inline]] inline float lane_sum(F v) {
  // A fixed pairwise order.
  float s[kLanes];
  store(s, v);
  for (std::size_t h = kLanes / 2; h > 0; h /= 2) {
    for (std::size_t i = 0; i < h; ++i) s[i] += s[i + h];
  }
  return s[0];
}

// dz in float32 or, rounded to nearest even, bfloat16: 16 lanes, and one value for the tail.
[[gnu::always_inline]] inline void put(float* dz, F v) { store(dz, v); }
[[gnu::always_inline]] inline void put(std::uint16_t* dz, F v) { store(dz, narrow(v)); }
[[gnu::always_inline]] inline void put1(float* dz, float v) { *dz = v; }
[[gnu::always_inline]] inline void put1(std::uint16_t* dz, float v) { *dz = narrow(F{} + v)[0]; }

template <typename Dz>
[[gnu::always_inline]] inline void head_backward(const float* x, const float* d, const float* w, std::size_t rows,
                                                 std::size_t width, std::size_t outs, float* dw, float* db, Dz* dz) {
  const std::size_t vec = width - width % kLanes;
  for (std::size_t r = 0; r < rows; ++r) {
    const float* xr = x + r * width;
    const float* dr = d + r * outs;
    for (std::size_t o = 0; o < outs; ++o) {
      db[o] += dr[o];
      float* dwo = dw + o * width;
      for (std::size_t k = 0; k < vec; k += kLanes) store(dwo + k, load<F>(dwo + k) + dr[o] * load<F>(xr + k));
      for (std::size_t k = vec; k < width; ++k) dwo[k] += dr[o] * xr[k];
    }
    for (std::size_t k = 0; k < vec; k += kLanes) {
      F g = F{};
      for (std::size_t o = 0; o < outs; ++o) g += dr[o] * load<F>(w + o * width + k);
      const F xv = load<F>(xr + k);
      put(dz + r * width + k, (1.0f - xv * xv) * g);
    }
    for (std::size_t k = vec; k < width; ++k) {
      float g = 0.0f;
      for (std::size_t o = 0; o < outs; ++o) g += dr[o] * w[o * width + k];
      put1(dz + r * width + k, (1.0f - xr[k] * xr[k]) * g);
    }
  }
}

}  // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) void head_forward(
    const float* x, const float* w, const float* b, std::size_t rows, std::size_t width, std::size_t outs, float* out) {
  const std::size_t vec = width - width % kLanes;
  for (std::size_t r = 0; r < rows; ++r) {
    const float* xr = x + r * width;
    for (std::size_t o = 0; o < outs; ++o) {
      const float* wo = w + o * width;
      F acc = F{};
      for (std::size_t k = 0; k < vec; k += kLanes) acc += load<F>(xr + k) * load<F>(wo + k);
      float s = lane_sum(acc);
      for (std::size_t k = vec; k < width; ++k) s += xr[k] * wo[k];
      out[r * outs + o] = s + b[o];
    }
  }
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void head_tanh_backward(
    const float* x, const float* d, const float* w, std::size_t rows, std::size_t width, std::size_t outs, float* dw,
    float* db, float* dz) {
  head_backward(x, d, w, rows, width, outs, dw, db, dz);
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void head_tanh_backward_bf16(
    const float* x, const float* d, const float* w, std::size_t rows, std::size_t width, std::size_t outs, float* dw,
    float* db, std::uint16_t* dz) {
  head_backward(x, d, w, rows, width, outs, dw, db, dz);
}

}  // namespace starling::learn
