#include "sim/sumo_bridge.hpp"

#include "core/errors.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace starling {
namespace {

std::atomic<bool> g_running{false};
constexpr const char* kAgentType = "starling_agent";
constexpr double kPi = 3.14159265358979323846;

std::vector<Vec2> to_points(const libsumo::TraCIPositionVector& shape) {
  std::vector<Vec2> out;
  out.reserve(shape.value.size());
  for (const auto& p : shape.value) out.emplace_back(p.x, p.y);
  return out;
}

}  // namespace

double sumo_angle_from_heading(double heading_rad) {
  double deg = 90.0 - heading_rad * 180.0 / kPi;
  deg = std::fmod(deg, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}

double heading_from_sumo_angle(double angle_deg) { return (90.0 - angle_deg) * kPi / 180.0; }

SumoBridge::SumoBridge(const SumoStartDef& def) : match_radius_m_(def.match_radius_m) {
  if (g_running.exchange(true)) {
    throw SimulationError("a SUMO simulation is already running in this process; libsumo holds one per process, "
                          "so run further simulations in separate processes");
  }
  // Fixed options as (key, value) pairs; an extra option of the same key replaces the fixed one.
  std::vector<std::pair<std::string, std::string>> fixed = {
      {"-c", def.sumocfg.string()},
      {"--net-file", def.net_file.string()},  // the manifest's net, whatever the sumocfg says
      {"--step-length", std::to_string(def.step_length_s)},
      {"--seed", std::to_string(def.seed % 2147483647ULL)},
      {"--time-to-teleport", "-1"},          // never teleport
      {"--collision.action", "none"},        // the testbed decides collisions with its own geometry
      {"--collision.check-junctions", "false"},
      {"--no-step-log", "true"},
      {"--no-warnings", "true"},
      {"--duration-log.disable", "true"},
      {"--begin", "0"},
  };
  for (const std::string& opt : def.extra_options) {
    if (opt.rfind("-", 0) != 0) continue;
    std::erase_if(fixed, [&](const auto& kv) { return kv.first == opt; });
  }
  if (def.net_file.empty()) std::erase_if(fixed, [](const auto& kv) { return kv.first == "--net-file"; });
  std::vector<std::string> args;
  for (const auto& [k, v] : fixed) {
    args.push_back(k);
    args.push_back(v);
  }
  args.insert(args.end(), def.extra_options.begin(), def.extra_options.end());
  try {
    libsumo::Simulation::load(args);
  } catch (const std::exception& e) {
    g_running = false;
    throw InputError("SUMO could not start on " + def.sumocfg.string() + ": " + e.what() +
                     " (check the .sumocfg, the net it names and any --sumo-option)");
  }
  if (!libsumo::Simulation::isLoaded()) {
    g_running = false;
    throw InputError("SUMO could not start on " + def.sumocfg.string() +
                     " (check the .sumocfg, the net it names and any --sumo-option)");
  }
  libsumo::VehicleType::copy("DEFAULT_VEHTYPE", kAgentType);
  libsumo::VehicleType::setMinGap(kAgentType, 0.0);
}

SumoBridge::~SumoBridge() {
  try {
    libsumo::Simulation::close();
  } catch (...) {
  }
  g_running = false;
}

std::string SumoBridge::sumo_version() const { return libsumo::Simulation::getVersion().second; }

NetGeometry SumoBridge::read_geometry() const {
  NetGeometry net;
  const std::vector<std::string> ids = libsumo::Lane::getIDList();
  net.lanes.reserve(ids.size());
  for (const std::string& id : ids) {
    LaneGeometry lane;
    lane.id = id;
    lane.edge_id = libsumo::Lane::getEdgeID(id);
    lane.internal = !id.empty() && id[0] == ':';
    lane.width_m = libsumo::Lane::getWidth(id);
    lane.length_m = libsumo::Lane::getLength(id);
    lane.speed_mps = libsumo::Lane::getMaxSpeed(id);
    lane.shape = to_points(libsumo::Lane::getShape(id));
    const auto pos = id.rfind('_');
    lane.index = pos == std::string::npos ? 0 : std::stoi(id.substr(pos + 1));
    lane.lanes_in_edge = libsumo::Edge::getLaneNumber(lane.edge_id);
    for (const auto& link : libsumo::Lane::getLinks(id)) {
      lane.successors.push_back(link.approachedInternal.empty() ? link.approachedLane : link.approachedInternal);
    }
    net.lanes.push_back(std::move(lane));
  }
  for (const std::string& id : libsumo::Junction::getIDList()) {
    if (!id.empty() && id[0] == ':') continue;
    auto shape = to_points(libsumo::Junction::getShape(id));
    if (shape.size() < 3) continue;
    net.junction_shapes.push_back(std::move(shape));
    net.junction_ids.push_back(id);
  }
  return net;
}

std::string SumoBridge::route_id(const std::vector<std::string>& edges) {
  std::string key = "r";
  for (const auto& e : edges) key += "|" + e;
  if (std::find(known_routes_.begin(), known_routes_.end(), key) == known_routes_.end()) {
    libsumo::Route::add(key, edges);
    known_routes_.push_back(key);
  }
  return key;
}

void SumoBridge::insert_car(const std::string& id, const Controlled& car) {
  libsumo::Vehicle::add(id, car.route_id, kAgentType, "now", "first", "base", "0");
  libsumo::Vehicle::setLength(id, car.length_m);
  libsumo::Vehicle::setWidth(id, car.width_m);
  libsumo::Vehicle::setSpeedMode(id, 0);       // no safe-speed checks: the testbed sets speed
  libsumo::Vehicle::setLaneChangeMode(id, 0);  // no lane changes of SUMO's own
}

void SumoBridge::add_car(const std::string& id, const std::vector<std::string>& route_edges, double length_m,
                         double width_m) {
  const Controlled car{route_id(route_edges), length_m, width_m};
  try {
    insert_car(id, car);
  } catch (const libsumo::TraCIException& e) {
    throw SimulationError("SUMO refused to add vehicle '" + id + "': " + e.what());
  }
  controlled_[id] = car;
}

void SumoBridge::place_car(const std::string& id, const Vec2& centre_m, double heading_rad, double speed_mps,
                           double length_m) {
  // SUMO positions a vehicle by the centre of its front bumper.
  const Vec2 front = centre_m + 0.5 * length_m * Vec2(std::cos(heading_rad), std::sin(heading_rad));
  const double angle = sumo_angle_from_heading(heading_rad);
  const auto where = [&] {
    return "SUMO bridge: moveToXY of vehicle '" + id + "' to (" + std::to_string(front.x()) + ", " +
           std::to_string(front.y()) + ") at angle " + std::to_string(angle);
  };
  with_context(where, [&] {
    try {
      libsumo::Vehicle::moveToXY(id, "", -1, front.x(), front.y(), angle, 2, match_radius_m_);
    } catch (const libsumo::TraCIException&) {
      const auto it = controlled_.find(id);
      if (it == controlled_.end()) throw;
      insert_car(id, it->second);  // SUMO let it arrive and removed it: put it back
      libsumo::Vehicle::moveToXY(id, "", -1, front.x(), front.y(), angle, 2, match_radius_m_);
    }
  });
  try {
    libsumo::Vehicle::setSpeed(id, speed_mps);
  } catch (const libsumo::TraCIException& e) {
    throw SimulationError(std::string("SUMO lost vehicle '") + id + "' right after moveToXY to (" +
                          std::to_string(front.x()) + ", " + std::to_string(front.y()) + "): " + e.what());
  }
}

void SumoBridge::remove_car(const std::string& id) {
  try {
    libsumo::Vehicle::remove(id);
  } catch (const libsumo::TraCIException&) {
    // Already gone: SUMO removed it on arrival during the last step.
  }
  controlled_.erase(id);
}

std::vector<SumoBridge::SumoVehicle> SumoBridge::sumo_vehicles() const {
  std::vector<SumoVehicle> out;
  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    const auto p = libsumo::Vehicle::getPosition(id);
    out.push_back({id, libsumo::Vehicle::getLaneID(id), libsumo::Vehicle::getLanePosition(id), Vec2(p.x, p.y)});
  }
  return out;
}

