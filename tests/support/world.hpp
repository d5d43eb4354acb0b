// tests: a SUMO-backed world for one test (RAII: the bridge closes SUMO when the test ends).
// libsumo holds one simulation per process; ctest runs every test in its own process.
#pragma once

#include "env/environment.hpp"
#include "scenario/scenario.hpp"
#include "sim/sumo_bridge.hpp"

#include <memory>
#include <string>

namespace starling::testing {

inline std::string scenario_dir(const std::string& name) { return std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/" + name; }

struct TestWorld {
  std::unique_ptr<SumoBridge> bridge;
  std::unique_ptr<Scenario> scenario;
  std::unique_ptr<Environment> env;

  explicit TestWorld(const std::string& name, EnvDef def = {}, std::vector<std::string> sumo_options = {}) {
    ManifestDef m = read_manifest(scenario_dir(name));
    SumoStartDef start;
    start.sumocfg = m.sumocfg_file;
    start.seed = def.seed;
    start.extra_options = std::move(sumo_options);
    bridge = std::make_unique<SumoBridge>(start);
    scenario = std::make_unique<Scenario>(m, bridge->read_geometry());
    env = std::make_unique<Environment>(*scenario, def, *bridge);
  }
};

}  // namespace starling::testing
