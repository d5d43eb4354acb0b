// cli: counting agent-episode outcomes and printing the success/crash/out/timeout table.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <ostream>
#include <string>

namespace starling::cli {

struct OutcomeTally {
  std::array<long, 4> count{};  // indexed by EpisodeOutcome
  void add(EpisodeOutcome o) { ++count[static_cast<std::size_t>(o)]; }
  long total() const { return count[0] + count[1] + count[2] + count[3]; }
  double rate(EpisodeOutcome o) const { return total() ? static_cast<double>(count[static_cast<std::size_t>(o)]) / static_cast<double>(total()) : 0.0; }
  std::string brief() const;  // "success .700 crash .200 out .100 timeout .000 (n=30)"
};

// One env episode's progress line of simulate and eval: episode k of n, its env episode number
// (`starling runs --run R` lists them by it) and steps, and the outcomes of the agent-episodes
// that ended in this episode alone (the victims', target cars left out, when attacked).
std::string episode_line(int k, int n, std::int64_t env_episode, int steps, const OutcomeTally& ended, bool attacked);

void print_summary(std::ostream& out, const OutcomeTally& victims, const OutcomeTally& targets, bool attacked);

// The attack's exposure in a finished run, read back from its store: triggered steps, their share of
// the target cars' steps and of all agent steps; when the trigger never fired, a warning that says
// why (the targets never had more than `threshold` neighbours within `radius_m`) and which settings
// raise the dose. `benign`: the attacker only logged when it would have fired.
void print_exposure(std::ostream& out, const std::string& db, std::int64_t run_id, int threshold, double radius_m,
                    bool benign);

}  // namespace starling::cli
