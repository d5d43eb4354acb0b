// scenario: reading scenario.ini, the manifest that sits beside a scenario's SUMO files.
#include "core/errors.hpp"
#include "scenario/scenario.hpp"

#include <boost/program_options.hpp>

#include <cctype>
#include <cmath>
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

// Whether `file` (after resolving symlinks and "..") lies inside `dir`.
bool inside(const std::filesystem::path& dir, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(dir, ec), f = fs::weakly_canonical(file, ec);
  auto di = d.begin(), fi = f.begin();
  for (; di != d.end() && !di->empty(); ++di, ++fi) {
    if (fi == f.end() || *di != *fi) return false;
  }
  return fi != f.end();
}

// The name of the first element of an XML file ("" when there is none in its first 64 KiB).
std::string root_element(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(65536, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  for (std::size_t p = head.find('<'); p != std::string::npos; p = head.find('<', p + 1)) {
    if (head.compare(p, 4, "<!--") == 0) {
      p = head.find("-->", p);
      if (p == std::string::npos) return "";
      continue;
    }
    if (p + 1 < head.size() && (head[p + 1] == '?' || head[p + 1] == '!')) continue;
    std::size_t e = p + 1;
    while (e < head.size() && (std::isalnum(static_cast<unsigned char>(head[e])) || head[e] == '_' || head[e] == '-' || head[e] == ':')) ++e;
    return head.substr(p + 1, e - p - 1);
  }
  return "";
}

// The value of the sumocfg's <net-file value="..."/> ("" when it names none).
std::string sumocfg_net_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  const auto tag = text.find("<net-file");
  if (tag == std::string::npos) return "";
  const auto end = text.find('>', tag);
  const std::string element = text.substr(tag, end == std::string::npos ? std::string::npos : end - tag);
  const auto attr = element.find("value");
  if (attr == std::string::npos) return "";
  const auto q = element.find_first_of("\"'", attr);
  if (q == std::string::npos) return "";
  const auto q2 = element.find(element[q], q + 1);
  return element.substr(q + 1, q2 == std::string::npos ? std::string::npos : q2 - q - 1);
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
  fs::path folder = m.dir;
  if (folder.filename().empty()) folder = folder.parent_path();
  const std::string folder_name = fs::weakly_canonical(folder).filename().string();
  if (m.name != folder_name) {
    fail("name = " + m.name + " but the scenario folder is '" + folder_name + "'; the name must equal the folder name "
         "(rename the folder or set name = " + folder_name + ")");
  }
  if (!inside(m.dir, m.net_file)) {
    fail("net = " + net + " lies outside the scenario folder " + m.dir.string() + "; put the net in the folder and name it relative to it");
  }
  if (!inside(m.dir, m.sumocfg_file)) {
    fail("sumocfg = " + cfg + " lies outside the scenario folder " + m.dir.string() + "; put it in the folder and name it relative to it");
  }
  if (!fs::is_regular_file(m.net_file)) fail("net file '" + m.net_file.string() + "' does not exist (build it with tools/build_nets.sh or netconvert)");
  if (!fs::is_regular_file(m.sumocfg_file)) fail("sumocfg file '" + m.sumocfg_file.string() + "' does not exist");
  if (const std::string root = root_element(m.net_file); root != "net") {
    fail("net = " + net + " is not a SUMO net file: its root element is " + (root.empty() ? "missing" : "<" + root + ">") +
         ", not <net> (name the .net.xml netconvert built)");
  }
  // The manifest names the net; the sumocfg may add options but not another net (the bridge
  // passes the manifest's net to SUMO explicitly, so a different one would silently be ignored).
  if (const std::string cfg_net = sumocfg_net_file(m.sumocfg_file); !cfg_net.empty()) {
    std::error_code ec;
    const fs::path named = m.sumocfg_file.parent_path() / cfg_net;
    if (fs::weakly_canonical(named, ec) != fs::weakly_canonical(m.net_file, ec)) {
      fail("sumocfg = " + cfg + " names the net-file '" + cfg_net + "' but net = " + net +
           "; the manifest's net is the scenario's: make the sumocfg's <net-file> the same file or drop it");
    }
  }
  if (m.agents < 1) fail("agents must be at least 1, got " + std::to_string(m.agents));
  if (m.agents > kMaxAgents) {
    fail("agents must be at most " + std::to_string(kMaxAgents) + ", got " + std::to_string(m.agents));
  }
  if (m.horizon_steps < 1) fail("horizon must be at least 1 step, got " + std::to_string(m.horizon_steps));
  if (m.horizon_steps > kMaxHorizonSteps) {
    fail("horizon must be at most " + std::to_string(kMaxHorizonSteps) + " steps, got " + std::to_string(m.horizon_steps));
  }
  if (m.spawn_lanes.empty()) fail("[spawn] lanes lists no lane");
  if (m.exit_edges.empty()) fail("[exits] edges lists no edge");
  if (m.slots_per_lane < 1) fail("[spawn] slots_per_lane must be at least 1");
  if (m.slots_per_lane > kMaxSlotsPerLane) {
    fail("[spawn] slots_per_lane must be at most " + std::to_string(kMaxSlotsPerLane) + ", got " + std::to_string(m.slots_per_lane));
  }
  if (!(m.slot_spacing_m >= kMinSlotSpacingM) || !std::isfinite(m.slot_spacing_m)) {
    std::ostringstream got;
    got << m.slot_spacing_m;
    fail("[spawn] slot_spacing_m = " + got.str() + " m: neighbouring slots would overlap; it must be a finite distance of at least " +
         "5 m (a car is 4.51 m long, plus a 0.49 m gap)");
  }
  if (!(m.first_slot_m >= 0) || !std::isfinite(m.first_slot_m)) fail("[spawn] first_slot_m must be a finite distance >= 0 m");
  return m;
}

}  // namespace starling
