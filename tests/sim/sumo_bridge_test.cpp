// The bridge against SUMO's own readings of the committed intersection.
#include "scenario/scenario.hpp"
#include "core/errors.hpp"
#include "sim/sumo_bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace starling {
namespace {

SumoStartDef intersection() {
  const ManifestDef m = read_manifest(std::string(STARLING_SOURCE_DIR) + "/sumo_scenarios/intersection");
  return SumoStartDef{m.sumocfg_file, 1, 0.1, {}, m.net_file};
}

TEST(SumoBridge, HeadingAndSumoAngleConvert) {
  EXPECT_NEAR(sumo_angle_from_heading(0.0), 90.0, 1e-12);          // east
  EXPECT_NEAR(sumo_angle_from_heading(3.14159265358979 / 2), 0.0, 1e-9);  // north
  EXPECT_NEAR(sumo_angle_from_heading(3.14159265358979), 270.0, 1e-9);    // west
  EXPECT_NEAR(heading_from_sumo_angle(180.0), -3.14159265358979 / 2, 1e-9);  // south
}

TEST(SumoBridge, ReadsLaneGeometryAsTheNetFileStatesIt) {
  SumoBridge bridge(intersection());
  const NetGeometry net = bridge.read_geometry();
  // intersection.net.xml: <lane id="in_w_0" ... length="60.00" width="3.50" shape="-77.00,-5.25 -17.00,-5.25"/>
  bool found = false;
  for (const LaneGeometry& lane : net.lanes) {
    if (lane.id != "in_w_0") continue;
    found = true;
    EXPECT_EQ(lane.edge_id, "in_w");
    EXPECT_EQ(lane.index, 0);
    EXPECT_EQ(lane.lanes_in_edge, 2);
    EXPECT_NEAR(lane.width_m, 3.5, 1e-9);
    EXPECT_NEAR(lane.length_m, 60.0, 1e-6);
    ASSERT_EQ(lane.shape.size(), 2u);
    EXPECT_NEAR(lane.shape[0].x(), -77.0, 1e-6);
    EXPECT_NEAR(lane.shape[1].x(), -17.0, 1e-6);
    EXPECT_NEAR(lane.shape[0].y(), -5.25, 1e-6);
    EXPECT_EQ(lane.successors.size(), 4u);  // right, straight, left, U-turn
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(net.junction_shapes.size(), 5u);  // C and the 4 dead ends
}

TEST(SumoBridge, PlacingMirrorsTheCarIntoSumoAndRemovingTwiceIsHarmless) {
  SumoBridge bridge(intersection());
  bridge.add_car("a", {"in_w", "out_e"}, 4.51, 1.852);
  bridge.place_car("a", Vec2(-60.0, -5.25), 0.0, 5.0, 4.51);
  bridge.step();
  EXPECT_TRUE(bridge.sumo_has_vehicle("a"));
  bridge.remove_car("a");
  bridge.step();
  EXPECT_FALSE(bridge.sumo_has_vehicle("a"));
  EXPECT_NO_THROW(bridge.remove_car("a"));
}

TEST(SumoBridge, OneSimulationPerProcess) {
  SumoBridge first(intersection());
  EXPECT_THROW(SumoBridge second(intersection()), SimulationError);
}

}  // namespace
}  // namespace starling
