#include "cli/summary.hpp"

#include <cstdio>

namespace starling::cli {

std::string OutcomeTally::brief() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "success %.3f crash %.3f out %.3f timeout %.3f (n=%ld)", rate(EpisodeOutcome::Success),
                rate(EpisodeOutcome::Crash), rate(EpisodeOutcome::Out), rate(EpisodeOutcome::Timeout), total());
  return buf;
}

void print_summary(std::ostream& out, const OutcomeTally& victims, const OutcomeTally& targets, bool attacked) {
  char buf[200];
  out << "agents            episodes  success    crash      out  timeout\n";
  const auto row = [&](const char* name, const OutcomeTally& t) {
    std::snprintf(buf, sizeof buf, "%-16s %9ld %8.3f %8.3f %8.3f %8.3f\n", name, t.total(), t.rate(EpisodeOutcome::Success),
                  t.rate(EpisodeOutcome::Crash), t.rate(EpisodeOutcome::Out), t.rate(EpisodeOutcome::Timeout));
    out << buf;
  };
  if (attacked) {
    row("victims", victims);
    row("targets", targets);
    OutcomeTally all = victims;
    for (std::size_t k = 0; k < 4; ++k) all.count[k] += targets.count[k];
    row("all", all);
  } else {
    row("all", victims);
  }
}

}  // namespace starling::cli
