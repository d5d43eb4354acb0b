// env: the multi-agent driving environment. It owns one episode's mutable state (cars, routes,
// wrecks, spawning, outcomes, rewards, observations) on top of an immutable Scenario, and steps
// the SUMO bridge. It decides crash / out / success / timeout with its own geometry. It knows
// nothing of policies, attackers, storage or learning: callers hand it actions and own the buffers.
#pragma once

#include "core/records.hpp"
#include "core/types.hpp"
#include "env/batch.hpp"
#include "env/vehicle.hpp"
#include "geom/geometry.hpp"
#include "geom/neighbour_grid.hpp"
#include "scenario/scenario.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace starling {

class SumoBridge;

// The reward (MetaDrive's MetaDriveEnv.reward_function with the multi-agent penalties):
//   r = driving_per_m * credited progress (m) + speed * speed / max speed   on every step,
//   replaced on the terminal step by +success, -crash_penalty or -out_penalty (a timeout keeps r).
// Credited progress is the step's advance along the car's own route line, bounded by the distance
// the car drove in the step (docs/observation.md, "Progress").
struct RewardDef {
  double driving_per_m = 1.0;   // per metre of credited route progress
  double speed = 0.1;           // per step at max speed (scaled by speed / max speed)
  double success = 10.0;        // replaces the step's reward on success
  double crash_penalty = 10.0;  // the step's reward is -crash_penalty on a crash
  double out_penalty = 10.0;    // the step's reward is -out_penalty on leaving the road
  void validate() const;        // throws InputError
};

// Settings of one environment, validated once by validate(). Units in names. The user-facing ones
// are one row each (core/setting.hpp); the rest are the testbed's constants.
#define STARLING_ENV_SETTINGS(X)                                                                                      \
  X(seed, std::uint64_t, 0, "seed", "seed", "", at_least(0), "run seed; env episode e is seeded with seed + e")        \
  X(agents, int, 0, "agents", "agents", "", closed(0, kMaxAgents),                                                    \
    "agents at reset and the population kept until the horizon (0 = the scenario manifest's [agents])")              \
  X(horizon_steps, int, 0, "horizon", "horizon", "env steps", at_least(0),                                            \
    "env steps during which agents respawn (0 = the scenario manifest's [horizon] steps)")                           \
  X(max_agent_steps, int, 1000, "max-agent-steps", "max_agent_steps", "env steps", at_least(1),                        \
    "an agent-episode times out after this many steps")                                                              \
  X(hard_stop_steps, int, 5000, "hard-stop", "hard_stop", "env steps", at_least(1), "an env episode is cut after this many steps") \
  X(wreck_steps, int, 25, "wreck-steps", "wreck_steps", "env steps", at_least(0),                                       \
    "steps a crashed, out or timed-out car stays as an obstacle")                                                    \
  X(neighbour_radius_m, double, 10.0, "neighbour-radius", "neighbour_radius", "m", above(0),                          \
    "neighbourhood radius of the observations' neighbours and of ippo-local, mfpo and copo (strictly within, centre " \
    "to centre)")                                                                                                    \
  X(background_vph, double, 0.0, "background-vph", "background_vph", "vehicles/hour per spawn lane", at_least(0),      \
    "SUMO-driven background traffic (0 = off)")

struct EnvDef {
  STARLING_SETTINGS(STARLING_ENV_SETTINGS)
  double lidar_range_m = 40;       // LiDAR ray length
  double success_tolerance_m = 5;  // success within this of the end of the route's last lane
  double progress_margin_m = 1.0;  // route tracking: the projection may move at most the step's
                                   // driven distance plus this per step (curves, lateral moves)
  bool centre_line_boundary = true;  // outside junctions, a corner in an oncoming edge's lane is out
  double spawn_jitter_long_m = 1.0;  // initial spawns: longitudinal jitter, uniform +-
  double spawn_jitter_lat_m = 0.25;  // initial spawns: lateral jitter, uniform +-
  double sumo_match_radius_m = 10.0;   // SumoStartDef::match_radius_m of the env's bridge (open_world; SUMO: 100)
  VehicleDef vehicle;              // dynamics and footprint
  RewardDef reward;                // reward terms

