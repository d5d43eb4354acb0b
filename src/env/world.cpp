#include "env/world.hpp"

namespace starling {

World open_world(const std::filesystem::path& scenario_dir, const EnvDef& def,
                 const std::vector<std::string>& sumo_options) {
  World w;
  ManifestDef manifest = read_manifest(scenario_dir);
  SumoStartDef start;
  start.sumocfg = manifest.sumocfg_file;
  start.seed = def.seed;
  // "--a=b" is split into "--a" "b" so SUMO's own parser sees the usual form.
  for (const std::string& opt : sumo_options) {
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
