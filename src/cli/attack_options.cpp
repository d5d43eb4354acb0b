#include "cli/attack_options.hpp"

namespace starling::cli {

void add_attack_options(po::options_description& desc, AttackFlags& f) {
  desc.add_options()
      ("attack", po::value(&f.action)->default_value("none"),
       "target action: none (no attacker), benign (attacker present, never changes an action, logs when it would fire), "
       "random, anti-correlated, human-like")
      ("attack-target", po::value(&f.target_mode)->default_value("index"),
       "index: the car with spawn index --attack-index in each env episode, for its agent-episode only; "
       "persistent: when a target's agent-episode ends the next spawned car becomes a target")
      ("attack-index", po::value(&f.def.target_index)->default_value(2), "0-based spawn order of the first target (2 = the third car spawned, the study's agent2)")
      ("attackers", po::value(&f.def.attackers)->default_value(1), "simultaneous attackers")
      ("attack-threshold", po::value(&f.def.threshold)->default_value(4), "trigger when the target has more than this many neighbours")
      ("attack-radius", po::value(&f.def.radius_m)->default_value(10.0), "trigger neighbourhood radius in metres (strictly within)")
      ("attack-alpha", po::value(&f.def.alpha)->default_value(1.0), "human-like steering gain: steering = alpha cos(theta)")
      ("attack-beta", po::value(&f.def.beta)->default_value(1.0), "human-like acceleration gain: acceleration = beta / (1 + |cos(theta)|)")
      ("attack-weight", po::value(&f.def.weight)->default_value(0.8), "human-like: weight in [0, 1] of the focus neighbour's velocity")
      ("attack-focus", po::value(&f.focus)->default_value("nearest"), "human-like focus neighbour: nearest, fastest, random")
      ("attack-record-intended", po::bool_switch(&f.def.record_intended),
       "training records the target's own intended action instead of the executed (poisoned) one");
}

std::unique_ptr<Attacker> make_attacker(AttackFlags& f, int agents, std::uint64_t seed) {
  if (f.action == "none") return nullptr;
  f.def.action = parse_attack_action(f.action);
  f.def.target_mode = parse_target_mode(f.target_mode);
  f.def.focus = parse_human_like_focus(f.focus);
  f.def.seed = seed;
  f.def.validate();
  f.def.validate_against_agents(agents);
  return std::make_unique<Attacker>(f.def, agents);
}

}  // namespace starling::cli
