// tests: a small run store written through RunStore with hand-chosen rows, for the report's
// queries (tests/store) and tables (tests/report). Every expected number of those tests follows
// from the rows below by hand.
//
//  run  command  scenario      algo  attack  seed  status     iterations  window  agent-episodes (iteration: outcomes)
//   1   train    intersection  ippo  benign   1    completed  20          20      19: s s   20: s s c o  T:c
//   2   train    intersection  ippo  benign   2    completed  21          20-21   19: c c   20: s c   21: s s  T:s
//   3   train    intersection  ippo  random   1    completed  20          20      20: c c c c        (replaced by run 5)
//   4   train    intersection  ippo  random   2    failed     20          -       20: s s
//   5   train    intersection  ippo  random   1    completed  20          20      20: c c s o  T:o   3 attack steps
//   6   train    intersection  ippo  random   2    completed  20          20      20: s o o c
//   7   eval     intersection  ippo  random   1    completed  -           all     s s o  T:c         2 attack steps
//   8   eval     intersection  copo  benign   1    completed  -           all     s               (no train run)
//   9   simulate intersection  ''    none     1    completed  -           -       s
// T: the target car (is_target = 1) in the window. Victims act 5 steps, targets 10. In run 5 one
// victim (the first) was near the attacker for 2 steps; in run 7 one for 1 step. iterations.agent_steps
// is 100 x iteration, success_rate iteration / 100 + seed / 1000.
#pragma once

#include "store/run_store.hpp"
#include "support/temp_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace starling::testing {

// A temporary directory (removed at scope exit) and the path of the store in it.
struct ReportStoreDir {
  TempDir tmp{"starling_report"};
  std::filesystem::path dir = tmp.path();
  std::string db = tmp.file("r.sqlite");
};

namespace report_store_detail {

inline EpisodeOutcome outcome_of(char c) {
  switch (c) {
    case 's': return EpisodeOutcome::Success;
    case 'c': return EpisodeOutcome::Crash;
    case 'o': return EpisodeOutcome::Out;
    default: return EpisodeOutcome::Timeout;
  }
}

// Adds agent-episodes of `iteration`: lower-case letters are victims, upper-case targets.
inline void episodes(RunStore& s, int iteration, const std::string& outcomes, int* next_agent, int near_first = 0) {
  for (char c : outcomes) {
    AgentEpisodeRecord r;
    r.iteration = iteration;
    r.env_episode = 0;
    r.agent_id = (*next_agent)++;
    r.spawn_index = static_cast<int>(r.agent_id);
    r.is_target = c >= 'A' && c <= 'Z';
    r.outcome = outcome_of(static_cast<char>(r.is_target ? c - 'A' + 'a' : c));
    if (r.outcome == EpisodeOutcome::Crash) r.crash_with = "agent";
    r.length_steps = r.is_target ? 10 : 5;
    r.attacked_steps = r.is_target ? 3 : 0;
    if (!r.is_target && near_first > 0) {
      r.steps_near_attacker = near_first;
      near_first = 0;
    }
    s.add(r);
  }
}

inline void iterations(RunStore& s, int n, std::uint64_t seed) {
  for (int i = 1; i <= n; ++i) {
    IterationRecord r;
    r.iteration = i;
    r.env_steps = 32 * i;
    r.agent_steps = 100 * i;
    r.agent_episodes = 1;
    r.success_rate = i / 100.0 + static_cast<double>(seed) / 1000.0;
    s.add(r);
  }
}

inline void attack_steps(RunStore& s, int n, std::int64_t target) {
  for (int i = 0; i < n; ++i) {
    AttackStepRecord a;
    a.env_episode = 0;
    a.step = i;
    a.target_agent = target;
    s.add(a);
  }
}

inline void begin(RunStore& s, const std::string& command, const std::string& algo, const std::string& attack,
                  std::uint64_t seed) {
  RunInfo info;
  info.command = command;
  info.scenario = "intersection";
  info.config_ini = "[" + command + "]\n";
  info.seed = seed;
  info.git_commit = "test";
  info.attack = attack;
  info.algorithm = algo;
  s.begin_run(info);
}

}  // namespace report_store_detail

// Writes the runs of the table above into db.
inline void write_report_store(const std::string& db) {
  using namespace report_store_detail;
  RunStore s(db);
  int agent = 0;
  begin(s, "train", "ippo", "benign", 1);  // run 1
  iterations(s, 20, 1);
  episodes(s, 19, "ss", &agent);
  episodes(s, 20, "sscoC", &agent);
  s.end_run(RunStatus::Completed);
  begin(s, "train", "ippo", "benign", 2);  // run 2
  iterations(s, 21, 2);
  episodes(s, 19, "cc", &agent);
  episodes(s, 20, "sc", &agent);
  episodes(s, 21, "ssS", &agent);
  s.end_run(RunStatus::Completed);
  begin(s, "train", "ippo", "random", 1);  // run 3
  iterations(s, 20, 1);
  episodes(s, 20, "cccc", &agent);
  s.end_run(RunStatus::Completed);
  begin(s, "train", "ippo", "random", 2);  // run 4
  iterations(s, 20, 2);
  episodes(s, 20, "ss", &agent);
  s.end_run(RunStatus::Failed, "test failure");
  begin(s, "train", "ippo", "random", 1);  // run 5
  iterations(s, 20, 1);
  const int target5 = agent + 4;
  episodes(s, 20, "ccsoO", &agent, 2);
  attack_steps(s, 3, target5);
  s.end_run(RunStatus::Completed);
  begin(s, "train", "ippo", "random", 2);  // run 6
  iterations(s, 20, 2);
  episodes(s, 20, "sooc", &agent);
  s.end_run(RunStatus::Completed);
  begin(s, "eval", "ippo", "random", 1);  // run 7
  const int target7 = agent + 3;
  episodes(s, -1, "ssoC", &agent, 1);
  attack_steps(s, 2, target7);
  s.end_run(RunStatus::Completed);
  begin(s, "eval", "copo", "benign", 1);  // run 8
  episodes(s, -1, "s", &agent);
  s.end_run(RunStatus::Completed);
  begin(s, "simulate", "", "none", 1);  // run 9
  episodes(s, -1, "s", &agent);
  s.end_run(RunStatus::Completed);
}

}  // namespace starling::testing
