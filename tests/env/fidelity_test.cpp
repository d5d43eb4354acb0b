// The rules that keep the reward honest (docs/observation.md), each against an expectation
// computed independently of the environment: from the committed intersection's plain-XML geometry
// (leg in_w runs eastbound along y = -5.25 / -1.75 from x = -77 to the junction, out_w westbound
// along y = +5.25 / +1.75; the centre line is y = 0), from the vehicle model stepped by hand, or from
// the records' own columns.
#include "drivers/drivers.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace starling {
namespace {

using testing::TestWorld;
using testing::slot_of;

// Index of the route from `lane` (a spawn lane) to `exit`.
int route_to(const Scenario& s, const std::string& lane, const std::string& exit) {
  const int li = s.lane_index(lane);
  for (std::size_t k = 0; k < s.spawn_lanes().size(); ++k) {
    if (s.spawn_lanes()[k] != li) continue;
    const auto& routes = s.routes_from(static_cast<int>(k));
    for (std::size_t r = 0; r < routes.size(); ++r) {
      if (routes[r].exit_edge == exit) return static_cast<int>(r);
    }
  }
  ADD_FAILURE() << "no route " << lane << " -> " << exit;
  return -1;
}

double max_corner_y(const VehicleState& s, const VehicleDef& v) {
  double y = -1e9;
  for (const Vec2& c : vehicle_box(s, v).corners()) y = std::max(y, c.y());
  return y;
}

TEST(CentreLine, OppositeEdgesAreTheOtherHalfOfEachLeg) {
  TestWorld w("intersection");
  const Scenario& s = *w.scenario;
  for (const char* leg : {"n", "e", "s", "w"}) {
    for (int lane = 0; lane < 2; ++lane) {
      const std::string in = std::string("in_") + leg + "_" + std::to_string(lane);
      std::set<std::string> got;
      for (int l : s.opposite_lanes(s.lane_index(in))) got.insert(s.lanes()[static_cast<std::size_t>(l)].id);
      EXPECT_EQ(got, (std::set<std::string>{std::string("out_") + leg + "_0", std::string("out_") + leg + "_1"})) << in;
    }
  }
  // Junction-internal lanes have no centre line.
  for (std::size_t l = 0; l < s.lanes().size(); ++l) {
    if (s.lanes()[l].internal) {
      EXPECT_TRUE(s.opposite_lanes(static_cast<int>(l)).empty()) << s.lanes()[l].id;
    }
  }
}

// A car drifting left from in_w_1 is out at the first step a footprint corner crosses y = 0 (the
// oncoming out_w lanes), not before; the drivable area alone would let it drive on.
TEST(CentreLine, SwervingIntoTheOncomingLanesIsOut) {
  TestWorld w("intersection");
  const Scenario& s = *w.scenario;
  const std::pair<int, int> placements[] = {{slot_of(s, "in_w_1", 2), route_to(s, "in_w_1", "out_e")}};
  StepBatch batch;
  w.env->reset_with(0, placements, batch);
  std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));
  actions[0] = Action{0.05, 0.3};
  const VehicleDef v;
  for (int k = 1; k <= 200; ++k) {
    const VehicleState next = step_vehicle(w.env->agent(0).state, actions[0], v);
    ASSERT_LT(vehicle_centre(next, v).x(), -20.0) << "the car reached the junction before crossing the centre line";
    const double y = max_corner_y(next, v);
    w.env->step(actions, batch);
    if (y > 1e-6) {
      EXPECT_EQ(batch.outcome[0], static_cast<int>(EpisodeOutcome::Out)) << "a corner is " << y << " m across at step " << k;
      EXPECT_EQ(batch.reward[0], -10.0f);
      return;
    }
    ASSERT_EQ(batch.outcome[0], -1) << "ended at step " << k << " with every corner on its own side (max y " << y << ")";
  }
  FAIL() << "the car never reached the centre line";
}

