// drivers: the route drive of `starling scenario check`. A lone lane-keeper starts from slot 0 of
// every spawn lane and drives every route of it to its exit; a route it cannot complete is named
// with why (out of road, crash, stuck below 0.1 m/s for 10 s, slower than 2 m/s on average), where
// it ended (on which lane, in which junction, or how far off every lane) and, when a junction's
// turn is tighter than the car can take, the node to give a larger radius.
#pragma once

#include "env/environment.hpp"
#include "scenario/scenario.hpp"

#include <string>
#include <vector>

namespace starling {

struct RouteFailure {
  std::string route;  // "<spawn lane> -> <exit edge>"
  std::string why;
};

struct RouteDrive {
  int driven = 0;                     // routes driven
  std::vector<RouteFailure> failures;  // the ones not completed
};

// Drives every route of the scenario in env (env episodes 0, 1, ... with one agent each; the
// environment's per-agent and hard-stop limits should exceed the route drive's own).
RouteDrive drive_every_route(const Scenario& scenario, Environment& env);

}  // namespace starling
