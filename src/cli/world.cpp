#include "cli/world.hpp"

#include "core/errors.hpp"
#include "core/hash.hpp"
#include "git_commit.hpp"

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <sstream>
#ifdef STARLING_WITH_TORCH
#include "learn/trainer.hpp"
#endif

namespace starling::cli {

void add_environment_options(po::options_description& desc, EnvDef& def, std::string& scenario_dir,
                             std::vector<std::string>& sumo_options) {
  desc.add_options()
      ("scenario", po::value(&scenario_dir)->required(), "scenario folder holding scenario.ini and its SUMO files, e.g. sumo_scenarios/intersection");
  add_settings(desc, def);
  add_settings(desc, def.vehicle);
  desc.add_options()
      ("sumo-option", po::value(&sumo_options)->composing(), "an option passed to SUMO verbatim, repeatable, e.g. --sumo-option=--fcd-output=fcd.xml; options the testbed owns are refused: "
       "--remote-port, --num-clients, --step-length, --begin, --end, --seed, --random, --save-configuration, --save-template, "
       "--save-schema, --configuration-file, --net-file");
}

void check_db_path(const std::string& db_path) {
  if (db_path.empty()) throw InputError("--db must name a file");
  if (std::filesystem::is_directory(db_path)) {
    throw InputError("--db '" + db_path + "' is a directory; name the SQLite file inside it, e.g. " +
                     (std::filesystem::path(db_path) / "runs.sqlite").string());
  }
  const auto dir = std::filesystem::path(db_path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw InputError("--db directory '" + dir.string() + "' does not exist; create it or pick another path");
  }
}

RunInfo make_run_info(const std::string& command, const World& world, const std::string& config_ini, std::uint64_t seed,
                      const std::string& attack) {
  RunInfo info;
  info.command = command;
  info.scenario = world.scenario->manifest().name;
  info.config_ini = "[" + command + "]\n" + config_ini;
  info.seed = seed;
  info.git_commit = git_commit();
  info.sumo_version = world.bridge->sumo_version();
  info.attack = attack;
  info.net_hash = net_file_hash(world.scenario->manifest().net_file);
#ifdef STARLING_WITH_TORCH
  info.torch_version = torch_version();  // the build's LibTorch, recorded for every command
#endif
  return info;
}

std::string git_commit() { return STARLING_GIT_COMMIT; }

std::string net_file_hash(const std::filesystem::path& net_file) {
  std::ifstream in(net_file, std::ios::binary);
  if (!in) throw InputError("cannot read the net " + net_file.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes.str())));
  return buf;
}

}  // namespace starling::cli
