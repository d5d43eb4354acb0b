// attack: the locality-based action-poisoning attacker (An, Yang & Choi 2024; SPEC section 6).
// It sits in the step seam: the policy proposes an action for every active car, the attacker may
// replace the target cars' actions, the simulator executes. Its only input is a BlackBoxView (car
// kinematics, neighbour lists, proposed actions); this layer links against starling_core alone and
// must not include env, learn, store or sim headers. docs/attack.md defines every rule exactly.
#pragma once

#include "attack/black_box_view.hpp"
#include "core/records.hpp"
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

// Attack settings. Plain data with defaults; validate() throws InputError naming the bad field.
struct AttackDef {
  AttackAction action = AttackAction::Benign;
  TargetMode target_mode = TargetMode::Index;
  int target_index = 2;     // 0-based spawn order in each env episode (MetaDrive's "agent2": the third car)
  int attackers = 1;        // simultaneous targets, >= 1
  int threshold = 4;        // trigger when the neighbour count is > threshold (strictly), >= 0
  double radius_m = 10.0;   // neighbours are cars whose centre is at distance < radius_m (strictly), >= 0
  double alpha = 1.0;       // human-like steering gain (dimensionless); steering = alpha cos(theta)
  double beta = 1.0;        // human-like acceleration gain (dimensionless); accel = beta / (1 + |cos|)
  double weight = 0.8;      // human-like: weight on the focus neighbour in [0, 1]; others share 1 - weight
  HumanLikeFocus focus = HumanLikeFocus::Nearest;
  bool record_intended = false;  // training sees: false = executed (poisoned) action, true = intended one
  std::uint64_t seed = 0;        // random action / random focus stream, combined with the env episode

  void validate() const;  // throws InputError
  // The CLI calls this once it knows the scenario's agent count: attackers must be <= n_agents.
  void validate_against_agents(int n_agents) const;
  // Index mode: an attack whose target_index is >= max_spawns (the most cars an env episode can
  // spawn) can never fire, and is refused.
  void validate_against_spawns(int max_spawns) const;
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
