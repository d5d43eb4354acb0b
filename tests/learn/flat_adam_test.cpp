// The learner's flat optimiser arithmetic (learn/flat_adam.hpp): the Adam step against the
// formula by hand and against torch::optim::Adam itself, and the clipping helpers.
#include "learn/flat_adam.hpp"
#include "support/learn_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace starling::learn {
namespace {

TEST(FlatAdam, TwoStepsByHand) {
  // One parameter, lr 0.1, eps 1e-8: step 1 with g = 2, step 2 with g = -1.
  float p = 1.0f, m = 0.0f, v = 0.0f;
  const float g1 = 2.0f, g2 = -1.0f;
  adam_step(&p, &g1, &m, &v, 1, 0.1, 0.9, 0.999, 1e-8, 1);
  // m = 0.2, v = 0.004; m_hat = 0.2 / 0.1 = 2, v_hat = 0.004 / 0.001 = 4: p = 1 - 0.1 * 2 / (2 + 1e-8)
  EXPECT_NEAR(m, 0.2f, 1e-7f);
  EXPECT_NEAR(v, 0.004f, 1e-9f);
  EXPECT_NEAR(p, 0.9f, 1e-6f);
  adam_step(&p, &g2, &m, &v, 1, 0.1, 0.9, 0.999, 1e-8, 2);
  const double m2 = 0.9 * 0.2 - 0.1, v2 = 0.999 * 0.004 + 0.001;
  const double expected = 0.9 - 0.1 / (1 - 0.81) * m2 / (std::sqrt(v2) / std::sqrt(1 - 0.999 * 0.999) + 1e-8);
  EXPECT_NEAR(m, m2, 1e-7);
  EXPECT_NEAR(v, v2, 1e-9);
  EXPECT_NEAR(p, expected, 1e-6);
}

TEST(FlatAdam, EqualsTorchAdamOverManySteps) {
  const probe::AdamComparison r = probe::compare_adam(1000, 50, 3e-4, 1e-5, 3);
  ASSERT_GT(r.max_change, 1e-3);  // the parameters did move
  EXPECT_LT(r.max_diff, 1e-6);    // float rounding of the same formula
}

TEST(FlatAdam, SumOfSquaresAndScale) {
  std::vector<float> x{3.0f, -4.0f, 12.0f};
  EXPECT_DOUBLE_EQ(sum_squares(x.data(), x.size()), 169.0);
  EXPECT_DOUBLE_EQ(sum_squares(x.data(), 0), 0.0);
  scale(x.data(), 2, 0.5);
  EXPECT_EQ(x, (std::vector<float>{1.5f, -2.0f, 12.0f}));
}

TEST(FlatAdam, SumOfSquaresEveryTailLength) {
  // The partial sums run 8 wide with a scalar tail: every length 0-40 against a long double sum.
  std::vector<float> x;
  for (int i = 0; i < 40; ++i) x.push_back(std::sin(0.7f * static_cast<float>(i)) * static_cast<float>(i + 1));
  for (std::size_t n = 0; n <= x.size(); ++n) {
    long double ref = 0;
    for (std::size_t i = 0; i < n; ++i) ref += static_cast<long double>(x[i]) * x[i];
    EXPECT_NEAR(sum_squares(x.data(), n), static_cast<double>(ref), 1e-12 * (1.0 + static_cast<double>(ref))) << n;
  }
}

TEST(FlatAdam, VectorLoopEqualsOneByOne) {
  // The vectorised loop over many parameters gives, bit for bit, what one call per parameter gives.
  const std::size_t n = 1037;
  std::vector<float> p(n), g(n), m(n, 0.0f), v(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = std::cos(static_cast<float>(i));
    g[i] = std::sin(1.3f * static_cast<float>(i)) * (i % 7 == 0 ? 100.0f : 0.01f);
  }
  std::vector<float> p1 = p, m1 = m, v1 = v;
  for (int step = 1; step <= 3; ++step) {
    adam_step(p.data(), g.data(), m.data(), v.data(), n, 1e-3, 0.9, 0.999, 1e-5, step);
    for (std::size_t i = 0; i < n; ++i) adam_step(&p1[i], &g[i], &m1[i], &v1[i], 1, 1e-3, 0.9, 0.999, 1e-5, step);
  }
  EXPECT_EQ(p, p1);
  EXPECT_EQ(m, m1);
  EXPECT_EQ(v, v1);
}

}  // namespace
}  // namespace starling::learn
