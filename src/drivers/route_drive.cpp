// drivers: the route drive of `starling scenario check` (route_drive.hpp).
#include "drivers/route_drive.hpp"

#include "drivers/drivers.hpp"
#include "env/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace starling {
namespace {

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

}  // namespace

RouteDrive drive_every_route(const Scenario& s, Environment& env) {
  const double dt = env.def().vehicle.dt_s;
  const int stuck_steps = static_cast<int>(std::lround(10.0 / dt));  // 10 s
  RouteDrive out;
  std::vector<RouteFailure>& failures = out.failures;
  int& driven = out.driven;
  StepBatch batch;
  std::vector<Action> actions(static_cast<std::size_t>(env.capacity()));
  int episode = 0;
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
  return out;
}

}  // namespace starling
