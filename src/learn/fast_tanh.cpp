// learn: tanh kernels (fast_tanh.hpp). Written with GCC's vector extensions, 16 lanes at a time,
// so that the selects compile to blends; target_clones builds one copy per instruction set
// (AVX-512, AVX2, baseline SSE2) and the dynamic loader picks the best one for the CPU.
#include "learn/fast_tanh.hpp"

#include "learn/lanes.hpp"

#include <algorithm>
#include <cstring>

namespace starling::learn {
namespace {

using namespace lanes;

// Every operation is lane-wise and without branches; comparisons give all-ones lanes.
[[gnu::always_inline]] inline F tanh_lanes(F a) {
  const float k = 7.90531110763549805f;
  F x = a > k ? F{} + k : a;  // NaN lanes compare false and pass through
  x = x < -k ? F{} - k : x;
  const F x2 = x * x;
  F p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;
  p = x2 * p + -8.60467152213735e-11f;
  p = x2 * p + 5.12229709037114e-08f;
  p = x2 * p + 1.48572235717979e-05f;
  p = x2 * p + 6.37261928875436e-04f;
  p = x2 * p + 4.89352455891786e-03f;
  p = x * p;
  F q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;
  q = x2 * q + 2.26843463243900e-03f;
  q = x2 * q + 4.89352518554385e-03f;
  const F r = p / q;
  U bits;
  std::memcpy(&bits, &a, sizeof bits);
  bits &= 0x7FFFFFFFu;
  F ax;
  std::memcpy(&ax, &bits, sizeof ax);
  return ax < 4e-4f ? a : r;  // tiny inputs are their own tanh; NaN lanes keep r = NaN
}

// out = f(in) over n elements of T, kLanes at a time; the tail through a zero-padded block.
template <typename T, typename Lanes, typename F>
[[gnu::always_inline]] inline void map_lanes(const T* in, T* out, std::size_t n, F f) {
  auto one = [&](const T* src, T* dst) __attribute__((always_inline)) {
    Lanes a;
    std::memcpy(&a, src, sizeof a);
    const Lanes y = f(a);
    std::memcpy(dst, &y, sizeof y);
  };
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) one(in + i, out + i);
  if (i < n) {
    T block[kLanes] = {};
    std::copy(in + i, in + n, block);
    one(block, block);
    std::copy(block, block + (n - i), out + i);
  }
}

}  // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) void tanh_f32(const float* in, float* out,
                                                                            std::size_t n) {
  map_lanes<float, F>(in, out, n, [](F a) __attribute__((always_inline)) { return tanh_lanes(a); });
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void tanh_bf16(const std::uint16_t* in,
                                                                             std::uint16_t* out, std::size_t n) {
  map_lanes<std::uint16_t, H>(in, out, n, [](H a) __attribute__((always_inline)) { return narrow(tanh_lanes(widen(a))); });
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void tanh_bf16_to_f32(const std::uint16_t* in,
                                                                                    float* out, std::size_t n) {
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) store(out + i, tanh_lanes(widen(load<H>(in + i))));
  if (i < n) {
    std::uint16_t block[kLanes] = {};
    std::copy(in + i, in + n, block);
    float y[kLanes];
    store(y, tanh_lanes(widen(load<H>(block))));
    std::copy(y, y + (n - i), out + i);
  }
}

}  // namespace starling::learn
