// attack: the locality-based action-poisoning attacker (An, Yang & Choi 2024; SPEC section 6).
// It sits in the step seam: the policy proposes an action for every active car, the attacker may
// replace the target cars' actions, the simulator executes. Its only input is a BlackBoxView (car
// kinematics, neighbour lists, proposed actions); this layer links against starling_core alone and
// must not include env, learn, store or sim headers. docs/attack.md defines every rule exactly.
#pragma once

#include "attack/black_box_view.hpp"
#include "core/records.hpp"
#include "core/setting.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <vector>

namespace starling {

// What a triggered target does instead of its own proposed action.
enum class AttackAction {
  Benign,          // keep the proposed action (baseline); triggered steps are still logged
  Random,          // each dimension uniform over the 500-point grid -1 + 2k/499, k = 0..499
  AntiCorrelated,  // -1 * mean of the neighbours' proposed actions (Eq. 5-6)
  HumanLike,       // steering = alpha cos(theta), acceleration = beta / (1 + |cos(theta)|) (Eq. 7-8)
};

// How the target cars of an env episode are chosen.
enum class TargetMode {
  Index,       // spawn indices target_index .. target_index+attackers-1, each for its agent-episode only
  Persistent,  // as Index, but a target whose agent-episode ends is replaced by the next car spawned
};

// Which neighbour gets the high weight in the human-like neighbour velocity.
enum class HumanLikeFocus {
  Nearest,  // smallest centre distance (ties: earlier in the view's neighbour list)
  Fastest,  // largest speed |v| (ties: the nearer one)
  Random,   // uniform over the neighbours, drawn from the attacker's seeded stream
};

// Attack settings: one row per numeric or boolean setting (core/setting.hpp: field, type,
// default, --flag / INI key, Python keyword, unit, range, help); the three choices (action,
// target mode, focus) are enums with their parsers below. docs/attack.md defines every rule.
#define STARLING_ATTACK_SETTINGS(X)                                                                                    \
  X(target_index, int, 2, "attack-index", "index", "", at_least(0),                                                    \
    "0-based spawn order of the first target (2 = the third car spawned, the study's agent2); in index mode it must " \
    "be below agents + min(horizon, hard-stop), the most cars an env episode can spawn")                              \
  X(attackers, int, 1, "attackers", "attackers", "", at_least(1), "simultaneous targets (at most the scenario's agents)") \
  X(threshold, int, 4, "attack-threshold", "threshold", "neighbours", at_least(0),                                      \
    "trigger when the target has more than this many neighbours")                                                     \
  X(radius_m, double, 10.0, "attack-radius", "radius", "m", at_least(0),                                                 \
    "trigger neighbourhood radius (neighbours strictly within, centre to centre)")                                   \
  X(alpha, double, 1.0, "attack-alpha", "alpha", "", finite(), "human-like steering gain: steering = alpha cos(theta)") \
  X(beta, double, 1.0, "attack-beta", "beta", "", finite(),                                                             \
    "human-like acceleration gain: acceleration = beta / (1 + |cos(theta)|)")                                         \
  X(weight, double, 0.8, "attack-weight", "weight", "", closed(0, 1),                                                   \
    "human-like: weight of the focus neighbour's velocity (the others share 1 - weight)")                             \
  X(record_intended, bool, false, "attack-record-intended", "record_intended", "", flag(),                              \
    "training records the target's own intended action instead of the executed (poisoned) one")

struct AttackDef {
  AttackAction action = AttackAction::Benign;
  TargetMode target_mode = TargetMode::Index;
  HumanLikeFocus focus = HumanLikeFocus::Nearest;
  STARLING_SETTINGS(STARLING_ATTACK_SETTINGS)
  std::uint64_t seed = 0;        // random action / random focus stream, combined with the env episode

  // The choices, then every row's range; InputError naming each setting as `name` spells it.
  void validate(SettingNamer name = setting_key) const;

