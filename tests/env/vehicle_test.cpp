// Kinematic bicycle model against closed-form results.
#include "env/vehicle.hpp"

#include "core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  def.coast_decel_mps2 = 0.0;  // a1 = 0 holds the speed: the arc at constant speed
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


// ---- Tyre-friction limit and the drive-feel figures, each against a closed form of its own. ----

constexpr double kG = 9.81;
constexpr double kV50 = 50.0 / 3.6, kV20 = 20.0 / 3.6, kV40 = 40.0 / 3.6;

// Footprint centre's radius for a rear-axle circle of radius r: the centre sits L/2 ahead along
// the tangent, so it is on a circle of radius sqrt(r^2 + (L/2)^2) about the same point.
double centre_radius(double rear_radius, double wheelbase) {
  return std::sqrt(rear_radius * rear_radius + 0.25 * wheelbase * wheelbase);
}

TEST(VehicleFriction, ValidateRefusesBadCoefficients) {
  for (double mu : {-0.1, 2.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    VehicleDef def;
    def.friction_mu = mu;
    EXPECT_THROW(def.validate(), InputError) << mu;
  }
  for (double mu : {0.0, 0.9, 2.0}) {
    VehicleDef def;
    def.friction_mu = mu;
    EXPECT_NO_THROW(def.validate()) << mu;
  }
  VehicleDef def;
  def.friction_mu = 0.9;
  def.gravity_mps2 = 0.0;
  EXPECT_THROW(def.validate(), InputError);
}

// While neither cap binds, friction on gives exactly the kinematic model's states.
TEST(VehicleFriction, NoEffectWhileTheTyresHold) {
  VehicleDef off, on;
  on.friction_mu = 2.0;  // 19.6 m/s^2: above 3 / 6 m/s^2, and above v^2 k at full lock below 7.6 m/s
  VehicleState a, b;
  for (int k = 0; k < 40; ++k) {
    const Action act{std::sin(0.3 * k), k < 12 ? 1.0 : -0.4};
    a = step_vehicle(a, act, off);
    b = step_vehicle(b, act, on);
    ASSERT_LT(a.speed_mps, 4.4);
    ASSERT_EQ(a.rear_m, b.rear_m) << k;
    ASSERT_EQ(a.heading_rad, b.heading_rad) << k;
    ASSERT_EQ(a.speed_mps, b.speed_mps) << k;
  }
}

TEST(VehicleFriction, BrakingIsCappedAtMuG) {
  VehicleDef def;
  def.max_brake_mps2 = 12.0;  // stronger than the tyres
  def.brake_knee = 1.0;       // linear in the command
  def.friction_mu = 0.5;      // 4.905 m/s^2
  VehicleState s;
  s.speed_mps = 10.0;
  s = step_vehicle(s, Action{0.0, -1.0}, def);
  EXPECT_NEAR(s.speed_mps, 10.0 - 0.5 * kG * def.dt_s, 1e-12);
  s = step_vehicle(s, Action{0.0, -0.2}, def);  // 2.4 m/s^2 < 4.905: linear in the command
  EXPECT_NEAR(s.speed_mps, 10.0 - 0.5 * kG * def.dt_s - 2.4 * def.dt_s, 1e-12);
  def.friction_mu = 0.2;  // 1.962 m/s^2 < max_accel 3: throttle is tyre-limited too
  s = step_vehicle(s, Action{0.0, 1.0}, def);
  EXPECT_NEAR(s.speed_mps, 10.0 - 0.5 * kG * def.dt_s - 2.4 * def.dt_s + 0.2 * kG * def.dt_s, 1e-12);
}

// At 40 km/h full lock asks for v^2 tan(40 deg) / L = 42 m/s^2; with mu = 0.9 the car turns at
// v^2 / (mu g) instead, its wheels still at full lock, and never exceeds mu g sideways.
TEST(VehicleFriction, SteeringBeyondGripUndersteers) {
  VehicleDef def;
  def.friction_mu = 0.9;
  def.coast_decel_mps2 = 0.0;  // constant speed
  VehicleState s;
  s.speed_mps = kV40;
  const double r = kV40 * kV40 / (0.9 * kG);
  const Vec2 centre(0.0, r);  // left turn from the origin heading +x
  for (int k = 0; k < 200; ++k) {
    s = step_vehicle(s, Action{1.0, 0.0}, def);
    ASSERT_NEAR((s.rear_m - centre).norm(), r, 1e-9) << k;
  }
  EXPECT_DOUBLE_EQ(s.steer_rad, def.max_steer_rad);
  EXPECT_NEAR(s.yaw_rate_radps * s.speed_mps, 0.9 * kG, 1e-9);
  // Any action sequence: lateral acceleration (mean speed x yaw rate) stays within mu g.
  VehicleState t;
  for (int k = 0; k < 600; ++k) {
    const double v0 = t.speed_mps;
    t = step_vehicle(t, Action{std::cos(0.07 * k), std::sin(0.05 * k)}, def);
    ASSERT_LE(std::abs(0.5 * (v0 + t.speed_mps) * t.yaw_rate_radps), 0.9 * kG + 1e-9) << k;
  }
}

TEST(DriveFeel, DefaultModelMatchesClosedForms) {
  const VehicleDef def;
  const DriveFeel f = measure_drive_feel(def);
  EXPECT_NEAR(f.top_speed_mps, 80.0 / 3.6, 1e-9);
  EXPECT_NEAR(f.zero_to_50_s, kV50 / 3.0, def.dt_s);  // v / a, within one step
  // v^2 / 2b at the saturated brake, within a step's travel; half brake: b x min(1, 0.5 / knee).
  EXPECT_NEAR(f.stop_from_50_m, kV50 * kV50 / (2 * def.max_brake_mps2), kV50 * def.dt_s);
  const double half = def.max_brake_mps2 * std::min(1.0, 0.5 / def.brake_knee);
  EXPECT_NEAR(f.stop_from_50_half_m, kV50 * kV50 / (2 * half), kV50 * def.dt_s);
  EXPECT_NEAR(f.coast_10s_from_50_mps, std::max(0.0, kV50 - 10.0 * def.coast_decel_mps2), 1e-9);
  const double geometric = centre_radius(2.47 / std::tan(40.0 * kPi / 180.0), 2.47);  // 3.19 m
  EXPECT_NEAR(f.turn_radius_20_m, geometric, 1e-6);
  EXPECT_NEAR(f.turn_radius_40_m, geometric, 1e-6);
}

TEST(DriveFeel, FrictionWidensTheTurnsButNotThePedals) {
  VehicleDef def;
  def.friction_mu = 0.9;
  def.max_brake_mps2 = 6.0;
  def.brake_knee = 1.0;
  const DriveFeel f = measure_drive_feel(def);
  // 3 and 6 m/s^2 are both below 0.9 g = 8.83 m/s^2: the pedals are untouched.
  EXPECT_NEAR(f.top_speed_mps, 80.0 / 3.6, 1e-9);
  EXPECT_NEAR(f.zero_to_50_s, kV50 / 3.0, def.dt_s);
  EXPECT_NEAR(f.stop_from_50_m, kV50 * kV50 / (2 * 6.0), kV50 * def.dt_s);
  const double geometric_rear = 2.47 / std::tan(40.0 * kPi / 180.0);
  for (const auto& [v, measured] : {std::pair{kV20, f.turn_radius_20_m}, std::pair{kV40, f.turn_radius_40_m}}) {
    const double friction_rear = v * v / (0.9 * kG);
    ASSERT_GE(friction_rear, geometric_rear);  // at both speeds the tyres, not the wheel angle, set the arc
    EXPECT_NEAR(measured, centre_radius(friction_rear, 2.47), 1e-6) << v;
  }
  EXPECT_GT(f.turn_radius_40_m, 13.9);  // ~ v^2 / (mu g) = 13.98 m
  // A brake stronger than the tyres stops in v^2 / (2 mu g).
  def.max_brake_mps2 = 20.0;
  EXPECT_NEAR(measure_drive_feel(def).stop_from_50_m, kV50 * kV50 / (2 * 0.9 * kG), kV50 * def.dt_s);
}

// MetaDrive's brake (docs/observation.md): 17.7 m/s^2 saturated from |a1| = 0.65, linear below it.
TEST(Vehicle, BrakeIsLinearUpToTheKneeThenSaturated) {
  VehicleDef def;
  def.max_brake_mps2 = 17.7;
  def.brake_knee = 0.65;
  def.coast_decel_mps2 = 0.36;
  for (const double a1 : {-0.05, -0.3, -0.6, -0.65, -0.8, -1.0, -3.0}) {
    VehicleState s;
    s.speed_mps = 20.0;
    const double decel = std::abs(a1) < 0.65 ? 17.7 * std::abs(a1) / 0.65 : 17.7;  // by hand
    EXPECT_NEAR(step_vehicle(s, Action{0.0, a1}, def).speed_mps, 20.0 - decel * 0.1, 1e-12) << a1;
  }
  // No reverse: a brake that would overshoot rests at 0.
  VehicleState slow;
  slow.speed_mps = 0.5;
  EXPECT_EQ(step_vehicle(slow, Action{0.0, -1.0}, def).speed_mps, 0.0);
  // Stopping from 50 km/h: v^2 / 2b with b = 17.7 (5.45 m) and at half brake b = 17.7 x 0.5 / 0.65.
  const DriveFeel f = measure_drive_feel(def);
  EXPECT_NEAR(f.stop_from_50_m, kV50 * kV50 / (2 * 17.7), kV50 * def.dt_s);
  EXPECT_NEAR(f.stop_from_50_half_m, kV50 * kV50 / (2 * 17.7 * 0.5 / 0.65), kV50 * def.dt_s);
  EXPECT_LT(f.stop_from_50_m, 6.0);
}

// The coast-down acts only when the command gives no engine force (a1 = 0), as MetaDrive's
// rolling friction; any throttle replaces it, and it stops at rest.
TEST(Vehicle, CoastDownOnlyAtZeroAcceleration) {
  VehicleDef def;
  def.coast_decel_mps2 = 0.36;
  VehicleState s;
  s.speed_mps = 10.0;
  EXPECT_NEAR(step_vehicle(s, Action{0.0, 0.0}, def).speed_mps, 10.0 - 0.036, 1e-12);
  EXPECT_NEAR(step_vehicle(s, Action{0.0, 1e-6}, def).speed_mps, 10.0 + 1e-6 * def.max_accel_mps2 * 0.1, 1e-12);
  // 10 s of coasting from 50 km/h loses 3.6 m/s; from 2 m/s it rests after 5.6 s and stays at 0.
  EXPECT_NEAR(measure_drive_feel(def).coast_10s_from_50_mps, kV50 - 3.6, 1e-9);
  VehicleState t;
  t.speed_mps = 2.0;
  for (int k = 0; k < 100; ++k) t = step_vehicle(t, Action{0.0, 0.0}, def);
  EXPECT_EQ(t.speed_mps, 0.0);
  // Off: the speed is held.
  def.coast_decel_mps2 = 0.0;
  EXPECT_EQ(step_vehicle(s, Action{0.0, 0.0}, def).speed_mps, 10.0);
}

TEST(Vehicle, BrakeKneeAndCoastAreRangeChecked) {
  for (const double knee : {0.0, -0.5, 1.0001, std::nan("")}) {
    VehicleDef def;
    def.brake_knee = knee;
    EXPECT_THROW(def.validate(), InputError) << knee;
  }
  for (const double coast : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    VehicleDef def;
    def.coast_decel_mps2 = coast;
    EXPECT_THROW(def.validate(), InputError) << coast;
  }
  VehicleDef ok;
  ok.brake_knee = 1.0;
  ok.coast_decel_mps2 = 0.0;
  EXPECT_NO_THROW(ok.validate());
}

TEST(DriveFeel, ASlowCarNeverReachesFifty) {
  VehicleDef def;
  def.max_speed_mps = 10.0;
  const DriveFeel f = measure_drive_feel(def);
  EXPECT_TRUE(std::isinf(f.zero_to_50_s));
  EXPECT_NEAR(f.top_speed_mps, 10.0, 1e-12);
}

}  // namespace
}  // namespace starling
