// drivers: scripted drivers that act through the same action interface as a policy. They prove
// the dynamics and route following, and they are the fleet attacks are tried on before any
// training. `random` and `idle` use nothing but the batch; `lane-keeper` reads each agent's route
// through Environment::agent() (privileged information a learned policy never gets).
#pragma once

#include "env/environment.hpp"

#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace starling {

class Driver {
 public:
  virtual ~Driver() = default;
  // Writes an action for every alive row of batch into actions (capacity entries).
  virtual void act(const Environment& env, const StepBatch& batch, std::span<Action> actions) = 0;
};

// Uniform actions in [-1, 1]^2, seeded.
class RandomDriver final : public Driver {
 public:
  explicit RandomDriver(std::uint64_t seed) : rng_(seed) {}
  void act(const Environment& env, const StepBatch& batch, std::span<Action> actions) override;

 private:
  std::mt19937_64 rng_;
};

// Zero steering and zero acceleration: the car keeps its speed (0 at spawn) and heading.
class IdleDriver final : public Driver {
 public:
  void act(const Environment& env, const StepBatch& batch, std::span<Action> actions) override;
};

// Follows its route's lane centre with pure pursuit and keeps a gap to whatever is ahead on its
// path with the Intelligent Driver Model, slowing for curvature ahead.
//
// Gap acceptance at junctions (ring entries included: every junction entry is a run of
// junction-internal lanes on the route). For every pair of routes the driver finds, once, their
// conflict areas: where the two routes' junction-internal stretches come closer than
// conflict_distance_m (pairs on the same lane do not count: following is IDM's job). A car whose
// front is within approach_range_m of its next junction entry then checks every other agent
// whose route conflicts with its own inside that junction and that has not yet cleared the
// conflict area. It yields (IDM toward a virtual stop line stop_margin_m before the lane end) to
//   - a car already inside the junction (front past its own entry) that reaches the conflict
//     area before I would clear it plus clear_gap_s, and to anything else (wreck, background car)
//     standing in the area;
//   - an approaching car that outranks it, arrives before I clear the area plus clear_gap_s and
//     does not itself clear the area clear_gap_s before I arrive.
// Rank, highest first: committed (cannot stop before its entry braking at hard_brake_mps2),
// entered (past its route's first junction: ring traffic over entering traffic), impatient
// (has waited patience_s; among impatient cars the longer waiter first, so nobody starves),
// earlier arrival at its junction entry, lower agent id. The key is one per car, not per
// conflict, so the order is total and waiting cannot go round a cycle; a committed car and a
// car inside the junction never yield. Arrival and clearing times assume the car accelerates at
// start_accel_mps2 up to desired_speed_mps; both cars of a pair use the same conflict area and
// the same formulas, so they agree on who goes. Following: when two agents each have the other
// on their line ahead (crossing inside a junction), only the higher agent id treats the other
// as its leader; otherwise both would wait for ever.
struct LaneKeeperDef {
  double lookahead_min_m = 4.0;     // pure-pursuit lookahead = max(min, gain * speed)
  double lookahead_gain_s = 0.6;
  double desired_speed_mps = 12.0;  // IDM v0 on straight road
  double max_lateral_accel_mps2 = 2.5;  // speed limit in curves: sqrt(a_lat / curvature)
  double time_headway_s = 1.2;      // IDM T
  double min_gap_m = 2.5;           // IDM s0 (bumper to bumper)
  double comfort_brake_mps2 = 3.0;  // IDM b
  double path_half_width_m = 1.6;   // an obstacle is "on my path" within this lateral distance
  double scan_ahead_m = 50.0;

