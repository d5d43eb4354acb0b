#include "drivers/drivers.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling {

void RandomDriver::act(const Environment&, const StepBatch& batch, std::span<Action> actions) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int r = 0; r < batch.capacity; ++r) {
    if (!batch.alive[r]) continue;
    actions[r].steering = u(rng_);
    actions[r].acceleration = u(rng_);
  }
}

void IdleDriver::act(const Environment&, const StepBatch& batch, std::span<Action> actions) {
  for (int r = 0; r < batch.capacity; ++r) {
    if (batch.alive[r]) actions[r] = Action{};
  }
}

void LaneKeeperDriver::act(const Environment& env, const StepBatch& batch, std::span<Action> actions) {
  for (int r = 0; r < batch.capacity; ++r) {
    if (batch.alive[r]) actions[r] = act_one(env, r);
  }
}

Action LaneKeeperDriver::act_one(const Environment& env, int row) const {
  const AgentInfo a = env.agent(row);
  const VehicleDef& v = env.def().vehicle;
  const RouteLine& route = *a.route;
  const double speed = a.state.speed_mps;

  // Steering: pure pursuit from the rear axle to a point on the line ahead.
  const double ld = std::max(def_.lookahead_min_m, def_.lookahead_gain_s * speed);
  const Vec2 target = route.point_at(a.projection.s_m + ld + 0.5 * v.wheelbase_m);
  const Vec2 rel = target - a.state.rear_m;
  const double alpha = wrap_angle(std::atan2(rel.y(), rel.x()) - a.state.heading_rad);
  const double steer = std::atan2(2.0 * v.wheelbase_m * std::sin(alpha), std::max(rel.norm(), 1e-3));

  // Desired speed: the lower of v0 and the curvature limit over the next stretch.
  double v_des = std::min(def_.desired_speed_mps, v.max_speed_mps);
  for (double ds = 2.0; ds <= 30.0; ds += 2.0) {
    const double s = a.projection.s_m + ds;
    if (s >= route.length_m()) break;
    const double dh = std::abs(wrap_angle(route.tangent_at(s + 1.0) - route.tangent_at(s - 1.0))) / 2.0;
    if (dh < 1e-4) continue;
    const double v_curve = std::sqrt(def_.max_lateral_accel_mps2 / dh);
    // Allow braking down to the curve speed over the distance to it.
    const double v_allow = std::sqrt(v_curve * v_curve + 2.0 * def_.comfort_brake_mps2 * std::max(ds - 2.0, 0.0));
    v_des = std::min(v_des, v_allow);
  }
  v_des = std::max(v_des, 1.0);

  // Leader: the nearest obstacle whose centre lies on my line ahead.
  env.obstacles_except(row, obstacles_);
  double gap = std::numeric_limits<double>::infinity();
  double leader_speed = 0.0;
  const Vec2 me = vehicle_centre(a.state, v);
  for (const Box& b : obstacles_) {
    if ((b.centre - me).squaredNorm() > def_.scan_ahead_m * def_.scan_ahead_m) continue;
    // Search the line for the obstacle's projection ahead of me.
    const RouteProjection p = project_on_route(route, b.centre, a.projection.segment);
    const double ahead = p.s_m - a.projection.s_m;
    if (ahead <= 0.0 || ahead > def_.scan_ahead_m) continue;
    if (std::abs(p.lateral_m) > def_.path_half_width_m + b.half_width_m) continue;
    const double g = ahead - 0.5 * v.length_m - b.half_length_m;
    if (g < gap) {
      gap = g;
      leader_speed = 0.0;  // conservative: treat obstacles as standing
    }
  }
  const double a_max = v.max_accel_mps2;
  double accel = a_max * (1.0 - std::pow(speed / v_des, 4.0));
  if (std::isfinite(gap)) {
    const double dv = speed - leader_speed;
    const double s_star = def_.min_gap_m + speed * def_.time_headway_s + speed * dv / (2.0 * std::sqrt(a_max * def_.comfort_brake_mps2));
    accel -= a_max * std::pow(s_star / std::max(gap, 0.1), 2.0);
  }
  Action out;
  out.steering = std::clamp(steer / v.max_steer_rad, -1.0, 1.0);
  out.acceleration = std::clamp(accel >= 0 ? accel / a_max : accel / v.max_brake_mps2, -1.0, 1.0);
  return out;
}

std::unique_ptr<Driver> make_driver(std::string_view name, std::uint64_t seed) {
  if (name == "random") return std::make_unique<RandomDriver>(seed);
  if (name == "idle") return std::make_unique<IdleDriver>();
  if (name == "lane-keeper") return std::make_unique<LaneKeeperDriver>();
  throw InputError("unknown driver '" + std::string(name) + "'; choose one of: random, idle, lane-keeper");
}

}  // namespace starling
