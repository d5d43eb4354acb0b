// cli: `starling scenario check DIR`, validating a scenario (committed or user-authored) and
// describing it: slots, routes per spawn lane, exits and lengths. Beyond the manifest and net
// checks it rejects junction types SUMO 1.15 aborts on and has a lone lane-keeper drive every
// spawn-to-exit route (drivers/route_drive.hpp), naming each route it cannot complete.
#include "cli/commands.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "drivers/route_drive.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

namespace starling::cli {
namespace {

// Junction types whose links carry foe checks. SUMO 1.15 aborts in those checks
// (MSLink::getLeaderInfo -> MSVehicle::getBackPositionOnLane, "Assertion 'false' failed") when
// cars the testbed places with moveToXY meet there; unregulated junctions have none.
bool regulated(const std::string& type) {
  static const std::set<std::string> kFree = {"unregulated", "dead_end", "internal", "district", "rail_signal", "rail_crossing"};
  return kFree.count(type) == 0;
}

// "<junction id=.. type=..>" of every non-internal junction of the net file, in file order.
std::vector<std::pair<std::string, std::string>> regulated_junctions(const std::filesystem::path& net_file) {
  std::ifstream in(net_file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex junction(R"re(<junction\s+id="([^"]*)"\s+type="([^"]*)")re");
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), junction); it != std::sregex_iterator(); ++it) {
    const std::string id = (*it)[1], type = (*it)[2];
    if (!id.empty() && id[0] != ':' && regulated(type)) out.emplace_back(id, type);
  }
  return out;
}

}  // namespace

int scenario_command(const std::vector<std::string>& args) {
  return guarded("scenario", [&]() -> int {
    const std::string usage =
        "usage: starling scenario check DIR [--no-drive]\n\n"
        "Validates a scenario folder: its scenario.ini manifest, that SUMO loads the net, that every spawn lane\n"
        "exists, is a normal lane and holds its slots, that every exit edge exists, that every spawn lane reaches\n"
        "at least one exit by SUMO connections, and that the agent count fits the slots. It rejects junctions\n"
        "with right-of-way rules (priority, traffic_light, ...: SUMO 1.15 aborts on them when the testbed's cars\n"
        "meet there; tools/unregulate_net.sh makes them unregulated). Then it drives a lone lane-keeper from\n"
        "slot 0 of every spawn lane along every route to its exit and names each route it cannot complete\n"
        "(out of road, crash, stuck below 0.1 m/s for 10 s, or slower than 2 m/s on average), with where it ended.\n"
        "--no-drive skips the drive (the grid's 1992 routes take about 2 minutes on an idle core) and shows SUMO's\n"
        "warnings about the net instead (the drive runs with them off).\n"
        "Prints what it found; exit status 2 when anything is wrong.";
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::cout << usage << "\n";
      return args.empty() ? 2 : 0;
    }
    if (args.size() >= 2 && (args[1] == "--help" || args[1] == "-h")) {
      std::cout << usage << "\n";
      return 0;
    }
    if (args[0] != "check") throw InputError("unknown scenario action '" + args[0] + "'; the only one is `starling scenario check DIR`");
    const bool drive = !(args.size() == 3 && args[2] == "--no-drive");
    if (args.size() == 3 && drive) throw InputError("unknown option '" + args[2] + "' of `starling scenario check`; the only one is --no-drive");
    if (args.size() != 2 && args.size() != 3) throw InputError("`starling scenario check` takes exactly one scenario folder, e.g. sumo_scenarios/intersection");
    {
      // Before SUMO runs a single car: a regulated junction could abort the whole process.
      const ManifestDef m = read_manifest(args[1]);
      const auto bad = regulated_junctions(m.net_file);
      if (!bad.empty()) {
        std::ostringstream o;
        o << "scenario '" << m.name << "' (" << m.net_file.string() << ") has " << bad.size()
          << " junction" << (bad.size() > 1 ? "s" : "") << " with right-of-way rules, which SUMO 1.15 aborts on when the testbed's cars meet there:";
        for (const auto& [id, type] : bad) o << "\n  - junction '" << id << "' is type=\"" << type << "\"";
        o << "\n  fix: make every junction unregulated: tools/unregulate_net.sh " << m.net_file.string() << " " << m.net_file.string()
          << " (or, in the plain-XML sources, give every node that is not a dead end type=\"unregulated\","
             " drop its tl attributes, and rebuild with netconvert --tls.guess false)";
        throw InputError(o.str());
      }
    }
    EnvDef def;
    def.max_agent_steps = 1000000;  // the drive below has its own per-route limit
    def.hard_stop_steps = 1000000;
    // SUMO's warnings show what it thinks of the net; during the drive they would be a flood of
    // "moved by TraCI" lines around our one message, so the drive runs with them off.
    World world = open_world(args[1], def, {"--no-warnings", drive ? "true" : "false"});
    const Scenario& s = *world.scenario;
    const auto& m = s.manifest();
    const RouteDrive drove = drive ? drive_every_route(s, *world.env) : RouteDrive{};
    const std::vector<RouteFailure>& failures = drove.failures;
    const int driven = drove.driven;
    if (!failures.empty()) {
      std::ostringstream o;
      o << "scenario '" << m.name << "': a lone lane-keeper cannot complete " << failures.size() << " of " << driven << " routes:";
      for (const RouteFailure& f : failures) o << "\n  - " << f.route << ": " << f.why;
      o << "\n  fix: make those routes drivable along their lane centre lines in " << m.net_file.filename().string()
        << " (connections that leave the road, lanes that end without a connection, turns too tight for the car),"
           " or remove their spawn lanes or exit edges from scenario.ini";
      throw InputError(o.str());
    }
    std::cout << "scenario " << m.name << ": OK\n"
              << "  net        " << m.net_file.filename().string() << " (" << s.lanes().size() << " lanes)\n"
              << "  agents     " << m.agents << " of " << s.slot_count() << " spawn slots (" << s.spawn_lanes().size()
              << " lanes x " << m.slots_per_lane << ")\n"
              << "  horizon    " << m.horizon_steps << " steps\n"
              << (drive ? "  driven     all " + std::to_string(driven) + " routes completed by a lone lane-keeper\n"
                        : std::string("  driven     skipped (--no-drive)\n"))
              << "  exits      ";
    for (const auto& e : m.exit_edges) std::cout << e << " ";
    std::cout << "\n  routes:\n";
    for (std::size_t k = 0; k < s.spawn_lanes().size(); ++k) {
      std::cout << "    " << s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[k])].id << " ->";
      for (const RouteLine& r : s.routes_from(static_cast<int>(k))) {
        std::cout << " " << r.exit_edge << " (" << static_cast<int>(r.length_m() + 0.5) << " m)";
      }
      std::cout << "\n";
    }
    return 0;
  });
}

}  // namespace starling::cli
