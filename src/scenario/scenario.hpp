// scenario: the immutable model of a scenario: its manifest (scenario.ini), its SUMO files and the
// road geometry read from the built net (lanes, junction shapes, lane links), the spawn slots and
// the routes from every spawn lane to every reachable exit. Loading validates everything and
// reports the first problem as an InputError naming the file and the fix. Nothing here changes
// during an episode; Environment holds the mutable part.
#pragma once

#include "core/types.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace starling {

struct ManifestDef {
  std::string name;
  std::filesystem::path dir;           // scenario directory
  std::filesystem::path net_file;      // absolute
  std::filesystem::path sumocfg_file;  // absolute
  int agents = 0;
  int horizon_steps = 1000;
  std::vector<std::string> spawn_lanes;
  int slots_per_lane = 6;
  double slot_spacing_m = 8.0;
  double first_slot_m = 4.0;  // distance from lane start to slot 0 (the respawn slot)
  std::vector<std::string> exit_edges;
};

// Parses <dir>/scenario.ini. Throws InputError on a missing or malformed manifest.
ManifestDef read_manifest(const std::filesystem::path& dir);

}  // namespace starling