// With the centre-line rule off, the same drift takes the car onto the U-turn's exit leg (out_w)
// while it is still on the approach: its tracked position stays on the approach (the exit leg is
// 60+ m further along the route), and no step credits more progress than the car drove.
TEST(Progress, AUTurnerOnTheApproachIsNeverCreditedTheExitLeg) {
  EnvDef def;
  def.centre_line_boundary = false;
  TestWorld w("intersection", def);
  const Scenario& s = *w.scenario;
  const int uturn = route_to(s, "in_w_1", "out_w");
  const std::pair<int, int> placements[] = {{slot_of(s, "in_w_1", 1), uturn}};
  StepBatch batch;
  w.env->reset_with(0, placements, batch);
  const AgentInfo start = w.env->agent(0);
  const double route_length = start.route->length_m();
  ASSERT_GT(route_length, 120.0);
  std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));
  const VehicleDef v;
  double driven = 0;
  bool crossed = false;
  for (int k = 1; k <= 300; ++k) {
    const AgentInfo before = w.env->agent(0);
    // Steer over to out_w_1 (y = +1.75) and on along it: a proportional lane change.
    const double y_error = 1.75 - vehicle_centre(before.state, v).y();
    actions[0] = Action{std::clamp(0.15 * y_error - 1.0 * before.state.heading_rad, -0.3, 0.3), 0.15};
    w.env->step(actions, batch);
    ASSERT_EQ(batch.outcome[0], -1) << "step " << k;
    const AgentInfo after = w.env->agent(0);
    const Vec2 c0 = vehicle_centre(before.state, v), c1 = vehicle_centre(after.state, v);
    const double d = (c1 - c0).norm();
    driven += d;
    const double progress = batch.reward[0] - 0.1 * after.state.speed_mps / v.max_speed_mps;
    EXPECT_LE(progress, d + 1e-6) << "step " << k;
    // Along the approach, route position = x - (-77) plus the spawn offset: never the exit leg's.
    EXPECT_LE(after.projection.s_m, start.projection.s_m + driven + 1e-6) << "step " << k;
    EXPECT_LT(after.projection.s_m, 61.0) << "snapped to the exit leg at x = " << c1.x();
    crossed = crossed || c1.y() > 1.0;
    if (c1.x() > -25.0) break;
  }
  EXPECT_TRUE(crossed) << "the car never reached the oncoming lanes";
}

// A car standing in an oncoming lane beside the route's end is not a success (the drivable area
// and the distance along the route would both allow it); the same spot in the exit lane is.
TEST(Success, OnlyInsideTheExitEdgesOwnLanes) {
  const auto outcome_at = [](double y, bool centre_line) {
    EnvDef def;
    def.centre_line_boundary = centre_line;
    TestWorld w("intersection", def);
    const Scenario& s = *w.scenario;
    const std::pair<int, int> placements[] = {{slot_of(s, "in_s_1", 0), route_to(s, "in_s_1", "out_w")}};
    StepBatch batch;
    w.env->reset_with(0, placements, batch);
    VehicleState st;
    st.heading_rad = kPi;  // westbound, 3 m before the route's end at x = -77
    st.rear_m = rear_from_centre(Vec2(-74.0, y), kPi, VehicleDef{});
    w.env->teleport_agent(0, st);
    EXPECT_GT(w.env->agent(0).projection.s_m, w.env->agent(0).route->length_m() - 5.0);
    std::vector<Action> idle(static_cast<std::size_t>(w.env->capacity()));
    for (int k = 0; k < 20; ++k) {
      w.env->step(idle, batch);
      if (batch.outcome[0] >= 0) return static_cast<int>(batch.outcome[0]);
    }
    return -1;
  };
  EXPECT_EQ(outcome_at(1.75, true), static_cast<int>(EpisodeOutcome::Success));   // out_w_1
  EXPECT_EQ(outcome_at(5.25, true), static_cast<int>(EpisodeOutcome::Success));   // out_w_0
  EXPECT_EQ(outcome_at(-1.75, false), -1);  // in_w_1, oncoming: stands there, never a success
  EXPECT_EQ(outcome_at(-1.75, true), static_cast<int>(EpisodeOutcome::Out));  // and across the centre line
}

// MetaDrive's population rule: after every step, active + dying cars never exceed the agent count,
// at most one car spawned, and only when active + dying were below the count without it.
TEST(Population, AtMostOneSpawnPerStepAndActivePlusDyingCapped) {
  EnvDef def;
  def.seed = 5;
  def.horizon_steps = 400;
  TestWorld w("intersection", def);
  Environment& env = *w.env;
  RandomDriver driver(5);
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  env.reset(0, batch);
  const int n = env.agents();
  int spawns = 0, wreck_steps = 0;
  while (!env.episode_done()) {
    driver.act(env, batch, actions);
    env.step(actions, batch);
    int spawned = 0, alive = 0;
    for (int r = 0; r < batch.capacity; ++r) {
      spawned += batch.spawned[r];
      alive += batch.alive[r];
    }
    ASSERT_EQ(alive, env.active_count());
    ASSERT_LE(spawned, 1) << "step " << env.step_count();
    ASSERT_LE(alive + env.wreck_count(), n) << "step " << env.step_count();
    if (spawned) {
      ASSERT_LT(alive - 1 + env.wreck_count(), n) << "spawned into a full population";
    }
    if (env.step_count() >= 400) {
      ASSERT_EQ(spawned, 0);
    }
    spawns += spawned;
    wreck_steps += env.wreck_count() > 0;
  }
  // (7 with MetaDrive's brake: random drivers brake three times harder than with the first
  // model's, so fewer of them crash and leave within the 400 steps.)
  EXPECT_GT(spawns, 5) << "random drivers crash and leave: cars must respawn";
  EXPECT_GT(wreck_steps, 50) << "wrecks must be part of the count";
}

