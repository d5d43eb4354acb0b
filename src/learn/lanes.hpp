// learn (internal): 16-lane float vectors (GCC vector extensions) and the bfloat16 conversions,
// shared by the learner's hand-written kernels (fast_tanh.cpp, head_kernels.cpp). Include only
// from translation units compiled with -Wno-psabi: the lane types never cross a call (every
// helper is always inlined), so GCC's note that AVX vector arguments changed ABI does not apply.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace starling::learn::lanes {

constexpr std::size_t kLanes = 16;
typedef float F __attribute__((vector_size(4 * kLanes)));
typedef std::uint32_t U __attribute__((vector_size(4 * kLanes)));
typedef std::int32_t I __attribute__((vector_size(4 * kLanes)));
typedef std::uint16_t H __attribute__((vector_size(2 * kLanes)));

// bfloat16 bit patterns to float (exact: bfloat16 is the upper half of a float).
[[gnu::always_inline]] inline F widen(H h) {
  const U u = __builtin_convertvector(h, U) << 16;
  F f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// Round to nearest even, as c10::BFloat16's round_to_nearest_even; a NaN keeps its quiet bit.
[[gnu::always_inline]] inline H narrow(F f) {
  U u;
  std::memcpy(&u, &f, sizeof u);
  const U rounded = (u + 0x7FFFu + ((u >> 16) & 1u)) >> 16;
  const I nan = (u & 0x7FFFFFFFu) > 0x7F800000u;
  const U quiet = (u >> 16) | 0x40u;
  const U out = nan ? quiet : rounded;
  return __builtin_convertvector(out, H);
}

template <typename V, typename T>
[[gnu::always_inline]] inline V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename V, typename T>
[[gnu::always_inline]] inline void store(T* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace starling::learn::lanes
