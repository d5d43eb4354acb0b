// env: the controlled car's dynamics, a kinematic bicycle model integrated exactly over each
// control step (constant speed and steering within a step give an exact circular arc). The state
// is referenced at the rear axle; the footprint box is centred half a wheelbase ahead of it.
#pragma once

#include "core/setting.hpp"
#include "core/types.hpp"
#include "geom/geometry.hpp"

namespace starling {

// Every constant of the dynamics. Defaults port MetaDrive 0.2.5's `static_default` car where it has
// a counterpart (footprint, wheelbase, steering lock, speed limit, the brake's curve and the coast-
// down, both worked out from Bullet's raycast vehicle: docs/observation.md, "Vehicle dynamics
// compared with MetaDrive"); the throttle's 3 m/s^2 matches MetaDrive's 2.91 within 3%.
// The dynamics' settings a user may change, one row each (core/setting.hpp); the other fields
// of VehicleDef are MetaDrive's car and are not settings.
// Brake: deceleration max_brake_mps2 x min(1, |a1| / brake_knee) for a1 < 0, linear in |a1| up
// to the knee and saturated beyond it. The defaults are MetaDrive's Bullet brake, ~17.7 m/s^2
// saturated from |a1| ~ 0.65 (docs/observation.md, "Vehicle dynamics compared with MetaDrive",
// and the A/B that adopted it); brake_knee = 1 is linear throughout (Starling's first model:
// max_brake_mps2 = 6). Knee in (0, 1].
// Coast-down when the command gives no engine force (a1 = 0 exactly), as MetaDrive's rolling
// friction (brake value 2.0 with no engine force: 0.36 m/s^2); 0 = the car holds its speed.
// Optional tyre-friction limit, dimensionless; 0 = off (the pure kinematic model). When > 0
// (e.g. 0.9 = MetaDrive's wheel_friction): the longitudinal acceleration (throttle or brake) is
// capped at mu * g, and the lateral acceleration v^2 * curvature of the rear axle's path at
// mu * g by capping the path curvature at mu * g / v^2 (v = the step's mean speed), so a car
// steering harder than the tyres can hold follows a wider arc than the wheel angle asks
// (understeer).
#define STARLING_VEHICLE_SETTINGS(X)                                                                                   \
  X(max_brake_mps2, double, 17.7, "max-brake", "max_brake", "m/s^2", open_closed(0, 100),                               \
    "deceleration at full brake (reached at |acceleration| >= --brake-knee); MetaDrive's car brakes at ~17.7")         \
  X(brake_knee, double, 0.65, "brake-knee", "brake_knee", "", open_closed(0, 1),                                       \
    "|acceleration| action from which the brake is saturated: deceleration = max-brake x min(1, |a| / knee); "         \
    "1 = linear, MetaDrive ~0.65")                                                                                    \
  X(coast_decel_mps2, double, 0.36, "coast-decel", "coast_decel", "m/s^2", closed(0, 10),                               \
    "deceleration at acceleration = 0 exactly (no engine force): MetaDrive's rolling friction is 0.36; 0 = the car "  \
    "holds its speed")                                                                                                \
  X(friction_mu, double, 0.0, "friction-mu", "friction_mu", "", open_closed(0, 2).or_off(0),                            \
    "tyre friction coefficient: caps braking, throttle and cornering at mu x 9.81 m/s^2, so a car steering harder "    \
    "than its tyres hold follows a wider arc (0.9 = MetaDrive's wheel_friction; off: the pure kinematic model)")

struct VehicleDef {
  STARLING_SETTINGS(STARLING_VEHICLE_SETTINGS)  // max_brake_mps2, brake_knee, coast_decel_mps2, friction_mu
  double length_m = 4.51;          // m, footprint length (MetaDrive static_default)
  double width_m = 1.852;          // m, footprint width
  double wheelbase_m = 2.47;       // m, rear axle to front axle (MetaDrive front 1.052 + rear 1.417)
  double max_steer_rad = 40.0 * kPi / 180.0;  // rad, front-wheel angle at steering = +-1 (40 deg)
  double max_accel_mps2 = 3.0;     // m/s^2, acceleration at acceleration = +1 (throttle), linear in it
  double max_speed_mps = 80.0 / 3.6;  // m/s, speed limit (22.2 m/s = 80 km/h); no reverse
  double dt_s = 0.1;               // s, control step (SUMO --step-length)
  double gravity_mps2 = 9.81;      // m/s^2, g of the friction limit (unused while friction_mu = 0)

  // The rows' ranges, then the constants; InputError naming each setting as `name` spells it.
  void validate(SettingNamer name = setting_key) const;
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
// With friction_mu > 0 the acceleration and the arc's curvature are capped as VehicleDef says.
// Allocation-free.
VehicleState step_vehicle(const VehicleState& s, const Action& action, const VehicleDef& def);

// What a driver feels of a VehicleDef, measured by driving the model with step_vehicle (no closed
// forms), each manoeuvre from the default state on a straight, flat plane:
struct DriveFeel {
  double top_speed_mps = 0;    // speed held after 2000 steps of full throttle from rest
  double zero_to_50_s = 0;     // time from rest to 50 km/h at full throttle, interpolated within the
                               // step that crosses it (infinity if never reached)
  double stop_from_50_m = 0;   // distance the rear axle travels from 50 km/h at full brake to rest
  double stop_from_50_half_m = 0;  // the same at half brake (a1 = -0.5): shows the brake's curve
  double coast_10s_from_50_mps = 0;  // speed after 10 s at a1 = 0 from 50 km/h (13.89 = no coast-down)
  double turn_radius_20_m = 0; // radius of the footprint centre's circle at full left steering and
  double turn_radius_40_m = 0; // constant 20 / 40 km/h (zero acceleration), after one step to settle
};
DriveFeel measure_drive_feel(const VehicleDef& def);
// The footprint centre's steady turn radius at constant speed_mps and steering command (one figure
// of DriveFeel, for any speed): the circumcircle of three centre positions a third of a turn apart.
// The coast-down is left out (the speed is held), whatever def says.
double measure_turn_radius(const VehicleDef& def, double speed_mps, double steering);

}  // namespace starling