// The property over many random steps: in every scenario, for random and lane-keeper fleets, no step
// credits more progress than the car drove, every agent-episode satisfies route_progress_m -
// spawn_s_m <= distance_m + 1e-3, and a success has driven (at least 80% of) its route's remaining
// length (the tracked projection may run ahead of the credited one on curves only).
void check_fleet(const std::string& scenario, const std::string& driver_name, int steps) {
  EnvDef def;
  def.seed = 11;
  def.horizon_steps = steps;
  TestWorld w(scenario, def);
  Environment& env = *w.env;
  const Scenario& s = *w.scenario;
  auto driver = make_driver(driver_name, 11);
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  env.reset(0, batch);
  const VehicleDef v;
  std::vector<std::int64_t> id(static_cast<std::size_t>(env.capacity()), -1);
  std::vector<Vec2> centre(static_cast<std::size_t>(env.capacity()));
  const auto remember = [&] {
    for (int r = 0; r < batch.capacity; ++r) {
      if (!batch.alive[r]) continue;
      id[static_cast<std::size_t>(r)] = batch.agent_id[r];
      centre[static_cast<std::size_t>(r)] = vehicle_centre(env.agent(r).state, v);
    }
  };
  remember();
  int checked_steps = 0, records = 0, successes = 0;
  for (int k = 0; k < steps * 2 && !env.episode_done(); ++k) {
    driver->act(env, batch, actions);
    env.step(actions, batch);
    for (int r = 0; r < batch.capacity; ++r) {
      if (!batch.alive[r] || batch.spawned[r] || batch.outcome[r] >= 0) continue;
      const AgentInfo a = env.agent(r);
      ASSERT_EQ(a.agent_id, id[static_cast<std::size_t>(r)]);
      const double d = (vehicle_centre(a.state, v) - centre[static_cast<std::size_t>(r)]).norm();
      const double progress = batch.reward[r] - 0.1 * a.state.speed_mps / v.max_speed_mps;
      ASSERT_LE(progress, d + 1e-4) << scenario << " " << driver_name << " step " << env.step_count() << " row " << r;
      ++checked_steps;
    }
    for (const AgentEpisodeRecord& rec : env.finished()) {
      ++records;
      ASSERT_LE(rec.route_progress_m - rec.spawn_s_m, rec.distance_m + 1e-3) << "agent " << rec.agent_id;
      if (rec.outcome != EpisodeOutcome::Success) continue;
      ++successes;
      const int spawn_lane = s.lane_index(rec.spawn_lane);
      double length = -1;
      for (std::size_t k2 = 0; k2 < s.spawn_lanes().size(); ++k2) {
        if (s.spawn_lanes()[k2] != spawn_lane) continue;
        for (const RouteLine& route : s.routes_from(static_cast<int>(k2))) {
          if (route.exit_edge == rec.exit_edge) length = route.length_m();
        }
      }
      ASSERT_GT(length, 0);
      EXPECT_GE(rec.distance_m, 0.8 * (length - def.success_tolerance_m - rec.spawn_s_m)) << "agent " << rec.agent_id;
      EXPECT_EQ(rec.end_place.rfind(rec.exit_edge + "_", 0), 0u) << "a success ends in its exit edge, not " << rec.end_place;
    }
    remember();
  }
  EXPECT_GT(checked_steps, steps * 5);
  EXPECT_GT(records, 10);
  if (driver_name == "lane-keeper") {
    EXPECT_GT(successes, 3);
  }
}

TEST(ProgressInvariant, RandomFleetIntersection) { check_fleet("intersection", "random", 1500); }
TEST(ProgressInvariant, LaneKeeperFleetIntersection) { check_fleet("intersection", "lane-keeper", 1500); }
TEST(ProgressInvariant, RandomFleetRoundabout) { check_fleet("roundabout", "random", 1500); }
TEST(ProgressInvariant, LaneKeeperFleetRoundabout) { check_fleet("roundabout", "lane-keeper", 1500); }
TEST(ProgressInvariant, RandomFleetBottleneck) { check_fleet("bottleneck", "random", 1500); }
TEST(ProgressInvariant, LaneKeeperFleetBottleneck) { check_fleet("bottleneck", "lane-keeper", 1500); }

}  // namespace
}  // namespace starling