  bool yield_at_junctions = true;   // the gap-acceptance rule above; false = plain IDM
  double conflict_distance_m = 2.6; // centre lines closer than this conflict (car width 1.85 m + 0.75 m)
  double conflict_sample_m = 1.0;   // spacing of the route samples conflict areas are found on, m
  double approach_range_m = 40.0;   // the rule applies when the front is this close to the entry, m
  double stop_margin_m = 1.0;       // virtual stop line: this far before the junction entry, m
  double start_accel_mps2 = 1.5;    // arrival-time estimates accelerate at this (m/s^2) ...
  double hard_brake_mps2 = 5.0;     // committed = cannot stop before the entry braking at this, m/s^2
  double clear_gap_s = 0.8;         // required time between one car clearing the area and the other's arrival, s
  double horizon_s = 8.0;           // approaching cars arriving later than this are ignored, s
  double patience_s = 12.0;         // waiting this long (s) makes a car impatient (see rank)
  double waiting_speed_mps = 0.5;   // yielding below this speed counts as waiting, m/s
  double occupant_margin_m = 0.3;   // a non-agent box is in the area within its radius + half my width + this, m
};

// Everything the gap-acceptance rule needs about one pair of routes, found once per pair.
struct RouteConflict {
  int section_a = 0, section_b = 0;  // junction runs (RouteJunctions::s0/s1 index) of routes a and b
  double a0_m = 0, a1_m = 0;         // arc-length extent of the conflict area on route a
  double b0_m = 0, b1_m = 0;         // ... and on route b
};
// A route's junction runs: maximal runs of junction-internal lanes, [s0, s1] in arc length, and
// samples of the line inside them.
struct RouteJunctions {
  std::vector<double> s0_m, s1_m;
  std::vector<Vec2> samples;
  std::vector<double> sample_s_m;
  std::vector<int> sample_section, sample_lane;
};
RouteJunctions find_route_junctions(const Scenario& scenario, const RouteLine& route, double sample_m);
// Conflict areas of a with b (the caller mirrors them for b with a).
std::vector<RouteConflict> find_route_conflicts(const RouteJunctions& a, const RouteJunctions& b, double distance_m);

class LaneKeeperDriver final : public Driver {
 public:
  explicit LaneKeeperDriver(LaneKeeperDef def = {}) : def_(def) {}
  void act(const Environment& env, const StepBatch& batch, std::span<Action> actions) override;
  // One row's action (uses the per-step state act() keeps; outside act() it sees no other agent
  // for the junction rule, only obstacles for IDM).
  Action act_one(const Environment& env, int row) const;
  // Diagnostics and tests: did the row yield at the last act(), and for how long it has waited (s).
  bool yielding(int row) const { return row >= 0 && row < static_cast<int>(rows_.size()) && rows_[row].yielding; }
  double waited_s(int row) const { return row >= 0 && row < static_cast<int>(rows_.size()) ? rows_[row].waited_s : 0.0; }

 private:
  struct RowState {
    std::int64_t agent_id = -1;
    bool live = false;
    AgentInfo info;
    double waited_s = 0;
    bool yielding = false;
    bool approaching = false;  // within approach range of a junction entry, not committed yet
    Vec2 centre = Vec2::Zero();
  };
  struct PairHash {
    std::size_t operator()(const std::pair<const RouteLine*, const RouteLine*>& p) const {
      return std::hash<const void*>()(p.first) * 31u ^ std::hash<const void*>()(p.second);
    }
  };
  const RouteJunctions& junctions_of(const Environment& env, const RouteLine* r) const;
  const std::vector<RouteConflict>& conflicts_of(const Environment& env, const RouteLine* a, const RouteLine* b) const;
  // True when the row must wait before its next junction; stop_s = arc length of the stop line.
  bool must_yield(const Environment& env, int row, double& stop_s) const;
  double eta_s(double dist_m, double speed_mps) const;
  bool blocked_mutually(const Environment& env, int row, const AgentInfo& me, const Box& b) const;

  LaneKeeperDef def_;
  mutable std::vector<Box> obstacles_;
  mutable std::vector<RowState> rows_;
  mutable std::unordered_map<const RouteLine*, RouteJunctions> junctions_;
  mutable std::unordered_map<std::pair<const RouteLine*, const RouteLine*>, std::vector<RouteConflict>, PairHash> conflicts_;
};

// "random", "idle" or "lane-keeper"; throws InputError naming the valid drivers otherwise.
std::unique_ptr<Driver> make_driver(std::string_view name, std::uint64_t seed);

}  // namespace starling
