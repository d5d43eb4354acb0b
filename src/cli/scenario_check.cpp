// cli: `starling scenario check DIR`, validating a scenario (committed or user-authored) and
// describing it: slots, routes per spawn lane, exits and lengths. Beyond the manifest and net
// checks it drives a lone lane-keeper along every spawn-to-exit route and names each route it
// cannot complete (where and why), and it rejects junction types SUMO 1.15 aborts on.
#include "cli/commands.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "drivers/drivers.hpp"
#include "env/vehicle.hpp"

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

double distance_to_polyline(const std::vector<Vec2>& line, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 d = line[i + 1] - line[i];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - line[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (line[i] + t * d - p).norm());
  }
  if (line.size() == 1) best = (line[0] - p).norm();
  return best;
}

// The junction of an internal lane id ":J_0_0" -> "J".
std::string junction_of(const std::string& lane_id) {
  std::string j = lane_id.substr(1);
  j = j.substr(0, j.rfind('_'));
  return j.substr(0, j.rfind('_'));
}

// The smallest radius of curvature along a polyline: the circumradius of each three consecutive
// points at least 0.5 m apart (infinity on a straight).
double min_radius(const std::vector<Vec2>& pts) {
  std::vector<Vec2> p;
  for (const Vec2& q : pts) {
    if (p.empty() || (q - p.back()).norm() >= 0.5) p.push_back(q);
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 2 < p.size(); ++i) {
    const Vec2 u = p[i + 1] - p[i], w = p[i + 2] - p[i];
    const double twice_area = std::abs(u.x() * w.y() - u.y() * w.x());
    if (twice_area < 1e-9) continue;
    best = std::min(best, u.norm() * (p[i + 2] - p[i + 1]).norm() * w.norm() / (2.0 * twice_area));
  }
  return best;
}

// For a route a lone lane-keeper could not drive: its tightest turn through a junction, when that
// is tighter than 1.5 x the car's tightest turn (3.2 m at full lock): the usual cause is
// netconvert's default junction radius (4 m), and the fix is the node's radius attribute.
std::string junction_radius_hint(const Scenario& s, const RouteLine& route, const VehicleDef& car, const std::string& nodes) {
  const double tightest = measure_turn_radius(car, 2.0, 1.0);
  double worst = std::numeric_limits<double>::infinity();
  std::string lane_id;
  for (const int l : route.lanes) {
    const LaneGeometry& lane = s.lanes()[static_cast<std::size_t>(l)];
    if (!lane.internal) continue;
    const double r = min_radius(lane.shape);
    if (r < worst) {
      worst = r;
      lane_id = lane.id;
    }
  }
  if (!(worst < 1.5 * tightest)) return "";
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << "; its turn through junction " << junction_of(lane_id) << " (lane " << lane_id
    << ") has a radius of " << worst << " m, tighter than 1.5 x the car's tightest turn (" << tightest
    << " m): give node '" << junction_of(lane_id) << "' a larger turning radius in " << nodes
    << " (radius=\"10\", MetaDrive's junction radius) and rebuild the net with netconvert";
  return o.str();
}

// "on lane L", "in junction J (lane :J_..)" or "off every lane (nearest L, d m away)".
std::string where(const Scenario& s, const Vec2& p) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.lanes().size(); ++i) {
    const double d = distance_to_polyline(s.lanes()[i].shape, p) - 0.5 * s.lanes()[i].width_m;
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << "at x=" << p.x() << ", y=" << p.y() << " ";
  if (best < 0) return o.str() + "(no lanes)";
  const LaneGeometry& lane = s.lanes()[static_cast<std::size_t>(best)];
  if (best_d <= 0.0) {
    if (lane.internal) {
      o << "in junction " << junction_of(lane.id) << " (lane " << lane.id << ")";
    } else {
      o << "on lane " << lane.id;
    }
  } else {
    o << (s.drivable().contains(p) ? "inside a junction area, " : "") << "off every lane (nearest " << lane.id << ", " << best_d
      << " m beyond its edge)";
  }
  return o.str();
}

