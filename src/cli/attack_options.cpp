#include "cli/attack_options.hpp"

#include "core/errors.hpp"


namespace starling::cli {

void add_attack_options(po::options_description& desc, AttackFlags& f) {
  desc.add_options()
      ("attack", from_def(&f.action),
       "target action: none (no attacker), benign (attacker present, never changes an action, logs when it would fire), "
       "random, anti-correlated, human-like")
      ("attack-target", from_def(&f.target_mode),
       "index: the car with spawn index --attack-index in each env episode, for its agent-episode only; "
       "persistent: when a target's agent-episode ends the next spawned car becomes a target")
      ("attack-focus", from_def(&f.focus), "human-like focus neighbour: nearest, fastest, random");
  add_settings(desc, f.def);
}

void check_attack_flags(AttackFlags& f) {
  if (f.action == "none") return;
  f.def.action = parse_attack_action(f.action);
  f.def.target_mode = parse_target_mode(f.target_mode);
  f.def.focus = parse_human_like_focus(f.focus);
  f.def.validate(setting_flag);
}

std::unique_ptr<Attacker> make_attacker(AttackFlags& f, int agents, int max_spawns, std::uint64_t seed) {
  if (f.action == "none") return nullptr;
  check_attack_flags(f);
  f.def.seed = seed;
  f.def.validate_against_agents(agents, setting_flag);
  f.def.validate_against_spawns(max_spawns, setting_flag);
  return std::make_unique<Attacker>(f.def, agents);
}

}  // namespace starling::cli
