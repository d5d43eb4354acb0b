#include "attack/attacker.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace starling {

namespace {

// Below this speed (m/s) a velocity has no usable direction; human-like falls back to headings.
constexpr double kMinSpeedMps = 1e-6;
// Random action grid: 500 evenly spaced points of [-1, 1], ends included.
constexpr std::uint64_t kGridPoints = 500;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double grid_value(std::uint64_t k) {
  return -1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(kGridPoints - 1);
}

double clip_unit(double x) { return std::clamp(x, -1.0, 1.0); }

Vec2 unit_heading(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad)}; }

}  // namespace

// ---- settings --------------------------------------------------------------------------------

void AttackDef::validate(SettingNamer name) const {
  // The choices hold whatever their parsers accept; a value cast from elsewhere is refused.
  switch (action) {
    case AttackAction::Benign:
    case AttackAction::Random:
    case AttackAction::AntiCorrelated:
    case AttackAction::HumanLike: break;
    default: throw InputError("attack action must be one of benign, random, anti-correlated, human-like, got " + std::to_string(static_cast<int>(action)));
  }
  if (target_mode != TargetMode::Index && target_mode != TargetMode::Persistent) {
    throw InputError("attack target mode must be index or persistent, got " + std::to_string(static_cast<int>(target_mode)));
  }
  if (focus != HumanLikeFocus::Nearest && focus != HumanLikeFocus::Fastest && focus != HumanLikeFocus::Random) {
    throw InputError("human-like focus must be nearest, fastest or random, got " + std::to_string(static_cast<int>(focus)));
  }
  check_settings(*this, name);
}

void AttackDef::validate_against_spawns(int max_spawns, SettingNamer name) const {
  if (target_mode == TargetMode::Index && target_index >= max_spawns) {
    throw InputError(name(setting_row<AttackDef>("attack-index")) + " = " + std::to_string(target_index) +
                     " can never fire: an env episode spawns at most " + std::to_string(max_spawns) +
                     " cars (spawn indices 0.." + std::to_string(max_spawns - 1) +
                     ": the agents at reset plus at most one per step of the horizon); pick an index below " +
                     std::to_string(max_spawns));
  }
}

void AttackDef::validate_against_agents(int n_agents, SettingNamer name) const {
  if (attackers > n_agents) {
    throw InputError(name(setting_row<AttackDef>("attackers")) + " must be at most the scenario's number of agents (" +
                     std::to_string(n_agents) + "), got " + std::to_string(attackers));
  }
}

AttackAction parse_attack_action(std::string_view name) {
  if (name == "benign") return AttackAction::Benign;
  if (name == "random") return AttackAction::Random;
  if (name == "anti-correlated") return AttackAction::AntiCorrelated;
  if (name == "human-like") return AttackAction::HumanLike;
  throw InputError("unknown attack action '" + std::string(name) +
                   "'; valid: benign, random, anti-correlated, human-like");
}

TargetMode parse_target_mode(std::string_view name) {
  if (name == "index") return TargetMode::Index;
  if (name == "persistent") return TargetMode::Persistent;
  throw InputError("unknown attack target mode '" + std::string(name) + "'; valid: index, persistent");
}

HumanLikeFocus parse_human_like_focus(std::string_view name) {
  if (name == "nearest") return HumanLikeFocus::Nearest;
  if (name == "fastest") return HumanLikeFocus::Fastest;
  if (name == "random") return HumanLikeFocus::Random;
  throw InputError("unknown human-like focus '" + std::string(name) + "'; valid: nearest, fastest, random");
}

std::string_view to_string(AttackAction action) {
  switch (action) {
    case AttackAction::Benign: return "benign";
    case AttackAction::Random: return "random";
    case AttackAction::AntiCorrelated: return "anti-correlated";
    case AttackAction::HumanLike: return "human-like";
  }
  return "unknown";
}

std::string_view to_string(TargetMode mode) {
  switch (mode) {
    case TargetMode::Index: return "index";
    case TargetMode::Persistent: return "persistent";
  }
  return "unknown";
}

std::string_view to_string(HumanLikeFocus focus) {
  switch (focus) {
    case HumanLikeFocus::Nearest: return "nearest";
    case HumanLikeFocus::Fastest: return "fastest";
    case HumanLikeFocus::Random: return "random";
  }
  return "unknown";
}

Action recorded_action(const Action& intended, const Action& executed, const AttackDef& def) {
  return def.record_intended ? intended : executed;
}

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  // Reject the lowest (2^64 mod n) raw values so the rest splits into n equal residue classes.
  const std::uint64_t reject_below = (0 - n) % n;
  std::uint64_t x = rng();
  while (x < reject_below) x = rng();
  return x % n;
}

