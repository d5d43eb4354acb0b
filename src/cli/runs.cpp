// cli: `starling runs`, a store's runs and a run's env episodes listed without SQL (the read-only
// queries are store/report_queries.hpp's).
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "store/report_queries.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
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

// --follow: a train run's success curve as text, `width` x `height` cells. x: env steps from 0 to
// x_max, column round(env_steps / x_max * (width - 1)); y: success from 0 to y_max, row
// round(success / y_max * (height - 1)) counted from the bottom; every iteration a '*'.
// y_max: the largest success rounded up to a multiple of 0.05 (at least 0.05).
std::vector<std::string> ascii_curve(const std::vector<CurvePoint>& points, std::int64_t x_max, int width, int height) {
  double top = 0;
  for (const CurvePoint& p : points) top = std::max(top, p.success_rate);
  const double y_max = std::max(0.05, std::ceil(top * 20 - 1e-9) / 20);
  std::vector<std::string> grid(static_cast<std::size_t>(height), std::string(static_cast<std::size_t>(width), ' '));
  for (const CurvePoint& p : points) {
    const auto col = static_cast<long>(std::lround(static_cast<double>(p.env_steps) / static_cast<double>(std::max<std::int64_t>(x_max, 1)) * (width - 1)));
    const auto row = static_cast<long>(std::lround(p.success_rate / y_max * (height - 1)));
    if (col < 0 || col >= width || row < 0 || row >= height) continue;
    grid[static_cast<std::size_t>(height - 1 - row)][static_cast<std::size_t>(col)] = '*';
  }
  std::vector<std::string> out;
  for (int r = 0; r < height; ++r) {
    const double y = y_max * (height - 1 - r) / (height - 1);
    char label[16] = "      ";
    if (r == 0 || r == height - 1 || r == (height - 1) / 2) std::snprintf(label, sizeof label, "%5.3f ", y);
    out.push_back(std::string(label) + "|" + grid[static_cast<std::size_t>(r)]);
  }
  out.push_back("      +" + std::string(static_cast<std::size_t>(width), '-'));
  const std::string right = std::to_string(x_max) + " env steps";
  std::string axis = "       0";
  axis += std::string(static_cast<std::size_t>(std::max<long>(1, 7 + width - static_cast<long>(axis.size()) - static_cast<long>(right.size()))), ' ');
  out.push_back(axis + right);
  return out;
}

constexpr int kFollowPollSeconds = 5;

