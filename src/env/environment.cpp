#include "env/environment.hpp"

#include "core/errors.hpp"
#include "sim/sumo_bridge.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

namespace starling {

// ---- settings -------------------------------------------------------------------------------

void EnvDef::validate(const Scenario& scenario) const {
  const int n = resolved_agents(scenario);
  if (agents < 0) throw InputError("agents must be at least 1 (0 means the manifest's " + std::to_string(scenario.manifest().agents) + "), got " + std::to_string(agents));
  if (n > scenario.slot_count()) {
    throw InputError("agents = " + std::to_string(n) + " but scenario '" + scenario.manifest().name + "' has only " +
                     std::to_string(scenario.slot_count()) + " spawn slots; use --agents " +
                     std::to_string(scenario.slot_count()) + " or fewer");
  }
  if (horizon_steps < 0) throw InputError("horizon must be at least 1 step (0 = the manifest's), got " + std::to_string(horizon_steps));
  if (max_agent_steps < 1) throw InputError("max-agent-steps must be at least 1, got " + std::to_string(max_agent_steps));
  if (hard_stop_steps < 1) throw InputError("hard-stop must be at least 1 step, got " + std::to_string(hard_stop_steps));
  if (wreck_steps < 0) throw InputError("wreck-steps must not be negative, got " + std::to_string(wreck_steps));
  if (!(neighbour_radius_m > 0) || !std::isfinite(neighbour_radius_m))
    throw InputError("neighbour radius must be a positive number of metres, got " + std::to_string(neighbour_radius_m));
  if (!(lidar_range_m > 0) || !std::isfinite(lidar_range_m)) throw InputError("lidar range must be positive");
  if (!(success_tolerance_m >= 0)) throw InputError("success tolerance must not be negative");
  if (!(spawn_jitter_long_m >= 0) || !(spawn_jitter_lat_m >= 0)) throw InputError("spawn jitter must not be negative");
  if (!(background_vph >= 0) || !std::isfinite(background_vph))
    throw InputError("background traffic must be 0 (off) or a positive rate in vehicles per hour, got " + std::to_string(background_vph));
  vehicle.validate();
}

// ---- route projection -----------------------------------------------------------------------

RouteProjection project_on_route(const RouteLine& route, const Vec2& p, int hint) {
  const int n_seg = static_cast<int>(route.points.size()) - 1;
  // A hint searches a window around the last segment (so a route that comes back near itself,
  // like a U-turn, is not confused); a negative hint searches the whole line.
  const int lo = hint < 0 ? 0 : std::max(0, hint - 3);
  const int hi = hint < 0 ? n_seg - 1 : std::min(n_seg - 1, hint + 40);
  RouteProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = lo; i <= hi; ++i) {
    const Vec2 a = route.points[i], b = route.points[i + 1];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * ab;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2 - 1e-12) {
      best_d2 = d2;
      best.segment = i;
      best.s_m = route.s_m[i] + t * std::sqrt(len2);
      best.tangent_rad = std::atan2(ab.y(), ab.x());
      const Vec2 rel = p - q;
      const double cross = ab.x() * rel.y() - ab.y() * rel.x();
      best.lateral_m = (cross >= 0 ? 1.0 : -1.0) * std::sqrt(d2);
    }
  }
  // Past either end of the line, extend the end segment so progress keeps counting.
  if (best.segment == n_seg - 1 || best.segment == 0) {
    const int i = best.segment;
    const Vec2 a = route.points[i], b = route.points[i + 1];
    const Vec2 u = (b - a).normalized();
    const double along = (p - a).dot(u);
    const double seg_len = (b - a).norm();
    if ((i == n_seg - 1 && along > seg_len) || (i == 0 && along < 0)) {
      best.s_m = route.s_m[i] + along;
      best.lateral_m = u.x() * (p - a).y() - u.y() * (p - a).x();
    }
  }
  return best;
}

// ---- agents ---------------------------------------------------------------------------------

namespace {
// SUMO vehicle ids: e<episode>_<kind><n>. (snprintf rather than string concatenation, on which
// GCC 12 raises a false -Wrestrict.)
std::string sumo_id(int episode, const char* kind, std::int64_t n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "e%d_%s%lld", episode, kind, static_cast<long long>(n));
  return buf;
}
}  // namespace