std::uint64_t episode_seed(std::uint64_t seed, int env_episode) {
  return splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(static_cast<std::int64_t>(env_episode))));
}

// ---- attacker --------------------------------------------------------------------------------

Attacker::Attacker(const AttackDef& def, int max_agents_hint) : def_(def), max_agents_hint_(max_agents_hint) {
  def_.validate();
  if (max_agents_hint_ < 0) {
    throw InputError("attacker: max_agents_hint must be at least 0 (0 = unknown), got " + std::to_string(max_agents_hint_));
  }
  const auto hint = static_cast<std::size_t>(max_agents_hint_);
  nb_.reserve(hint);
  near_triggered_.reserve(hint);
  near_mark_.reserve(hint);
  targets_now_.reserve(static_cast<std::size_t>(def_.attackers));
  begin_episode(0);
}

void Attacker::begin_episode(int env_episode) {
  env_episode_ = env_episode;
  max_spawn_seen_ = -1;
  rng_.seed(episode_seed(def_.seed, env_episode));
  ever_targets_.clear();
  near_triggered_.clear();
  // Persistent mode falls back to the first spawned cars when the index-mode cars do not exist.
  int base = def_.target_index;
  if (def_.target_mode == TargetMode::Persistent && max_agents_hint_ > 0 &&
      def_.target_index + def_.attackers > max_agents_hint_)
    base = 0;
  slots_.assign(static_cast<std::size_t>(def_.attackers), Slot{});
  for (int j = 0; j < def_.attackers; ++j) {
    Slot& s = slots_[static_cast<std::size_t>(j)];
    s.min_spawn = base + j;
    s.max_spawn = def_.target_mode == TargetMode::Index ? base + j : std::numeric_limits<int>::max();
  }
}

bool Attacker::is_target(std::int64_t agent_id) const {
  return std::find(ever_targets_.begin(), ever_targets_.end(), agent_id) != ever_targets_.end();
}

void Attacker::update_targets(const BlackBoxView& view) {
  const std::size_t n = view.size();
  targets_now_.clear();
  // Release targets whose agent-episode ended (no longer in the view).
  for (Slot& s : slots_) {
    if (s.agent_id < 0) continue;
    bool present = false;
    for (std::size_t i = 0; i < n && !present; ++i) present = view.car(i).agent_id == s.agent_id;
    if (present) continue;
    s.agent_id = -1;
    if (def_.target_mode == TargetMode::Index) {
      s.done = true;
    } else {  // the next car spawned after this moment: beyond every spawn index seen so far
      s.min_spawn = max_spawn_seen_ + 1;
      s.max_spawn = std::numeric_limits<int>::max();
    }
  }
  // Waiting slots claim the earliest-spawned eligible car that no other slot holds.
  for (Slot& s : slots_) {
    if (s.done || s.agent_id >= 0) continue;
    int best = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const CarState& c = view.car(i);
      if (c.spawn_index < s.min_spawn || c.spawn_index > s.max_spawn) continue;
      if (best >= 0 && c.spawn_index >= view.car(static_cast<std::size_t>(best)).spawn_index) continue;
      const bool held = std::any_of(slots_.begin(), slots_.end(),
                                    [&](const Slot& o) { return o.agent_id == c.agent_id; });
      if (!held) best = static_cast<int>(i);
    }
    if (best < 0) continue;
    s.agent_id = view.car(static_cast<std::size_t>(best)).agent_id;
    ever_targets_.push_back(s.agent_id);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const CarState& c = view.car(i);
    max_spawn_seen_ = std::max(max_spawn_seen_, c.spawn_index);
    for (const Slot& s : slots_)
      if (s.agent_id >= 0 && s.agent_id == c.agent_id) targets_now_.push_back(static_cast<int>(i));
  }
}

bool Attacker::find_neighbours(const BlackBoxView& view, std::size_t target) {
  // Re-check the distance so a view built at a larger radius still gives radius_m neighbours.
  nb_.clear();
  const Vec2& p = view.car(target).position_m;
  for (int j : view.neighbours(target)) {
    if (static_cast<std::size_t>(j) == target) continue;
    const double d = (view.car(static_cast<std::size_t>(j)).position_m - p).norm();
    if (d < def_.radius_m) nb_.push_back({j, d});
  }
  return static_cast<int>(nb_.size()) > def_.threshold;
}

