// CoPO's survivor rule against hand-computed values on the real environment: two cars drive on
// side by side while two others, 8 m ahead (within the 10 m radius of both), crash into each other.
// The crashers keep their own -10 unmixed and are in nobody's neighbourhood; the global reward is
// the mean over all four (CoPO's CCEnv: sum(r.values()) / len(r)).
#include "learn/ppo_math.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace starling::learn {
namespace {

using starling::testing::slot_of;

TEST(SurvivorRule, CrashersKeepTheirOwnPenaltyAndAreNobodysNeighbour) {
  EnvDef def;
  def.vehicle.coast_decel_mps2 = 0.0;  // a1 = 0 holds the speed (the rewards by hand below assume it)
  starling::testing::TestWorld w("intersection", def);
  const Scenario& s = *w.scenario;
  // Rows 0, 1: in_w_0 / in_w_1 slot 1 (x = -65, y = -5.25 / -1.75). Rows 2, 3: in_w_0 slot 2
  // (x = -57) and a car teleported 2 m ahead of it, overlapping.
  const std::pair<int, int> placements[] = {
      {slot_of(s, "in_w_0", 1), 0}, {slot_of(s, "in_w_1", 1), 0}, {slot_of(s, "in_w_0", 2), 0}, {slot_of(s, "in_w_0", 3), 0}};
  StepBatch batch;
  w.env->reset_with(0, placements, batch);
  const VehicleDef v;
  const auto at = [&](double x, double y, double speed) {
    VehicleState st;
    st.rear_m = rear_from_centre(Vec2(x, y), 0.0, v);
    st.speed_mps = speed;
    return st;
  };
  w.env->teleport_agent(0, at(-65.0, -5.25, 5.0));
  w.env->teleport_agent(1, at(-65.0, -1.75, 8.0));
  w.env->teleport_agent(3, at(-55.0, -5.25, 0.0));
  std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));  // hold speed, straight
  w.env->step(actions, batch);

  // By hand: constant speed straight along the lane, progress = speed * 0.1 s.
  const double r0 = 5.0 * 0.1 + 0.1 * 5.0 / v.max_speed_mps;
  const double r1 = 8.0 * 0.1 + 0.1 * 8.0 / v.max_speed_mps;
  ASSERT_EQ(batch.outcome[2], static_cast<int>(EpisodeOutcome::Crash));
  ASSERT_EQ(batch.outcome[3], static_cast<int>(EpisodeOutcome::Crash));
  ASSERT_EQ(batch.outcome[0], -1);
  ASSERT_EQ(batch.outcome[1], -1);
  EXPECT_NEAR(batch.reward[0], r0, 1e-5);
  EXPECT_NEAR(batch.reward[1], r1, 1e-5);

  // Neighbourhoods: rows 0 and 1 only see each other; the crashers have none.
  const auto list = [&](int r) {
    return std::vector<int>(batch.neighbour_rows.begin() + batch.neighbour_offsets[r],
                            batch.neighbour_rows.begin() + batch.neighbour_offsets[r + 1]);
  };
  EXPECT_EQ(list(0), std::vector<int>({1}));
  EXPECT_EQ(list(1), std::vector<int>({0}));
  EXPECT_TRUE(list(2).empty());
  EXPECT_TRUE(list(3).empty());

  std::vector<std::uint8_t> acted{1, 1, 1, 1};
  acted.resize(static_cast<std::size_t>(batch.capacity), 0);
  std::vector<float> local(static_cast<std::size_t>(batch.capacity)), nb(local.size());
  local_mean_rewards(batch.reward, acted, batch.neighbour_offsets, batch.neighbour_rows, local);
  neighbour_mean_rewards(batch.reward, acted, batch.neighbour_offsets, batch.neighbour_rows, nb);
  // ippo-local: survivors average each other only (without the rule: (r0 + r1 - 20) / 4 for both).
  EXPECT_NEAR(local[0], (r0 + r1) / 2, 1e-5);
  EXPECT_NEAR(local[1], (r0 + r1) / 2, 1e-5);
  EXPECT_FLOAT_EQ(local[2], -10.0f);
  EXPECT_FLOAT_EQ(local[3], -10.0f);
  // CoPO neighbourhood: the other survivor's reward; 0 for the crashers.
  EXPECT_NEAR(nb[0], r1, 1e-5);
  EXPECT_NEAR(nb[1], r0, 1e-5);
  EXPECT_FLOAT_EQ(nb[2], 0.0f);
  EXPECT_FLOAT_EQ(nb[3], 0.0f);
  // CoPO global: over everyone who acted, crashers included.
  EXPECT_NEAR(global_mean_reward(batch.reward, acted), (r0 + r1 - 20.0) / 4, 1e-5);
  // MFPO: the crashers' neighbour part is zero, the survivors' mean is the other survivor's obs.
  const int d = batch.obs_dim;
  std::vector<float> executed(2 * static_cast<std::size_t>(batch.capacity), 0.5f);
  std::vector<float> critic(static_cast<std::size_t>(batch.capacity) * static_cast<std::size_t>(mfpo_critic_dim(d)));
  mfpo_critic_input(batch.obs, d, executed, acted, batch.neighbour_offsets, batch.neighbour_rows, critic);
  const float* c0 = critic.data();
  const float* c2 = critic.data() + 2 * static_cast<std::size_t>(mfpo_critic_dim(d));
  for (int k = 0; k < d; ++k) {
    EXPECT_FLOAT_EQ(c0[d + k], batch.obs_row(1)[k]);
    EXPECT_FLOAT_EQ(c2[d + k], 0.0f);
  }
  EXPECT_FLOAT_EQ(c2[2 * d], 0.0f);
  EXPECT_FLOAT_EQ(c2[2 * d + 1], 0.0f);
}

}  // namespace
}  // namespace starling::learn