  // The CLI calls this once it knows the scenario's agent count: attackers must be <= n_agents.
  void validate_against_agents(int n_agents, SettingNamer name = setting_key) const;
  // Index mode: an attack whose target_index is >= max_spawns (the most cars an env episode can
  // spawn) can never fire, and is refused.
  void validate_against_spawns(int max_spawns, SettingNamer name = setting_key) const;
};

// Parsers for the command line; each throws InputError listing the valid names.
AttackAction parse_attack_action(std::string_view name);  // benign, random, anti-correlated, human-like
TargetMode parse_target_mode(std::string_view name);      // index, persistent
HumanLikeFocus parse_human_like_focus(std::string_view name);  // nearest, fastest, random
std::string_view to_string(AttackAction action);
std::string_view to_string(TargetMode mode);
std::string_view to_string(HumanLikeFocus focus);

// What training records for an agent this step: the executed action (the study's poisoned tuple)
// unless def.record_intended, then the agent's own intended (proposed) action.
Action recorded_action(const Action& intended, const Action& executed, const AttackDef& def);

// Uniform integer in [0, n), n >= 1, by rejection: unbiased and independent of the standard
// library's distribution code, so results are identical on every platform.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

// The seed of an env episode's stream: splitmix64(seed ^ splitmix64(env_episode)).
std::uint64_t episode_seed(std::uint64_t seed, int env_episode);

// The attacker. One per run; begin_episode() at each env reset, apply() at each env step.
class Attacker {
 public:
  // Validates def. max_agents_hint (0 = unknown) is the scenario's agent count: it sizes scratch
  // buffers, and in Persistent mode, when fewer than target_index + attackers agents exist, the
  // initial targets are spawn indices 0 .. attackers-1 instead.
  explicit Attacker(const AttackDef& def, int max_agents_hint = 0);

  // Reset targets and reseed the random stream for an env episode. apply() calls it by itself when
  // the view's env episode differs from the current one.
  void begin_episode(int env_episode);

  // executed is parallel to view's cars and arrives holding the proposed actions. For each target
  // with more than threshold neighbours within radius_m, writes the attack action into executed and
  // appends one AttackStepRecord to log. Returns the number of triggered targets this step.
  int apply(const BlackBoxView& view, std::span<Action> executed, std::vector<AttackStepRecord>& log);

  // Is or was agent_id a target in the current env episode.
  bool is_target(std::int64_t agent_id) const;
  // Dense view indices (ascending, unique) of the cars that were neighbours of a triggered target in
  // the last apply(). A target can appear here if it neighbours another triggered target.
  std::span<const int> neighbours_of_triggered() const { return near_triggered_; }

  const AttackDef& def() const { return def_; }

 private:
  // One target slot: waits for a car with spawn_index in [min_spawn, max_spawn], then follows it.
  struct Slot {
    int min_spawn = 0;
    int max_spawn = 0;
    std::int64_t agent_id = -1;  // -1 while waiting
    bool done = false;           // Index mode: its target has finished; no target until next episode
  };

  bool find_neighbours(const BlackBoxView& view, std::size_t target);  // fills nb_, true if triggered
  void update_targets(const BlackBoxView& view);
  Action attack_action(const BlackBoxView& view, std::size_t target, const Action& mean);
  Action human_like_action(const BlackBoxView& view, std::size_t target);

  AttackDef def_;
  int max_agents_hint_;
  int env_episode_ = -1;
  int max_spawn_seen_ = -1;  // largest spawn_index in any view of this env episode
  std::mt19937_64 rng_;
  std::vector<Slot> slots_;
  std::vector<std::int64_t> ever_targets_;  // agent ids designated this env episode
  std::vector<int> targets_now_;            // dense indices of this step's targets, ascending
  // scratch, reused across apply() calls
  struct Neighbour {
    int index;
    double distance_m;
  };
  std::vector<Neighbour> nb_;
  std::vector<int> near_triggered_;
  std::vector<char> near_mark_;
};

}  // namespace starling
