#include "env/vehicle.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace starling {

void VehicleDef::validate(SettingNamer name) const {
  check_settings(*this, name);
  const auto positive = [](double v, const char* field) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(std::string("vehicle.") + field + " must be a positive number");
  };
  positive(length_m, "length_m");
  positive(width_m, "width_m");
  positive(wheelbase_m, "wheelbase_m");
  positive(max_steer_rad, "max_steer_rad");
  positive(max_accel_mps2, "max_accel_mps2");
  positive(max_speed_mps, "max_speed_mps");
  positive(dt_s, "dt_s");
  positive(gravity_mps2, "gravity_mps2");
  if (wheelbase_m >= length_m) throw InputError("vehicle.wheelbase_m must be shorter than vehicle.length_m");
  if (max_steer_rad >= kPi / 2) throw InputError("vehicle.max_steer_rad must be below pi/2");
}

Vec2 vehicle_centre(const VehicleState& s, const VehicleDef& def) {
  return s.rear_m + 0.5 * def.wheelbase_m * Vec2(std::cos(s.heading_rad), std::sin(s.heading_rad));
}

Box vehicle_box(const VehicleState& s, const VehicleDef& def) {
  return Box{vehicle_centre(s, def), s.heading_rad, 0.5 * def.length_m, 0.5 * def.width_m};
}

Vec2 rear_from_centre(const Vec2& centre_m, double heading_rad, const VehicleDef& def) {
  return centre_m - 0.5 * def.wheelbase_m * Vec2(std::cos(heading_rad), std::sin(heading_rad));
}

VehicleState step_vehicle(const VehicleState& s, const Action& action, const VehicleDef& def) {
  const double steer_cmd = std::clamp(action.steering, -1.0, 1.0);
  const double accel_cmd = std::clamp(action.acceleration, -1.0, 1.0);
  double accel = 0.0;
  if (accel_cmd > 0) {
    accel = accel_cmd * def.max_accel_mps2;
  } else if (accel_cmd < 0) {
    accel = -def.max_brake_mps2 * std::min(1.0, -accel_cmd / def.brake_knee);
  } else {
    accel = -def.coast_decel_mps2;  // no engine force: rolling friction (the speed clip stops it at 0)
  }
  const bool friction = def.friction_mu > 0;
  const double grip_mps2 = def.friction_mu * def.gravity_mps2;  // tyre limit, only used with friction
  if (friction) accel = std::clamp(accel, -grip_mps2, grip_mps2);
  VehicleState n = s;
  n.speed_mps = std::clamp(s.speed_mps + accel * def.dt_s, 0.0, def.max_speed_mps);
  n.steer_rad = steer_cmd * def.max_steer_rad;
  const double distance = 0.5 * (s.speed_mps + n.speed_mps) * def.dt_s;
  double curvature = std::tan(n.steer_rad) / def.wheelbase_m;  // 1/m, positive = left
  if (friction) {
    // Lateral acceleration v^2 * curvature at the step's mean speed capped at mu * g: understeer.
    const double v_mean = 0.5 * (s.speed_mps + n.speed_mps);
    const double v2 = v_mean * v_mean;
    if (v2 * std::abs(curvature) > grip_mps2) curvature = std::copysign(grip_mps2 / v2, curvature);
  }
  const double dtheta = distance * curvature;
  if (std::abs(dtheta) < 1e-9) {
    n.rear_m = s.rear_m + distance * Vec2(std::cos(s.heading_rad), std::sin(s.heading_rad));
  } else {
    const double radius = 1.0 / curvature;
    const double h0 = s.heading_rad, h1 = s.heading_rad + dtheta;
    n.rear_m = s.rear_m + radius * Vec2(std::sin(h1) - std::sin(h0), std::cos(h0) - std::cos(h1));
  }
  n.heading_rad = wrap_angle(s.heading_rad + dtheta);
  n.yaw_rate_radps = dtheta / def.dt_s;
  return n;
}

namespace {
constexpr double k50kmh = 50.0 / 3.6;
constexpr int kMaxSteps = 100000;  // a bound on every manoeuvre (10^4 s of model time at 0.1 s)
}  // namespace

double measure_turn_radius(const VehicleDef& def_in, double speed_mps, double steering) {
  // At constant speed: a1 = 0 holds it only without the coast-down.
  VehicleDef def = def_in;
  def.coast_decel_mps2 = 0.0;
  VehicleState s;
  s.speed_mps = speed_mps;
  s = step_vehicle(s, Action{steering, 0.0}, def);  // settle: the wheel angle applies at once
  // Heading change per step, measured; three centre positions a third of a turn apart.
  const VehicleState probe = step_vehicle(s, Action{steering, 0.0}, def);
  const double dtheta = std::abs(wrap_angle(probe.heading_rad - s.heading_rad));
  if (dtheta < 1e-12) return std::numeric_limits<double>::infinity();
  const int gap = std::clamp(static_cast<int>(std::lround((2.0 * kPi / 3.0) / dtheta)), 1, kMaxSteps);
  Vec2 p[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = vehicle_centre(s, def);
    for (int i = 0; i < gap && k < 2; ++i) s = step_vehicle(s, Action{steering, 0.0}, def);
  }
  const double a = (p[1] - p[0]).norm(), b = (p[2] - p[1]).norm(), c = (p[2] - p[0]).norm();
  const Vec2 u = p[1] - p[0], w = p[2] - p[0];
  const double twice_area = std::abs(u.x() * w.y() - u.y() * w.x());
  if (twice_area < 1e-12) return std::numeric_limits<double>::infinity();
  return a * b * c / (2.0 * twice_area);  // circumradius abc / (4 area)
}

DriveFeel measure_drive_feel(const VehicleDef& def) {
  def.validate();
  DriveFeel f;
  // Full throttle from rest: the first crossing of 50 km/h and the speed held at the end.
  {
    VehicleState s;
    f.zero_to_50_s = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= 2000; ++k) {
      const double v0 = s.speed_mps;
      s = step_vehicle(s, Action{0.0, 1.0}, def);
      if (v0 < k50kmh && s.speed_mps >= k50kmh && std::isinf(f.zero_to_50_s)) {
        // Speed is linear in time within a step (constant acceleration).
        f.zero_to_50_s = (k - 1 + (k50kmh - v0) / (s.speed_mps - v0)) * def.dt_s;
      }
    }
    f.top_speed_mps = s.speed_mps;
  }
  // Full and half brake from 50 km/h on a straight: the distance travelled until the car rests.
  const auto stop_from_50 = [&](double a1) {
    VehicleState s;
    s.speed_mps = k50kmh;
    for (int k = 0; k < kMaxSteps && s.speed_mps > 0; ++k) s = step_vehicle(s, Action{0.0, a1}, def);
    return (s.rear_m - VehicleState{}.rear_m).norm();
  };
  f.stop_from_50_m = stop_from_50(-1.0);
  f.stop_from_50_half_m = stop_from_50(-0.5);
  // Coasting (a1 = 0) from 50 km/h for 10 s.
  {
    VehicleState s;
    s.speed_mps = k50kmh;
    const int steps = static_cast<int>(std::lround(10.0 / def.dt_s));
    for (int k = 0; k < steps; ++k) s = step_vehicle(s, Action{0.0, 0.0}, def);
    f.coast_10s_from_50_mps = s.speed_mps;
  }
  f.turn_radius_20_m = measure_turn_radius(def, 20.0 / 3.6, 1.0);
  f.turn_radius_40_m = measure_turn_radius(def, 40.0 / 3.6, 1.0);
  return f;
}

}  // namespace starling
