#include "env/environment.hpp"

#include "env/agent_state.hpp"

#include "core/errors.hpp"
#include "sim/sumo_bridge.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

namespace starling {

// ---- settings -------------------------------------------------------------------------------

void EnvDef::validate_settings(SettingNamer name) const {
  check_settings(*this, name);
  if (!(lidar_range_m > 0) || !std::isfinite(lidar_range_m)) throw InputError("lidar range must be positive");
  if (!(success_tolerance_m >= 0)) throw InputError("success tolerance must not be negative");
  if (!(progress_margin_m >= 0) || !std::isfinite(progress_margin_m))
    throw InputError("progress margin must be a non-negative number of metres, got " + std::to_string(progress_margin_m));
  if (!(spawn_jitter_long_m >= 0) || !(spawn_jitter_lat_m >= 0)) throw InputError("spawn jitter must not be negative");
  vehicle.validate(name);
  reward.validate();
}

void EnvDef::validate(const Scenario& scenario, SettingNamer name) const {
  validate_settings(name);
  const int n = resolved_agents(scenario);
  if (n > scenario.slot_count()) {
    throw InputError("agents = " + std::to_string(n) + " but scenario '" + scenario.manifest().name + "' has only " +
                     std::to_string(scenario.slot_count()) + " spawn slots; use --agents " +
                     std::to_string(scenario.slot_count()) + " or fewer");
  }
}

void RewardDef::validate() const {
  const auto finite = [](double v, const char* name) {
    if (!std::isfinite(v)) throw InputError(std::string("reward.") + name + " must be a finite number");
  };
  finite(driving_per_m, "driving_per_m");
  finite(speed, "speed");
  finite(success, "success");
  finite(crash_penalty, "crash_penalty");
  finite(out_penalty, "out_penalty");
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

RouteProjection track_on_route(const RouteLine& route, const Vec2& p, double prev_s_m, double back_m, double ahead_m) {
  const int n_seg = static_cast<int>(route.points.size()) - 1;
  const double lo_s = prev_s_m - back_m, hi_s = prev_s_m + ahead_m;
  // First segment that ends at or after lo_s.
  int i = static_cast<int>(std::lower_bound(route.s_m.begin() + 1, route.s_m.end(), lo_s) - route.s_m.begin()) - 1;
  i = std::clamp(i, 0, n_seg - 1);
  RouteProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (; i < n_seg && (route.s_m[i] <= hi_s || i == 0); ++i) {
    const Vec2 a = route.points[i], b = route.points[i + 1];
    const Vec2 ab = b - a;
    const double len = ab.norm();
    if (len <= 0) continue;
    // The window's part of this segment; the end segments extend past the line's ends.
    double t_lo = (lo_s - route.s_m[i]) / len, t_hi = (hi_s - route.s_m[i]) / len;
    if (i > 0) t_lo = std::max(t_lo, 0.0);
    if (i < n_seg - 1) t_hi = std::min(t_hi, 1.0);
    if (t_lo > t_hi) continue;
    const double t = std::clamp((p - a).dot(ab) / (len * len), t_lo, t_hi);
    const Vec2 q = a + t * ab;
    const Vec2 rel = p - q;
    const double d2 = rel.squaredNorm();
    if (d2 < best_d2 - 1e-12) {
      best_d2 = d2;
      best.segment = i;
      best.s_m = route.s_m[i] + t * len;
      best.tangent_rad = std::atan2(ab.y(), ab.x());
      const double cross = ab.x() * rel.y() - ab.y() * rel.x();
      best.lateral_m = (cross >= 0 ? 1.0 : -1.0) * std::sqrt(d2);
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
  // A teleport is a new start: the credited progress is re-based to the new position.
  a->record.spawn_s_m += a->proj.s_m - a->credited_s_m;
  a->credited_s_m = a->proj.s_m;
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
  a->proj = track_on_route(*a->route, centre, slot.s_m, std::abs(dlong_m) + 1.0, std::abs(dlong_m) + 1.0);
  a->credited_s_m = a->proj.s_m;
  a->record.spawn_s_m = a->proj.s_m;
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

// MetaDrive's population rule: a car spawns only while active + dying (wreck) cars are fewer
// than the agent count, and at most one per step, at the respawn slot (slot 0) of a random spawn
// lane whose 8 m x 3 m region is free.
void Environment::respawn(StepBatch& out) {
  int live = 0;
  for (const auto& a : rows_) live += a ? 1 : 0;
  if (live + static_cast<int>(wrecks_.size()) >= agents_) return;
  spawn_order_.resize(scenario_.spawn_lanes().size());
  for (std::size_t i = 0; i < spawn_order_.size(); ++i) spawn_order_[i] = static_cast<int>(i);
  std::shuffle(spawn_order_.begin(), spawn_order_.end(), rng_);
  const int slots_per_lane = scenario_.manifest().slots_per_lane;
  for (int k : spawn_order_) {
    const SpawnSlot& slot = scenario_.slots()[static_cast<std::size_t>(k * slots_per_lane)];
    if (!slot_free(slot)) continue;
    const int row = free_row();
    if (row < 0) return;
    spawn(slot, 0.0, 0.0, row, out);
    const Agent& a = *rows_[row];
    boxes_.push_back(vehicle_box(a.state, def_.vehicle));
    centres_.push_back(boxes_.back().centre);
    box_row_.push_back(row);
    box_kind_.push_back(BoxKind::Agent);
    return;
  }
}

void Environment::collect_boxes() {
  boxes_.clear();
  centres_.clear();
  box_row_.clear();
  box_kind_.clear();
  for (const auto& a : rows_) {
    if (!a) continue;
    boxes_.push_back(vehicle_box(a->state, def_.vehicle));
    box_row_.push_back(a->row);
    box_kind_.push_back(BoxKind::Agent);
  }
  for (const Wreck& w : wrecks_) {
    boxes_.push_back(w.box);
    box_row_.push_back(w.owner_row);
    box_kind_.push_back(BoxKind::Wreck);
  }
  if (def_.background_vph > 0) {
    bridge_.read_background(background_);
    for (const BackgroundCar& b : background_) {
      boxes_.push_back(Box{b.centre_m, b.heading_rad, 0.5 * b.length_m, 0.5 * b.width_m});
      box_row_.push_back(-1);
      box_kind_.push_back(BoxKind::Background);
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

// One env step, as a physics engine lists its step: every stage reads what the ones before it
// wrote, and the batch is complete only after the last.
void Environment::step(std::span<const Action> actions, StepBatch& out) {
  if (episode_done_) throw SimulationError("step() called on a finished episode; call reset() first");
  if (static_cast<int>(actions.size()) < capacity_) {
    throw SimulationError("step() needs one action per batch row (" + std::to_string(capacity_) + "), got " + std::to_string(actions.size()));
  }
  out.clear_step_fields();
  finished_.clear();
  std::fill(row_busy_.begin(), row_busy_.end(), std::uint8_t{0});
  ++step_;
  // A library's exception (std::bad_alloc, std::length_error, ...) leaves naming the stage, the
  // step and the episode; the stages' own SimulationErrors pass as they are.
  const auto at = [this](const char* stage) {
    return [this, stage] {
      return "env: " + std::string(stage) + " of env step " + std::to_string(step_) + " of env episode " +
             std::to_string(episode_) + " (" + std::to_string(cars_.size()) + " active agents, " +
             std::to_string(wrecks_.size()) + " wrecks)";
    };
  };
  with_context(at("advance (dynamics, SUMO)"), [&] { advance(actions); });
  with_context(at("decide_outcomes"), [&] { decide_outcomes(out); });
  with_context(at("build_neighbourhoods"), [&] { build_neighbourhoods(out); });
  with_context(at("assign_rewards"), [&] { assign_rewards(out); });
  with_context(at("retire"), [&] { retire(); });
  with_context(at("observe_and_respawn"), [&] { observe_and_respawn(out); });
}

// Stage 1: the dynamics of every live agent, mirrored into SUMO; wrecks age and leave; background
// traffic departs; SUMO steps; this step's footprints are collected.
void Environment::advance(std::span<const Action> actions) {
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
    a->step_distance_m = (centre - before).norm();
    a->record.distance_m += a->step_distance_m;
    a->outcome = -1;
    a->crash_with = "";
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
}

// Outside junctions the centre line is a boundary (MetaDrive's continuous yellow line): a corner
// in a lane of an edge that runs opposite to the car's route edge, or to the edge under its
// centre, is out. Junction interiors are free; lanes of the same direction stay crossable.
bool Environment::out_of_road(const Agent& a, const Box& box) const {
  const auto corners = box.corners();
  const DrivableArea& area = scenario_.drivable();
  for (const Vec2& c : corners) {
    if (!area.contains(c)) return true;
  }
  if (!def_.centre_line_boundary) return false;
  const int route_lane = a.route->lanes[static_cast<std::size_t>(a.route->lane_of_segment[static_cast<std::size_t>(a.proj.segment)])];
  const int centre_lane = area.junction_at(box.centre) >= 0 ? -1 : area.lane_at(box.centre, false);
  const auto opposite_of = [&](int lane) -> const std::vector<int>* {
    return lane < 0 || scenario_.opposite_lanes(lane).empty() ? nullptr : &scenario_.opposite_lanes(lane);
  };
  const std::vector<int>* by_route = opposite_of(route_lane);
  const std::vector<int>* by_centre = centre_lane == route_lane ? nullptr : opposite_of(centre_lane);
  if (!by_route && !by_centre) return false;
  // Each corner is looked up in the junctions once, and only when a centre line is near.
  for (const Vec2& c : corners) {
    if (area.junction_at(c) >= 0) continue;
    for (const std::vector<int>* opposite : {by_route, by_centre}) {
      if (!opposite) continue;
      for (int lane : *opposite) {
        if (scenario_.lane_contains(lane, c)) return true;
      }
    }
  }
  return false;
}

// Stage 2: where each agent is on its route (tracked within a window of what it can drive, the
// credited progress bounded by the distance it drove), and whether its agent-episode ends:
// crash > out > success > timeout.
void Environment::decide_outcomes(StepBatch& out) {
  const double crash_reach = 2.0 * Box{Vec2::Zero(), 0, 0.5 * def_.vehicle.length_m, 0.5 * def_.vehicle.width_m}.bounding_radius() + 0.5;
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (box_kind_[i] != BoxKind::Agent) continue;
    const int row = box_row_[i];
    Agent& a = *rows_[row];
    const Box& me = boxes_[i];
    const double reach = a.step_distance_m + def_.progress_margin_m;
    const double s_before = a.proj.s_m;
    a.proj = track_on_route(*a.route, me.centre, s_before, reach, reach);
    a.progress_m = std::clamp(a.proj.s_m - s_before, -a.step_distance_m, a.step_distance_m);
    a.credited_s_m += a.progress_m;

    // Crash: the footprint overlaps another; a moving agent is named before a wreck, a wreck
    // before background traffic.
    BoxKind hit = BoxKind::Background;
    bool crash = false;
    grid_.points_within(me.centre, crash_reach, scratch_, static_cast<int>(i));
    for (int j : scratch_) {
      const auto k = static_cast<std::size_t>(j);
      if (!boxes_overlap(me, boxes_[k])) continue;
      if (!crash || static_cast<int>(box_kind_[k]) < static_cast<int>(hit)) hit = box_kind_[k];
      crash = true;
    }
    const bool off_road = !crash && out_of_road(a, me);
    bool success = false;
    if (!crash && !off_road && a.proj.s_m >= a.route->length_m() - def_.success_tolerance_m) {
      for (int lane : a.route->exit_lanes) success = success || scenario_.lane_contains(lane, me.centre);
    }
    const bool timeout = a.age >= def_.max_agent_steps || step_ >= def_.hard_stop_steps;
    if (crash) {
      a.outcome = static_cast<int>(EpisodeOutcome::Crash);
      a.crash_with = hit == BoxKind::Agent ? "agent" : hit == BoxKind::Wreck ? "wreck" : "background";
    } else if (off_road) {
      a.outcome = static_cast<int>(EpisodeOutcome::Out);
    } else if (success) {
      a.outcome = static_cast<int>(EpisodeOutcome::Success);
    } else if (timeout) {
      a.outcome = static_cast<int>(EpisodeOutcome::Timeout);
    }
    if (a.outcome >= 0) {
      out.outcome[row] = static_cast<std::int8_t>(a.outcome);
      if (a.outcome == static_cast<int>(EpisodeOutcome::Timeout)) out.truncated[row] = 1;
      else out.terminated[row] = 1;
    }
  }
}

// Stage 3: neighbourhoods over the survivors of the step (CoPO computes them over the vehicles
// still active after done handling): an agent that ended is nobody's neighbour and has none.
void Environment::build_neighbourhoods(StepBatch& out) {
  agent_centres_.clear();
  agent_rows_.clear();
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (box_kind_[i] != BoxKind::Agent || out.outcome[box_row_[i]] >= 0) continue;
    agent_centres_.push_back(boxes_[i].centre);
    agent_rows_.push_back(box_row_[i]);
  }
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
}

// Stage 4: each agent's own reward (RewardDef); the terminal step's is replaced.
void Environment::assign_rewards(StepBatch& out) {
  const RewardDef& rd = def_.reward;
  for (auto& ap : rows_) {
    if (!ap) continue;
    Agent& a = *ap;
    double reward = rd.driving_per_m * a.progress_m + rd.speed * a.state.speed_mps / def_.vehicle.max_speed_mps;
    switch (a.outcome) {
      case static_cast<int>(EpisodeOutcome::Crash): reward = -rd.crash_penalty; break;
      case static_cast<int>(EpisodeOutcome::Out): reward = -rd.out_penalty; break;
      case static_cast<int>(EpisodeOutcome::Success): reward = rd.success; break;
      default: break;
    }
    out.reward[a.row] = static_cast<float>(reward);
    a.record.episode_return += static_cast<float>(reward);
    a.record.route_progress_m = a.credited_s_m;
    a.record.length_steps = a.age;
  }
}

// Stage 5: agents whose agent-episode ended are recorded; crashed, out and timed-out cars stay as
// wrecks for wreck_steps, successful ones leave at once.
void Environment::retire() {
  for (auto& ap : rows_) {
    if (!ap || ap->outcome < 0) continue;
    Agent& a = *ap;
    const Vec2 centre = vehicle_centre(a.state, def_.vehicle);
    a.record.outcome = static_cast<EpisodeOutcome>(a.outcome);
    a.record.end_x_m = centre.x();
    a.record.end_y_m = centre.y();
    a.record.end_place = scenario_.place_at(centre);
    a.record.crash_with = a.crash_with;
    finished_.push_back(a.record);
    if (a.record.outcome != EpisodeOutcome::Success && def_.wreck_steps > 0) {
      bridge_.place_car(a.sumo_id, centre, a.state.heading_rad, 0.0, def_.vehicle.length_m);
      wrecks_.push_back(Wreck{a.sumo_id, vehicle_box(a.state, def_.vehicle), def_.wreck_steps, a.row});
    } else {
      bridge_.remove_car(a.sumo_id);
    }
  }
}

// Stage 6: observations of every row that acted (the final one for the ended), the ended rows
// freed (reusable from the next step), at most one new car, and whether the episode is over.
void Environment::observe_and_respawn(StepBatch& out) {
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
    const Vec2 centre = vehicle_centre(a->state, def_.vehicle);
    a->record.outcome = EpisodeOutcome::Timeout;
    a->record.end_x_m = centre.x();
    a->record.end_y_m = centre.y();
    a->record.end_place = scenario_.place_at(centre);
    finished_.push_back(a->record);
  }
  rows_.clear();
  rows_.resize(static_cast<std::size_t>(capacity_));
  cars_.clear();
  episode_done_ = true;
}

}  // namespace starling