// `starling runs --follow`: redraws train run run_id's curve from the store every few seconds
// until the run is no longer 'running' (then once more) or a signal arrives (exit 0).
int follow(const std::string& db_path, std::int64_t run_id) {
  install_interrupt_handlers();  // Ctrl-C ends the watch, not a run
  const bool tty = isatty(STDOUT_FILENO);
  std::size_t drawn_lines = 0;
  std::string last_key;
  for (;;) {
    std::optional<RunHead> head;
    std::vector<CurvePoint> points;
    {
      ReportReader reader(db_path);  // opened afresh each time: sees what the trainer committed since
      head = reader.run_head(run_id);
      if (!head) throw InputError("the store " + db_path + " has no run " + std::to_string(run_id) + "; `starling runs --db " + db_path + "` lists them");
      if (head->command != "train") {
        throw InputError("run " + std::to_string(run_id) + " is a " + head->command +
                         " run: --follow draws a train run's curve (its iterations); `starling runs --db " + db_path +
                         " --run " + std::to_string(run_id) + "` lists its env episodes");
      }
      points = reader.curve(run_id);
    }
    const long long steps = config_integer(head->config_ini, "env-steps").value_or(0),
                    per = config_integer(head->config_ini, "steps-per-iteration").value_or(0);
    const long long total = steps > 0 && per > 0 ? (steps + per - 1) / per : 0;
    const std::int64_t last_steps = points.empty() ? 0 : points.back().env_steps;
    const std::int64_t x_max = std::max<std::int64_t>(total > 0 ? total * per : last_steps, std::max<std::int64_t>(last_steps, 1));
    const std::string key = head->status + " " + std::to_string(points.size());
    if (key != last_key) {
      std::vector<std::string> lines;
      lines.push_back("run " + std::to_string(run_id) + (head->run_name.empty() ? "" : " (" + head->run_name + ")") + ": train " +
                      head->algorithm + " on " + head->scenario + ", attack " + head->attack + ", seed " +
                      std::to_string(head->seed) + "; " + head->status + ", iteration " +
                      std::to_string(points.empty() ? 0 : points.back().iteration) + "/" + (total > 0 ? std::to_string(total) : "?"));
      lines.push_back("success per iteration (share of the agent-episodes that ended in it):");
      for (std::string& l : ascii_curve(points, x_max, 64, 11)) lines.push_back(std::move(l));
      if (!points.empty()) {
        const auto best = std::max_element(points.begin(), points.end(),
                                           [](const CurvePoint& a, const CurvePoint& b) { return a.success_rate < b.success_rate; });
        lines.push_back("last: iteration " + std::to_string(points.back().iteration) + " at " + std::to_string(points.back().env_steps) +
                        " env steps, success " + fixed3(points.back().success_rate) + "; best " + fixed3(best->success_rate) +
                        " at iteration " + std::to_string(best->iteration));
      } else {
        lines.push_back("no iteration recorded yet");
      }
      if (tty && drawn_lines > 0) std::cout << "\033[" << drawn_lines << "A\033[J";  // over the previous drawing
      for (const std::string& l : lines) std::cout << l << "\n";
      std::cout << std::flush;
      drawn_lines = lines.size();
      last_key = key;
    }
    if (head->status != "running") return 0;
    // A run left 'running' by a killed process stays so: the watch then lasts until Ctrl-C.
    for (int i = 0; i < kFollowPollSeconds * 10; ++i) {
      if (interrupt_signal()) return 0;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (interrupt_signal()) return 0;
  }
}

}  // namespace

int runs_command(const std::vector<std::string>& args) {
  return guarded("runs", [&]() -> int {
    std::string db_path = kDefaultDb;
    std::int64_t run_id = -1;
    bool follow_run = false;
    po::options_description desc("Options");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("db", from_def(&db_path), "the run store to list (opened read-only; the same default for every command)")
        ("run", po::value(&run_id), "list this run's env episodes instead of the runs")
        ("follow", po::bool_switch(&follow_run), "draw train run --run R's success curve in the terminal from the store, "
         "redrawn every 5 s while the run is 'running' (then once more, and exit); Ctrl-C ends the watch (exit 0); "
         "without --run, the store's newest train run");
    po::variables_map vm;
    const std::string usage =
        "usage: starling runs [--db FILE] [--run R] [--follow]\n\n"
        "Lists every run of the store: id, name, command, scenario, algorithm, attack, seed, status, iterations,\n"
        "env steps, final success (train: the last iteration's, every agent; eval and simulate: the victims' over\n"
        "all their agent-episodes), the attack's triggered steps and how many env episodes recorded trajectories\n"
        "(`starling replay` plays those). With --run R, R's env episodes: the iteration they ended in, the victims'\n"
        "outcomes, the targets' outcomes, triggered steps and whether the episode can be replayed.";
    if (!parse_with_config("runs", usage, args, desc, nullptr, vm)) return 0;
    if (db_path.empty()) throw InputError("--db must name the run store to list");
    if (vm.count("run") && run_id < 1) throw InputError("--run must be a run id >= 1, got " + std::to_string(run_id));
    if (follow_run) {
      if (run_id < 0) {
        ReportReader reader(db_path);
        for (const ReportRun& r : reader.runs()) {
          if (r.command == "train") run_id = r.run_id;
        }
        if (run_id < 0) throw InputError(db_path + " holds no train run to follow; `starling runs --db " + db_path + "` lists its runs");
        std::cout << "following run " << run_id << ", the store's newest train run (--run R follows another)\n";
      }
      return follow(db_path, run_id);
    }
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
