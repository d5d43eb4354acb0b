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
// sumo_options verbatim after check_sumo_option; "--key=value" is split into "--key" "value"), builds and validates the
// scenario and the environment. Throws InputError on bad input.
// InputError naming the option when a --sumo-option is one the testbed owns: --remote-port,
// --num-clients (hang), --step-length, --begin/-b, --end/-e, --seed, --random (desynchronise),
// --save-configuration/-C, --save-template, --save-schema (write and exit), --configuration-file/-c,
// --net-file/-n (the manifest names them). Both "--key value" and "--key=value" forms are caught.
void check_sumo_option(const std::string& option);

World open_world(const std::filesystem::path& scenario_dir, const EnvDef& def,
                 const std::vector<std::string>& sumo_options = {});

}  // namespace starling
