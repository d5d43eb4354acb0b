// The drivable area: the union of lane capsules, junction polygons and the strips between
// neighbouring lanes of an edge, checked against the geometry it is built from.
#include "scenario/scenario.hpp"
#include "sim/sumo_bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace starling {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A net file states coordinates in 0.01 m.
double cm(double v) { return std::round(v * 100.0) / 100.0; }

// A left-turning arc lane of `radius` around the origin, from 0 to 50 degrees in 1-degree steps,
// its points rounded as netconvert writes them (the roundabout's ring lanes: 40.5 and 37.0 m).
LaneGeometry arc_lane(const std::string& edge, int index, double radius) {
  LaneGeometry l;
  l.edge_id = edge;
  l.id = edge + "_" + std::to_string(index);
  l.index = index;
  l.lanes_in_edge = 2;
  l.width_m = 3.5;
  for (int deg = 0; deg <= 50; ++deg) {
    const double a = deg * kPi / 180.0;
    l.shape.emplace_back(cm(radius * std::cos(a)), cm(radius * std::sin(a)));
  }
  return l;
}

Vec2 polar(double r, double deg) { return {r * std::cos(deg * kPi / 180.0), r * std::sin(deg * kPi / 180.0)}; }

// Points on the divider of the two lanes (radius 38.75 = 40.5 - 1.75 = 37.0 + 1.75), every
// 0.01 degree from 1 to 49 degrees, that the area leaves out.
int divider_points_outside(const DrivableArea& area) {
  int outside = 0;
  for (int k = 100; k <= 4900; ++k) outside += area.contains(polar(38.75, k / 100.0)) ? 0 : 1;
  return outside;
}

TEST(DrivableArea, RoundedCurvedLanesOfOneEdgeLeaveNoSeamBetweenThem) {
  // Control: the same two lanes as two separate edges get no strip, and their capsules alone
  // leave slivers on the divider (the seam this guards against exists in these shapes).
  NetGeometry apart;
  apart.lanes = {arc_lane("a", 0, 40.5), arc_lane("b", 1, 37.0)};
  DrivableArea capsules_only;
  capsules_only.build(apart);
  EXPECT_GT(divider_points_outside(capsules_only), 100);

  NetGeometry one_edge;
  one_edge.lanes = {arc_lane("ring", 0, 40.5), arc_lane("ring", 1, 37.0)};
  DrivableArea area;
  area.build(one_edge);
  EXPECT_EQ(divider_points_outside(area), 0);
  // The road is no wider for it: 1 cm beyond either outer edge (42.25 and 35.25 m) is off it, 1 cm
  // inside is on it, and no strip is taken for a junction.
  for (int k = 100; k <= 4900; k += 7) {
    const double deg = k / 100.0;
    EXPECT_FALSE(area.contains(polar(42.26, deg))) << deg;
    EXPECT_FALSE(area.contains(polar(35.24, deg))) << deg;
    EXPECT_TRUE(area.contains(polar(42.24, deg))) << deg;
    EXPECT_TRUE(area.contains(polar(35.26, deg))) << deg;
    EXPECT_EQ(area.junction_at(polar(38.75, deg)), -1);
  }
}

TEST(DrivableArea, LanesOfDifferentPointCountsAreJoinedByOneBand) {
  // Lane 1 of the edge sampled at 2-degree steps: the band between the two centre lines closes
  // the divider all the same.
  NetGeometry net;
  LaneGeometry outer = arc_lane("ring", 0, 40.5), inner = arc_lane("ring", 1, 37.0);
  std::vector<Vec2> coarse;
  for (std::size_t i = 0; i < inner.shape.size(); i += 2) coarse.push_back(inner.shape[i]);
  inner.shape = coarse;
  net.lanes = {outer, inner};
  DrivableArea area;
  area.build(net);
  // The coarse lane's own chords sag up to 37 (1 - cos 1 deg) = 5.6 mm inward; its capsule still
  // reaches 38.744 m, and the band covers the rest up to the outer lane's spine.
  EXPECT_EQ(divider_points_outside(area), 0);
  EXPECT_FALSE(area.contains(polar(42.26, 25.0)));
}

TEST(DrivableArea, EveryLaneDividerOfTheShippedScenariosIsOnTheRoad) {
  // Each scenario's net as SUMO reads it: every point of every divider between neighbouring lanes
  // of an edge (the midpoints of their centre lines, 20 per segment) lies in the drivable area.
  for (const char* name : {"roundabout", "intersection", "bottleneck", "grid"}) {
    SCOPED_TRACE(name);
    // libsumo holds one simulation per process: read each net in turn and close it.
    const ManifestDef m = read_manifest(std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/" + name);
    NetGeometry net;
    {
      SumoBridge bridge(SumoStartDef{m.sumocfg_file, 1, 0.1, {}, m.net_file});
      net = bridge.read_geometry();
    }
    DrivableArea area;
    area.build(net);
    std::map<std::pair<std::string, int>, const LaneGeometry*> lanes;
    for (const LaneGeometry& l : net.lanes) {
      if (!l.internal) lanes[{l.edge_id, l.index}] = &l;
    }
    int checked = 0, outside = 0;
    for (const auto& [key, right] : lanes) {
      const auto it = lanes.find({key.first, key.second + 1});
      if (it == lanes.end() || it->second->shape.size() != right->shape.size()) continue;
      const auto& a = right->shape;
      const auto& b = it->second->shape;
      for (std::size_t i = 1; i < a.size(); ++i) {
        for (int k = 0; k <= 20; ++k) {
          const double t = k / 20.0;
          const Vec2 p = 0.5 * ((a[i - 1] + t * (a[i] - a[i - 1])) + (b[i - 1] + t * (b[i] - b[i - 1])));
          ++checked;
          if (!area.contains(p)) {
            ++outside;
            ADD_FAILURE() << key.first << " segment " << i << " t " << t << " (" << p.x() << ", " << p.y() << ")";
          }
        }
      }
    }
    EXPECT_GT(checked, 0);
    EXPECT_EQ(outside, 0) << "of " << checked;
  }
}

}  // namespace
}  // namespace starling
