// The reward each algorithm trains on, the MFPO critic input and the CoPO advantage mix,
// against hand-built neighbourhoods.
#include "learn/ppo_math.hpp"
#include "support/hood.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace starling::learn {
namespace {

using testing_hood::Hood;  // tests/support/hood.hpp

TEST(Rewards, IppoLocalIsTheMeanOfOwnAndNeighbours) {
  const Hood h;
  std::vector<float> out(4, -1.0f);
  local_mean_rewards(h.reward, h.acted, h.offsets, h.rows, out);
  EXPECT_FLOAT_EQ(out[0], 7.0f / 3.0f);  // (1 + 2 + 4) / 3, row 3 skipped
  EXPECT_FLOAT_EQ(out[1], 1.5f);         // (2 + 1) / 2
  EXPECT_FLOAT_EQ(out[2], 4.0f);         // alone: own reward
  EXPECT_FLOAT_EQ(out[3], 0.0f);         // did not act
}

TEST(Rewards, CopoNeighbourhoodRewardExcludesSelfAndIsZeroWhenAlone) {
  const Hood h;
  std::vector<float> out(4, -1.0f);
  neighbour_mean_rewards(h.reward, h.acted, h.offsets, h.rows, out);
  EXPECT_FLOAT_EQ(out[0], 3.0f);  // (2 + 4) / 2
  EXPECT_FLOAT_EQ(out[1], 1.0f);
  EXPECT_FLOAT_EQ(out[2], 0.0f);
  EXPECT_FLOAT_EQ(out[3], 0.0f);
}

TEST(Rewards, CopoGlobalRewardIsTheMeanOverRowsThatActed) {
  const Hood h;
  EXPECT_FLOAT_EQ(global_mean_reward(h.reward, h.acted), 7.0f / 3.0f);
  const std::vector<std::uint8_t> none(4, 0);
  EXPECT_FLOAT_EQ(global_mean_reward(h.reward, none), 0.0f);
}

TEST(Rewards, MfpoCriticInputIsOwnObsMeanNeighbourObsAndMeanNeighbourAction) {
  const Hood h;
  const std::vector<float> obs{1, 2, 3, 4, 5, 6, 7, 8};  // obs_dim 2
  const std::vector<float> act{0.1f, 0.2f, 0.3f, 0.4f, -0.5f, 0.6f, 9.0f, 9.0f};
  ASSERT_EQ(mfpo_critic_dim(2), 6);
  std::vector<float> out(4 * 6, -1.0f);
  mfpo_critic_input(obs, 2, act, h.acted, h.offsets, h.rows, out);
  const std::vector<float> expected{
      1, 2, 4, 5, -0.1f, 0.5f,   // row 0: neighbours 1 and 2 (row 3 did not act)
      3, 4, 1, 2, 0.1f, 0.2f,    // row 1: neighbour 0
      5, 6, 0, 0, 0, 0,          // row 2: no neighbour -> zeros
      0, 0, 0, 0, 0, 0};         // row 3: did not act
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(out[k], expected[k], 1e-6) << "k=" << k;
}

TEST(Rewards, CopoAdvantageMixAtZeroFortyFiveAndNinetyDegrees) {
  const std::vector<float> own{1.0f, 1.0f, 1.0f, 2.0f};
  const std::vector<float> nb{-3.0f, -3.0f, -3.0f, 5.0f};
  const std::vector<float> lcf{0.0f, 1.0f, 0.5f, -1.0f};  // phi = 0, 90, 45, -90 degrees
  std::vector<float> out(4);
  copo_mix(own, nb, lcf, out);
  EXPECT_NEAR(out[0], 1.0f, 1e-6);   // phi = 0: own advantage only
  EXPECT_NEAR(out[1], -3.0f, 1e-6);  // phi = 90: neighbourhood advantage only
  EXPECT_NEAR(out[2], (1.0 - 3.0) * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(out[3], -5.0f, 1e-6);  // phi = -90: minus the neighbours' advantage
}

TEST(Rewards, ExplainedVariance) {
  const std::vector<float> target{1, 2, 3, 4};
  EXPECT_NEAR(explained_variance(target, target), 1.0, 1e-12);
  const std::vector<float> mean(4, 2.5f);
  EXPECT_NEAR(explained_variance(mean, target), 0.0, 1e-12);
  const std::vector<float> half{0.5f, 1.0f, 1.5f, 2.0f};  // residual = target / 2: 1 - 1/4
  EXPECT_NEAR(explained_variance(half, target), 0.75, 1e-6);
  const std::vector<float> flat(4, 1.0f);
  EXPECT_EQ(explained_variance(target, flat), 0.0);
}

TEST(Normaliser, ParallelUpdateMatchesTheWholeSampleAndClips) {
  RunningNorm norm(2, 10.0);
  const std::vector<float> a{1, 10, 2, 20, 3, 30};         // 3 rows
  const std::vector<float> b{4, 40, 100, 100, 5, 50};      // row 1 masked out
  const std::vector<std::uint8_t> mask{1, 0, 1};
  norm.update(a, 3);
  norm.update(b, 3, mask);
  // Whole sample: x0 = {1,2,3,4,5}, x1 = {10,...,50}: mean 3 / 30, population var 2 / 200.
  EXPECT_DOUBLE_EQ(norm.count(), 5.0);
  EXPECT_NEAR(norm.mean()[0], 3.0, 1e-12);
  EXPECT_NEAR(norm.mean()[1], 30.0, 1e-12);
  EXPECT_NEAR(norm.var()[0], 2.0, 1e-12);
  EXPECT_NEAR(norm.var()[1], 200.0, 1e-9);
  const std::vector<float> x{5, 30, 1000, -1000};
  std::vector<float> z(4);
  norm.apply(x, 2, z);
  EXPECT_NEAR(z[0], 2.0 / std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(z[1], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(z[2], 10.0f);   // clipped
  EXPECT_FLOAT_EQ(z[3], -10.0f);  // clipped
}

}  // namespace
}  // namespace starling::learn
