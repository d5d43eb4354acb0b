// scenario: the immutable model of a scenario: its manifest (scenario.ini), the road geometry read
// from the built net through the bridge (lanes, junction shapes, lane links), the drivable area,
// the spawn slots and the routes from every spawn lane to every reachable exit. Building it
// validates everything and reports problems as one InputError naming the file and the fix.
// Nothing here changes during an episode; Environment holds the mutable part.
#pragma once

#include "core/types.hpp"
#include "sim/sumo_bridge.hpp"

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

namespace starling {

struct ManifestDef {
  std::string name;
  std::filesystem::path dir;           // scenario directory
  std::filesystem::path net_file;      // absolute
  std::filesystem::path sumocfg_file;  // absolute
  int agents = 0;                      // agents at reset
  int horizon_steps = 1000;            // respawning stops after this step
  std::vector<std::string> spawn_lanes;
  int slots_per_lane = 6;
  double slot_spacing_m = 8.0;
  double first_slot_m = 4.0;  // distance from the lane's start to slot 0, the respawn slot
  std::vector<std::string> exit_edges;
};

// Manifest bounds: a car is 4.51 m long, so neighbouring slots closer than 5 m would overlap.
inline constexpr double kMinSlotSpacingM = 5.0;
inline constexpr int kMaxAgents = 1000;
inline constexpr int kMaxSlotsPerLane = 1000;
inline constexpr int kMaxHorizonSteps = 1'000'000;

// Parses <dir>/scenario.ini. Throws InputError on a missing or malformed manifest, naming the key
// and the fix: `name` must equal the folder's name; `net` and `sumocfg` must lie inside the folder;
// `net` must be a SUMO net (root element <net>); a <net-file> in the sumocfg must be that same net;
// agents in 1..kMaxAgents, slots_per_lane in 1..kMaxSlotsPerLane, slot_spacing_m >= kMinSlotSpacingM.
ManifestDef read_manifest(const std::filesystem::path& dir);

// A route's reference line: the centre line of the lane sequence from spawn lane to exit lane.
struct RouteLine {
  std::vector<Vec2> points;            // polyline
  std::vector<double> s_m;             // cumulative arc length at each point
  std::vector<int> lane_of_segment;    // for each segment, index into lanes
  std::vector<int> lanes;              // indices into Scenario::lanes(), in driving order
  std::vector<double> lane_end_s_m;    // arc length at the end of each of `lanes`
  std::vector<double> lane_turn_rad;   // heading change along each of `lanes` (+ = left)
  std::vector<std::string> edges;      // SUMO (non-internal) edges, for SUMO's route
  std::string exit_edge;
  std::vector<int> exit_lanes;         // indices into Scenario::lanes(): the exit edge's own lanes
  double exit_width_m = 0;             // total width of the exit edge
  double length_m() const { return s_m.empty() ? 0.0 : s_m.back(); }
  // Point and unit tangent at arc length s (clamped to the line).
  Vec2 point_at(double s) const;
  double tangent_at(double s) const;
};

struct SpawnSlot {
  int lane = 0;           // index into Scenario::lanes()
  int slot = 0;           // 0 = the respawn slot (most upstream)
  double s_m = 0;         // arc length along the lane
  Vec2 centre_m;
  double heading_rad = 0;
};

// Uniform-grid index over lane capsules (segment + half width), junction polygons and the strips
// between neighbouring lanes of one edge. The strips close the seams of the capsule union: two
// lanes of an edge touch along their shared boundary only on paper, and once SUMO's net file has
// rounded their shapes to 0.01 m a curved edge's capsules leave slivers of a few millimetres
// between them (measured on the roundabout's ring: up to 3.3 mm on 29% of its lane dividers), in
// which a car straddling the divider would be off the road. Each strip is the quadrilateral between
// the two lanes' centre lines over one segment, 1 mm longer at each end so that consecutive quads
// overlap (the whole band between them when their shapes have different point counts); it reaches
// into each lane's capsule along its spine, so the road gets no wider.
class DrivableArea {
 public:
  void build(const NetGeometry& net, double cell_m = 8.0);
  bool contains(const Vec2& p) const;
  // Index (into the net's junction_shapes) of a junction polygon containing p, else -1.
  int junction_at(const Vec2& p) const;
  // Index (into the net's lanes) of a lane whose capsule contains p, else -1; normal lanes first
  // when internal_too, normal lanes only otherwise.
  int lane_at(const Vec2& p, bool internal_too) const;

 private:
  struct Capsule { Vec2 a, b; double r2; int lane; bool internal; };
  std::int64_t key(const Vec2& p) const;
  double cell_m_ = 8.0;
  std::vector<Capsule> capsules_;
  std::vector<std::vector<Vec2>> polygons_;  // the junctions' (junction_count_ first), then the strips
  std::size_t junction_count_ = 0;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;  // >= 0 capsule, < 0 polygon (-1 - i)
};

class Scenario {
 public:
  // Validates the manifest against the net SUMO loaded and builds routes and slots.
  Scenario(ManifestDef manifest, const NetGeometry& net);

  const ManifestDef& manifest() const { return manifest_; }
  const std::vector<LaneGeometry>& lanes() const { return lanes_; }
  int lane_index(const std::string& id) const;  // -1 when absent
  const std::vector<SpawnSlot>& slots() const { return slots_; }
  int slot_count() const { return static_cast<int>(slots_.size()); }
  const std::vector<int>& spawn_lanes() const { return spawn_lanes_; }  // lane indices
  // Routes from spawn lane (index into spawn_lanes()) to each reachable exit.
  const std::vector<RouteLine>& routes_from(int spawn_lane) const { return routes_[spawn_lane]; }
  const DrivableArea& drivable() const { return drivable_; }
  // The lanes of the edges that run the opposite way beside `lane`'s edge, across its centre line
  // (anti-parallel, leftmost lanes adjacent): MetaDrive's continuous yellow line. Empty for
  // junction-internal lanes and for edges with no oncoming edge beside them.
  const std::vector<int>& opposite_lanes(int lane) const { return opposite_[static_cast<std::size_t>(lane)]; }
  // Whether p lies within `lane` (its centre line's capsule of half the lane width).
  bool lane_contains(int lane, const Vec2& p) const;
  const std::vector<std::string>& junction_ids() const { return junction_ids_; }
  // Where p is, for records: a normal lane's id, else a junction's id, else an internal lane's id,
  // else "" (off every lane and junction).
  std::string place_at(const Vec2& p) const;

 private:
  void find_opposite_lanes();
  RouteLine build_route(const std::vector<int>& lane_path) const;
  ManifestDef manifest_;
  std::vector<LaneGeometry> lanes_;
  std::unordered_map<std::string, int> lane_by_id_;
  std::vector<int> spawn_lanes_;
  std::vector<SpawnSlot> slots_;
  std::vector<std::vector<RouteLine>> routes_;
  DrivableArea drivable_;
  std::vector<std::vector<int>> opposite_;  // per lane
  std::vector<std::string> junction_ids_;
};

}  // namespace starling