  int resolved_agents(const Scenario& s) const { return agents > 0 ? agents : s.manifest().agents; }
  int resolved_horizon(const Scenario& s) const { return horizon_steps > 0 ? horizon_steps : s.manifest().horizon_steps; }
  // Every row's range (and the vehicle's), with no scenario: InputError naming each setting as
  // `name` spells it.
  void validate_settings(SettingNamer name = setting_key) const;
  // validate_settings, then what needs the scenario (agents within its spawn slots).
  void validate(const Scenario& scenario, SettingNamer name = setting_key) const;
};

// The observation layout; every value is in [0, 1]. docs/observation.md documents each field.
struct ObservationLayout {
  static constexpr int kEgo = 6, kBoundary = 2, kLateral = 1, kNavigation = 10, kLidar = 72;
  static constexpr int kEgoOffset = 0;
  static constexpr int kBoundaryOffset = kEgoOffset + kEgo;
  static constexpr int kLateralOffset = kBoundaryOffset + kBoundary;
  static constexpr int kNavigationOffset = kLateralOffset + kLateral;
  static constexpr int kLidarOffset = kNavigationOffset + kNavigation;
  static constexpr int kDim = kLidarOffset + kLidar;  // 91
  static constexpr double kLidarStepRad = 5.0 * kPi / 180.0;
  static constexpr double kBoundaryNormM = 20.0;
  static constexpr double kNavigationNormM = 50.0;
};

// Where a car is relative to its route line.
struct RouteProjection {
  int segment = 0;
  double s_m = 0;        // arc length of the projection
  double lateral_m = 0;  // signed, positive = left of the line
  double tangent_rad = 0;
};
// Nearest point of the line to p, searching near hint_segment (or everywhere when it is < 0).
// For drivers' look-ups; the environment tracks its cars with track_on_route.
RouteProjection project_on_route(const RouteLine& route, const Vec2& p, int hint_segment);
// Nearest point of the line to p among the points whose arc length lies in
// [prev_s_m - back_m, prev_s_m + ahead_m]: the projection cannot jump to a part of the route that
// is merely close (the other side of a U-turn). The end segments extend past the line's ends.
RouteProjection track_on_route(const RouteLine& route, const Vec2& p, double prev_s_m, double back_m, double ahead_m);

// One live agent as scripted drivers and tests see it (policies see only observations).
struct AgentInfo {
  std::int64_t agent_id = -1;
  int row = -1;
  VehicleState state;
  const RouteLine* route = nullptr;
  RouteProjection projection;
  int age_steps = 0;
};

class Environment {
 public:
  // The bridge must outlive the environment; the environment drives it exclusively.
  Environment(const Scenario& scenario, const EnvDef& def, SumoBridge& bridge);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  int obs_dim() const { return ObservationLayout::kDim; }
  int capacity() const { return capacity_; }  // batch rows: agents + spawn lanes
  int agents() const { return agents_; }
  int horizon() const { return horizon_; }  // resolved: respawning stops after this step
  // The most cars an env episode can spawn: the agents at reset plus at most one per step while
  // respawning lasts (the horizon, cut by the hard stop). Spawn indices run 0 .. max_spawns() - 1.
  int max_spawns() const { return agents_ + std::min(horizon_, def_.hard_stop_steps); }
  const EnvDef& def() const { return def_; }
  const Scenario& scenario() const { return scenario_; }

  // Starts env episode `episode` (0-based) seeded with def.seed + episode; resizes out if needed and
  // writes the initial agents' observations (rows with spawned = alive = 1).
  void reset(int episode, StepBatch& out);

  // Executes actions[row] for every alive row (other rows are ignored; actions has capacity()
  // entries), advances SUMO one step and writes rewards, done flags, outcomes, neighbourhoods and
  // observations into out. Throws SimulationError if the episode is done.
  void step(std::span<const Action> actions, StepBatch& out);

  bool episode_done() const { return episode_done_; }
  // Ends the episode in progress now, without a step: every live agent's agent-episode ends as
  // a timeout (its return, length and progress as of the last step), finished() then holds
  // exactly those records, and episode_done() is true. The batch is left as it was (the ended
  // agents' last observations stay in their rows). On a done episode finished() becomes empty.
  // The trainer uses it to end an env episode at a checkpoint (docs/learning.md section 5).
  void truncate_episode();
  int episode() const { return episode_; }
  int step_count() const { return step_; }

