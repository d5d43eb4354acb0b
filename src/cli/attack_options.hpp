// cli: the attack flags shared by simulate, train and eval: the three choices (action, target
// mode, focus) and a flag per row of AttackDef's table (attack/attacker.hpp).
#pragma once

#include "attack/attacker.hpp"
#include "cli/options.hpp"

#include <memory>

namespace starling::cli {

struct AttackFlags {
  std::string action = "none";
  AttackDef def;
  std::string target_mode{to_string(AttackDef{}.target_mode)};
  std::string focus{to_string(AttackDef{}.focus)};
};

void add_attack_options(po::options_description& desc, AttackFlags& flags);
// Parses and checks the flags that need no scenario (InputError naming the flag); a no-op for
// --attack none.
void check_attack_flags(AttackFlags& flags);
// nullptr for --attack none; otherwise a validated attacker (InputError on bad settings, and on an
// index-mode --attack-index >= max_spawns, the most cars an env episode can spawn).
std::unique_ptr<Attacker> make_attacker(AttackFlags& flags, int agents, int max_spawns, std::uint64_t seed);

}  // namespace starling::cli
