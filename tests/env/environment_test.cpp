// Environment semantics on the committed intersection, expected values from hand geometry: the
// entry lane in_w_0 runs along y = -5.25 from x = -77 (eastbound, 3.5 m wide, road edge y = -7),
// in_w_1 along y = -1.75. Slot k of a lane is 4 + 8k m from its start.
#include "drivers/drivers.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

namespace starling {
namespace {

using testing::TestWorld;
using testing::slot_of;

TEST(Environment, SlotsLieOnTheLaneAtTheirDistances) {
  TestWorld w("intersection");
  const SpawnSlot& s0 = w.scenario->slots()[slot_of(*w.scenario, "in_w_0", 0)];
  const SpawnSlot& s3 = w.scenario->slots()[slot_of(*w.scenario, "in_w_0", 3)];
  EXPECT_NEAR(s0.centre_m.x(), -77.0 + 4.0, 1e-6);
  EXPECT_NEAR(s0.centre_m.y(), -5.25, 1e-6);
  EXPECT_NEAR(s3.centre_m.x(), -77.0 + 28.0, 1e-6);
  EXPECT_NEAR(s0.heading_rad, 0.0, 1e-9);
  EXPECT_EQ(w.scenario->slot_count(), 48);
  EXPECT_EQ(w.env->obs_dim(), 91);
}

TEST(Environment, LidarRangesEqualAnalyticDistancesToPlacedBoxes) {
  TestWorld w("intersection");
  const Scenario& s = *w.scenario;
  const std::pair<int, int> placements[] = {
      {slot_of(s, "in_w_0", 0), 0},  // row 0: ego at x = -73
      {slot_of(s, "in_w_0", 3), 0},  // row 1: 24 m ahead in the same lane
      {slot_of(s, "in_w_1", 0), 0},  // row 2: beside the ego, one lane to its left
  };
  StepBatch batch;
  w.env->reset_with(0, placements, batch);
  std::vector<Action> idle(static_cast<std::size_t>(w.env->capacity()));
  w.env->step(idle, batch);  // cars at rest stay put
  const float* lidar0 = batch.obs_row(0) + ObservationLayout::kLidarOffset;
  const float* lidar1 = batch.obs_row(1) + ObservationLayout::kLidarOffset;
  const double half_len = 4.51 / 2, half_wid = 1.852 / 2;
  // Straight ahead: centre-to-centre 24 m minus the other car's half length.
  EXPECT_NEAR(lidar0[0], (24.0 - half_len) / 40.0, 1e-5);
  // The car ahead sees the ego straight behind (ray 36 = 180 degrees).
  EXPECT_NEAR(lidar1[36], (24.0 - half_len) / 40.0, 1e-5);
  // To the left (ray 18 = 90 degrees): 3.5 m between lane centres minus half a width; rays at 85 and
  // 95 degrees meet the same side face at 2.574 / sin(85 deg).
  const double side = 3.5 - half_wid;
  EXPECT_NEAR(lidar0[18], side / 40.0, 1e-5);
  EXPECT_NEAR(lidar0[17], side / std::sin(85.0 * kPi / 180) / 40.0, 1e-5);
  EXPECT_NEAR(lidar0[19], side / std::sin(95.0 * kPi / 180) / 40.0, 1e-5);
  // At 45 degrees the ray would meet the side face at x = 2.574 m ahead, beyond the 2.255 m half
  // length: it misses, as does everything to the right and behind.
  EXPECT_EQ(lidar0[9], 1.0f);
  EXPECT_EQ(lidar0[54], 1.0f);
  EXPECT_EQ(lidar0[36], 1.0f);
  // Every value of every observation is in [0, 1].
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < batch.obs_dim; ++k) {
      EXPECT_GE(batch.obs_row(r)[k], 0.0f);
      EXPECT_LE(batch.obs_row(r)[k], 1.0f);
    }
  }
  // Neighbourhood at 10 m: rows 0 and 2 (3.5 m apart), not row 1 (24 m).
  std::vector<int> n0(batch.neighbour_rows.begin() + batch.neighbour_offsets[0],
                      batch.neighbour_rows.begin() + batch.neighbour_offsets[1]);
  EXPECT_EQ(n0, std::vector<int>({2}));
}

TEST(Environment, TwoCarsDrivenIntoEachOtherCrash) {
  TestWorld w("intersection");
  const Scenario& s = *w.scenario;
  const std::pair<int, int> placements[] = {{slot_of(s, "in_w_0", 0), 0}, {slot_of(s, "in_w_0", 1), 0}};
  StepBatch batch;
  w.env->reset_with(0, placements, batch);
  // Row 0 at full throttle into row 1 standing 8 m ahead: they touch once it has covered the gap.
  const VehicleDef def;
  const double gap = 8.0 - def.length_m;
  VehicleState probe;
  int expected_step = 0;
  while (probe.rear_m.x() <= gap) {
    probe = step_vehicle(probe, Action{0.0, 1.0}, def);
    ++expected_step;
  }
  std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));
  actions[0] = Action{0.0, 1.0};
  for (int k = 1; k <= expected_step; ++k) {
    w.env->step(actions, batch);
    if (k < expected_step) {
      ASSERT_EQ(batch.outcome[0], -1) << "crashed early at step " << k;
    }
  }
  EXPECT_EQ(batch.outcome[0], static_cast<int>(EpisodeOutcome::Crash));
  EXPECT_EQ(batch.outcome[1], static_cast<int>(EpisodeOutcome::Crash));
  EXPECT_EQ(batch.reward[0], -10.0f);
  EXPECT_EQ(batch.reward[1], -10.0f);
  EXPECT_TRUE(batch.terminated[0] && batch.terminated[1]);
  ASSERT_EQ(w.env->finished().size(), 2u);
  // Both stay as wrecks.
  EXPECT_EQ(w.env->wreck_count(), 2);
}

