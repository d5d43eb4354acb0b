// learn: the heads' kernels (head_kernels.hpp), 16 lanes at a time with a scalar tail.
#include "learn/head_kernels.hpp"

#include "learn/lanes.hpp"

#include <type_traits>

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

template <typename StoreDz>
[[gnu::always_inline]] inline void head_backward(const float* x, const float* d, const float* w, std::size_t rows,
                                                 std::size_t width, std::size_t outs, float* dw, float* db,
                                                 StoreDz store_dz) {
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
      store_dz(r * width + k, (1.0f - xv * xv) * g);
    }
    for (std::size_t k = vec; k < width; ++k) {
      float g = 0.0f;
      for (std::size_t o = 0; o < outs; ++o) g += dr[o] * w[o * width + k];
      store_dz(r * width + k, (1.0f - xr[k] * xr[k]) * g);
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
  head_backward(x, d, w, rows, width, outs, dw, db, [&](std::size_t at, auto v) __attribute__((always_inline)) {
    if constexpr (std::is_same_v<decltype(v), F>) {
      store(dz + at, v);
    } else {
      dz[at] = v;
    }
  });
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void head_tanh_backward_bf16(
    const float* x, const float* d, const float* w, std::size_t rows, std::size_t width, std::size_t outs, float* dw,
    float* db, std::uint16_t* dz) {
  head_backward(x, d, w, rows, width, outs, dw, db, [&](std::size_t at, auto v) __attribute__((always_inline)) {
    if constexpr (std::is_same_v<decltype(v), F>) {
      store(dz + at, narrow(v));
    } else {
      dz[at] = narrow1(v);
    }
  });
}

}  // namespace starling::learn
