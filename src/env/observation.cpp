// env: the observation writer. Every value is in [0, 1]; docs/observation.md documents each field
// (ObservationLayout gives the offsets). It reads the agent's state, its tracked route projection
// and this step's footprints; it changes nothing.
#include "env/agent_state.hpp"
#include "env/environment.hpp"

#include <algorithm>
#include <cmath>

namespace starling {


namespace {
inline float unit01(double x) { return static_cast<float>(std::clamp(x, 0.0, 1.0)); }
inline float signed01(double x) { return static_cast<float>((std::clamp(x, -1.0, 1.0) + 1.0) * 0.5); }
}  // namespace

void Environment::write_observation(int row, float* obs) const {
  using L = ObservationLayout;
  const Agent& a = *rows_[row];
  const VehicleDef& v = def_.vehicle;
  const RouteLine& route = *a.route;
  const RouteProjection& p = a.proj;
  const int lane_k = route.lane_of_segment[static_cast<std::size_t>(p.segment)];
  const LaneGeometry& lane = scenario_.lanes()[static_cast<std::size_t>(route.lanes[static_cast<std::size_t>(lane_k)])];

  // Ego state.
  float* e = obs + L::kEgoOffset;
  e[0] = signed01(wrap_angle(a.state.heading_rad - p.tangent_rad) / kPi);
  e[1] = unit01(a.state.speed_mps / v.max_speed_mps);
  e[2] = signed01(a.state.steer_rad / v.max_steer_rad);
  e[3] = signed01(a.last_action.acceleration);
  e[4] = signed01(a.last_action.steering);
  e[5] = signed01(a.state.yaw_rate_radps * v.dt_s / 0.1);

  // Road boundaries of the current edge, measured from the car's centre.
  const double w = lane.width_m;
  const double right = p.lateral_m + 0.5 * w + lane.index * w;
  const double left = (lane.lanes_in_edge - 1 - lane.index) * w + 0.5 * w - p.lateral_m;
  obs[L::kBoundaryOffset + 0] = unit01(left / L::kBoundaryNormM);
  obs[L::kBoundaryOffset + 1] = unit01(right / L::kBoundaryNormM);
  obs[L::kLateralOffset] = signed01(2.0 * p.lateral_m / w);

  // Navigation: the ends of the current and the next lane of the route, in the car's frame.
  const Vec2 centre = vehicle_centre(a.state, v);
  const Vec2 fwd(std::cos(a.state.heading_rad), std::sin(a.state.heading_rad));
  const Vec2 side(-fwd.y(), fwd.x());
  const int n_lanes = static_cast<int>(route.lanes.size());
  for (int c = 0; c < 2; ++c) {
    const int k = std::min(lane_k + c, n_lanes - 1);
    const Vec2 d = route.point_at(route.lane_end_s_m[static_cast<std::size_t>(k)]) - centre;
    const double turn = route.lane_turn_rad[static_cast<std::size_t>(k)];
    const double len = route.lane_end_s_m[static_cast<std::size_t>(k)] - (k > 0 ? route.lane_end_s_m[static_cast<std::size_t>(k - 1)] : 0.0);
    const double radius = std::abs(turn) > 1e-3 ? len / std::abs(turn) : 1e9;
    float* n = obs + L::kNavigationOffset + 5 * c;
    n[0] = signed01(d.dot(fwd) / L::kNavigationNormM);
    n[1] = signed01(d.dot(side) / L::kNavigationNormM);
    n[2] = unit01(radius / 100.0);
    n[3] = turn > 0.01 ? 1.0f : (turn < -0.01 ? 0.0f : 0.5f);
    n[4] = unit01(std::abs(turn) / kPi);
  }

  // LiDAR: 72 rays from the centre, 5 degrees apart starting straight ahead, against other boxes.
  float* lidar = obs + L::kLidarOffset;
  std::fill(lidar, lidar + L::kLidar, 1.0f);
  const double range = def_.lidar_range_m;
  const double reach = range + std::hypot(0.5 * v.length_m, 0.5 * v.width_m) + 1.0;
  grid_.points_within(centre, reach, scratch_);
  for (int j : scratch_) {
    if (box_row_[static_cast<std::size_t>(j)] == row) continue;
    const Box& b = boxes_[static_cast<std::size_t>(j)];
    const Vec2 rel = b.centre - centre;
    const double dist = rel.norm();
    int k0 = 0, k1 = L::kLidar - 1;
    if (dist > b.bounding_radius() + 1e-6) {
      // Only the rays inside the angular span of the box's corners can hit it.
      const double mid = std::atan2(rel.y(), rel.x()) - a.state.heading_rad;
      double lo = 0, hi = 0;
      for (const Vec2& cnr : b.corners()) {
        const Vec2 rc = cnr - centre;
        const double ang = wrap_angle(std::atan2(rc.y(), rc.x()) - a.state.heading_rad - mid);
        lo = std::min(lo, ang);
        hi = std::max(hi, ang);
      }
      k0 = static_cast<int>(std::ceil((mid + lo) / L::kLidarStepRad - 1e-9));
      k1 = static_cast<int>(std::floor((mid + hi) / L::kLidarStepRad + 1e-9));
    }
    for (int kk = k0; kk <= k1; ++kk) {
      const int k = ((kk % L::kLidar) + L::kLidar) % L::kLidar;
      const double ang = a.state.heading_rad + k * L::kLidarStepRad;
      const auto hit = ray_box_distance(centre, Vec2(std::cos(ang), std::sin(ang)), b, range);
      if (hit) lidar[k] = std::min(lidar[k], static_cast<float>(*hit / range));
    }
  }
}

}  // namespace starling
