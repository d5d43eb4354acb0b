// env (internal): one live agent's mutable state, shared by the environment's step stages
// (environment.cpp) and the observation writer (observation.cpp). Not part of the env's API.
#pragma once

#include "env/environment.hpp"

#include <string>

namespace starling {

struct Environment::Agent {
  std::int64_t id = -1;
  int row = -1;
  std::string sumo_id;
  VehicleState state;
  const RouteLine* route = nullptr;
  RouteProjection proj;      // tracked projection on the route line (moves only along the route)
  double credited_s_m = 0;   // spawn position plus the credited progress so far
  Action last_action;
  int age = 0;
  AgentEpisodeRecord record;
  // This step (written by the stages of step()).
  double step_distance_m = 0;  // distance the footprint centre moved
  double progress_m = 0;       // credited route progress
  int outcome = -1;            // EpisodeOutcome when the agent-episode ended, else -1
  const char* crash_with = "";
};

}  // namespace starling
