// env: the multi-agent driving environment. It owns one episode's mutable state (cars, routes,
// wrecks, spawning, outcomes, rewards, observations) on top of an immutable Scenario, and steps
// the SUMO bridge. It decides crash / out / success / timeout with its own geometry. It knows
// nothing of policies, attackers, storage or learning: callers hand it actions and own the buffers.
#pragma once

#include "core/records.hpp"
#include "core/types.hpp"
#include "env/batch.hpp"
#include "env/vehicle.hpp"
#include "scenario/scenario.hpp"

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace starling {

class SumoBridge;
class RoadGeometry;

// Settings of one environment, validated once by validate(). Units in names.
struct EnvDef {
  int agents = 0;                  // agents at reset and population kept until the horizon; 0 = manifest
  int horizon_steps = 0;           // respawning stops after this step; 0 = manifest (1000)
  int max_agent_steps = 1000;      // an agent-episode times out after this many steps
  int hard_stop_steps = 5000;      // the env episode is cut here whatever happens
  int wreck_steps = 25;            // a crashed / out / timed-out car stays as an obstacle this long
  double neighbour_radius_m = 10;  // neighbourhood radius (strictly within, centre to centre)
  double lidar_range_m = 40;       // LiDAR ray length
  double success_tolerance_m = 5;  // success when within this of the end of the route's last lane
  double spawn_jitter_long_m = 1.0;   // initial spawns: longitudinal jitter, uniform +-
  double spawn_jitter_lat_m = 0.25;   // initial spawns: lateral jitter, uniform +-
  double background_vph = 0;       // SUMO background traffic, vehicles per hour per spawn edge (0 = off)
  std::uint64_t seed = 0;          // run seed; episode e uses seed + e
  std::vector<std::string> sumo_options;  // extra options passed to SUMO verbatim
  VehicleDef vehicle;              // dynamics and footprint

  void validate(const Scenario& scenario) const;  // throws InputError
};

// The observation layout (all values in [0, 1]); docs/observation.md documents each field.
struct ObservationLayout {
  static constexpr int kEgo = 6, kBoundary = 2, kLateral = 1, kNavigation = 10, kLidar = 72;
  static constexpr int kEgoOffset = 0;
  static constexpr int kBoundaryOffset = kEgoOffset + kEgo;
  static constexpr int kLateralOffset = kBoundaryOffset + kBoundary;
  static constexpr int kNavigationOffset = kLateralOffset + kLateral;
  static constexpr int kLidarOffset = kNavigationOffset + kNavigation;
  static constexpr int kDim = kLidarOffset + kLidar;  // 91
};

// A route's reference line: the centre line of the lane sequence from spawn lane to exit lane.
struct RouteLine {
  std::vector<Vec2> points;            // polyline
  std::vector<double> s_m;             // cumulative arc length at each point
  std::vector<int> lane_of_segment;    // index into lane_ids for each segment
  std::vector<std::string> lane_ids;   // SUMO lanes in order (normal and internal)
  std::vector<double> lane_end_s_m;    // arc length at the end of each lane
  std::vector<double> lane_width_m;
  std::vector<int> lanes_in_edge;      // lane count of each lane's edge (1 for internal lanes)
  std::vector<int> lane_index;         // index of each lane within its edge (0 = rightmost)
  std::string exit_edge;
  double length_m() const { return s_m.empty() ? 0.0 : s_m.back(); }
};

// Where a car is relative to its route line.
struct RouteProjection {
  int segment = 0;
  double s_m = 0;        // arc length of the projection
  double lateral_m = 0;  // signed, positive = left of the line
  double tangent_rad = 0;
};

// One active agent, for scripted drivers, tests and diagnostics (policies see only obs).
struct AgentInfo {
  std::int64_t agent_id;
  int slot;
  const VehicleState& state;
  const RouteLine& route;
  const RouteProjection& projection;
  int age_steps;
};

class Environment {
 public:
  Environment(const Scenario& scenario, const EnvDef& def);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  int obs_dim() const { return ObservationLayout::kDim; }
  int capacity() const { return capacity_; }  // batch rows: agents + spawn lanes
  const EnvDef& def() const { return def_; }
  const Scenario& scenario() const { return scenario_; }

  // Starts env episode `episode` (0-based), seeding it with def.seed + episode, and writes the
  // initial agents' observations into out (rows with spawned = alive = 1).
  void reset(int episode, StepBatch& out);

  // Executes actions[row] for every alive row (other rows are ignored), advances SUMO one 0.1 s
  // step and writes rewards, done flags, outcomes, neighbourhoods and observations into out.
  void step(std::span<const Action> actions, StepBatch& out);

  bool episode_done() const { return episode_done_; }
  int episode() const { return episode_; }
  int step_count() const { return step_; }

  // Active agents (alive rows) as the simulator exposes them: the black-box view's raw material.
  std::span<const CarState> cars() const { return cars_; }
  // Agent-episodes that ended during the last reset/step, complete except for the attack fields.
  std::span<const AgentEpisodeRecord> finished() const { return finished_; }
  // Info on the agent in an alive row (privileged: for scripted drivers and tests).
  AgentInfo agent(int row) const;
  // All obstacle footprints other than the agent in `row` (other agents, wrecks, background cars).
  void obstacles_except(int row, std::vector<Box>& out) const;

  // Test hooks: put the agent in `row` at a pose (rear-axle reference) and speed.
  void teleport_agent(int row, const VehicleState& state);

 private:
  struct Agent;
  struct Wreck;
  void spawn_agent(int lane, double s_m, double lateral_m, int row);
  void respawn();
  void write_observations(StepBatch& out);
  void write_observation(const Agent& agent, float* row) const;
  void update_cars();
  int free_row() const;

  const Scenario& scenario_;
  EnvDef def_;
  int capacity_ = 0;
  std::unique_ptr<SumoBridge> bridge_;
  std::mt19937_64 rng_;
  int episode_ = -1;
  int step_ = 0;
  bool episode_done_ = true;
  std::int64_t next_agent_id_ = 0;
  std::vector<std::unique_ptr<Agent>> rows_;  // [capacity]; null = free
  std::vector<std::uint8_t> row_busy_;        // freed this step: not reusable until next step
  std::vector<Wreck> wrecks_;
  std::vector<CarState> cars_;
  std::vector<AgentEpisodeRecord> finished_;
  // scratch, reused every step
  std::vector<Box> boxes_;
  std::vector<Vec2> centres_;
  std::vector<int> box_owner_;
};

}  // namespace starling
