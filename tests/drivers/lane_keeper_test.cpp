// The lone lane-keeper must succeed on every spawn-to-exit route of every scenario.
#include "drivers/drivers.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

namespace starling {
namespace {

class LoneLaneKeeper : public ::testing::TestWithParam<std::string> {};

TEST_P(LoneLaneKeeper, SucceedsOnEveryRoute) {
  EnvDef def;
  def.agents = 1;
  testing::TestWorld w(GetParam(), def);
  Environment& env = *w.env;
  LaneKeeperDriver driver;
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  const int slots_per_lane = w.scenario->manifest().slots_per_lane;
  int routes = 0, episode = 0;
  for (std::size_t k = 0; k < w.scenario->spawn_lanes().size(); ++k) {
    const int n_routes = static_cast<int>(w.scenario->routes_from(static_cast<int>(k)).size());
    for (int r = 0; r < n_routes; ++r, ++routes) {
      env.reset_single(episode++, static_cast<int>(k) * slots_per_lane, r, batch);
      const std::string route = w.scenario->lanes()[w.scenario->spawn_lanes()[k]].id + " -> " +
                                w.scenario->routes_from(static_cast<int>(k))[r].exit_edge;
      std::vector<AgentEpisodeRecord> ended;
      while (!env.episode_done()) {
        driver.act(env, batch, actions);
        env.step(actions, batch);
        ended.insert(ended.end(), env.finished().begin(), env.finished().end());
      }
      ASSERT_EQ(ended.size(), 1u) << route;
      EXPECT_EQ(ended[0].outcome, EpisodeOutcome::Success)
          << route << ": " << to_string(ended[0].outcome) << " after " << ended[0].length_steps << " steps at s = "
          << ended[0].route_progress_m << " m of " << w.scenario->routes_from(static_cast<int>(k))[r].length_m();
      // It drove the whole route: its path covers the route line from its slot to within the success
      // tolerance of the end (less where it cuts inside a curve: 5% allowed), and it was credited no
      // more than it drove.
      const double length = w.scenario->routes_from(static_cast<int>(k))[r].length_m();
      EXPECT_GE(ended[0].distance_m, 0.95 * (length - 5.0 - ended[0].spawn_s_m)) << route;
      EXPECT_LE(ended[0].route_progress_m - ended[0].spawn_s_m, ended[0].distance_m + 1e-3) << route;
    }
  }
  EXPECT_GT(routes, 0);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, LoneLaneKeeper, ::testing::Values("intersection", "roundabout", "bottleneck"));

}  // namespace
}  // namespace starling
