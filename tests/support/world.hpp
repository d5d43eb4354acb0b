// tests: a SUMO-backed world for one test (RAII: the bridge closes SUMO when the test ends).
// libsumo holds one simulation per process; ctest runs every test in its own process.
#pragma once

#include "env/world.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace starling::testing {

inline std::string scenario_dir(const std::string& name) { return std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/" + name; }

// A committed scenario opened by name, exactly as the CLI opens it.
struct TestWorld : World {
  explicit TestWorld(const std::string& name, const EnvDef& def = {}, const std::vector<std::string>& sumo_options = {})
      : World(open_world(scenario_dir(name), def, sumo_options)) {}
};

// Index into Scenario::slots() of slot k on a spawn lane (a test failure when there is none).
inline int slot_of(const Scenario& s, const std::string& lane, int k) {
  const int li = s.lane_index(lane);
  for (int i = 0; i < s.slot_count(); ++i) {
    if (s.slots()[i].lane == li && s.slots()[i].slot == k) return i;
  }
  ADD_FAILURE() << "no slot " << k << " on " << lane;
  return -1;
}

}  // namespace starling::testing
