// Environment step throughput (agent-steps per second) against a baseline measured in the same
// run: a bare bridge loop that only places the same number of cars with moveToXY + setSpeed and
// steps SUMO. Also the per-agent cost at 40, 80, 160 and 320 agents on the grid net. Every env
// case runs twice, with SUMO's default placement search (moveToXY's matchThreshold 100 m) and with
// the env's own (EnvDef::sumo_match_radius_m): the ratio of the two is the placement's saving.
// Usage: env_step_bench [steps_per_case=600]   (prints a table; tee it into bench/results/)
#include "drivers/drivers.hpp"
#include "env/environment.hpp"
#include "env/world.hpp"
#include "scenario/scenario.hpp"
#include "sim/sumo_bridge.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

using namespace starling;

namespace {

std::string dir_of(const std::string& name) { return std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/" + name; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Full environment: random actions, dynamics, SUMO placement and step, outcomes, rewards,
// neighbourhoods, observations with LiDAR, respawning. Returns agent-steps per second.
double env_rate(const std::string& scenario, int agents, int steps, double& mean_live, double match_radius_m) {
  EnvDef def;
  def.sumo_match_radius_m = match_radius_m;
  def.agents = agents;
  def.seed = 1;
  def.horizon_steps = 100000;
  def.max_agent_steps = 100000;
  def.hard_stop_steps = 100000;
  World world = open_world(dir_of(scenario), def);
  Environment& env = *world.env;
  RandomDriver driver(1);
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  env.reset(0, batch);
  for (int k = 0; k < 50; ++k) {  // warm up: SUMO's first steps insert the cars
    driver.act(env, batch, actions);
    for (auto& a : actions) a.acceleration = std::abs(a.acceleration) * 0.3;
    env.step(actions, batch);
  }
  long agent_steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    driver.act(env, batch, actions);
    // Gentle random driving so cars move along the net rather than all crashing at once.
    for (auto& a : actions) {
      a.acceleration = std::abs(a.acceleration) * 0.3;
      a.steering *= 0.05;
    }
    for (int r = 0; r < batch.capacity; ++r) agent_steps += batch.alive[r];
    env.step(actions, batch);
  }
  const double secs = seconds_since(t0);
  mean_live = static_cast<double>(agent_steps) / steps;
  return static_cast<double>(agent_steps) / secs;
}

// Baseline: the same number of cars placed with moveToXY each step along their spawn lanes'
// routes at 10 m/s, then SUMO steps. Nothing else.
double baseline_rate(const std::string& scenario, int agents, int steps) {
  ManifestDef m = read_manifest(dir_of(scenario));
  SumoBridge bridge(SumoStartDef{m.sumocfg_file, 1, 0.1, {}, m.net_file});
  Scenario s(m, bridge.read_geometry());
  struct Car { std::string id; const RouteLine* route; double s_m; };
  std::vector<Car> cars;
  for (int k = 0; k < agents; ++k) {
    const SpawnSlot& slot = s.slots()[static_cast<std::size_t>(k % s.slot_count())];
    const int lane_k = static_cast<int>(std::find(s.spawn_lanes().begin(), s.spawn_lanes().end(), slot.lane) - s.spawn_lanes().begin());
    const RouteLine* route = &s.routes_from(lane_k)[static_cast<std::size_t>(k) % s.routes_from(lane_k).size()];
    char id[32];
    std::snprintf(id, sizeof id, "b%d", k);
    cars.push_back({id, route, slot.s_m});
    bridge.add_car(cars.back().id, route->edges, 4.51, 1.852);
  }
  const auto place_all = [&] {
    for (Car& c : cars) {
      c.s_m += 1.0;
      if (c.s_m > c.route->length_m() - 5) c.s_m = 4.0;
      bridge.place_car(c.id, c.route->point_at(c.s_m), c.route->tangent_at(c.s_m), 10.0, 4.51);
    }
    bridge.step();
  };
  for (int k = 0; k < 50; ++k) place_all();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) place_all();
  return static_cast<double>(agents) * steps / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 600;
  const double sumo_default = 100.0, env_radius = EnvDef{}.sumo_match_radius_m;
  std::printf("Environment step vs bare moveToXY loop, %d steps per case (agent-steps/s; higher is better);\n"
              "env at moveToXY's matchThreshold %.0f m (SUMO's default) and %.0f m (the env's)\n\n",
              steps, sumo_default, env_radius);
  std::printf("%-14s %7s %9s %12s %12s %12s %10s %12s\n", "scenario", "agents", "mean live", "env 100 m", "env", "baseline",
              "step x", "env cost x");
  for (const auto& [name, n] : std::vector<std::pair<std::string, int>>{{"intersection", 30}, {"roundabout", 40}, {"bottleneck", 20}, {"grid", 160}}) {
    double live = 0, live_default = 0;
    const double d = env_rate(name, n, steps, live_default, sumo_default);
    const double e = env_rate(name, n, steps, live, env_radius);
    const double b = baseline_rate(name, static_cast<int>(std::lround(live)), steps);
    // step x: the env step's time with the env's radius over its time with SUMO's default.
    std::printf("%-14s %7d %9.1f %12.0f %12.0f %12.0f %10.2f %12.2f\n", name.c_str(), n, live, d, e, b, d / e, b / e);
  }
  std::printf("\nPer-agent cost on the grid net (microseconds per agent-step)\n\n");
  std::printf("%7s %9s %12s %12s %12s %12s %14s\n", "agents", "mean live", "env 100 m us", "env us", "baseline us",
              "step x", "growth vs 40");
  double first = 0;
  for (int n : {40, 80, 160, 320}) {
    double live = 0, live_default = 0;
    const double d = env_rate("grid", n, steps / 2, live_default, sumo_default);
    const double e = env_rate("grid", n, steps / 2, live, env_radius);
    const double b = baseline_rate("grid", static_cast<int>(std::lround(live)), steps / 2);
    const double us = 1e6 / e;
    if (first == 0) first = us;
    std::printf("%7d %9.1f %12.2f %12.2f %12.2f %12.2f %14.2f\n", n, live, 1e6 / d, us, 1e6 / b, d / e, us / first);
  }
  return 0;
}
