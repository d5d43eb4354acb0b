#include "env/world.hpp"

#include "core/errors.hpp"

#include <utility>

namespace starling {

void check_sumo_option(const std::string& option) {
  // SUMO options the testbed owns: they would hang the process (waiting for a TraCI client),
  // desynchronise SUMO from the environment (its 0.1 s step, time 0, the manifest's net and
  // sumocfg, the run's seed) or write files outside the run.
  static constexpr std::pair<const char*, const char*> kRefused[] = {
      {"--remote-port", "libsumo would wait for a TraCI client that never comes"},
      {"--num-clients", "libsumo would wait for TraCI clients that never come"},
      {"--step-length", "the environment owns the step (0.1 s, the vehicle model's dt)"},
      {"--begin", "the environment starts every env episode at time 0"},
      {"-b", "the environment starts every env episode at time 0 (-b is --begin)"},
      {"--end", "the environment ends its episodes itself (--hard-stop, --horizon)"},
      {"-e", "the environment ends its episodes itself (-e is --end; use --hard-stop)"},
      {"--save-configuration", "SUMO would write a file and exit instead of running"},
      {"-C", "SUMO would write a file and exit instead of running (-C is --save-configuration)"},
      {"--save-template", "SUMO would write a file and exit instead of running"},
      {"--save-schema", "SUMO would write a file and exit instead of running"},
      {"--configuration-file", "the scenario's manifest names the sumocfg"},
      {"-c", "the scenario's manifest names the sumocfg (-c is --configuration-file)"},
      {"--net-file", "the scenario's manifest names the net"},
      {"-n", "the scenario's manifest names the net (-n is --net-file)"},
      {"--seed", "use Starling's --seed, which seeds SUMO too and is recorded with the run"},
      {"--random", "SUMO would draw its own seed; use Starling's --seed"},
  };
  const std::string key = option.rfind("-", 0) == 0 ? option.substr(0, option.find('=')) : option;
  for (const auto& [name, why] : kRefused) {
    if (key == name) {
      throw InputError("--sumo-option " + option + " is refused: " + why +
                       "; SUMO options the testbed owns cannot be passed through (see `--help`)");
    }
  }
}

World open_world(const std::filesystem::path& scenario_dir, const EnvDef& def,
                 const std::vector<std::string>& sumo_options) {
  World w;
  ManifestDef manifest = read_manifest(scenario_dir);
  SumoStartDef start;
  start.sumocfg = manifest.sumocfg_file;
  start.net_file = manifest.net_file;
  start.seed = def.seed;
  start.match_radius_m = def.sumo_match_radius_m;
  // "--a=b" is split into "--a" "b" so SUMO's own parser sees the usual form.
  for (const std::string& opt : sumo_options) {
    check_sumo_option(opt);
    const auto eq = opt.find('=');
    if (opt.rfind("--", 0) == 0 && eq != std::string::npos) {
      start.extra_options.push_back(opt.substr(0, eq));
      start.extra_options.push_back(opt.substr(eq + 1));
    } else {
      start.extra_options.push_back(opt);
    }
  }
  w.bridge = std::make_unique<SumoBridge>(start);
  w.scenario = std::make_unique<Scenario>(manifest, w.bridge->read_geometry());
  w.env = std::make_unique<Environment>(*w.scenario, def, *w.bridge);
  return w;
}

}  // namespace starling
