#include "cli/summary.hpp"

#include "store/report_queries.hpp"

#include <cstdio>

namespace starling::cli {

std::string OutcomeTally::brief() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "success %.3f crash %.3f out %.3f timeout %.3f (n=%ld)", rate(EpisodeOutcome::Success),
                rate(EpisodeOutcome::Crash), rate(EpisodeOutcome::Out), rate(EpisodeOutcome::Timeout), total());
  return buf;
}

std::string episode_line(int k, int n, std::int64_t env_episode, int steps, const OutcomeTally& ended, bool attacked) {
  return "episode " + std::to_string(k) + "/" + std::to_string(n) + " (env episode " + std::to_string(env_episode) + ", " +
         std::to_string(steps) + " steps)  " + (attacked ? "victims" : "agents") + " in this episode: " + ended.brief();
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

void print_exposure(std::ostream& out, const std::string& db, std::int64_t run_id, int threshold, double radius_m,
                    bool benign) {
  ReportReader reader(db);
  const RunExposure e = reader.exposure(run_id);
  char buf[320];
  const auto share = [](std::int64_t a, std::int64_t b) { return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  std::snprintf(buf, sizeof buf, "%s: %lld (%.2f%% of the targets' %lld steps, %.4f%% of all %lld agent steps)\n",
                benign ? "attack trigger met (benign: logged, not applied)" : "triggered attack steps",
                static_cast<long long>(e.triggered_steps), 100 * share(e.triggered_steps, e.target_steps),
                static_cast<long long>(e.target_steps), 100 * share(e.triggered_steps, e.agent_steps),
                static_cast<long long>(e.agent_steps));
  out << buf;
  if (e.triggered_steps == 0) {
    std::snprintf(buf, sizeof buf, "%g", radius_m);
    out << "warning: the attack never fired: no target had more than " << threshold << " neighbours within " << buf
        << " m on any step; for a larger dose lower --attack-threshold (0: whenever it has a neighbour), widen "
           "--attack-radius, add --attackers, or use --attack-target persistent (every car after the target's end)\n";
  }
}

}  // namespace starling::cli
