// The env's placement search radius (EnvDef::sumo_match_radius_m, moveToXY's matchThreshold)
// against SUMO's default 100 m: the same env episodes, step by step, give every vehicle SUMO
// holds (the testbed's cars and SUMO's own background traffic) the same lane, lane position and
// position, and the testbed's cars the same outcomes. Fleets that stay on their lanes
// (lane-keepers) and ones that do not (random drivers, which leave the road), with background
// traffic that reacts to the placed cars, on the intersection and on the 4x4 grid.
#include "drivers/drivers.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace starling {
namespace {

struct Trace {
  std::vector<std::string> steps;  // per step: every SUMO vehicle's id, lane, lane position, position
  std::vector<std::string> outcomes;
  int off_lane = 0;                // vehicle-steps SUMO mapped onto no lane
};

Trace play(const std::string& scenario, int agents, bool random, double radius, int steps) {
  EnvDef def;
  def.agents = agents;
  def.seed = 5;
  def.background_vph = 600;
  def.sumo_match_radius_m = radius;
  testing::TestWorld w(scenario, def);
  Environment& env = *w.env;
  std::unique_ptr<Driver> driver;
  if (random) {
    driver = std::make_unique<RandomDriver>(3);
  } else {
    driver = std::make_unique<LaneKeeperDriver>();
  }
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  env.reset(0, batch);
  Trace t;
  for (int k = 0; k < steps; ++k) {
    driver->act(env, batch, actions);
    env.step(actions, batch);
    std::ostringstream line;
    line.precision(17);
    for (const SumoBridge::SumoVehicle& v : w.bridge->sumo_vehicles()) {
      line << v.id << ' ' << v.lane << ' ' << v.lane_pos_m << ' ' << v.front_m.x() << ' ' << v.front_m.y() << ';';
      if (v.lane.empty()) ++t.off_lane;
    }
    t.steps.push_back(line.str());
    for (const AgentEpisodeRecord& r : env.finished()) {
      t.outcomes.push_back(std::to_string(r.agent_id) + ":" + std::to_string(static_cast<int>(r.outcome)));
    }
  }
  return t;
}

void expect_same(const std::string& scenario, int agents, bool random) {
  const int steps = 300;
  const double radius = EnvDef{}.sumo_match_radius_m;
  ASSERT_LT(radius, 100.0) << "the env's radius is SUMO's default: nothing to compare";
  const Trace wide = play(scenario, agents, random, 100.0, steps);
  const Trace narrow = play(scenario, agents, random, radius, steps);
  ASSERT_EQ(wide.steps.size(), narrow.steps.size());
  for (std::size_t k = 0; k < wide.steps.size(); ++k) {
    ASSERT_EQ(wide.steps[k], narrow.steps[k]) << scenario << (random ? " random" : " lane-keeper") << ", step " << k + 1;
  }
  EXPECT_EQ(wide.outcomes, narrow.outcomes);
  EXPECT_FALSE(wide.outcomes.empty());  // agent-episodes did end: the comparison saw outcomes
  EXPECT_EQ(wide.off_lane, narrow.off_lane);
}

TEST(Placement, TheEnvsSearchRadiusMapsEveryCarAsSumosDefaultOnTheIntersection) {
  expect_same("intersection", 30, false);
  expect_same("intersection", 30, true);
}

TEST(Placement, TheEnvsSearchRadiusMapsEveryCarAsSumosDefaultOnTheGrid) {
  expect_same("grid", 80, false);
  expect_same("grid", 80, true);
}

}  // namespace
}  // namespace starling