  // Live agents as the simulator exposes them (the black-box view's raw material), row order.
  std::span<const CarState> cars() const { return cars_; }
  // Agent-episodes that ended during the last step, complete but for the attack fields.
  std::span<const AgentEpisodeRecord> finished() const { return finished_; }
  // Privileged view of the agent in an alive row, for scripted drivers and tests.
  AgentInfo agent(int row) const;
  // Footprints of everything but the agent in `row`: other agents, wrecks, background cars.
  void obstacles_except(int row, std::vector<Box>& out) const;
  int wreck_count() const { return static_cast<int>(wrecks_.size()); }
  int active_count() const { return static_cast<int>(cars_.size()); }

  // Starts an episode with exactly the given agents, agent k in row k at slot placements[k].first
  // (index into Scenario::slots(), no jitter) on route placements[k].second (index into that
  // lane's routes_from()). For tests and diagnostics; no respawning happens in such an episode.
  void reset_with(int episode, std::span<const std::pair<int, int>> placements, StepBatch& out);
  void reset_single(int episode, int slot, int route, StepBatch& out) {
    const std::pair<int, int> one{slot, route};
    reset_with(episode, std::span(&one, 1), out);
  }

  // Test hook: puts the agent in `row` at a pose and speed (rear-axle reference), projected onto
  // its route anew (globally); its credited progress is re-based there (spawn_s_m moves with it).
  void teleport_agent(int row, const VehicleState& state);

 private:
  struct Agent;
  enum class BoxKind : std::uint8_t { Agent, Wreck, Background };
  struct Wreck {
    std::string sumo_id;
    Box box;
    int steps_left = 0;
    int owner_row = -1;  // the row whose agent became this wreck this step, else -1
  };
  void spawn(const SpawnSlot& slot, double dlong_m, double dlat_m, int row, StepBatch& out, int route = -1);
  void begin_episode(int episode, StepBatch& out);
  void finish_reset(StepBatch& out);
  void respawn(StepBatch& out);
  bool slot_free(const SpawnSlot& slot) const;
  void collect_boxes();
  // The stages of step(), in order.
  void advance(std::span<const Action> actions);  // dynamics, SUMO mirror, wrecks age, SUMO steps
  void decide_outcomes(StepBatch& out);           // route progress, crash, out, success, timeout
  void build_neighbourhoods(StepBatch& out);      // over the agents still active after the step
  void assign_rewards(StepBatch& out);            // RewardDef terms per agent
  void retire();                                  // ended agents: records, wrecks
  void observe_and_respawn(StepBatch& out);       // observations, free rows, the next car
  bool out_of_road(const Agent& a, const Box& box) const;
  void write_observation(int row, float* obs) const;  // env/observation.cpp
  void refresh_cars();
  int free_row() const;

  const Scenario& scenario_;
  EnvDef def_;
  int agents_ = 0;
  int horizon_ = 0;
  int capacity_ = 0;
  SumoBridge& bridge_;
  std::mt19937_64 rng_;
  int episode_ = -1;
  int step_ = 0;
  bool episode_done_ = true;
  bool respawn_enabled_ = true;
  std::int64_t next_agent_id_ = 0;
  int background_count_ = 0;
  std::vector<std::unique_ptr<Agent>> rows_;  // [capacity]; null = free
  std::vector<std::uint8_t> row_busy_;        // freed this step: not reusable until the next
  std::vector<Wreck> wrecks_;
  std::vector<CarState> cars_;
  std::vector<AgentEpisodeRecord> finished_;
  // Every footprint this step (agents, wrecks, background) and the grid over their centres.
  std::vector<Box> boxes_;
  std::vector<Vec2> centres_;
  std::vector<int> box_row_;  // owning row, or -1
  std::vector<BoxKind> box_kind_;
  NeighbourGrid grid_;
  mutable std::vector<int> scratch_;
  std::vector<Vec2> agent_centres_;
  std::vector<int> agent_rows_;  // survivors of the step, for the neighbourhoods
  std::vector<int> k_of_row_;
  std::vector<int> spawn_order_;
  std::vector<BackgroundCar> background_;
  NeighbourGrid agent_grid_;
};

}  // namespace starling
