// The lane-keeper's gap acceptance at junctions: of two cars whose straight paths cross in the
// intersection, one waits behind its stop line while the other passes, and both then succeed;
// a lone car is not slowed by the rule.
#include "drivers/drivers.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace starling {
namespace {

struct Placement {
  int slot = -1, route = -1, spawn_lane = -1;
};

// The slot `slot` of spawn lane `lane_id` and its route to `exit_edge`, looked up by name.
Placement place(const Scenario& s, const std::string& lane_id, int slot, const std::string& exit_edge) {
  Placement p;
  for (std::size_t k = 0; k < s.spawn_lanes().size(); ++k) {
    if (s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[k])].id != lane_id) continue;
    p.spawn_lane = static_cast<int>(k);
    for (int i = 0; i < s.slot_count(); ++i) {
      const SpawnSlot& sl = s.slots()[static_cast<std::size_t>(i)];
      if (sl.lane == s.spawn_lanes()[k] && sl.slot == slot) p.slot = i;
    }
    const auto& routes = s.routes_from(static_cast<int>(k));
    for (std::size_t r = 0; r < routes.size(); ++r) {
      if (routes[r].exit_edge == exit_edge) p.route = static_cast<int>(r);
    }
  }
  return p;
}

double polyline_length(const std::vector<Vec2>& line) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) len += (line[i + 1] - line[i]).norm();
  return len;
}

struct TwoCarRun {
  std::vector<AgentEpisodeRecord> ended;
  double min_distance_m = 1e9;      // centre to centre, while both are alive
  double waiter_max_front_m = -1e9; // waiter's front past its stop line while the other is in the junction before the crossing
  double waiter_min_speed_mps = 1e9;  // waiter's lowest speed before it enters the junction, once it has moved
  bool waiter_moved = false;          // it has been faster than 3 m/s
  bool other_was_in_junction = false;
};

// Row 0: in_n_0 -> out_s (southbound straight), row 1: in_w_0 -> out_e (eastbound straight),
// both at slot 5 (16 m before the stop line) and standing: the same distance to the crossing.
TwoCarRun run_crossing(bool yield) {
  EnvDef def;
  testing::TestWorld w("intersection", def);
  const Scenario& s = *w.scenario;
  const Placement a = place(s, "in_n_0", 5, "out_s"), b = place(s, "in_w_0", 5, "out_e");
  EXPECT_GE(a.slot, 0);
  EXPECT_GE(b.route, 0);
  const std::pair<int, int> placements[] = {{a.slot, a.route}, {b.slot, b.route}};
  Environment& env = *w.env;
  StepBatch batch;
  env.reset_with(0, placements, batch);
  LaneKeeperDef lk;
  lk.yield_at_junctions = yield;
  LaneKeeperDriver driver(lk);
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  const double half = 0.5 * env.def().vehicle.length_m;
  // Independent of the route model: the spawn lanes' lengths from SUMO's lane shapes.
  const double stop_a = polyline_length(s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[a.spawn_lane])].shape);
  const double stop_b = polyline_length(s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[b.spawn_lane])].shape);
  // The crossing point of the two straight paths: in_n_0 runs along x = const, in_w_0 along y = const.
  const Vec2 crossing(s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[a.spawn_lane])].shape.back().x(),
                      s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[b.spawn_lane])].shape.back().y());
  TwoCarRun out;
  int guard = 0;
  while (!env.episode_done() && ++guard < 3000) {
    if (batch.alive[0] && batch.alive[1]) {
      const AgentInfo ia = env.agent(0), ib = env.agent(1);
      out.min_distance_m = std::min(out.min_distance_m, (vehicle_centre(ia.state, env.def().vehicle) -
                                                         vehicle_centre(ib.state, env.def().vehicle)).norm());
      // Southbound: in the junction and its centre not yet past the crossing point.
      const bool a_in = ia.projection.s_m + half > stop_a && vehicle_centre(ia.state, env.def().vehicle).y() > crossing.y();
      if (a_in) {
        out.other_was_in_junction = true;
        out.waiter_max_front_m = std::max(out.waiter_max_front_m, ib.projection.s_m + half - stop_b);
      }
      out.waiter_moved = out.waiter_moved || ib.state.speed_mps > 3.0;
      if (out.waiter_moved && ib.projection.s_m + half < stop_b) out.waiter_min_speed_mps = std::min(out.waiter_min_speed_mps, ib.state.speed_mps);
    }
    driver.act(env, batch, actions);
    env.step(actions, batch);
    out.ended.insert(out.ended.end(), env.finished().begin(), env.finished().end());
  }
  return out;
}

TEST(JunctionYield, CrossingCarWaitsBehindStopLineThenBothSucceed) {
  const TwoCarRun r = run_crossing(true);
  ASSERT_EQ(r.ended.size(), 2u);
  for (const AgentEpisodeRecord& e : r.ended) EXPECT_EQ(e.outcome, EpisodeOutcome::Success) << "agent " << e.agent_id;
  // Equal arrival: the lower id (row 0, southbound) goes first; the eastbound car stopped ...
  ASSERT_TRUE(r.other_was_in_junction);
  EXPECT_LT(r.waiter_min_speed_mps, 0.5) << "it drove off and then stopped";
  // ... and its front stayed behind the end of its lane while the other crossed the junction.
  EXPECT_LE(r.waiter_max_front_m, 0.0);
  // Never closer than two car widths side by side.
  EXPECT_GT(r.min_distance_m, 2.0 * 1.852);
}

TEST(JunctionYield, WithoutTheRuleBothEnterTogether) {
  // The setup really is a conflict: with the rule off the eastbound car does not wait at its
  // stop line but enters while the southbound car is still short of the crossing.
  const TwoCarRun r = run_crossing(false);
  ASSERT_TRUE(r.other_was_in_junction);
  EXPECT_GT(r.waiter_max_front_m, 0.0);
}

// A lone car's drive is step for step the same with and without the rule.
TEST(JunctionYield, LoneCarIsNotSlowed) {
  for (const char* name : {"intersection", "roundabout"}) {
    SCOPED_TRACE(name);
    EnvDef def;
    testing::TestWorld w(name, def);
    const Placement p = place(*w.scenario, "in_n_0", 0, "out_e");
    ASSERT_GE(p.route, 0);
    std::vector<double> speeds[2];
    for (int yield = 0; yield < 2; ++yield) {
      LaneKeeperDef lk;
      lk.yield_at_junctions = yield == 1;
      LaneKeeperDriver driver(lk);
      StepBatch batch;
      w.env->reset_single(yield, p.slot, p.route, batch);
      std::vector<Action> actions(static_cast<std::size_t>(w.env->capacity()));
      while (!w.env->episode_done()) {
        speeds[yield].push_back(w.env->agent(0).state.speed_mps);
        driver.act(*w.env, batch, actions);
        w.env->step(actions, batch);
        if (!w.env->finished().empty()) {
          EXPECT_EQ(w.env->finished()[0].outcome, EpisodeOutcome::Success);
        }
      }
    }
    ASSERT_EQ(speeds[0].size(), speeds[1].size());
    for (std::size_t i = 0; i < speeds[0].size(); ++i) ASSERT_DOUBLE_EQ(speeds[0][i], speeds[1][i]) << "step " << i;
  }
}

}  // namespace
}  // namespace starling
