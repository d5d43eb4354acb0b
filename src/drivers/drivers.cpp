// drivers: the random, idle and lane-keeper drivers (drivers.hpp).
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

RouteJunctions find_route_junctions(const Scenario& scenario, const RouteLine& route, double sample_m) {
  RouteJunctions j;
  const auto& lanes = scenario.lanes();
  const std::size_t n = route.lanes.size();
  for (std::size_t k = 0; k < n;) {
    if (!lanes[static_cast<std::size_t>(route.lanes[k])].internal) {
      ++k;
      continue;
    }
    const std::size_t first = k;
    while (k < n && lanes[static_cast<std::size_t>(route.lanes[k])].internal) ++k;
    const double s0 = first == 0 ? 0.0 : route.lane_end_s_m[first - 1];
    const double s1 = route.lane_end_s_m[k - 1];
    const int section = static_cast<int>(j.s0_m.size());
    j.s0_m.push_back(s0);
    j.s1_m.push_back(s1);
    const int count = std::max(1, static_cast<int>(std::ceil((s1 - s0) / sample_m)));
    std::size_t lane = first;
    for (int i = 0; i <= count; ++i) {
      const double s = s0 + (s1 - s0) * i / count;
      while (lane + 1 < k && s > route.lane_end_s_m[lane]) ++lane;
      j.samples.push_back(route.point_at(s));
      j.sample_s_m.push_back(s);
      j.sample_section.push_back(section);
      j.sample_lane.push_back(route.lanes[lane]);
    }
  }
  return j;
}

std::vector<RouteConflict> find_route_conflicts(const RouteJunctions& a, const RouteJunctions& b, double distance_m) {
  std::vector<RouteConflict> out;
  const double d2 = distance_m * distance_m;
  for (std::size_t ia = 0; ia < a.samples.size(); ++ia) {
    for (std::size_t ib = 0; ib < b.samples.size(); ++ib) {
      if (a.sample_lane[ia] == b.sample_lane[ib]) continue;  // same lane: following, IDM's job
      if ((a.samples[ia] - b.samples[ib]).squaredNorm() >= d2) continue;
      const int sa = a.sample_section[ia], sb = b.sample_section[ib];
      auto it = std::find_if(out.begin(), out.end(), [&](const RouteConflict& c) { return c.section_a == sa && c.section_b == sb; });
      if (it == out.end()) {
        out.push_back({sa, sb, a.sample_s_m[ia], a.sample_s_m[ia], b.sample_s_m[ib], b.sample_s_m[ib]});
      } else {
        it->a0_m = std::min(it->a0_m, a.sample_s_m[ia]);
        it->a1_m = std::max(it->a1_m, a.sample_s_m[ia]);
        it->b0_m = std::min(it->b0_m, b.sample_s_m[ib]);
        it->b1_m = std::max(it->b1_m, b.sample_s_m[ib]);
      }
    }
  }
  return out;
}

const RouteJunctions& LaneKeeperDriver::junctions_of(const Environment& env, const RouteLine* r) const {
  auto it = junctions_.find(r);
  if (it == junctions_.end()) it = junctions_.emplace(r, find_route_junctions(env.scenario(), *r, def_.conflict_sample_m)).first;
  return it->second;
}

const std::vector<RouteConflict>& LaneKeeperDriver::conflicts_of(const Environment& env, const RouteLine* a, const RouteLine* b) const {
  auto it = conflicts_.find({a, b});
  if (it != conflicts_.end()) return it->second;
  // Found once per unordered pair and mirrored, so both cars of a pair see the same areas.
  std::vector<RouteConflict> ab = find_route_conflicts(junctions_of(env, a), junctions_of(env, b), def_.conflict_distance_m);
  std::vector<RouteConflict> ba;
  ba.reserve(ab.size());
  for (const RouteConflict& c : ab) ba.push_back({c.section_b, c.section_a, c.b0_m, c.b1_m, c.a0_m, c.a1_m});
  conflicts_.emplace(std::make_pair(b, a), std::move(ba));
  return conflicts_.emplace(std::make_pair(a, b), std::move(ab)).first->second;
}

// Earliest arrival after dist_m from speed_mps, accelerating at start_accel up to the desired speed.
double LaneKeeperDriver::eta_s(double dist_m, double speed_mps) const {
  if (dist_m <= 0.0) return 0.0;
  const double a = def_.start_accel_mps2;
  const double v_cap = std::max(def_.desired_speed_mps, speed_mps);
  if (speed_mps >= v_cap) return dist_m / std::max(speed_mps, 1e-6);
  const double t1 = (v_cap - speed_mps) / a;
  const double d1 = 0.5 * (speed_mps + v_cap) * t1;
  if (dist_m >= d1) return t1 + (dist_m - d1) / v_cap;
  return (-speed_mps + std::sqrt(speed_mps * speed_mps + 2.0 * a * dist_m)) / a;
}