struct Environment::Agent {
  std::int64_t id = -1;
  int row = -1;
  std::string sumo_id;
  VehicleState state;
  const RouteLine* route = nullptr;
  RouteProjection proj;
  Action last_action;
  int age = 0;
  AgentEpisodeRecord record;
};

Environment::Environment(const Scenario& scenario, const EnvDef& def, SumoBridge& bridge)
    : scenario_(scenario), def_(def), bridge_(bridge) {
  def_.validate(scenario_);
  agents_ = def_.resolved_agents(scenario_);
  horizon_ = def_.resolved_horizon(scenario_);
  capacity_ = agents_ + static_cast<int>(scenario_.spawn_lanes().size());
  rows_.resize(static_cast<std::size_t>(capacity_));
  row_busy_.assign(static_cast<std::size_t>(capacity_), 0);
}

Environment::~Environment() = default;

int Environment::free_row() const {
  for (int r = 0; r < capacity_; ++r) {
    if (!rows_[r] && !row_busy_[r]) return r;
  }
  return -1;
}

AgentInfo Environment::agent(int row) const {
  const Agent* a = (row >= 0 && row < capacity_) ? rows_[row].get() : nullptr;
  if (!a) throw SimulationError("no live agent in row " + std::to_string(row));
  return AgentInfo{a->id, a->row, a->state, a->route, a->proj, a->age};
}

void Environment::teleport_agent(int row, const VehicleState& state) {
  Agent* a = (row >= 0 && row < capacity_) ? rows_[row].get() : nullptr;
  if (!a) throw SimulationError("no live agent in row " + std::to_string(row));
  a->state = state;
  a->proj = project_on_route(*a->route, vehicle_centre(state, def_.vehicle), -1);
  collect_boxes();
  grid_.build(centres_, std::max(def_.neighbour_radius_m, 5.0));
  refresh_cars();
}

void Environment::obstacles_except(int row, std::vector<Box>& out) const {
  out.clear();
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (box_row_[i] != row) out.push_back(boxes_[i]);
  }
}

void Environment::refresh_cars() {
  cars_.clear();
  for (const auto& a : rows_) {
    if (!a) continue;
    CarState c;
    c.agent_id = a->id;
    c.spawn_index = static_cast<int>(a->id);
    c.slot = a->row;
    c.position_m = vehicle_centre(a->state, def_.vehicle);
    c.heading_rad = a->state.heading_rad;
    c.velocity_mps = a->state.speed_mps * Vec2(std::cos(a->state.heading_rad), std::sin(a->state.heading_rad));
    cars_.push_back(c);
  }
}

void Environment::spawn(const SpawnSlot& slot, double dlong_m, double dlat_m, int row, StepBatch& out, int route) {
  const auto& routes = scenario_.routes_from(static_cast<int>(
      std::find(scenario_.spawn_lanes().begin(), scenario_.spawn_lanes().end(), slot.lane) - scenario_.spawn_lanes().begin()));
  std::uniform_int_distribution<std::size_t> pick(0, routes.size() - 1);
  auto a = std::make_unique<Agent>();
  a->id = next_agent_id_++;
  a->row = row;
  if (route >= static_cast<int>(routes.size())) throw SimulationError("route index out of range");
  a->route = &routes[route >= 0 ? static_cast<std::size_t>(route) : pick(rng_)];
  a->sumo_id = sumo_id(episode_, "agent", a->id);
  const Vec2 u(std::cos(slot.heading_rad), std::sin(slot.heading_rad));
  const Vec2 left(-u.y(), u.x());
  const Vec2 centre = slot.centre_m + dlong_m * u + dlat_m * left;
  a->state.heading_rad = slot.heading_rad;
  a->state.rear_m = rear_from_centre(centre, slot.heading_rad, def_.vehicle);
  a->proj = project_on_route(*a->route, centre, 0);
  a->record.env_episode = episode_;
  a->record.agent_id = a->id;
  a->record.spawn_index = static_cast<int>(a->id);
  a->record.spawn_lane = scenario_.lanes()[slot.lane].id;
  a->record.exit_edge = a->route->exit_edge;
  a->record.spawn_step = step_;
  bridge_.add_car(a->sumo_id, a->route->edges, def_.vehicle.length_m, def_.vehicle.width_m);
  bridge_.place_car(a->sumo_id, centre, slot.heading_rad, 0.0, def_.vehicle.length_m);
  out.agent_id[row] = a->id;
  out.alive[row] = 1;
  out.spawned[row] = 1;
  rows_[row] = std::move(a);
}