bool SumoBridge::sumo_has_vehicle(const std::string& id) const {
  const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

void SumoBridge::remove_all() {
  for (const auto& id : libsumo::Vehicle::getIDList()) libsumo::Vehicle::remove(id);
  // Vehicles SUMO does not list as running still hold their ids: one waiting for insertion, one
  // being teleported. Every id this bridge added and did not remove is removed too, so the same
  // ids can be added again (an env episode played twice in one process, from Python).
  std::vector<std::string> rest = libsumo::Simulation::getPendingVehicles();
  for (const auto& [id, car] : controlled_) rest.push_back(id);
  rest.insert(rest.end(), background_.begin(), background_.end());
  for (const auto& id : rest) {
    try {
      libsumo::Vehicle::remove(id);
    } catch (const libsumo::TraCIException&) {
      // already gone (removed above, or arrived)
    }
  }
  controlled_.clear();
  background_.clear();
}

void SumoBridge::add_background(const std::string& id, const std::vector<std::string>& route_edges) {
  libsumo::Vehicle::add(id, route_id(route_edges), "DEFAULT_VEHTYPE", "now", "best", "base", "max");
  background_.push_back(id);
}

void SumoBridge::read_background(std::vector<BackgroundCar>& out) const {
  out.clear();
  const std::vector<std::string> present = libsumo::Vehicle::getIDList();
  for (const std::string& id : background_) {
    if (std::find(present.begin(), present.end(), id) == present.end()) continue;
    BackgroundCar car;
    car.id = id;
    const auto p = libsumo::Vehicle::getPosition(id);
    car.heading_rad = heading_from_sumo_angle(libsumo::Vehicle::getAngle(id));
    car.length_m = libsumo::Vehicle::getLength(id);
    car.width_m = libsumo::Vehicle::getWidth(id);
    car.speed_mps = libsumo::Vehicle::getSpeed(id);
    car.centre_m = Vec2(p.x, p.y) - 0.5 * car.length_m * Vec2(std::cos(car.heading_rad), std::sin(car.heading_rad));
    out.push_back(car);
  }
}

void SumoBridge::step() {
  try {
    libsumo::Simulation::step();
  } catch (const std::exception& e) {
    throw SimulationError(std::string("SUMO step failed: ") + e.what());
  }
  // Background cars that arrived are gone from SUMO; forget them.
  if (!background_.empty()) {
    const std::vector<std::string> present = libsumo::Vehicle::getIDList();
    std::erase_if(background_, [&](const std::string& id) {
      return std::find(present.begin(), present.end(), id) == present.end();
    });
  }
}

double SumoBridge::time_s() const { return libsumo::Simulation::getTime(); }

}  // namespace starling