void LaneKeeperDriver::act(const Environment& env, const StepBatch& batch, std::span<Action> actions) {
  if (rows_.size() != static_cast<std::size_t>(batch.capacity)) rows_.resize(static_cast<std::size_t>(batch.capacity));
  const VehicleDef& v = env.def().vehicle;
  for (int r = 0; r < batch.capacity; ++r) {
    RowState& st = rows_[static_cast<std::size_t>(r)];
    if (!batch.alive[r]) {
      st.live = false;
      st.agent_id = -1;
      continue;
    }
    st.info = env.agent(r);
    if (st.info.agent_id != st.agent_id) {
      st.agent_id = st.info.agent_id;
      st.waited_s = 0.0;
      st.approaching = false;
    }
    st.live = true;
    st.centre = vehicle_centre(st.info.state, v);
  }
  for (int r = 0; r < batch.capacity; ++r) {
    if (batch.alive[r]) actions[r] = act_one(env, r);
  }
  // Waiting time, updated after every row decided (so no row sees another's update this step).
  for (int r = 0; r < batch.capacity; ++r) {
    RowState& st = rows_[static_cast<std::size_t>(r)];
    if (!st.live) continue;
    if (!st.approaching) st.waited_s = 0.0;
    else if (st.yielding && st.info.state.speed_mps < def_.waiting_speed_mps) st.waited_s += v.dt_s;
  }
}

bool LaneKeeperDriver::must_yield(const Environment& env, int row, double& stop_s) const {
  RowState& me = rows_[static_cast<std::size_t>(row)];
  me.approaching = false;
  const VehicleDef& vd = env.def().vehicle;
  const double half = 0.5 * vd.length_m;
  const RouteLine* A = me.info.route;
  const RouteJunctions& ja = junctions_of(env, A);
  const double s = me.info.projection.s_m, v = me.info.state.speed_mps;
  int k = -1;
  for (std::size_t i = 0; i < ja.s1_m.size(); ++i) {
    if (ja.s1_m[i] > s - half) {
      k = static_cast<int>(i);
      break;
    }
  }
  if (k < 0) return false;
  const double front = s + half;
  const double to_entry = ja.s0_m[static_cast<std::size_t>(k)] - front;
  if (to_entry < 0.0 || to_entry > def_.approach_range_m) return false;  // inside (priority) or far
  me.approaching = true;
  stop_s = ja.s0_m[static_cast<std::size_t>(k)] - def_.stop_margin_m;
  if (v * v / (2.0 * def_.hard_brake_mps2) > to_entry) return false;  // committed: cannot stop any more
  const bool impatient = me.waited_s >= def_.patience_s;
  const bool entered = !ja.s1_m.empty() && s - half > ja.s1_m[0];
  const double t_entry = eta_s(to_entry, v);
  const double reach2 = std::pow(2.0 * def_.approach_range_m + def_.scan_ahead_m, 2.0);

  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const RowState& o = rows_[j];
    if (!o.live || static_cast<int>(j) == row || o.info.route == A) continue;
    if ((o.centre - me.centre).squaredNorm() > reach2) continue;
    const RouteLine* B = o.info.route;
    const std::vector<RouteConflict>& cs = conflicts_of(env, A, B);
    if (cs.empty()) continue;
    const RouteJunctions& jb = junctions_of(env, B);
    const double sj = o.info.projection.s_m, vj = o.info.state.speed_mps, front_j = sj + half;
    for (const RouteConflict& c : cs) {
      if (c.section_a != k || sj - half > c.b1_m) continue;  // another junction, or it has cleared the area
      const double t_clear = eta_s(c.a1_m - (s - half), v);
      const double t_j = eta_s(c.b0_m - front_j, vj);
      if (t_j > t_clear + def_.clear_gap_s) continue;  // it arrives after I am through
      const double entry_j = jb.s0_m[static_cast<std::size_t>(c.section_b)];
      if (front_j > entry_j) return true;  // inside the junction: priority
      if (t_j > def_.horizon_s) continue;
      // It clears the area before I arrive (both estimates from its speed and mine).
      if (eta_s(c.a0_m - front, v) > eta_s(c.b1_m - (sj - half), vj) + def_.clear_gap_s) continue;
      const bool committed_j = vj * vj / (2.0 * def_.hard_brake_mps2) > entry_j - front_j;
      const bool impatient_j = o.waited_s >= def_.patience_s;
      const bool entered_j = sj - half > jb.s1_m[0];
      // Does j outrank me? (committed, entered, impatient -- the longer waiter first --, earlier
      // arrival at its entry, lower id): one key per car, not per conflict, so the order is total
      // and waiting cannot go round a cycle.
      const double t_entry_j = eta_s(entry_j - front_j, vj);
      bool outranks;
      if (committed_j) outranks = true;  // I am not committed (checked above)
      else if (entered_j != entered) outranks = entered_j;
      else if (impatient_j != impatient) outranks = impatient_j;
      else if (impatient && o.waited_s != me.waited_s) outranks = o.waited_s > me.waited_s;
      else if (t_entry_j != t_entry) outranks = t_entry_j < t_entry;
      else outranks = o.info.agent_id < me.info.agent_id;
      if (outranks) return true;
    }
  }

  // Anything that is not an agent (wreck, background car) standing in my junction's conflict area.
  const double r_me = 0.5 * vd.width_m + def_.occupant_margin_m;
  for (const Box& b : obstacles_) {
    if ((b.centre - me.centre).squaredNorm() > reach2) continue;
    bool agent = false;
    for (const RowState& o : rows_) {
      if (o.live && (o.centre - b.centre).squaredNorm() < 0.25) {
        agent = true;
        break;
      }
    }
    if (agent) continue;
    const double r = b.bounding_radius() + r_me;
    for (std::size_t i = 0; i < ja.samples.size(); ++i) {
      if (ja.sample_section[i] == k && (ja.samples[i] - b.centre).squaredNorm() < r * r) return true;
    }
  }
  return false;
}

