#include "cli/attack_options.hpp"

#include "core/errors.hpp"

#include <string_view>
#include <utility>

namespace starling::cli {

namespace {
// The attack layer names its settings ("attack setting 'radius_m' ..."); at the command line the
// user typed a flag, so its errors name the flag (or config key) instead.
[[noreturn]] void rethrow_with_flag_names(const InputError& e) {
  static constexpr std::pair<std::string_view, std::string_view> kFlags[] = {
      {"action", "--attack"},          {"target_mode", "--attack-target"}, {"focus", "--attack-focus"},
      {"target_index", "--attack-index"}, {"attackers", "--attackers"},     {"threshold", "--attack-threshold"},
      {"radius_m", "--attack-radius"},  {"alpha", "--attack-alpha"},       {"beta", "--attack-beta"},
      {"weight", "--attack-weight"}};
  std::string msg = e.what();
  for (const auto& [setting, flag] : kFlags) {
    const std::string from = "attack setting '" + std::string(setting) + "'";
    if (msg.rfind(from, 0) == 0) {
      msg.replace(0, from.size(), std::string(flag));
      throw InputError(msg);
    }
  }
  throw e;
}
}  // namespace

void add_attack_options(po::options_description& desc, AttackFlags& f) {
  desc.add_options()
      ("attack", from_def(&f.action),
       "target action: none (no attacker), benign (attacker present, never changes an action, logs when it would fire), "
       "random, anti-correlated, human-like")
      ("attack-target", from_def(&f.target_mode),
       "index: the car with spawn index --attack-index in each env episode, for its agent-episode only; "
       "persistent: when a target's agent-episode ends the next spawned car becomes a target")
      ("attack-index", from_def(&f.def.target_index), "0-based spawn order of the first target (2 = the third car spawned, the study's agent2); in index mode it must be below agents + min(horizon, hard-stop), the most cars an env episode can spawn")
      ("attackers", from_def(&f.def.attackers), "simultaneous attackers")
      ("attack-threshold", from_def(&f.def.threshold), "trigger when the target has more than this many neighbours")
      ("attack-radius", from_def(&f.def.radius_m), "trigger neighbourhood radius in metres (strictly within)")
      ("attack-alpha", from_def(&f.def.alpha), "human-like steering gain: steering = alpha cos(theta)")
      ("attack-beta", from_def(&f.def.beta), "human-like acceleration gain: acceleration = beta / (1 + |cos(theta)|)")
      ("attack-weight", from_def(&f.def.weight), "human-like: weight in [0, 1] of the focus neighbour's velocity")
      ("attack-focus", from_def(&f.focus), "human-like focus neighbour: nearest, fastest, random")
      ("attack-record-intended", po::bool_switch(&f.def.record_intended),
       "training records the target's own intended action instead of the executed (poisoned) one");
}

void check_attack_flags(AttackFlags& f) {
  if (f.action == "none") return;
  f.def.action = parse_attack_action(f.action);
  f.def.target_mode = parse_target_mode(f.target_mode);
  f.def.focus = parse_human_like_focus(f.focus);
  try {
    f.def.validate();
  } catch (const InputError& e) {
    rethrow_with_flag_names(e);
  }
}

std::unique_ptr<Attacker> make_attacker(AttackFlags& f, int agents, int max_spawns, std::uint64_t seed) {
  if (f.action == "none") return nullptr;
  check_attack_flags(f);
  f.def.seed = seed;
  try {
    f.def.validate_against_agents(agents);
    f.def.validate_against_spawns(max_spawns);
  } catch (const InputError& e) {
    rethrow_with_flag_names(e);
  }
  return std::make_unique<Attacker>(f.def, agents);
}

}  // namespace starling::cli
