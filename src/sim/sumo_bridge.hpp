// sim: the SUMO bridge, the only code in Starling that includes libsumo. It owns the one SUMO
// simulation a process may hold (libsumo allows one; parallelism means processes): starting it
// headless with fixed options, reading the road geometry, mirroring the testbed's cars into SUMO
// with moveToXY(keepRoute=2) + setSpeed, stepping, and SUMO background traffic. It decides
// nothing about outcomes: the environment's own geometry does.
#pragma once

#include "core/types.hpp"

#include <filesystem>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace starling {

struct LaneGeometry {
  std::string id;
  std::string edge_id;
  int index = 0;            // within its edge, 0 = rightmost
  int lanes_in_edge = 1;
  bool internal = false;    // a junction-internal lane (id starts with ':')
  double width_m = 0;
  double length_m = 0;
  double speed_mps = 0;
  std::vector<Vec2> shape;  // centre line, upstream to downstream
  std::vector<std::string> successors;  // lanes reachable by SUMO links (internal lane if any)
};

struct NetGeometry {
  std::vector<LaneGeometry> lanes;
  std::vector<std::vector<Vec2>> junction_shapes;  // polygons of every non-internal junction
  std::vector<std::string> junction_ids;           // parallel to junction_shapes
};

struct SumoStartDef {
  std::filesystem::path sumocfg;   // the scenario's .sumocfg
  std::uint64_t seed = 0;
  double step_length_s = 0.1;
  std::vector<std::string> extra_options;  // passed to SUMO verbatim, after the fixed ones
  std::filesystem::path net_file;  // the manifest's net, passed as --net-file (wins over the sumocfg's); empty = the sumocfg's
  // moveToXY's matchThreshold: SUMO maps a placed car onto the best lane among the edges within
  // this radius (libsumo Helper::moveToXYMap collects them from its edge tree, then rates every
  // lane of each). SUMO's default is 100 m, which on a large net makes every placement rate
  // dozens of lanes; a car the testbed drives is never more than a few metres from its lane.
  double match_radius_m = 100.0;
};

// A car SUMO drives itself (background traffic), as seen this step.
struct BackgroundCar {
  std::string id;
  Vec2 centre_m;
  double heading_rad;
  double speed_mps;
  double length_m;
  double width_m;
};

class SumoBridge {
 public:
  // Starts SUMO in process. Throws InputError when SUMO rejects the files or options (with SUMO's
  // own message), SimulationError when a simulation is already running in this process.
  explicit SumoBridge(const SumoStartDef& def);
  ~SumoBridge();
  SumoBridge(const SumoBridge&) = delete;
  SumoBridge& operator=(const SumoBridge&) = delete;

  std::string sumo_version() const;  // e.g. "SUMO v1_15_0+0000-..." as SUMO reports it
  NetGeometry read_geometry() const;

  // Controlled cars. route_edges is the SUMO edge list of the car's route.
  void add_car(const std::string& id, const std::vector<std::string>& route_edges, double length_m, double width_m);
  // Places the car with its geometric centre at centre_m, heading (world frame, ccw from +x).
  // SUMO removes a vehicle it thinks has arrived (moveToXY onto the end of an edge of its route);
  // such a car is re-inserted here, so the mirror never loses a car the testbed still drives.
  void place_car(const std::string& id, const Vec2& centre_m, double heading_rad, double speed_mps, double length_m);
  void remove_car(const std::string& id);
  // Whether SUMO currently holds the vehicle (for tests and diagnostics).
  bool sumo_has_vehicle(const std::string& id) const;
  // Every vehicle SUMO holds (controlled and background), as SUMO sees it: the lane it mapped the
  // vehicle onto ("" when none), the position along it and the front bumper's position. For the
  // tests of placement.
  struct SumoVehicle {
    std::string id, lane;
    double lane_pos_m = 0;
    Vec2 front_m;
  };
  std::vector<SumoVehicle> sumo_vehicles() const;
  void remove_all();

  // Background traffic: a SUMO-driven car on route_edges, departing now from the first lane.
  void add_background(const std::string& id, const std::vector<std::string>& route_edges);
  void read_background(std::vector<BackgroundCar>& out) const;

  void step();
  double time_s() const;

 private:
  std::string route_id(const std::vector<std::string>& edges);
  struct Controlled {
    std::string route_id;
    double length_m, width_m;
  };
  void insert_car(const std::string& id, const Controlled& car);
  std::unordered_map<std::string, Controlled> controlled_;
  std::vector<std::string> background_;
  std::vector<std::string> known_routes_;
  double match_radius_m_ = 100.0;
};

// Converts between the world heading (radians, ccw from +x) and SUMO's angle (degrees, cw from north).
double sumo_angle_from_heading(double heading_rad);
double heading_from_sumo_angle(double angle_deg);

}  // namespace starling