// True when the obstacle b on my line is another agent that has me on its own line ahead as
// well and ranks above me by lower agent id: it sees me as its leader and stops, so I go.
// Without this, two cars crossing inside a junction each take the other for a standing leader
// and wait for ever.
bool LaneKeeperDriver::blocked_mutually(const Environment& env, int row, const AgentInfo& me, const Box& b) const {
  if (row >= static_cast<int>(rows_.size())) return false;
  for (const RowState& o : rows_) {
    if (!o.live || o.info.row == row || (o.centre - b.centre).squaredNorm() > 0.25) continue;
    if (o.info.agent_id < me.agent_id) return false;  // it has priority: I keep it as my leader
    const Vec2 my_centre = vehicle_centre(me.state, env.def().vehicle);
    const RouteProjection p = project_on_route(*o.info.route, my_centre, o.info.projection.segment);
    const double ahead = p.s_m - o.info.projection.s_m;
    return ahead > 0.0 && ahead <= def_.scan_ahead_m &&
           std::abs(p.lateral_m) <= def_.path_half_width_m + 0.5 * env.def().vehicle.width_m;
  }
  return false;
}

namespace {
// IDM acceleration toward a leader gap_m ahead (bumper to bumper) moving at leader_mps.
double idm_accel(const LaneKeeperDef& d, double a_max, double speed, double v_des, double gap_m, double leader_mps) {
  double accel = a_max * (1.0 - std::pow(speed / v_des, 4.0));
  if (std::isfinite(gap_m)) {
    const double dv = speed - leader_mps;
    const double s_star = d.min_gap_m + speed * d.time_headway_s + speed * dv / (2.0 * std::sqrt(a_max * d.comfort_brake_mps2));
    accel -= a_max * std::pow(std::max(s_star, 0.0) / std::max(gap_m, 0.1), 2.0);
  }
  return accel;
}
}  // namespace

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
    if (g < gap && def_.yield_at_junctions && blocked_mutually(env, row, a, b)) continue;
    if (g < gap) {
      gap = g;
      leader_speed = 0.0;  // conservative: treat obstacles as standing
    }
  }
  const double a_max = v.max_accel_mps2;
  double accel = idm_accel(def_, a_max, speed, v_des, gap, leader_speed);

  // Junction gap acceptance: a virtual standing obstacle at the stop line while yielding. The
  // IDM keeps min_gap_m to it, so the gap is measured to min_gap_m beyond the stop line.
  const bool tracked = def_.yield_at_junctions && row < static_cast<int>(rows_.size()) &&
                       rows_[static_cast<std::size_t>(row)].live && rows_[static_cast<std::size_t>(row)].agent_id == a.agent_id;
  if (tracked) {
    RowState& st = rows_[static_cast<std::size_t>(row)];
    double stop_s = 0.0;
    st.yielding = must_yield(env, row, stop_s);
    if (st.yielding) {
      const double stop_gap = stop_s - (a.projection.s_m + 0.5 * v.length_m) + def_.min_gap_m;
      accel = std::min(accel, idm_accel(def_, a_max, speed, v_des, stop_gap, 0.0));
    }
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
