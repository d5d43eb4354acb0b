// cli: `starling scenario check DIR`, validating a scenario (committed or user-authored) and
// describing it: slots, routes per spawn lane, exits and lengths.
#include "cli/commands.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"

#include <iostream>
#include <set>

namespace starling::cli {

int scenario_command(const std::vector<std::string>& args) {
  return guarded("scenario", [&]() -> int {
    const std::string usage =
        "usage: starling scenario check DIR\n\n"
        "Validates a scenario folder: its scenario.ini manifest, that SUMO loads the net, that every spawn lane\n"
        "exists, is a normal lane and holds its slots, that every exit edge exists, that every spawn lane reaches\n"
        "at least one exit by SUMO connections, and that the agent count fits the slots. Prints what it found.";
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::cout << usage << "\n";
      return args.empty() ? 2 : 0;
    }
    if (args.size() == 2 && (args[1] == "--help" || args[1] == "-h")) {
      std::cout << usage << "\n";
      return 0;
    }
    if (args[0] != "check") throw InputError("unknown scenario action '" + args[0] + "'; the only one is `starling scenario check DIR`");
    if (args.size() != 2) throw InputError("`starling scenario check` takes exactly one scenario folder, e.g. sumo_scenarios/intersection");
    EnvDef def;
    World world = open_world(args[1], def, {"--no-warnings", "false"});
    const Scenario& s = *world.scenario;
    const auto& m = s.manifest();
    std::cout << "scenario " << m.name << ": OK\n"
              << "  net        " << m.net_file.filename().string() << " (" << s.lanes().size() << " lanes)\n"
              << "  agents     " << m.agents << " of " << s.slot_count() << " spawn slots (" << s.spawn_lanes().size()
              << " lanes x " << m.slots_per_lane << ")\n"
              << "  horizon    " << m.horizon_steps << " steps\n"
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