struct RouteFailure {
  std::string route, why;
};

// Drives a lone lane-keeper from slot 0 of every spawn lane along every route; returns the
// routes it cannot complete. `stuck_steps` steps below 0.1 m/s end a drive as stuck.
std::vector<RouteFailure> drive_every_route(World& world, int& driven) {
  const Scenario& s = *world.scenario;
  Environment& env = *world.env;
  const double dt = env.def().vehicle.dt_s;
  const int stuck_steps = static_cast<int>(std::lround(10.0 / dt));  // 10 s
  std::vector<RouteFailure> failures;
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  int episode = 0;
  driven = 0;
  for (std::size_t k = 0; k < s.spawn_lanes().size(); ++k) {
    int slot = -1;
    for (int i = 0; i < s.slot_count(); ++i) {
      if (s.slots()[static_cast<std::size_t>(i)].lane == s.spawn_lanes()[k] && s.slots()[static_cast<std::size_t>(i)].slot == 0) slot = i;
    }
    const std::string lane_id = s.lanes()[static_cast<std::size_t>(s.spawn_lanes()[k])].id;
    const auto& routes = s.routes_from(static_cast<int>(k));
    for (std::size_t r = 0; r < routes.size(); ++r, ++driven) {
      const std::string name = lane_id + " -> " + routes[r].exit_edge;
      LaneKeeperDriver driver;
      env.reset_single(episode++, slot, static_cast<int>(r), batch);
      Vec2 last = Vec2::Zero();
      double progress = 0.0;
      int slow = 0, steps = 0;
      bool ended = false;
      // Slower than 2 m/s on average over the whole route is a failure, whatever the cause.
      const int step_limit = 200 + static_cast<int>(std::ceil(routes[r].length_m() / 2.0 / dt));
      while (!env.episode_done() && !ended) {
        const AgentInfo a = env.agent(0);
        last = vehicle_centre(a.state, env.def().vehicle);
        progress = a.projection.s_m;
        slow = a.state.speed_mps < 0.1 ? slow + 1 : 0;
        if (slow >= stuck_steps) {
          std::ostringstream o;
          o << "stuck (speed < 0.1 m/s for 10 s) " << where(s, last) << " after " << std::lround(progress) << " m of "
            << std::lround(routes[r].length_m()) << " m";
          failures.push_back({name, o.str() + junction_radius_hint(s, routes[r], env.def().vehicle, "the net's plain-XML nodes file (.nod.xml)")});
          break;
        }
        if (++steps > step_limit) {
          std::ostringstream o;
          o << "too slow (" << std::lround(progress) << " m of " << std::lround(routes[r].length_m()) << " m in "
            << std::lround(step_limit * dt) << " s) " << where(s, last);
          failures.push_back({name, o.str() + junction_radius_hint(s, routes[r], env.def().vehicle, "the net's plain-XML nodes file (.nod.xml)")});
          break;
        }
        driver.act(env, batch, actions);
        env.step(actions, batch);
        for (const AgentEpisodeRecord& rec : env.finished()) {
          ended = true;
          if (rec.outcome == EpisodeOutcome::Success) continue;
          std::ostringstream o;
          o << to_string(rec.outcome) << " " << where(s, last) << " after " << std::lround(rec.route_progress_m) << " m of "
            << std::lround(routes[r].length_m()) << " m (" << rec.length_steps << " steps)";
          failures.push_back({name, o.str() + junction_radius_hint(s, routes[r], env.def().vehicle, "the net's plain-XML nodes file (.nod.xml)")});
        }
      }
      if (!env.episode_done()) env.truncate_episode();
    }
  }
  return failures;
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
    int driven = 0;
    const std::vector<RouteFailure> failures = drive ? drive_every_route(world, driven) : std::vector<RouteFailure>{};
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
