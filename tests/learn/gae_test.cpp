// GAE against hand-computed values: one row whose slot holds three agents in turn (a timeout,
// a termination, then the rollout cut), and the same data interleaved with another row.
#include "learn/ppo_math.hpp"
#include "learn/rollout.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace starling::learn {
namespace {

// Row 0 in time order:
//   t0, t1  agent A, truncated (timeout) at t1 with V(final obs) = 2.0
//   t2, t3  agent B, terminated (crash, r = -10) at t3: no bootstrap
//   t4      agent C, still alive at the rollout cut with V(current obs) = 1.5
// gamma 0.99, lambda 0.95 (gamma * lambda = 0.9405):
//   A1 = 2 + 0.99 * 2.0 - 1.0                         =  2.98
//   A0 = (1 + 0.99 * 1.0 - 0.5) + 0.9405 * 2.98       =  1.49 + 2.80269 = 4.29269
//   A3 = -10 - 0.4                                    = -10.4
//   A2 = (0.5 + 0.99 * 0.4 - 0.2) + 0.9405 * -10.4    =  0.696 - 9.7812 = -9.0852
//   A4 = 1 + 0.99 * 1.5 - 0.3                         =  2.185
const std::vector<float> kRewards{1.0f, 2.0f, 0.5f, -10.0f, 1.0f};
const std::vector<float> kValues{0.5f, 1.0f, 0.2f, 0.4f, 0.3f};
const std::vector<float> kExpected{4.29269f, 2.98f, -9.0852f, -10.4f, 2.185f};

TEST(Gae, HandComputedSequenceWithTimeoutTerminationAndCut) {
  const std::vector<std::uint8_t> terminated{0, 0, 0, 1, 0};
  const std::vector<std::uint8_t> truncated{0, 1, 0, 0, 0};
  // Bootstrap values are read only where a trajectory is truncated or cut; the others are junk.
  const std::vector<float> bootstrap{99.0f, 2.0f, 99.0f, 99.0f, 1.5f};
  const std::vector<float> adv = gae_sequence(kRewards, kValues, terminated, truncated, bootstrap, 0.99, 0.95);
  ASSERT_EQ(adv.size(), kExpected.size());
  for (std::size_t t = 0; t < adv.size(); ++t) EXPECT_NEAR(adv[t], kExpected[t], 1e-4) << "t=" << t;
}

TEST(Gae, LambdaZeroIsOneStepTdAndLambdaOneIsMonteCarlo) {
  const std::vector<float> r{1.0f, 1.0f, 1.0f};
  const std::vector<float> v{0.0f, 0.0f, 0.0f};
  const std::vector<std::uint8_t> term{0, 0, 1}, trunc{0, 0, 0};
  const std::vector<float> boot{0.0f, 0.0f, 0.0f};
  const auto td = gae_sequence(r, v, term, trunc, boot, 0.5, 0.0);
  EXPECT_FLOAT_EQ(td[0], 1.0f);
  const auto mc = gae_sequence(r, v, term, trunc, boot, 0.5, 1.0);
  EXPECT_FLOAT_EQ(mc[0], 1.75f);  // 1 + 0.5 + 0.25
  EXPECT_FLOAT_EQ(mc[1], 1.5f);
  EXPECT_FLOAT_EQ(mc[2], 1.0f);
}

// The rollout store links each agent's transitions even when rows interleave, and gives the
// same advantages as the hand computation; returns are A + V.
TEST(Gae, RolloutLinksInterleavedRowsPerAgent) {
  Rollout ro(/*policy_dim=*/1, /*critic_dim=*/1, /*heads=*/1);
  const std::array<float, 2> a{0.0f, 0.0f};
  const std::vector<std::int64_t> agent_of_t{0, 0, 1, 1, 2};
  std::vector<int> index_of_t;
  for (int t = 0; t < 5; ++t) {
    const float obs = static_cast<float>(t);
    const float v = kValues[static_cast<std::size_t>(t)];
    const float r = kRewards[static_cast<std::size_t>(t)];
    index_of_t.push_back(static_cast<int>(ro.size()));
    ro.add(0, agent_of_t[static_cast<std::size_t>(t)], {&obs, 1}, {&obs, 1}, a, 0.0f, {&v, 1}, {&r, 1});
    // A second row with a constant-reward agent living through the whole rollout.
    const float v7 = 7.0f, r7 = 0.0f;
    ro.add(3, 100, {&obs, 1}, {&obs, 1}, a, 0.0f, {&v7, 1}, {&r7, 1});
    const float two = 2.0f;
    if (t == 1) ro.end(0, /*terminated=*/false, {&two, 1});
    if (t == 3) ro.end(0, /*terminated=*/true, {});
  }
  EXPECT_EQ(ro.open_rows(), (std::vector<int>{0, 3}));
  const float cut_c = 1.5f, cut_other = 7.0f;
  ro.end(0, false, {&cut_c, 1});
  ro.end(3, false, {&cut_other, 1});
  const std::vector<double> gammas{0.99};
  ro.finish(gammas, 0.95);
  for (int t = 0; t < 5; ++t) {
    const auto i = static_cast<std::size_t>(index_of_t[static_cast<std::size_t>(t)]);
    EXPECT_NEAR(ro.advantages(0)[i], kExpected[static_cast<std::size_t>(t)], 1e-4) << "t=" << t;
    EXPECT_NEAR(ro.returns(0)[i], kExpected[static_cast<std::size_t>(t)] + kValues[static_cast<std::size_t>(t)], 1e-4);
    // row 3: r = 0, V = 7 everywhere, bootstrap 7 at the cut: delta = 0.99 * 7 - 7 = -0.07 per step.
    EXPECT_LT(ro.advantages(0)[i + 1], 0.0f);
  }
  EXPECT_NEAR(ro.advantages(0)[9], -0.07f, 1e-5);
}

// The same rollout with its values left pending: set_values puts each value and bootstrap where
// the given-values rollout had it (checked through the hand-computed advantages above), in the
// order the transitions and the pending ends came.
TEST(Gae, PendingValuesSetLaterGiveTheSameAdvantages) {
  Rollout ro(/*policy_dim=*/1, /*critic_dim=*/2, /*heads=*/1);
  const std::array<float, 2> a{0.0f, 0.0f};
  const std::vector<std::int64_t> agent_of_t{0, 0, 1, 1, 2};
  std::vector<float> values, boots;  // what the learner would compute, in the rollout's order
  std::vector<float> boot_inputs;    // the critic inputs it would compute them from
  for (int t = 0; t < 5; ++t) {
    const float obs = static_cast<float>(t);
    const float cobs[2] = {obs, 10.0f};
    const float r = kRewards[static_cast<std::size_t>(t)];
    ro.add(0, agent_of_t[static_cast<std::size_t>(t)], {&obs, 1}, cobs, a, 0.0f, {}, {&r, 1});
    values.push_back(kValues[static_cast<std::size_t>(t)]);
    const float r7 = 0.0f, cobs7[2] = {obs, 70.0f};
    ro.add(3, 100, {&obs, 1}, cobs7, a, 0.0f, {}, {&r7, 1});
    values.push_back(7.0f);
    if (t == 1) {
      const float next[2] = {2.0f, 20.0f};
      ro.end_pending(0, next);
      boots.push_back(2.0f);
      boot_inputs.insert(boot_inputs.end(), next, next + 2);
    }
    if (t == 3) ro.end(0, /*terminated=*/true, {});
  }
  const float cut0[2] = {1.5f, 15.0f}, cut3[2] = {7.0f, 77.0f};
  ro.end_pending(0, cut0);
  ro.end_pending(3, cut3);
  boots.insert(boots.end(), {1.5f, 7.0f});
  boot_inputs.insert(boot_inputs.end(), {1.5f, 15.0f, 7.0f, 77.0f});
  const std::vector<double> gammas{0.99};
  EXPECT_TRUE(ro.values_pending());
  EXPECT_THROW(ro.finish(gammas, 0.95), std::runtime_error);  // nothing to compute advantages from yet
  ASSERT_EQ(ro.bootstrap_count(), 3u);
  EXPECT_EQ(std::vector<float>(ro.bootstrap_critic_obs().begin(), ro.bootstrap_critic_obs().end()), boot_inputs);
  EXPECT_THROW(ro.set_values(values, std::vector<float>(2)), std::runtime_error);  // one bootstrap short
  ro.set_values(values, boots);
  EXPECT_FALSE(ro.values_pending());
  ro.finish(gammas, 0.95);
  for (int t = 0; t < 5; ++t) {
    const auto i = static_cast<std::size_t>(2 * t);
    EXPECT_NEAR(ro.advantages(0)[i], kExpected[static_cast<std::size_t>(t)], 1e-4) << "t=" << t;
    EXPECT_NEAR(ro.returns(0)[i], kExpected[static_cast<std::size_t>(t)] + kValues[static_cast<std::size_t>(t)], 1e-4);
  }
  EXPECT_NEAR(ro.advantages(0)[9], -0.07f, 1e-5);
}

TEST(Gae, RolloutRefusesMixingGivenAndPendingValues) {
  Rollout ro(1, 1, 1);
  const float x = 0.0f;
  const std::array<float, 2> a{0.0f, 0.0f};
  ro.add(0, 1, {&x, 1}, {&x, 1}, a, 0.0f, {}, {&x, 1});
  EXPECT_THROW(ro.add(1, 2, {&x, 1}, {&x, 1}, a, 0.0f, {&x, 1}, {&x, 1}), std::runtime_error);
  EXPECT_THROW(ro.end(0, /*terminated=*/false, {&x, 1}), std::runtime_error);  // a pending rollout ends with end_pending
  Rollout given(1, 1, 1);
  given.add(0, 1, {&x, 1}, {&x, 1}, a, 0.0f, {&x, 1}, {&x, 1});
  EXPECT_THROW(given.add(1, 2, {&x, 1}, {&x, 1}, a, 0.0f, {}, {&x, 1}), std::runtime_error);
  EXPECT_THROW(given.end_pending(0, {&x, 1}), std::runtime_error);
  EXPECT_THROW(given.set_values(std::vector<float>(1), {}), std::runtime_error);
}

TEST(Gae, RolloutRejectsANewAgentInAnOpenRowAndUnfinishedTrajectories) {
  Rollout ro(1, 1, 1);
  const float x = 0.0f;
  const std::array<float, 2> a{0.0f, 0.0f};
  ro.add(0, 1, {&x, 1}, {&x, 1}, a, 0.0f, {&x, 1}, {&x, 1});
  EXPECT_THROW(ro.add(0, 2, {&x, 1}, {&x, 1}, a, 0.0f, {&x, 1}, {&x, 1}), std::runtime_error);
  const std::vector<double> gammas{0.99};
  EXPECT_THROW(ro.finish(gammas, 0.95), std::runtime_error);
}

}  // namespace
}  // namespace starling::learn
