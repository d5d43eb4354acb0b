// env: opening a scenario for a run. The SUMO bridge, the scenario model and the environment are
// built in that order (the scenario needs SUMO's geometry, the environment both), and held
// together so they are torn down in reverse. Every caller (CLI, tests, benchmarks) opens one here.
#pragma once

#include "env/environment.hpp"
#include "scenario/scenario.hpp"
#include "sim/sumo_bridge.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace starling {

struct World {
  std::unique_ptr<SumoBridge> bridge;
  std::unique_ptr<Scenario> scenario;
  std::unique_ptr<Environment> env;
};

// Reads and validates the manifest in scenario_dir, starts SUMO on it (seeded with def.seed, plus
// sumo_options verbatim; "--key=value" is split into "--key" "value"), builds and validates the
// scenario and the environment. Throws InputError on bad input.
World open_world(const std::filesystem::path& scenario_dir, const EnvDef& def,
                 const std::vector<std::string>& sumo_options = {});

}  // namespace starling
