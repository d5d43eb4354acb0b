// cli: counting agent-episode outcomes and printing the success/crash/out/timeout table.
#pragma once

#include "core/types.hpp"

#include <array>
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

void print_summary(std::ostream& out, const OutcomeTally& victims, const OutcomeTally& targets, bool attacked);

}  // namespace starling::cli