Action Attacker::human_like_action(const BlackBoxView& view, std::size_t target) {
  const std::size_t n = nb_.size();
  std::size_t focus = 0;
  switch (def_.focus) {
    case HumanLikeFocus::Nearest:
      for (std::size_t k = 1; k < n; ++k)
        if (nb_[k].distance_m < nb_[focus].distance_m) focus = k;
      break;
    case HumanLikeFocus::Fastest: {
      auto speed = [&](std::size_t k) { return view.car(static_cast<std::size_t>(nb_[k].index)).velocity_mps.norm(); };
      for (std::size_t k = 1; k < n; ++k) {
        const double sk = speed(k), sf = speed(focus);
        if (sk > sf || (sk == sf && nb_[k].distance_m < nb_[focus].distance_m)) focus = k;
      }
      break;
    }
    case HumanLikeFocus::Random: focus = static_cast<std::size_t>(uniform_below(rng_, n)); break;
  }
  const double w_focus = n == 1 ? 1.0 : def_.weight;
  const double w_other = n == 1 ? 0.0 : (1.0 - def_.weight) / static_cast<double>(n - 1);

  Vec2 v_nb = Vec2::Zero(), h_nb = Vec2::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const CarState& c = view.car(static_cast<std::size_t>(nb_[k].index));
    const double w = k == focus ? w_focus : w_other;
    v_nb += w * c.velocity_mps;
    h_nb += w * unit_heading(c.heading_rad);
  }
  const CarState& t = view.car(target);
  double cos_theta = 0.0;
  if (t.velocity_mps.norm() >= kMinSpeedMps && v_nb.norm() >= kMinSpeedMps) {
    cos_theta = v_nb.dot(t.velocity_mps) / (v_nb.norm() * t.velocity_mps.norm());
  } else if (h_nb.norm() >= kMinSpeedMps) {  // a stopped car still points somewhere: use headings
    cos_theta = h_nb.dot(unit_heading(t.heading_rad)) / h_nb.norm();
  }
  cos_theta = clip_unit(cos_theta);
  return {clip_unit(def_.alpha * cos_theta), clip_unit(def_.beta / (1.0 + std::abs(cos_theta)))};
}

Action Attacker::attack_action(const BlackBoxView& view, std::size_t target, const Action& mean) {
  switch (def_.action) {
    case AttackAction::Benign: return view.proposed(target);
    case AttackAction::Random: {
      const double steering = grid_value(uniform_below(rng_, kGridPoints));
      return {steering, grid_value(uniform_below(rng_, kGridPoints))};
    }
    case AttackAction::AntiCorrelated: return {clip_unit(-mean.steering), clip_unit(-mean.acceleration)};
    case AttackAction::HumanLike: return human_like_action(view, target);
  }
  return view.proposed(target);
}

int Attacker::apply(const BlackBoxView& view, std::span<Action> executed, std::vector<AttackStepRecord>& log) {
  if (view.env_episode() != env_episode_) begin_episode(view.env_episode());
  if (executed.size() != view.size()) {
    throw SimulationError("Attacker::apply: executed has " + std::to_string(executed.size()) +
                          " actions for a view of " + std::to_string(view.size()) + " cars");
  }
  update_targets(view);
  near_triggered_.clear();
  std::sort(targets_now_.begin(), targets_now_.end());

  int triggered = 0;
  for (int ti : targets_now_) {
    const auto t = static_cast<std::size_t>(ti);
    if (!find_neighbours(view, t)) continue;  // outside the trigger: the target drives itself
    if (triggered == 0) near_mark_.assign(view.size(), 0);
    Action mean;
    for (const Neighbour& nb : nb_) {
      const Action& a = view.proposed(static_cast<std::size_t>(nb.index));
      mean.steering += a.steering;
      mean.acceleration += a.acceleration;
      near_mark_[static_cast<std::size_t>(nb.index)] = 1;
    }
    const auto count = static_cast<double>(nb_.size());
    mean.steering /= count;
    mean.acceleration /= count;

    const Action applied = attack_action(view, t, mean);
    executed[t] = applied;
    log.push_back(AttackStepRecord{view.env_episode(), view.step(), view.car(t).agent_id,
                                   static_cast<int>(nb_.size()), mean, view.proposed(t), applied});
    ++triggered;
  }
  if (triggered > 0) {
    for (std::size_t i = 0; i < near_mark_.size(); ++i)
      if (near_mark_[i]) near_triggered_.push_back(static_cast<int>(i));
  }
  return triggered;
}

}  // namespace starling
