// cli: the attack flags shared by simulate, train and eval.
#pragma once

#include "attack/attacker.hpp"
#include "cli/options.hpp"

#include <memory>

namespace starling::cli {

struct AttackFlags {
  std::string action = "none";
  std::string target_mode = "index";
  std::string focus = "nearest";
  AttackDef def;
};

void add_attack_options(po::options_description& desc, AttackFlags& flags);
// nullptr for --attack none; otherwise a validated attacker (InputError on bad settings).
std::unique_ptr<Attacker> make_attacker(AttackFlags& flags, int agents, std::uint64_t seed);

}  // namespace starling::cli
