#include "env/vehicle.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

void VehicleDef::validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(std::string("vehicle.") + name + " must be a positive number");
  };
  positive(length_m, "length_m");
  positive(width_m, "width_m");
  positive(wheelbase_m, "wheelbase_m");
  positive(max_steer_rad, "max_steer_rad");
  positive(max_accel_mps2, "max_accel_mps2");
  positive(max_brake_mps2, "max_brake_mps2");
  positive(max_speed_mps, "max_speed_mps");
  positive(dt_s, "dt_s");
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
  const double accel = accel_cmd >= 0 ? accel_cmd * def.max_accel_mps2 : accel_cmd * def.max_brake_mps2;
  VehicleState n = s;
  n.speed_mps = std::clamp(s.speed_mps + accel * def.dt_s, 0.0, def.max_speed_mps);
  n.steer_rad = steer_cmd * def.max_steer_rad;
  const double distance = 0.5 * (s.speed_mps + n.speed_mps) * def.dt_s;
  const double curvature = std::tan(n.steer_rad) / def.wheelbase_m;  // 1/m, positive = left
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

}  // namespace starling
