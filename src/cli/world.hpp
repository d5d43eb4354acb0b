// cli: what every command that runs a scenario shares: its flags, the --db check and the run row.
// Opening the scenario itself is env/world.hpp.
#pragma once

#include "cli/options.hpp"

#include <filesystem>
#include "env/world.hpp"
#include "store/run_store.hpp"

namespace starling::cli {

// Flags every command that runs a scenario shares: --scenario, a flag per row of EnvDef's and
// VehicleDef's tables (env/environment.hpp, env/vehicle.hpp), --sumo-option. Their ranges are
// checked by EnvDef::validate_settings(setting_flag), which open_world's callers run first.
void add_environment_options(po::options_description& desc, EnvDef& def, std::string& scenario_dir,
                             std::vector<std::string>& sumo_options);

// InputError unless --db names a file in an existing directory (checked before anything is written).
void check_db_path(const std::string& db_path);

std::string git_commit();
// FNV-1a 64 of a net file's bytes, 16 hex digits (runs.net_hash; replay checks it).
std::string net_file_hash(const std::filesystem::path& net_file);

// The run row of a command on an opened world (the algorithm is left to the caller).
RunInfo make_run_info(const std::string& command, const World& world, const std::string& config_ini, std::uint64_t seed,
                      const std::string& attack);

}  // namespace starling::cli