bool Environment::slot_free(const SpawnSlot& slot) const {
  const Box region{slot.centre_m, slot.heading_rad, 4.0, 1.5};  // 8 m x 3 m
  for (const Box& b : boxes_) {
    if (boxes_overlap(region, b)) return false;
  }
  return true;
}

void Environment::respawn(StepBatch& out) {
  int live = 0;
  for (const auto& a : rows_) live += a ? 1 : 0;
  if (live >= agents_) return;
  spawn_order_.resize(scenario_.spawn_lanes().size());
  for (std::size_t i = 0; i < spawn_order_.size(); ++i) spawn_order_[i] = static_cast<int>(i);
  std::shuffle(spawn_order_.begin(), spawn_order_.end(), rng_);
  const int slots_per_lane = scenario_.manifest().slots_per_lane;
  for (int k : spawn_order_) {
    if (live >= agents_) break;
    const SpawnSlot& slot = scenario_.slots()[static_cast<std::size_t>(k * slots_per_lane)];
    if (!slot_free(slot)) continue;
    const int row = free_row();
    if (row < 0) break;
    spawn(slot, 0.0, 0.0, row, out);
    const Agent& a = *rows_[row];
    boxes_.push_back(vehicle_box(a.state, def_.vehicle));
    centres_.push_back(boxes_.back().centre);
    box_row_.push_back(row);
    ++live;
  }
}

void Environment::collect_boxes() {
  boxes_.clear();
  centres_.clear();
  box_row_.clear();
  for (const auto& a : rows_) {
    if (!a) continue;
    boxes_.push_back(vehicle_box(a->state, def_.vehicle));
    box_row_.push_back(a->row);
  }
  for (const Wreck& w : wrecks_) {
    boxes_.push_back(w.box);
    box_row_.push_back(w.owner_row);
  }
  if (def_.background_vph > 0) {
    bridge_.read_background(background_);
    for (const BackgroundCar& b : background_) {
      boxes_.push_back(Box{b.centre_m, b.heading_rad, 0.5 * b.length_m, 0.5 * b.width_m});
      box_row_.push_back(-1);
    }
  }
  for (const Box& b : boxes_) centres_.push_back(b.centre);
}

// ---- reset and step -------------------------------------------------------------------------

void Environment::begin_episode(int episode, StepBatch& out) {
  if (out.capacity != capacity_ || out.obs_dim != obs_dim()) out.resize(capacity_, obs_dim());
  bridge_.remove_all();
  rows_.clear();
  rows_.resize(static_cast<std::size_t>(capacity_));
  std::fill(row_busy_.begin(), row_busy_.end(), std::uint8_t{0});
  wrecks_.clear();
  finished_.clear();
  episode_ = episode;
  step_ = 0;
  next_agent_id_ = 0;
  background_count_ = 0;
  episode_done_ = false;
  respawn_enabled_ = true;
  rng_.seed(def_.seed + static_cast<std::uint64_t>(episode));
  out.clear_step_fields();
  std::fill(out.agent_id.begin(), out.agent_id.end(), -1);
  std::fill(out.alive.begin(), out.alive.end(), std::uint8_t{0});
}

void Environment::finish_reset(StepBatch& out) {
  bridge_.step();
  collect_boxes();
  refresh_cars();
  grid_.build(centres_, std::max(def_.neighbour_radius_m, 5.0));
  for (int r = 0; r < capacity_; ++r) {
    if (rows_[r]) write_observation(r, out.obs_row(r));
  }
}

void Environment::reset(int episode, StepBatch& out) {
  begin_episode(episode, out);
  // Initial agents: distinct slots drawn without replacement, each jittered.
  std::vector<int> order(static_cast<std::size_t>(scenario_.slot_count()));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), rng_);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < agents_; ++k) {
    const double dl = def_.spawn_jitter_long_m * unit(rng_);
    const double dt = def_.spawn_jitter_lat_m * unit(rng_);
    spawn(scenario_.slots()[static_cast<std::size_t>(order[k])], dl, dt, k, out);
  }
  finish_reset(out);
}

void Environment::reset_with(int episode, std::span<const std::pair<int, int>> placements, StepBatch& out) {
  if (static_cast<int>(placements.size()) > capacity_) throw SimulationError("more placements than batch rows");
  begin_episode(episode, out);
  respawn_enabled_ = false;
  for (std::size_t k = 0; k < placements.size(); ++k) {
    const auto [slot, route] = placements[k];
    if (slot < 0 || slot >= scenario_.slot_count()) throw SimulationError("slot index out of range");
    spawn(scenario_.slots()[static_cast<std::size_t>(slot)], 0.0, 0.0, static_cast<int>(k), out, route);
  }
  finish_reset(out);
}

