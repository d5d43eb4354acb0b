// Kinematic bicycle model against closed-form results.
#include "env/vehicle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace starling {
namespace {

TEST(Vehicle, FullThrottleReachesAndHoldsTheSpeedLimit) {
  VehicleDef def;
  VehicleState s;
  const int steps_to_limit = static_cast<int>(std::ceil(def.max_speed_mps / (def.max_accel_mps2 * def.dt_s)));
  double x_expected = 0.0;
  for (int k = 1; k <= steps_to_limit + 50; ++k) {
    const double v0 = s.speed_mps;
    s = step_vehicle(s, Action{0.0, 1.0}, def);
    const double v_expected = std::min(k * def.max_accel_mps2 * def.dt_s, def.max_speed_mps);
    ASSERT_NEAR(s.speed_mps, v_expected, 1e-9) << "step " << k;
    x_expected += 0.5 * (v0 + v_expected) * def.dt_s;  // trapezoid: exact for piecewise-constant accel
    ASSERT_NEAR(s.rear_m.x(), x_expected, 1e-9);
    ASSERT_NEAR(s.rear_m.y(), 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(s.speed_mps, 80.0 / 3.6);
}

TEST(Vehicle, BrakeStopsWithoutReversing) {
  VehicleDef def;
  VehicleState s;
  s.speed_mps = 1.0;
  s = step_vehicle(s, Action{0.0, -1.0}, def);
  EXPECT_DOUBLE_EQ(s.speed_mps, std::max(0.0, 1.0 - def.max_brake_mps2 * def.dt_s));
  for (int k = 0; k < 10; ++k) s = step_vehicle(s, Action{0.0, -1.0}, def);
  EXPECT_EQ(s.speed_mps, 0.0);
}

TEST(Vehicle, ActionsAreClippedToUnitRange) {
  VehicleDef def;
  VehicleState a, b;
  a.speed_mps = b.speed_mps = 5.0;
  a = step_vehicle(a, Action{7.0, 3.0}, def);
  b = step_vehicle(b, Action{1.0, 1.0}, def);
  EXPECT_EQ(a.rear_m, b.rear_m);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_DOUBLE_EQ(a.steer_rad, def.max_steer_rad);
}

// At constant speed and steering angle the rear axle moves on a circle of radius L / tan(delta)
// about the point R to the left of the initial pose.
TEST(Vehicle, ConstantSteeringGivesTheBicycleTurningRadius) {
  VehicleDef def;
  for (double steering : {0.25, 0.5, -0.8, 1.0}) {
    const double delta = steering * def.max_steer_rad;
    const double radius = def.wheelbase_m / std::tan(std::abs(delta));
    VehicleState s;
    s.speed_mps = 8.0;
    s.heading_rad = 0.3;
    const double side = steering > 0 ? 1.0 : -1.0;
    const Vec2 centre = s.rear_m + side * radius * Vec2(-std::sin(s.heading_rad), std::cos(s.heading_rad));
    double turned = 0.0;
    for (int k = 0; k < 400; ++k) {
      const double h0 = s.heading_rad;
      s = step_vehicle(s, Action{steering, 0.0}, def);
      turned += wrap_angle(s.heading_rad - h0);
      ASSERT_NEAR((s.rear_m - centre).norm(), radius, 1e-9) << "steering " << steering << " step " << k;
    }
    // Heading turns by distance / radius.
    EXPECT_NEAR(std::abs(turned), 400 * 8.0 * def.dt_s / radius, 1e-9);
    EXPECT_NEAR(s.yaw_rate_radps, side * 8.0 / radius, 1e-9);
  }
}

TEST(Vehicle, FootprintCentreIsHalfAWheelbaseAhead) {
  VehicleDef def;
  VehicleState s;
  s.rear_m = Vec2(1.0, 2.0);
  s.heading_rad = kPi / 2;
  const Box b = vehicle_box(s, def);
  EXPECT_NEAR(b.centre.x(), 1.0, 1e-12);
  EXPECT_NEAR(b.centre.y(), 2.0 + def.wheelbase_m / 2, 1e-12);
  EXPECT_NEAR((rear_from_centre(b.centre, s.heading_rad, def) - s.rear_m).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(b.half_length_m, 4.51 / 2);
  EXPECT_DOUBLE_EQ(b.half_width_m, 1.852 / 2);
}

}  // namespace
}  // namespace starling
