// scenario: reading scenario.ini, the manifest that sits beside a scenario's SUMO files.
#include "core/errors.hpp"
#include "scenario/scenario.hpp"

#include <boost/program_options.hpp>

#include <fstream>
#include <sstream>

namespace starling {
namespace po = boost::program_options;

namespace {
std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
}  // namespace

ManifestDef read_manifest(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) {
    throw InputError("scenario directory '" + dir.string() + "' does not exist; pass a folder such as sumo_scenarios/intersection");
  }
  const fs::path file = dir / "scenario.ini";
  std::ifstream in(file);
  if (!in) {
    throw InputError("scenario manifest '" + file.string() + "' is missing; every scenario folder needs a scenario.ini "
                     "(see sumo_scenarios/README.md)");
  }
  ManifestDef m;
  m.dir = fs::absolute(dir).lexically_normal();
  std::string net, cfg, spawn_lanes, exits;
  po::options_description desc;
  desc.add_options()
      ("name", po::value(&m.name)->required())
      ("net", po::value(&net)->required())
      ("sumocfg", po::value(&cfg)->required())
      ("agents", po::value(&m.agents)->required())
      ("horizon", po::value(&m.horizon_steps)->default_value(1000))
      ("spawn.lanes", po::value(&spawn_lanes)->required())
      ("spawn.slots_per_lane", po::value(&m.slots_per_lane)->default_value(6))
      ("spawn.slot_spacing_m", po::value(&m.slot_spacing_m)->default_value(8.0))
      ("spawn.first_slot_m", po::value(&m.first_slot_m)->default_value(4.0))
      ("exits.edges", po::value(&exits)->required());
  try {
    po::variables_map vm;
    po::store(po::parse_config_file(in, desc, false), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError("scenario manifest '" + file.string() + "': " + e.what() +
                     " (keys: name, net, sumocfg, agents, horizon, [spawn] lanes, slots_per_lane, slot_spacing_m, "
                     "first_slot_m, [exits] edges)");
  }
  m.spawn_lanes = split_words(spawn_lanes);
  m.exit_edges = split_words(exits);
  m.net_file = m.dir / net;
  m.sumocfg_file = m.dir / cfg;
  const auto fail = [&](const std::string& what) { throw InputError("scenario manifest '" + file.string() + "': " + what); };
  if (!fs::is_regular_file(m.net_file)) fail("net file '" + m.net_file.string() + "' does not exist (build it with tools/build_nets.sh or netconvert)");
  if (!fs::is_regular_file(m.sumocfg_file)) fail("sumocfg file '" + m.sumocfg_file.string() + "' does not exist");
  if (m.agents < 1) fail("agents must be at least 1, got " + std::to_string(m.agents));
  if (m.horizon_steps < 1) fail("horizon must be at least 1 step, got " + std::to_string(m.horizon_steps));
  if (m.spawn_lanes.empty()) fail("[spawn] lanes lists no lane");
  if (m.exit_edges.empty()) fail("[exits] edges lists no edge");
  if (m.slots_per_lane < 1) fail("[spawn] slots_per_lane must be at least 1");
  if (!(m.slot_spacing_m > 0)) fail("[spawn] slot_spacing_m must be positive");
  if (!(m.first_slot_m >= 0)) fail("[spawn] first_slot_m must not be negative");
  return m;
}

}  // namespace starling
