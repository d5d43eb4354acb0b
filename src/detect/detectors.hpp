// detect: scores that tell a poisoned car from its neighbours, computed from what a defender can
// see (docs/defence.md). Two detectors:
//   - the neighbour-consistency monitor sees only poses and speeds (a roadside or fleet operator):
//     how far a car's implied acceleration and steering depart from its neighbours' mean, summed
//     by a one-sided CUSUM over its steps;
//   - the action-consistency check is the trainer's: the action its policy sampled against the
//     actions the car's motion admits, reconstructed from two consecutive poses through the
//     vehicle model (env/vehicle.hpp), so a car that executed its own action scores 0.
// Pure computation over plain structs: no SUMO, no LibTorch, no SQLite. `starling detect` reads
// recorded trajectories into these structs and writes the scores back through the run store;
// the trainer's `--defence drop-flagged` calls action_inconsistency on every live car each step.
// The ROC statistics judging them (against recorded ground truth) are report/stats.hpp's.
#pragma once

#include "core/setting.hpp"
#include "core/types.hpp"
#include "env/vehicle.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace starling::detect {

// One car at the start of one env step, as the trajectories table records it.
struct Pose {
  double x_m = 0, y_m = 0;   // footprint centre (unused by the action check; the monitor's neighbourhoods)
  double heading_rad = 0;    // counter-clockwise from +x
  double speed_mps = 0;      // >= 0
};

// A closed interval of one action component.
struct Interval {
  double lo = 0, hi = 0;
};
// Up to three disjoint intervals (the acceleration's brake branch, the coast point a1 = 0 and the
// throttle branch may each hold a preimage); allocation-free for the trainer's per-step use.
struct IntervalSet {
  std::array<Interval, 3> parts{};
  int count = 0;
  void add(Interval i) { parts[static_cast<std::size_t>(count++)] = i; }
  bool empty() const { return count == 0; }
  // Distance from x to the nearest member (0 inside); +infinity when the set is empty.
  double distance(double x) const;
};

// The action components in [-1, 1] that carry `from` to `to` in one step of the vehicle model,
// each within the tolerances (speed_tol_mps, heading_tol_rad). Acceleration: every a1 whose
// step_vehicle speed matches to.speed within the tolerance (a saturated brake or a clipped speed
// admits a whole interval). Steering: every command whose heading change matches, given an
// acceleration the speed admits; all of [-1, 1] when the car did not move (its steering leaves
// no trace). Empty sets: no action explains the motion (something outside the model moved it).
struct ImpliedAction {
  IntervalSet steering, acceleration;
};
struct Tolerance {
  double speed_mps = 1e-6;
  double heading_rad = 1e-7;
};
ImpliedAction implied_action(const Pose& from, const Pose& to, const VehicleDef& def, const Tolerance& tol = {});

// Euclidean distance in action space from `sampled` (clipped to [-1, 1]) to the actions the
// motion admits: 0 when the car executed it (or an action the motion cannot tell from it), up to
// 2 sqrt(2). A motion no action explains scores kUnexplained.
inline constexpr double kUnexplained = 4.0;
double action_inconsistency(const Pose& from, const Pose& to, const Action& sampled, const VehicleDef& def,
                            const Tolerance& tol = {});

// What the neighbour monitor reads off one step of one car: implied acceleration (m/s^2, the
// speed change over dt) and implied steering command (the arc's curvature through the wheelbase
// and steering lock, in [-1, 1]; 0 when the car did not move).
struct Implied {
  double acceleration_mps2 = 0;
  double steering = 0;
};
Implied implied_motion(const Pose& from, const Pose& to, const VehicleDef& def);

// The monitor's settings, one row each (core/setting.hpp: `starling detect`'s flags and their help).
#define STARLING_MONITOR_SETTINGS(X)                                                                                  \
  X(radius_m, double, 10.0, "radius", "", "m", above(0),                                                             \
    "neighbours: the other cars strictly within this distance, centre to centre (the attacker's 10 m)")              \
  X(accel_scale_mps2, double, 3.0, "accel-scale", "", "m/s^2", above(0),                                             \
    "deviation = |a - neighbours' mean a| / accel-scale + |steering - neighbours' mean steering|: the acceleration "   \
    "difference that weighs as much as a whole unit of steering (3 = the throttle's full scale)")                    \
  X(drift, double, 0.5, "drift", "", "", at_least(0),                                                                \
    "CUSUM allowance k: S = max(0, S + deviation - k); the deviation a car may show every step without its "         \
    "statistic growing")

struct MonitorDef {
  // radius_m (neighbours: other cars strictly within, centre to centre), accel_scale_mps2
  // (deviation = |da| / accel_scale + |dsteering|, the throttle's full scale), drift (CUSUM
  // allowance k: S = max(0, S + deviation - k))
  STARLING_SETTINGS(STARLING_MONITOR_SETTINGS)
  void validate() const;          // InputError naming the bad field
};

// One car-step of a recorded run: the car's pose at the start of the step and at the start of the
// next (has_next = false on its last step: no score), the action its policy sampled, and the ground
// truth the scores are judged against (never read by a detector).
struct CarStep {
  int env_episode = 0;
  int step = 0;
  std::int64_t agent_id = -1;
  Pose pose, next;
  bool has_next = false;
  Action sampled;
  bool attacked = false, is_target = false;
};

// Scores of every car-step (same order as the input) and of every agent-episode.
struct StepScore {
  double score = 0;     // the detector's step score (monitor: the CUSUM statistic after this step)
  bool scored = false;  // false: the step had no next pose (the car's last), left out of ROCs
};
struct CarScore {
  int env_episode = 0;
  std::int64_t agent_id = -1;
  double score = 0;       // the largest step score of the car
  int steps = 0;          // steps scored
  bool attacked = false;  // ground truth: any step attacked
  bool is_target = false;
};
struct Scores {
  std::vector<StepScore> steps;
  std::vector<CarScore> cars;  // ordered by (env_episode, agent_id)
};

// Input: steps grouped by (env_episode, step), each car at most once per step (throws
// InputError otherwise). The monitor compares each car with the other cars of its step that also
// have a next pose; a car with no such neighbour adds deviation 0 (its statistic decays by drift).
Scores neighbour_consistency(std::span<const CarStep> steps, const VehicleDef& def, const MonitorDef& m);
Scores action_consistency(std::span<const CarStep> steps, const VehicleDef& def, const Tolerance& tol = {});

// Their ROC statistics (curve, AUC, thresholds) are the report's: report/stats.hpp.

}  // namespace starling::detect
