// The learner's flat optimiser arithmetic (learn/flat_adam.hpp): the Adam step against the
// formula by hand and against torch::optim::Adam itself, and the clipping helpers.
#include "learn/flat_adam.hpp"
#include "learn/probe.hpp"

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

}  // namespace
}  // namespace starling::learn
