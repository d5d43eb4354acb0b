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
};

class LaneKeeperDriver final : public Driver {
 public:
  explicit LaneKeeperDriver(LaneKeeperDef def = {}) : def_(def) {}
  void act(const Environment& env, const StepBatch& batch, std::span<Action> actions) override;
  Action act_one(const Environment& env, int row) const;

 private:
  LaneKeeperDef def_;
  mutable std::vector<Box> obstacles_;
};

// "random", "idle" or "lane-keeper"; throws InputError naming the valid drivers otherwise.
std::unique_ptr<Driver> make_driver(std::string_view name, std::uint64_t seed);

}  // namespace starling