void Environment::step(std::span<const Action> actions, StepBatch& out) {
  if (episode_done_) throw SimulationError("step() called on a finished episode; call reset() first");
  if (static_cast<int>(actions.size()) < capacity_) {
    throw SimulationError("step() needs one action per batch row (" + std::to_string(capacity_) + "), got " + std::to_string(actions.size()));
  }
  out.clear_step_fields();
  finished_.clear();
  std::fill(row_busy_.begin(), row_busy_.end(), std::uint8_t{0});
  ++step_;

  // 1. Dynamics of every live agent, mirrored into SUMO; wrecks age.
  for (auto& a : rows_) {
    if (!a) continue;
    const Action& act = actions[a->row];
    if (!std::isfinite(act.steering) || !std::isfinite(act.acceleration)) {
      throw SimulationError("non-finite action for agent " + std::to_string(a->id) + " at step " + std::to_string(step_));
    }
    const Vec2 before = vehicle_centre(a->state, def_.vehicle);
    a->state = step_vehicle(a->state, act, def_.vehicle);
    a->last_action = Action{std::clamp(act.steering, -1.0, 1.0), std::clamp(act.acceleration, -1.0, 1.0)};
    const Vec2 centre = vehicle_centre(a->state, def_.vehicle);
    a->record.distance_m += (centre - before).norm();
    ++a->age;
    bridge_.place_car(a->sumo_id, centre, a->state.heading_rad, a->state.speed_mps, def_.vehicle.length_m);
  }
  for (Wreck& w : wrecks_) {
    --w.steps_left;
    w.owner_row = -1;
  }
  std::erase_if(wrecks_, [&](const Wreck& w) {
    if (w.steps_left > 0) return false;
    bridge_.remove_car(w.sumo_id);
    return true;
  });
  if (def_.background_vph > 0 && step_ < horizon_) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double p = def_.background_vph / 3600.0 * def_.vehicle.dt_s;
    for (std::size_t k = 0; k < scenario_.spawn_lanes().size(); ++k) {
      if (u01(rng_) >= p) continue;
      const auto& routes = scenario_.routes_from(static_cast<int>(k));
      std::uniform_int_distribution<std::size_t> pick(0, routes.size() - 1);
      bridge_.add_background(sumo_id(episode_, "bg", background_count_++), routes[pick(rng_)].edges);
    }
  }
  bridge_.step();
  collect_boxes();
  grid_.build(centres_, std::max(def_.neighbour_radius_m, 5.0));

  // 2. Outcome, reward and neighbourhood of every agent that acted.
  const double crash_reach = 2.0 * Box{Vec2::Zero(), 0, 0.5 * def_.vehicle.length_m, 0.5 * def_.vehicle.width_m}.bounding_radius() + 0.5;
  agent_centres_.clear();
  agent_rows_.clear();
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const int row = box_row_[i];
    if (row < 0) continue;
    Agent& a = *rows_[row];
    const Box& me = boxes_[i];
    const double s_before = a.proj.s_m;
    a.proj = project_on_route(*a.route, me.centre, a.proj.segment);
    const double progress = a.proj.s_m - s_before;

    bool crash = false;
    grid_.points_within(me.centre, crash_reach, scratch_, static_cast<int>(i));
    for (int j : scratch_) {
      if (boxes_overlap(me, boxes_[static_cast<std::size_t>(j)])) {
        crash = true;
        break;
      }
    }
    bool out_of_road = false;
    for (const Vec2& c : me.corners()) {
      if (!scenario_.drivable().contains(c)) {
        out_of_road = true;
        break;
      }
    }
    const bool success = a.proj.s_m >= a.route->length_m() - def_.success_tolerance_m &&
                         std::abs(a.proj.lateral_m) < a.route->exit_width_m;
    const bool timeout = a.age >= def_.max_agent_steps || step_ >= def_.hard_stop_steps;

    float reward = static_cast<float>(progress + 0.1 * a.state.speed_mps / def_.vehicle.max_speed_mps);
    int outcome = -1;
    if (crash) outcome = static_cast<int>(EpisodeOutcome::Crash), reward = -10.0f;
    else if (out_of_road) outcome = static_cast<int>(EpisodeOutcome::Out), reward = -10.0f;
    else if (success) outcome = static_cast<int>(EpisodeOutcome::Success), reward = 10.0f;
    else if (timeout) outcome = static_cast<int>(EpisodeOutcome::Timeout);
    out.reward[row] = reward;
    a.record.episode_return += reward;
    a.record.route_progress_m = a.proj.s_m;
    a.record.length_steps = a.age;
    if (outcome >= 0) {
      out.outcome[row] = static_cast<std::int8_t>(outcome);
      if (outcome == static_cast<int>(EpisodeOutcome::Timeout)) out.truncated[row] = 1;
      else out.terminated[row] = 1;
    }
    agent_centres_.push_back(me.centre);
    agent_rows_.push_back(row);
  }
  // Neighbourhoods over the agents that acted (just-ended ones included), CSR by row.
  agent_grid_.build(agent_centres_, def_.neighbour_radius_m);
  k_of_row_.assign(static_cast<std::size_t>(capacity_), -1);
  for (std::size_t k = 0; k < agent_rows_.size(); ++k) k_of_row_[static_cast<std::size_t>(agent_rows_[k])] = static_cast<int>(k);
  for (int r = 0; r < capacity_; ++r) {
    out.neighbour_offsets[r] = static_cast<int>(out.neighbour_rows.size());
    const int k = k_of_row_[static_cast<std::size_t>(r)];
    if (k < 0) continue;
    agent_grid_.neighbours_within(k, scratch_);
    for (int j : scratch_) out.neighbour_rows.push_back(agent_rows_[static_cast<std::size_t>(j)]);
  }
  out.neighbour_offsets[capacity_] = static_cast<int>(out.neighbour_rows.size());

  // 3. Ended agents leave their rows; crashed, out and timed-out cars stay as wrecks.
  for (int r = 0; r < capacity_; ++r) {
    if (!rows_[r] || out.outcome[r] < 0) continue;
    Agent& a = *rows_[r];
    a.record.outcome = static_cast<EpisodeOutcome>(out.outcome[r]);
    finished_.push_back(a.record);
    const auto outcome = a.record.outcome;
    if (outcome != EpisodeOutcome::Success && def_.wreck_steps > 0) {
      bridge_.place_car(a.sumo_id, vehicle_centre(a.state, def_.vehicle), a.state.heading_rad, 0.0, def_.vehicle.length_m);
      wrecks_.push_back(Wreck{a.sumo_id, vehicle_box(a.state, def_.vehicle), def_.wreck_steps, r});
    } else {
      bridge_.remove_car(a.sumo_id);
    }
  }

  // 4. Observations of every row that acted (final ones for the ended), then respawn.
  for (int r = 0; r < capacity_; ++r) {
    if (rows_[r]) write_observation(r, out.obs_row(r));
  }
  for (int r = 0; r < capacity_; ++r) {
    if (!rows_[r] || out.outcome[r] < 0) continue;
    rows_[r].reset();
    row_busy_[r] = 1;
    out.alive[r] = 0;
  }
  collect_boxes();
  if (respawn_enabled_ && step_ < horizon_ && step_ < def_.hard_stop_steps) {
    const std::size_t before = boxes_.size();
    respawn(out);
    if (boxes_.size() != before) {
      grid_.build(centres_, std::max(def_.neighbour_radius_m, 5.0));
      for (int r = 0; r < capacity_; ++r) {
        if (out.spawned[r]) write_observation(r, out.obs_row(r));
      }
    }
  }
  for (int r = 0; r < capacity_; ++r) {
    if (!rows_[r] && !row_busy_[r]) out.agent_id[r] = -1;
  }
  refresh_cars();
  bool any_alive = false;
  for (const auto& a : rows_) any_alive = any_alive || a != nullptr;
  episode_done_ = step_ >= def_.hard_stop_steps || ((step_ >= horizon_ || !respawn_enabled_) && !any_alive);
}

void Environment::truncate_episode() {
  finished_.clear();
  if (episode_done_) return;
  for (auto& a : rows_) {
    if (!a) continue;
    a->record.outcome = EpisodeOutcome::Timeout;
    finished_.push_back(a->record);
  }
  rows_.clear();
  rows_.resize(static_cast<std::size_t>(capacity_));
  cars_.clear();
  episode_done_ = true;
}

// ---- observation ----------------------------------------------------------------------------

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
