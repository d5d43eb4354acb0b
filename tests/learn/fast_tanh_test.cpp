// The learner's tanh (learn/fast_tanh.hpp): its values against std::tanh in double over the whole
// useful range, bfloat16 rounding against an independent nearest-even search, the special values,
// every tail length, and its gradient through autograd against 1 - tanh^2.
#include "learn/fast_tanh.hpp"
#include "support/learn_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace starling::learn {
namespace {

float from_bits(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

float bf16_value(std::uint16_t b) { return from_bits(static_cast<std::uint32_t>(b) << 16); }

TEST(FastTanh, MatchesStdTanhWithinAFewUlpsEverywhere) {
  std::vector<float> x;
  for (double v = -12.0; v <= 12.0; v += 1.0 / 4096) x.push_back(static_cast<float>(v));
  for (double v = 1e-8; v < 1e-2; v *= 1.01) {  // the small-|x| branch and its edge at 4e-4
    x.push_back(static_cast<float>(v));
    x.push_back(static_cast<float>(-v));
  }
  std::vector<float> y(x.size());
  tanh_f32(x.data(), y.data(), x.size());
  double worst_ulps = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double exact = std::tanh(static_cast<double>(x[i]));
    const double ulp = std::max(std::abs(exact), 1e-30) * std::numeric_limits<float>::epsilon();
    worst_ulps = std::max(worst_ulps, std::abs(static_cast<double>(y[i]) - exact) / ulp);
    ASSERT_LE(std::abs(y[i]), 1.0f) << x[i];
    ASSERT_EQ(std::signbit(y[i]), std::signbit(x[i])) << x[i];
  }
  EXPECT_LT(worst_ulps, 8.0);
}

TEST(FastTanh, SpecialValuesAndInPlace) {
  std::vector<float> x = {0.0f, -0.0f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN(), 1e30f, -1e30f, 3e-39f /* subnormal */};
  tanh_f32(x.data(), x.data(), x.size());  // in place
  EXPECT_EQ(x[0], 0.0f);
  EXPECT_TRUE(std::signbit(x[1]));
  // Beyond the clamp (|x| > 7.905) the approximation saturates 4 float ULPs below 1.
  EXPECT_NEAR(x[2], 1.0f, 3e-7f);
  EXPECT_NEAR(x[3], -1.0f, 3e-7f);
  EXPECT_TRUE(std::isnan(x[4]));  // a poisoned batch stays visible to the finiteness checks
  EXPECT_NEAR(x[5], 1.0f, 3e-7f);
  EXPECT_NEAR(x[6], -1.0f, 3e-7f);
  EXPECT_EQ(x[7], 3e-39f);
}

TEST(FastTanh, EveryLengthGivesTheSameValuesAsOneLongCall) {
  std::vector<float> x(40);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.37f * static_cast<float>(i) - 7.0f;
  std::vector<float> whole(x.size());
  tanh_f32(x.data(), whole.data(), x.size());
  for (std::size_t n = 0; n <= x.size(); ++n) {  // tails of every length below and above 16 lanes
    std::vector<float> part(x.size(), 42.0f);
    tanh_f32(x.data(), part.data(), n);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(part[i], i < n ? whole[i] : 42.0f) << n << " " << i;
  }
}

// Every one of the 65,536 bfloat16 inputs: the output is the bfloat16 nearest (ties to even) to
// tanh(x), or, where the float approximation lies within float rounding of a midpoint between
// two bfloat16 values, one of those two.
TEST(FastTanh, Bfloat16IsTheNearestBfloat16OfTanh) {
  std::vector<std::uint16_t> in(65536), out(65536);
  for (std::uint32_t b = 0; b < 65536; ++b) in[b] = static_cast<std::uint16_t>(b);
  tanh_bf16(in.data(), out.data(), in.size());
  int nan = 0, checked = 0;
  for (std::uint32_t b = 0; b < 65536; ++b) {
    const float x = bf16_value(in[b]);
    const float y = bf16_value(out[b]);
    if (std::isnan(x)) {
      EXPECT_TRUE(std::isnan(y)) << b;
      ++nan;
      continue;
    }
    const double exact = std::tanh(static_cast<double>(x));
    // Neighbouring bfloat16 values of the output, by bit pattern.
    const double below = bf16_value(static_cast<std::uint16_t>(out[b] - 1)), above = bf16_value(static_cast<std::uint16_t>(out[b] + 1));
    const double err = std::abs(y - exact);
    const double slack = 8.0 * std::abs(exact) * std::numeric_limits<float>::epsilon() + 1e-40;
    // No other bfloat16 is closer to tanh(x) than the output (beyond the approximation's slack).
    if (y != 0.0f) {
      EXPECT_LE(err, std::abs(below - exact) + slack) << "input bits " << b;
      if (std::abs(y) < 1.0f) {
        EXPECT_LE(err, std::abs(above - exact) + slack) << "input bits " << b;
      }
    }
    ++checked;
  }
  EXPECT_EQ(nan, 2 * 127);  // exponent all ones, mantissa non-zero, both signs
  EXPECT_EQ(checked, 65536 - 2 * 127);
}

TEST(FastTanh, GradientThroughAutogradIsOneMinusTanhSquared) {
  std::vector<float> x, g;
  for (int i = -60; i <= 60; ++i) {
    x.push_back(0.1f * static_cast<float>(i));
    g.push_back(1.0f + 0.01f * static_cast<float>(i));
  }
  const std::vector<float> grad = probe::fast_tanh_gradient(x, g);
  ASSERT_EQ(grad.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = std::tanh(static_cast<double>(x[i]));
    EXPECT_NEAR(grad[i], g[i] * (1.0 - t * t), 1e-6) << x[i];
  }
}

}  // namespace
}  // namespace starling::learn
