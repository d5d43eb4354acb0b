// cli: `starling runs`, a store's runs and a run's env episodes listed without SQL (the read-only
// queries are store/report_queries.hpp's).
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/errors.hpp"
#include "store/report_queries.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace starling::cli {
namespace {

// Columns padded to their widest cell, two spaces apart, the last one unpadded.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows) {
    width.resize(std::max(width.size(), r.size()));
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      line += r[i];
      if (i + 1 < r.size()) line += std::string(width[i] - r[i].size() + 2, ' ');
    }
    std::cout << line << "\n";
  }
}

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

int runs_command(const std::vector<std::string>& args) {
  return guarded("runs", [&]() -> int {
    std::string db_path;
    std::int64_t run_id = -1;
    po::options_description desc("Options");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("db", po::value(&db_path), "the run store to list (required; opened read-only)")
        ("run", po::value(&run_id), "list this run's env episodes instead of the runs");
    po::variables_map vm;
    const std::string usage =
        "usage: starling runs --db FILE [--run R]\n\n"
        "Lists every run of the store: id, name, command, scenario, algorithm, attack, seed, status, iterations,\n"
        "env steps, final success (train: the last iteration's, every agent; eval and simulate: the victims' over\n"
        "all their agent-episodes), the attack's triggered steps and how many env episodes recorded trajectories\n"
        "(`starling replay` plays those). With --run R, R's env episodes: the iteration they ended in, the victims'\n"
        "outcomes, the targets' outcomes, triggered steps and whether the episode can be replayed.";
    if (!parse_with_config("runs", usage, args, desc, nullptr, vm)) return 0;
    if (db_path.empty()) throw InputError("--db is required: the run store to list");
    if (vm.count("run") && run_id < 1) throw InputError("--run must be a run id >= 1, got " + std::to_string(run_id));
    ReportReader reader(db_path);
    if (run_id < 0) {
      const std::vector<RunListing> runs = reader.listing();
      if (runs.empty()) {
        std::cout << db_path << " holds no runs yet\n";
        return 0;
      }
      std::vector<std::vector<std::string>> rows{{"run", "name", "command", "scenario", "algorithm", "attack", "seed",
                                                  "status", "iterations", "env_steps", "episodes", "success",
                                                  "triggered", "replayable"}};
      for (const RunListing& r : runs) {
        rows.push_back({std::to_string(r.run_id), r.run_name.empty() ? "-" : r.run_name, r.command, r.scenario,
                        r.algorithm.empty() ? "-" : r.algorithm, r.attack, std::to_string(r.seed), r.status,
                        std::to_string(r.iterations), std::to_string(r.env_steps), std::to_string(r.episodes),
                        r.has_success ? fixed3(r.success) : "-", std::to_string(r.triggered_steps),
                        std::to_string(r.recorded_episodes)});
      }
      print_table(rows);
      std::cout << "\n" << runs.size() << " runs; `starling runs --db " << db_path
                << " --run R` lists a run's env episodes\n";
      return 0;
    }
    const std::vector<EpisodeListing> eps = reader.episodes(run_id);
    if (eps.empty()) {
      std::cout << "run " << run_id << " recorded no agent-episodes\n";
      return 0;
    }
    std::vector<std::vector<std::string>> rows{
        {"env_episode", "iteration", "victims", "success", "crash", "out", "timeout", "targets", "triggered", "replayable"}};
    std::int64_t replayable = 0, first_replayable = -1;
    for (const EpisodeListing& e : eps) {
      rows.push_back({std::to_string(e.env_episode), e.iteration < 0 ? "-" : std::to_string(e.iteration),
                      std::to_string(e.victims.episodes), std::to_string(e.victims.success), std::to_string(e.victims.crash),
                      std::to_string(e.victims.out), std::to_string(e.victims.timeout),
                      e.target_outcomes.empty() ? "-" : e.target_outcomes, std::to_string(e.triggered_steps),
                      e.trajectories ? "yes" : "no"});
      if (e.trajectories && first_replayable < 0) first_replayable = e.env_episode;
      replayable += e.trajectories ? 1 : 0;
    }
    print_table(rows);
    std::cout << "\n" << eps.size() << " env episodes of run " << run_id << ", " << replayable << " replayable";
    if (first_replayable >= 0) {
      std::cout << " (e.g. `starling replay --db " << db_path << " --run " << run_id << " --episode " << first_replayable
                << "`)";
    }
    std::cout << "\n";
    return 0;
  });
}

}  // namespace starling::cli
