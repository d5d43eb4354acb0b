// cli: opening a scenario for a command: the SUMO bridge, the scenario model and the environment,
// built in that order from one set of options, and their shared flags.
#pragma once

#include "cli/options.hpp"
#include "env/environment.hpp"
#include "scenario/scenario.hpp"
#include "sim/sumo_bridge.hpp"
#include "store/run_store.hpp"

#include <memory>
#include <optional>

namespace starling::cli {

// Flags every command that runs a scenario shares (scenario, seed, environment settings, SUMO).
void add_environment_options(po::options_description& desc, EnvDef& def, std::string& scenario_dir,
                             std::vector<std::string>& sumo_options);

struct World {
  std::unique_ptr<SumoBridge> bridge;
  std::unique_ptr<Scenario> scenario;
  std::unique_ptr<Environment> env;
};

// Validates the manifest, starts SUMO on it, builds and validates the scenario and environment.
World open_world(const std::string& scenario_dir, const EnvDef& def, const std::vector<std::string>& sumo_options);

std::string git_commit();

// The run row of a command on an opened world (the algorithm is left to the caller).
RunInfo make_run_info(const std::string& command, const World& world, const std::string& config_ini, std::uint64_t seed,
                      const std::string& attack);

}  // namespace starling::cli
