// core: plain value types shared by every layer (no simulator, no storage, no learning).
// Everything here is data: actions, outcomes, car states, records. Units are in the names.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <string_view>

namespace starling {

using Vec2 = Eigen::Vector2d;

// One agent's control input. Both components live in [-1, 1] and are clipped there by the env.
//   steering     -1 = full right, +1 = full left (front-wheel angle = steering * max_steer_rad)
//   acceleration +1 = full throttle, -1 = full brake
struct Action {
  double steering = 0.0;
  double acceleration = 0.0;
  friend bool operator==(const Action&, const Action&) = default;
};

// How an agent-episode ended. Each agent-episode has exactly one.
enum class EpisodeOutcome : std::int8_t { Success = 0, Crash = 1, Out = 2, Timeout = 3 };

std::string_view to_string(EpisodeOutcome outcome);

// What the simulator exposes about one active car: the black-box view's raw material.
struct CarState {
  std::int64_t agent_id = -1;  // unique within an env episode, never reused (agent0, agent1, ...)
  int spawn_index = -1;        // 0-based order of spawning within the env episode (== agent_id)
  int slot = -1;               // row of the caller-owned batch this car occupies
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;    // world frame, counter-clockwise from +x
  Vec2 velocity_mps = Vec2::Zero();
};

}  // namespace starling