TEST(Environment, CarSteeredOffTheRoadIsOut) {
  TestWorld w("intersection");
  const Scenario& s = *w.scenario;
  const std::pair<int, int> placements[] = {{slot_of(s, "in_w_0", 2), 0}};
  StepBatch batch;
  w.env->reset_with(0, placements, batch);
  std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));
  actions[0] = Action{-1.0, 0.5};  // hard right towards the road edge at y = -7
  const VehicleDef def;
  double previous_min_y = 0;
  for (int k = 1; k <= 100; ++k) {
    const double min_y_before = previous_min_y;
    const AgentInfo a = w.env->agent(0);
    VehicleState next = step_vehicle(a.state, actions[0], def);
    double min_y = 1e9;
    for (const Vec2& c : vehicle_box(next, def).corners()) min_y = std::min(min_y, c.y());
    previous_min_y = min_y;
    w.env->step(actions, batch);
    if (batch.outcome[0] >= 0) {
      EXPECT_EQ(batch.outcome[0], static_cast<int>(EpisodeOutcome::Out));
      EXPECT_LT(min_y, -7.0) << "a corner must be past the road edge";
      EXPECT_GE(min_y_before, -7.0) << "the step before, every corner was on the road";
      EXPECT_EQ(batch.reward[0], -10.0f);
      return;
    }
    ASSERT_GE(min_y, -7.0 - 1e-9) << "a corner left the road at step " << k << " but the car is not out";
  }
  FAIL() << "the car never left the road";
}

TEST(Environment, RespawningKeepsThePopulationUntilTheHorizon) {
  EnvDef def;
  def.horizon_steps = 300;
  TestWorld w("roundabout", def);
  Environment& env = *w.env;
  LaneKeeperDriver driver;
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  env.reset(0, batch);
  const auto live = [&] {
    int n = 0;
    for (int r = 0; r < batch.capacity; ++r) n += batch.alive[r];
    return n;
  };
  EXPECT_EQ(live(), 40);
  std::set<std::int64_t> ids;
  int ended = 0, full_steps = 0, before_horizon = 0, previous = 40;
  while (!env.episode_done()) {
    driver.act(env, batch, actions);
    env.step(actions, batch);
    ended += static_cast<int>(env.finished().size());
    for (int r = 0; r < batch.capacity; ++r) {
      if (batch.alive[r]) ids.insert(batch.agent_id[r]);
    }
    const int n = live();
    ASSERT_LE(n + env.wreck_count(), 40) << "active + dying cars never exceed the agent count";
    if (env.step_count() < 300) {
      ++before_horizon;
      full_steps += n + env.wreck_count() >= 39;
    } else {
      ASSERT_LE(n, previous) << "no agent may spawn after the horizon";
    }
    previous = n;
  }
  // Respawning adds one car per step whenever active + dying cars are fewer than 40 and a respawn
  // slot is free, so the population stays within one car of full on most steps; after the horizon
  // the episode runs until the last agent is done.
  EXPECT_GE(full_steps, before_horizon * 3 / 4);
  EXPECT_GT(static_cast<int>(ids.size()), 40) << "agents respawned";
  EXPECT_EQ(ended, static_cast<int>(ids.size())) << "every agent-episode ended with exactly one outcome";
  EXPECT_EQ(live(), 0);
}

TEST(Environment, SameSeedSameEpisodeDifferentSeedDifferent) {
  const auto run = [](std::uint64_t seed) {
    EnvDef def;
    def.seed = seed;
    def.horizon_steps = 150;
    TestWorld w("intersection", def);
    RandomDriver driver(seed);
    StepBatch batch;
    std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));
    w.env->reset(0, batch);
    std::uint64_t h = 1469598103934665603ULL;
    const auto mix = [&](double v) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ULL;
    };
    while (!w.env->episode_done()) {
      driver.act(*w.env, batch, actions);
      w.env->step(actions, batch);
      for (const auto& rec : w.env->finished()) {
        mix(static_cast<double>(rec.agent_id));
        mix(static_cast<double>(rec.outcome));
        mix(rec.episode_return);
        mix(rec.distance_m);
      }
    }
    return h;
  };
  const auto a = run(3);
  EXPECT_EQ(a, run(3));
  EXPECT_NE(a, run(4));
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

TEST(Environment, BackgroundTrafficIsOffByDefaultAndSeenAsObstaclesWhenOn) {
  const auto obstacles_after = [](double vph) {
    EnvDef def;
    def.background_vph = vph;
    def.seed = 2;
    testing::TestWorld w("roundabout", def);
    const std::pair<int, int> placements[] = {{0, 0}};
    StepBatch batch;
    w.env->reset_with(0, placements, batch);
    std::vector<Action> idle(static_cast<std::size_t>(w.env->capacity()));
    std::vector<Box> boxes;
    std::size_t most = 0;
    for (int k = 0; k < 150 && !w.env->episode_done(); ++k) {
      w.env->step(idle, batch);
      if (!batch.alive[0]) break;
      w.env->obstacles_except(0, boxes);
      most = std::max(most, boxes.size());
    }
    return most;
  };
  EXPECT_EQ(obstacles_after(0.0), 0u);  // a lone agent, nothing else on the road
  // 1800 vehicles/hour on each of 8 spawn lanes = one every 2 s per lane on average.
  EXPECT_GT(obstacles_after(1800.0), 5u);
}

}  // namespace
}  // namespace starling
