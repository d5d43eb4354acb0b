// env: the controlled car's dynamics, a kinematic bicycle model integrated exactly over each
// control step (constant speed and steering within a step give an exact circular arc). The state
// is referenced at the rear axle; the footprint box is centred half a wheelbase ahead of it.
#pragma once

#include "core/types.hpp"
#include "geom/geometry.hpp"

namespace starling {

struct VehicleDef {
  double length_m = 4.51;          // footprint (MetaDrive static_default)
  double width_m = 1.852;
  double wheelbase_m = 2.47;       // front 1.052 + rear 1.417
  double max_steer_rad = 40.0 * kPi / 180.0;  // front-wheel angle at steering = +-1
  double max_accel_mps2 = 3.0;     // at acceleration = +1 (throttle)
  double max_brake_mps2 = 6.0;     // at acceleration = -1 (brake)
  double max_speed_mps = 80.0 / 3.6;  // 22.2 m/s; no reverse
  double dt_s = 0.1;               // control step (SUMO --step-length)

  void validate() const;  // throws InputError
};

struct VehicleState {
  Vec2 rear_m = Vec2::Zero();  // rear-axle centre, world frame
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double steer_rad = 0.0;      // front-wheel angle applied during the last step
  double yaw_rate_radps = 0.0; // during the last step
};

// Centre of the footprint box (half a wheelbase ahead of the rear axle).
Vec2 vehicle_centre(const VehicleState& s, const VehicleDef& def);
Box vehicle_box(const VehicleState& s, const VehicleDef& def);
// The rear-axle state whose footprint centre is at centre_m.
Vec2 rear_from_centre(const Vec2& centre_m, double heading_rad, const VehicleDef& def);

// Advances one control step: speed first (clipped to [0, max]), then the pose along the exact arc
// of radius wheelbase / tan(steer) at the mean speed of the step. Actions are clipped to [-1, 1].
VehicleState step_vehicle(const VehicleState& s, const Action& action, const VehicleDef& def);

}  // namespace starling
