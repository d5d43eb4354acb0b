// cli: `starling sweep GRID.ini`: the expanded grid run as a local pool of `starling train` (and
// `starling eval`) processes writing to one run store, resumable; `--status` lists every run's
// state; `--task I` runs one run (a Slurm array task); `--emit-slurm DIR` writes the job array,
// its merge step and a submit script. Grid files, the decisions and the process pool are
// src/sweep (the CLI parses, gives the pool the store through a RunLedger, and prints); the semantics
// are docs/sweeps.md.
#include "cli/attack_options.hpp"
#include "cli/commands.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "store/run_store.hpp"
#include "sweep/grid.hpp"
#include "sweep/pool.hpp"
#ifdef STARLING_WITH_TORCH
#include "learn/trainer.hpp"
#endif

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace starling::cli {
namespace {

namespace fs = std::filesystem;
using sweep::Action;
using sweep::Grid;
using sweep::GridRun;

// What the pool reads of a task's state in the store.
sweep::TaskRecord record_of(const SweepTaskState& s) {
  return {.train_run = s.train_run, .eval_run = s.eval_run, .train_status = s.train_status, .eval_status = s.eval_status,
          .failures = s.failures, .train_env_steps = s.train_env_steps, .train_seconds = s.train_seconds};
}

std::vector<sweep::TaskRecord> records_of(const std::vector<SweepTaskState>& states) {
  std::vector<sweep::TaskRecord> out;
  for (const SweepTaskState& s : states) out.push_back(record_of(s));
  return out;
}

// The pool's view of the run store.
class StoreLedger final : public sweep::RunLedger {
 public:
  StoreLedger(RunStore& store, std::string sweep) : store_(store), sweep_(std::move(sweep)) {}
  std::vector<sweep::TaskRecord> read() override { return records_of(store_.sweep_state(sweep_)); }
  void mark_killed(std::int64_t run_id, const std::string& why) override { store_.mark_killed(run_id, why); }
  void count_attempt(int task, bool failed) override { store_.count_attempt(sweep_, task, failed); }

 private:
  RunStore& store_;
  std::string sweep_;
};

// The eval arguments of a run: its axis values and the grid's settings eval takes too (the
// environment and attacker flags), its final checkpoint, the grid's eval-episodes.
std::vector<std::string> eval_args(const Grid& g, const GridRun& r) {
  po::options_description shared;
  EnvDef env;
  std::string scenario;
  std::vector<std::string> sumo;
  AttackFlags attack;
  add_environment_options(shared, env, scenario, sumo);
  add_attack_options(shared, attack);
  std::vector<std::string> args = {"--checkpoint", sweep::checkpoint_of(r), "--algo", r.algorithm, "--scenario", r.scenario_path,
                                   "--attack", r.attack, "--seed", std::to_string(r.seed), "--episodes",
                                   std::to_string(g.eval_episodes), "--db", g.db, "--run-name", r.name};
  // eval also takes the network's shape and precision, which must match the checkpoint's.
  static const std::set<std::string> kNetwork = {"hidden", "layers", "precision"};
  for (const auto& [k, v] : r.settings) {
    if (shared.find_nothrow(k, false) || kNetwork.count(k)) args.push_back("--" + k + "=" + v);
  }
  return args;
}

// Every run's train settings as `starling train` parses them, before anything is started. A
// refusal becomes one message naming the grid and the run, with train's own reason (which names
// the setting).
void check_runs(const Grid& g, const std::vector<GridRun>& runs) {
  std::set<std::vector<std::string>> seen;  // runs differing only in seed and name parse alike
  for (const GridRun& r : runs) {
    std::vector<std::string> args = sweep::train_args(g, r);
    std::vector<std::string> key;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (i > 0 && (args[i - 1] == "--seed" || args[i - 1] == "--run-name" || args[i - 1] == "--checkpoint-dir")) continue;
      key.push_back(args[i]);
    }
    if (!seen.insert(key).second) continue;
    args.push_back("--dry-run");
    std::ostringstream captured;
    std::streambuf* const old = std::cerr.rdbuf(captured.rdbuf());
    int rc = 0;
    try {
      rc = train_command(args);
    } catch (...) {
      std::cerr.rdbuf(old);
      throw;
    }
    std::cerr.rdbuf(old);
    if (rc != 0) {
      std::string why = captured.str();
      const std::string head = "starling train: error: ";
      if (why.rfind(head, 0) == 0) why = why.substr(head.size());
      while (!why.empty() && why.back() == '\n') why.pop_back();
      throw InputError("grid file '" + g.file + "': run " + r.name + " (task " + std::to_string(r.task) +
                       "): `starling train` refuses its settings: " + why + "; fix the grid's [axes] or [train] section");
    }
  }
}

// The sweep's own lock (one local sweep per out folder): an exclusive flock held for the life
// of the process.
std::string shell_quoted(const std::string& s);

// One sweep process per run store at a time, whatever its --out: the lock lives beside the store
// (<db>.sweep.lock), so two sweeps of one grid writing to one store never train a run twice.
int take_sweep_lock(const Grid& g) {
  const std::string path = g.db + ".sweep.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw InputError("another `starling sweep` writes to the store " + g.db + " now (lock " + path +
                     "); wait for it, or watch it with `starling sweep " + g.file + " --out " + shell_quoted(g.out) + " --status`");
  }
  return fd;
}

// Every run's state, or those of `only` (--tasks) when it lists some.
void print_status(const Grid& g, const std::vector<GridRun>& all, const std::vector<SweepTaskState>& states,
                  const std::vector<int>& only) {
  std::map<std::string, int> counts;
  std::vector<GridRun> runs;
  for (const GridRun& r : all) {
    if (only.empty() || std::find(only.begin(), only.end(), r.task) != only.end()) runs.push_back(r);
  }
  std::cout << "sweep " << g.name << " (grid " << g.file << ", hash " << sweep::grid_hash(g) << "): " << all.size()
            << " runs" << (only.empty() ? std::string() : ", " + std::to_string(runs.size()) + " of them listed (--tasks)")
            << ", records in " << g.db << "\n";
  // Columns as wide as their widest value (a 20,000-task grid, a long scenario name), at least the
  // header's.
  int task_w = 5, name_w = 44;
  for (const GridRun& r : runs) {
    task_w = std::max(task_w, static_cast<int>(std::to_string(r.task).size()) + 1);
    name_w = std::max(name_w, static_cast<int>(r.name.size()) + 1);
  }
  std::cout << std::left << std::setw(task_w) << "task" << std::setw(name_w) << "run" << std::setw(13) << "state" << std::setw(7)
            << "run_id" << std::setw(12) << "iterations" << std::setw(9) << "success" << std::setw(9) << "attempts"
            << "failures\n";
  for (const GridRun& r : runs) {
    const SweepTaskState& s = states.at(static_cast<std::size_t>(r.task));
    const std::string state = sweep::state_label(g, sweep::facts_of(r, record_of(s)));
    ++counts[state];
    std::string its = "-", success = "-";
    if (s.train_run >= 0) {
      const long long steps = config_integer(s.train_config, "env-steps").value_or(-1),
                      per = config_integer(s.train_config, "steps-per-iteration").value_or(-1);
      const long long total = steps > 0 && per > 0 ? (steps + per - 1) / per : -1;
      its = std::to_string(std::max(s.last_iteration, 0)) + "/" + (total > 0 ? std::to_string(total) : "?");
      if (s.last_iteration >= 1) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%.3f", s.last_success);
        success = buf;
      }
    }
    std::cout << std::setw(task_w) << r.task << std::setw(name_w) << r.name << std::setw(13) << state << std::setw(7)
              << (s.train_run >= 0 ? std::to_string(s.train_run) : "-") << std::setw(12) << its << std::setw(9) << success
              << std::setw(9) << s.attempts << s.failures << "\n";
  }
  std::cout << "states:";
  for (const auto& [state, n] : counts) std::cout << " " << state << " " << n;
  std::cout << "\n";
  // Why the failed runs failed: their run row's message, or the last line of their log (a run
  // that failed before its row was written, e.g. when SUMO refused to start, has only its log).
  for (const GridRun& r : runs) {
    const SweepTaskState& s = states.at(static_cast<std::size_t>(r.task));
    if (s.failures == 0 || sweep::next_action(g, sweep::facts_of(r, record_of(s))) == Action::Done) continue;
    std::string why = s.train_status == "failed" ? s.train_message : "";
    if (why.empty()) {
      std::ifstream log(r.log);
      for (std::string line; std::getline(log, line);) {
        if (!line.empty() && line.rfind("== ", 0) != 0) why = line;
      }
    }
    std::cout << "  " << r.name << ": " << why << " (log " << r.log << ")\n";
  }
}

// A word for bash: single-quoted, a ' inside closed, escaped and reopened.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// An #SBATCH value: double-quoted (sbatch's own option parser honours quotes), for paths with spaces.
std::string sbatch_quoted(const std::string& s) {
  if (s.find_first_of("\"\n") != std::string::npos) {
    throw InputError("the path '" + s + "' holds a double quote or a newline, which an #SBATCH line cannot carry; move it");
  }
  return "\"" + s + "\"";
}

void emit_slurm(const Grid& g, const std::vector<GridRun>& runs, const std::string& dir, int parallel,
                const std::vector<std::string>& slurm_options, const std::string& out_override, bool shared_store) {
  // Every check before anything is written.
  for (const std::string& o : slurm_options) {
    if (o.find_first_of("\n\r") != std::string::npos) {
      std::string shown;
      for (const char c : o) shown += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : std::string(1, c);
      throw InputError("--slurm-option '" + shown + "' holds a line break; give each #SBATCH option as its own --slurm-option");
    }
    if (o.rfind("--", 0) == 0 && (o.size() == 2 || o[2] == ' ' || o[2] == '=')) {
      throw InputError("--slurm-option '" + o + "' names no sbatch option after its --; write it as sbatch takes it, e.g. "
                       "--slurm-option=--partition=cpu");
    }
    if (o.rfind("--", 0) != 0) {
      throw InputError("--slurm-option '" + o + "' does not start with --; write it as sbatch takes it, e.g. "
                       "--slurm-option=--partition=cpu");
    }
  }
  const fs::path out = fs::absolute(g.out);
  if (!shared_store && fs::absolute(g.db) != out / "sweep.sqlite") {
    throw InputError("the grid names its own store ([sweep] db = " + g.db + "), but per-task stores live under <out>/tasks/; "
                     "drop [sweep] db, or pass --slurm-shared-store to have every task write to " + g.db +
                     " (only on a file system with working locks, never NFS)");
  }
  constexpr std::size_t kSlurmMaxArraySize = 1001;  // stock slurm.conf MaxArraySize: task ids 0..1000
  if (runs.size() > kSlurmMaxArraySize) {
    std::cerr << "starling sweep: warning: " << runs.size() << " array tasks, but stock Slurm caps job arrays at "
              << kSlurmMaxArraySize << " (MaxArraySize); sbatch will refuse the array unless the cluster raised it: ask "
                 "for a larger MaxArraySize, or split the grid into grid files of at most "
              << kSlurmMaxArraySize << " runs each (--slurm-parallel only limits how many run at once)\n";
  }
  const char* sumo_home = std::getenv("SUMO_HOME");
  const std::string home = sumo_home ? sumo_home : "/usr/share/sumo";
  if (home.find_first_of("\"$`\\}\n") != std::string::npos) {
    throw InputError("SUMO_HOME '" + home + "' holds a character a job script cannot carry (\" $ ` \\ } or a newline); move SUMO");
  }
  const fs::path abs_dir = fs::absolute(dir);
  const std::string logs = (abs_dir / "logs").string(), chdir = fs::current_path().string();
  sbatch_quoted(logs);
  sbatch_quoted(chdir);
  // A file of DIR is replaced only when an earlier --emit-slurm wrote it (its header line says so).
  {
    std::error_code ec;
    for (const char* name : {"sweep.sbatch", "merge.sbatch", "submit.sh", "tasks.tsv"}) {
      const fs::path f = abs_dir / name;
      if (!fs::exists(f, ec)) continue;
      std::ifstream in(f);
      std::string first, second;
      std::getline(in, first);
      std::getline(in, second);
      const bool ours = std::string(name) == "tasks.tsv" ? first.rfind("task\trun_name\t", 0) == 0
                                                         : second.rfind("# Written by `starling sweep ", 0) == 0;
      if (!ours || !fs::is_regular_file(f, ec)) {
        throw InputError("--emit-slurm " + dir + ": " + f.string() + " was not written by `starling sweep --emit-slurm` and "
                         "would be replaced; pass an empty or new folder, or move the file");
      }
    }
    fs::create_directories(abs_dir / "logs", ec);
    if (ec) {
      throw InputError("--emit-slurm " + dir + ": cannot create " + logs + " (" + ec.message() +
                       "); pass a folder in a writable place");
    }
  }
  const std::string self = shell_quoted(sweep::self_executable()), grid = shell_quoted(fs::absolute(g.file).string());
  const std::string out_flag = out_override.empty() ? std::string() : " --out " + shell_quoted(out.string());
  // The lines every job script starts with: its name, log, folder, one CPU, the user's options.
  auto header = [&](std::ostream& o, const std::string& job, const std::string& log_name) {
    o << "#SBATCH --job-name=" << job << "\n"
      << "#SBATCH --output=" << sbatch_quoted((abs_dir / "logs" / log_name).string()) << "\n"
      << "#SBATCH --chdir=" << sbatch_quoted(chdir) << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=1\n";
    for (const std::string& o2 : slurm_options) o << "#SBATCH " << o2 << "\n";
    o << "export SUMO_HOME=\"${SUMO_HOME:-" << home << "}\"\n";
  };
  // Written to a temporary name and renamed into place, executable.
  auto write_script = [&](const std::string& name, const std::string& text) {
    const std::string path = (abs_dir / name).string(), tmp = path + ".tmp";
    {
      std::ofstream f(tmp);
      f << text;
      if (!f) throw InputError("cannot write " + tmp);
    }
    fs::permissions(tmp, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
    fs::rename(tmp, path);
    return path;
  };
  const std::string head = "# Written by `starling sweep " + g.file + " --emit-slurm " + dir + "` for sweep " + g.name + " (" +
                           std::to_string(runs.size()) + " runs, grid hash " + sweep::grid_hash(g) + ").\n";
  std::ostringstream array;
  array << "#!/bin/bash\n" << head;
  if (shared_store) {
    array << "# One array task per run, all writing to " << g.db << " (--slurm-shared-store: only on a file system\n"
          << "# with working locks). Submit with `sbatch " << (abs_dir / "sweep.sbatch").string() << "`. Re-submitting is safe:\n"
          << "# completed runs are skipped, interrupted or killed ones resume from their checkpoints, failed ones are\n"
          << "# retried ([sweep] retries). tasks.tsv maps task ids to run names.\n";
  } else {
    array << "# One array task per run, each with a store, checkpoints and log of its own under\n"
          << "# " << (out / "tasks").string() << "/<task>/ (no file shared between nodes: SQLite over NFS is unsafe);\n"
          << "# merge.sbatch then combines them into " << (out / "sweep.sqlite").string() << ". Submit both with\n"
          << "# `" << (abs_dir / "submit.sh").string() << "`. Re-submitting is safe: completed runs are skipped,\n"
          << "# interrupted or killed ones resume from their checkpoints, failed ones are retried ([sweep] retries),\n"
          << "# and the merge takes every run's latest state. tasks.tsv maps task ids to run names.\n";
  }
  array << "#SBATCH --array=0-" << runs.size() - 1 << "%" << parallel << "\n";
  header(array, "starling-" + g.name, "%A_%a.out");
  if (shared_store) {
    array << "exec " << self << " sweep " << grid << out_flag << " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  } else {
    array << "exec " << self << " sweep " << grid << " --out " << shell_quoted((out / "tasks").string())
          << "/\"$SLURM_ARRAY_TASK_ID\" --task \"$SLURM_ARRAY_TASK_ID\"\n";
  }
  const std::string script = write_script("sweep.sbatch", array.str());
  if (!shared_store) {
    std::ostringstream merge;
    merge << "#!/bin/bash\n" << head
          << "# The merge step: every array task's store into " << (out / "sweep.sqlite").string() << " (starling merge:\n"
          << "# idempotent, a run further along replaces its older copy). submit.sh runs it after the array\n"
          << "# (--dependency=afterany), so it also runs after a cancelled or failed array; run it again any time.\n";
    header(merge, "starling-" + g.name + "-merge", "merge_%j.out");
    merge << "set -euo pipefail\nshopt -s nullglob\n"
          << "stores=(" << shell_quoted((out / "tasks").string()) << "/*/sweep.sqlite)\n"
          << "if [ ${#stores[@]} -eq 0 ]; then echo \"no task stores under " << (out / "tasks").string()
          << " (did the array run?)\" >&2; exit 1; fi\n"
          << "exec " << self << " merge " << shell_quoted((out / "sweep.sqlite").string()) << " \"${stores[@]}\"\n";
    write_script("merge.sbatch", merge.str());
    std::ostringstream submit;
    submit << "#!/bin/bash\n" << head
           << "# Submits the job array and, after it (whatever its tasks' ends), the merge step. Extra arguments go to\n"
           << "# the array's sbatch (e.g. --time=24:00:00). Prints the two job ids.\n"
           << "set -euo pipefail\n"
           << "array=$(sbatch --parsable \"$@\" " << shell_quoted(script) << ")\n"
           << "array=${array%%;*}\n"
           << "merge=$(sbatch --parsable --dependency=afterany:\"$array\" " << shell_quoted((abs_dir / "merge.sbatch").string())
           << ")\n"
           << "echo \"submitted job array $array and merge job ${merge%%;*} (runs after the array)\"\n";
    write_script("submit.sh", submit.str());
  }
  std::ofstream tasks(abs_dir / "tasks.tsv");
  tasks << "task\trun_name\tscenario\talgo\tattack\tseed\n";
  for (const GridRun& r : runs) {
    tasks << r.task << "\t" << r.name << "\t" << r.scenario << "\t" << r.algorithm << "\t" << r.attack << "\t" << r.seed << "\n";
  }
  if (shared_store) {
    std::cout << "wrote " << script << " (" << runs.size() << " array tasks, at most " << parallel
              << " at once, one shared store) and tasks.tsv; submit with: sbatch " << script << "\n";
  } else {
    std::cout << "wrote " << script << " (" << runs.size() << " array tasks, at most " << parallel
              << " at once, a store each under " << (out / "tasks").string() << "), merge.sbatch and tasks.tsv; submit both with: "
              << (abs_dir / "submit.sh").string() << "\n";
  }
}

// "0-11", "0,4,8-9": task indices, each in 0..n-1, each once, ascending as given.
std::vector<int> parse_tasks(const std::string& text, int n) {
  std::vector<int> out;
  std::set<int> seen;
  std::stringstream in(text);
  std::string item;
  const auto bad = [&](const std::string& why) {
    throw InputError("--tasks '" + text + "': " + why + "; give task indices 0.." + std::to_string(n - 1) +
                     " and ranges, e.g. 0-11 or 0,4,8-9");
  };
  if (!text.empty() && text.back() == ',') bad("it ends with a comma");
  // A task is digits only (no sign, blank or base prefix, which stoi would let through).
  const auto index = [&](const std::string& digits, const std::string& whole) {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
      bad("'" + whole + "' is not a task or a range");
    }
    return std::stoi(digits);
  };
  while (std::getline(in, item, ',')) {
    const auto dash = item.find('-');
    const int lo = index(item.substr(0, dash), item);
    const int hi = dash == std::string::npos ? lo : index(item.substr(dash + 1), item);
    if (lo < 0 || hi >= n || lo > hi) bad("'" + item + "' is outside 0.." + std::to_string(n - 1) + " or runs backwards");
    for (int t = lo; t <= hi; ++t) {
      if (!seen.insert(t).second) bad("task " + std::to_string(t) + " is listed twice");
      out.push_back(t);
    }
  }
  if (out.empty()) bad("no task given");
  return out;
}

// `starling train`'s budget when a grid gives no env-steps (TrainDef's default where the build
// has the learning layer).
#ifdef STARLING_WITH_TORCH
const long long kTrainDefaultEnvSteps = TrainDef{}.total_env_steps;
#else
const long long kTrainDefaultEnvSteps = 1'000'000;
#endif

// The pool's last line: what was done, gave up, runs elsewhere or waits for a later part.
void print_summary(const Grid& g, const std::vector<GridRun>& runs, const sweep::PoolResult& r) {
  std::cerr << "[" << sweep::clock_text() << "] sweep " << g.name << ": " << r.done << " done";
  if (!r.gave_up.empty()) std::cerr << ", " << r.gave_up.size() << " gave up after " << g.retries + 1 << " failed attempts";
  if (r.busy > 0) std::cerr << ", " << r.busy << " running in another process";
  if (r.deferred > 0) std::cerr << ", " << r.deferred << " left for a later part (they would not finish before the --deadline)";
  std::cerr << " (" << sweep::duration_text(r.seconds) << "); `starling sweep " << g.file << " --out " << shell_quoted(g.out)
            << " --status` lists them\n";
  for (int task : r.gave_up) {
    const GridRun& run = runs[static_cast<std::size_t>(task)];
    std::cerr << "  gave up: " << run.name << " (log " << run.log << ")\n";
  }
}

// A calibration probe's wall seconds: the run's own `starling train` (its settings, attack and
// seed) for `iterations` iterations of `per` env steps into a throwaway store and folder.
double probe_seconds(const Grid& g, const GridRun& r, long long per, int iterations, const fs::path& dir) {
  Grid pg = g;
  pg.out = (dir / ("probe-" + std::to_string(iterations))).string();
  pg.db = (dir / ("probe-" + std::to_string(iterations) + ".sqlite")).string();
  GridRun pr = r;
  std::vector<sweep::Setting> kept;
  for (const auto& [k, v] : r.settings) {
    if (k != "env-steps" && k != "checkpoint-every") kept.emplace_back(k, v);
  }
  kept.emplace_back("env-steps", std::to_string(per * iterations));
  kept.emplace_back("checkpoint-every", std::to_string(iterations));
  pr.settings = kept;
  const std::string log = (dir / ("probe-" + std::to_string(iterations) + ".log")).string();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = sweep::start_process(sweep::self_executable(), [&] {
    std::vector<std::string> a = {"train"};
    for (std::string& x : sweep::train_args(pg, pr)) a.push_back(std::move(x));
    return a;
  }(), log);
  for (;;) {
    throw_if_interrupted("while calibrating " + r.scenario + " " + r.algorithm);
    const sweep::Exit e = sweep::wait_any(200);
    if (e.pid != pid) continue;
    if (e.code != 0) {
      std::ifstream in(log);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      throw SimulationError("the calibration run of " + r.scenario + " " + r.algorithm + " failed (exit " +
                            std::to_string(e.code) + "): " + text.substr(text.size() > 600 ? text.size() - 600 : 0));
    }
    break;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// `--estimate`: each (scenario, algorithm) with work left at the rate measured by this sweep's
// completed runs, else --throughput, else a calibration: its first run's train for 1 and for 4
// iterations, one process at a time; the difference is 3 iterations' time without start-up.
void print_estimate(const Grid& g, const std::vector<GridRun>& runs, const std::vector<int>& wanted,
                    const std::vector<sweep::TaskRecord>& records, double throughput, int jobs) {
  sweep::Rates rates;
  std::map<std::pair<std::string, std::string>, int> completed;
  for (const GridRun& r : runs) {
    if (records.at(static_cast<std::size_t>(r.task)).train_status == "completed") ++completed[{r.scenario, r.algorithm}];
  }
  for (const auto& [key, rate] : sweep::measured_rates(runs, records)) {
    rates[key] = {rate, "measured: " + std::to_string(completed[key]) + " completed run(s) of this sweep"};
  }
  std::optional<fs::path> tmp;
  for (int t : wanted) {
    const GridRun& r = runs.at(static_cast<std::size_t>(t));
    if (rates.count({r.scenario, r.algorithm})) continue;
    if (sweep::next_action(g, sweep::facts_of(r, records.at(static_cast<std::size_t>(t)))) == Action::Done) continue;
    if (throughput > 0) {
      rates[{r.scenario, r.algorithm}] = {throughput, "--throughput"};
      continue;
    }
    if (!tmp) {
      std::string tmpl = (fs::temp_directory_path() / "starling-estimate-XXXXXX").string();
      if (!::mkdtemp(tmpl.data())) throw SimulationError("cannot create a temporary folder for the calibration runs");
      tmp = tmpl;
    }
    long long per = 1024;
    for (const auto& [k, v] : r.settings) {
      if (k == "steps-per-iteration") per = std::stoll(v);
    }
    std::cerr << "sweep " << g.name << ": calibrating " << r.scenario << " " << r.algorithm << " (" << r.name
              << "'s settings, 1 and 4 iterations of " << per << " env steps)\n";
    const fs::path dir = *tmp / std::to_string(t);
    fs::create_directories(dir);
    const double one = probe_seconds(g, r, per, 1, dir), four = probe_seconds(g, r, per, 4, dir);
    const double rate = 3.0 * static_cast<double>(per) / std::max(1e-3, four - one);
    char buf[96];
    std::snprintf(buf, sizeof buf, "calibrated: 3 iterations in %.1f s", four - one);
    rates[{r.scenario, r.algorithm}] = {rate, buf};
  }
  if (tmp) {
    std::error_code ec;
    fs::remove_all(*tmp, ec);
  }
  const sweep::Cost c = sweep::sweep_cost(g, runs, wanted, records, rates, jobs, kTrainDefaultEnvSteps);
  std::cout << "sweep " << g.name << " (grid " << g.file << "): " << wanted.size() << " runs wanted, " << c.done
            << " done; the rest, " << jobs << " at a time" << (g.eval_episodes > 0 ? ", each with its eval of " +
                                                                   std::to_string(g.eval_episodes) + " env episodes" : "")
            << ":\n";
  std::size_t sw = 9, aw = 10;
  for (const sweep::CostLine& l : c.lines) sw = std::max(sw, l.scenario.size() + 1), aw = std::max(aw, l.algorithm.size() + 1);
  std::cout << std::left << std::setw(static_cast<int>(sw)) << "scenario" << std::setw(static_cast<int>(aw)) << "algorithm"
            << std::setw(6) << "runs" << std::setw(12) << "env steps" << std::setw(12) << "steps/s" << std::setw(11)
            << "per run" << "rate from\n";
  for (const sweep::CostLine& l : c.lines) {
    char steps[32], rate[32];
    std::snprintf(steps, sizeof steps, "%.3gM", l.env_steps / 1e6);
    std::snprintf(rate, sizeof rate, "%.0f", l.rate.env_steps_per_s);
    std::cout << std::setw(static_cast<int>(sw)) << l.scenario << std::setw(static_cast<int>(aw)) << l.algorithm << std::setw(6)
              << l.runs << std::setw(12) << steps << std::setw(12) << rate << std::setw(11)
              << sweep::duration_text(l.run_seconds / std::max(1, l.runs)) << l.rate.source << "\n";
  }
  std::cout << "total: " << sweep::duration_text(c.run_seconds) << " of runs; about " << sweep::duration_text(c.wall_seconds)
            << " of wall time with --jobs " << jobs << " (runs started in task order on the first free slot)\n";
  std::cout << "a calibration's rate is of a run's first iterations alone on the machine; runs sharing the cores, and "
               "the later iterations of a run as its flock learns, can be slower\n";
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  return guarded("sweep", [&]() -> int {
    std::string grid_file, emit_dir, out_dir;
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int jobs = cores, task = -1, parallel = 32;
    std::string tasks_text;
    double deadline_min = 0, throughput = 0;
    bool status = false, shared_store = false, estimate = false;
    std::vector<std::string> slurm_options;
    po::options_description desc("Options");
    desc.add_options()
        ("help,h", "show this help")
        ("grid", po::value(&grid_file)->required(), "the grid file (the first argument), e.g. configs/smoke.ini")
        ("jobs,j", from_def(&jobs), "runs at once, each a process of its own (default: the machine's hardware threads)")
        ("out", po::value(&out_dir), "the sweep's folder, instead of the grid's [sweep] out (and its db, unless [sweep] db names one)")
        ("estimate", po::bool_switch(&estimate), "print the wall time of the runs left (per scenario and algorithm, from this sweep's completed runs, else --throughput, else a calibration run of each: 1 and 4 iterations) and exit")
        ("status", po::bool_switch(&status), "list every run's state (done, pending, running, killed, interrupted, failed, gave-up, eval-pending) and exit")
        ("task", po::value(&task), "run only task I of the expanded grid (a Slurm array task: --task \"$SLURM_ARRAY_TASK_ID\")")
        ("tasks", po::value(&tasks_text), "run only these tasks, e.g. 0-11 or 0,4,8-9: one part of the grid, with --out giving the part its own store (merge the parts with `starling merge`)")
        ("deadline", po::value(&deadline_min), "start no train run that cannot finish within MINUTES from now (estimated from the store's completed runs of the same scenario and algorithm, else --throughput); the part then ends cleanly, the rest left pending; the eval of a trained run always starts")
        ("throughput", po::value(&throughput), "with --deadline or --estimate: env steps per second to assume where the store has no completed train run of a scenario and algorithm yet")
        ("emit-slurm", po::value(&emit_dir), "write DIR/sweep.sbatch (a Slurm job array, one task per run, each with its own store under <out>/tasks/), DIR/merge.sbatch (merges them into <out>/sweep.sqlite), DIR/submit.sh (submits both) and DIR/tasks.tsv, and exit")
        ("slurm-shared-store", po::bool_switch(&shared_store), "with --emit-slurm: every array task writes to the grid's one store instead (no merge step; only on a file system with working locks, never NFS)")
        ("slurm-parallel", from_def(&parallel), "with --emit-slurm: array tasks running at once (--array=0-N%K)")
        ("slurm-option", po::value(&slurm_options)->composing(), "with --emit-slurm: an #SBATCH line, repeatable, e.g. --slurm-option=--partition=cpu --slurm-option=--time=24:00:00");
    po::positional_options_description positional;
    positional.add("grid", 1);
    po::variables_map vm;
    const std::string usage =
        "usage: starling sweep GRID.ini [--jobs N] [--status] [--estimate] [--task I] [--emit-slurm DIR]\n\n"
        "Runs every run of a grid (scenarios x algorithms x attacks x seeds; docs/sweeps.md) as `starling train`\n"
        "processes, --jobs at a time, all writing to the grid's run store ([sweep] db, default\n"
        "results/sweeps/<name>/sweep.sqlite), each with checkpoints in <out>/runs/<run> and a log in <out>/logs/<run>.log.\n"
        "Resumable: run it again and completed runs are skipped, interrupted or killed ones continue from their\n"
        "checkpoints, failed ones are retried ([sweep] retries, default 1) and then reported. SIGTERM, SIGINT or SIGHUP\n"
        "stop every run 'interrupted' (exit 128 + signal). With [sweep] eval-episodes N, each final checkpoint is then\n"
        "evaluated for N env episodes under the run's attack. Exit status: 0 when every run is done, 1 when some gave up\n"
        "or run in another process, 2 for bad input (nothing started).";
    if (!parse_with_config("sweep", usage, args, desc, &positional, vm)) return 0;
    if (jobs < 1 || jobs > 4096) throw InputError("--jobs must be in 1..4096, got " + std::to_string(jobs));
    if (parallel < 1) throw InputError("--slurm-parallel must be at least 1, got " + std::to_string(parallel));
    Grid g = sweep::read_grid(grid_file);
    if (vm.count("out")) {
      if (out_dir.empty()) throw InputError("--out must name a folder");
      if (g.db == (fs::path(g.out) / "sweep.sqlite").string()) g.db = (fs::path(out_dir) / "sweep.sqlite").string();
      g.out = out_dir;
    }
    const std::vector<GridRun> runs = sweep::expand(g);
    if (task >= 0 && task >= static_cast<int>(runs.size())) {
      throw InputError("--task " + std::to_string(task) + " is beyond the grid's " + std::to_string(runs.size()) +
                       " runs (tasks 0.." + std::to_string(runs.size() - 1) + ")");
    }
    if (vm.count("task") && task < 0) throw InputError("--task must be a task index >= 0, got " + std::to_string(task));
    std::vector<int> part;
    if (vm.count("tasks")) {
      if (vm.count("task")) throw InputError("--task and --tasks both choose tasks; give one of them");
      part = parse_tasks(tasks_text, static_cast<int>(runs.size()));
    }
    if (vm.count("deadline") && !(deadline_min > 0 && deadline_min <= 525600)) {
      throw InputError("--deadline must be a number of minutes in (0, 525600] (a year), got " + number_text(deadline_min));
    }
    if (vm.count("throughput") && !(throughput > 0 && std::isfinite(throughput))) {
      throw InputError("--throughput must be a positive number of env steps per second, got " + number_text(throughput));
    }
    if (vm.count("throughput") && !vm.count("deadline") && !estimate) {
      throw InputError("--throughput only matters with --deadline or --estimate; add one or drop it");
    }
    if (estimate && (status || vm.count("deadline") || vm.count("emit-slurm"))) {
      throw InputError("--estimate prints the cost and exits; drop --status, --deadline and --emit-slurm");
    }
    const bool emit = vm.count("emit-slurm") > 0;
    if (emit && emit_dir.empty()) throw InputError("--emit-slurm must name a folder for the job scripts");
    if (emit && (status || task >= 0)) throw InputError("--emit-slurm writes a script and exits; drop --status and --task");
    if (emit && (vm.count("tasks") || vm.count("deadline"))) {
      throw InputError("--emit-slurm writes the whole grid as one job array; --tasks and --deadline choose a local part. "
                       "To submit some tasks only, emit the whole grid and pass the array's tasks to submit.sh, e.g. "
                       "submit.sh --array=0-11");
    }
    if (shared_store && !emit) throw InputError("--slurm-shared-store only matters with --emit-slurm DIR; add it or drop the flag");
    if (!emit && (!slurm_options.empty() || !vm["slurm-parallel"].defaulted())) {
      throw InputError("--slurm-option and --slurm-parallel only matter with --emit-slurm DIR; add it or drop them");
    }
    if (status && vm.count("deadline")) throw InputError("--status lists the runs and exits; --deadline and --throughput only matter when the sweep runs");
    check_runs(g, runs);
    if (emit) {
      emit_slurm(g, runs, emit_dir, std::min<int>(parallel, static_cast<int>(runs.size())), slurm_options, out_dir,
                 shared_store);
      return 0;
    }
    SweepDef def;
    def.name = g.name;
    def.grid_hash = sweep::grid_hash(g);
    def.grid_ini = sweep::normalised(g);
    for (const GridRun& r : runs) def.tasks.push_back({r.task, r.name, r.scenario, r.algorithm, r.attack, r.seed});
    if (status) {
      if (!fs::exists(g.db)) {
        std::cout << "sweep " << g.name << ": not started (no " << g.db << "); " << runs.size() << " runs to do\n";
        return 0;
      }
      RunStore store(g.db);
      store.register_sweep(def);  // refuses a database of another grid; writes only into an empty one
      print_status(g, runs, store.sweep_state(g.name), part);
      return 0;
    }
    if (estimate) {
      std::vector<int> wanted = task >= 0 ? std::vector<int>{task} : part;
      if (wanted.empty()) {
        for (const GridRun& r : runs) wanted.push_back(r.task);
      }
      std::vector<sweep::TaskRecord> records(runs.size());
      if (fs::exists(g.db)) {
        RunStore store(g.db);
        store.register_sweep(def);  // refuses a database of another grid; writes only into an empty one
        records = records_of(store.sweep_state(g.name));
      }
      install_interrupt_handlers();
      print_estimate(g, runs, wanted, records, throughput, task >= 0 ? 1 : jobs);
      return 0;
    }
    if (vm.count("deadline") && throughput <= 0 && !fs::exists(g.db)) {
      throw InputError("--deadline needs a throughput: " + g.db + " holds no completed train run to measure yet; pass "
                       "--throughput ENV_STEPS_PER_S (e.g. 1000 for ippo-local on the intersection on 2 cores)");
    }
    // The folders this invocation creates are removed again (when still empty) if the store then
    // refuses the sweep: a refused sweep leaves nothing behind.
    std::vector<fs::path> created;
    const auto make_dir = [&](const fs::path& dir) {
      std::error_code ec;
      std::vector<fs::path> missing;
      for (fs::path p = fs::absolute(dir); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) missing.push_back(p);
      fs::create_directories(dir, ec);
      if (ec) {
        throw InputError("cannot create the sweep's folder " + dir.string() + " (" + ec.message() +
                         "); pass an --out (or [sweep] out / db) in a writable place");
      }
      created.insert(created.end(), missing.begin(), missing.end());
    };
    make_dir(g.out);
    if (!fs::path(g.db).parent_path().empty()) make_dir(fs::path(g.db).parent_path());
    std::optional<RunStore> opened;
    int lock = -1;  // one sweep process per store; a --task's guard is its run's checkpoint lock
    std::vector<int> wanted = task >= 0 ? std::vector<int>{task} : part;
    if (wanted.empty()) {
      for (const GridRun& r : runs) wanted.push_back(r.task);
    }
    sweep::PoolDef pool;
    pool.jobs = task >= 0 ? 1 : jobs;
    pool.default_env_steps = kTrainDefaultEnvSteps;
    pool.eval_args = [&g](const GridRun& r) { return eval_args(g, r); };
    try {
      opened.emplace(g.db);
      opened->register_sweep(def);
      if (task < 0) lock = take_sweep_lock(g);
      if (vm.count("deadline")) {
        pool.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                std::chrono::duration<double>(60.0 * deadline_min));
        pool.throughput = throughput;
        // Every (scenario, algorithm) with work left needs a rate before anything starts.
        const std::vector<SweepTaskState> states = opened->sweep_state(g.name);
        const auto rates = sweep::measured_rates(runs, records_of(states));
        for (int t : wanted) {
          const GridRun& r = runs.at(static_cast<std::size_t>(t));
          if (states.at(static_cast<std::size_t>(t)).train_status == "completed" || rates.count({r.scenario, r.algorithm}) || throughput > 0) continue;
          throw InputError("--deadline needs a throughput for " + r.scenario + " " + r.algorithm +
                           ": the store holds no completed train run of it yet; pass --throughput ENV_STEPS_PER_S "
                           "(e.g. 1000 for ippo-local on the intersection on 2 cores)");
        }
      }
    } catch (const InputError&) {
      opened.reset();
      if (lock >= 0) ::close(lock);
      std::error_code ec;
      if (fs::exists(g.db, ec) && std::find(created.begin(), created.end(), fs::absolute(fs::path(g.db).parent_path())) != created.end()) {
        for (const char* tail : {"", "-wal", "-shm", ".sweep.lock"}) fs::remove(g.db + tail, ec);
      }
      for (const fs::path& d : created) fs::remove(d, ec);  // only empty ones go; innermost first
      throw;
    }
    RunStore& store = *opened;
    install_interrupt_handlers();
    if (task >= 0) {
      // one task: its checkpoint lock is the guard
    } else if (!part.empty()) {
      std::cerr << "sweep " << g.name << ": " << part.size() << " of " << runs.size() << " runs (--tasks " << tasks_text << "), "
                << jobs << " at a time; records in " << g.db << "\n";
    } else {
      std::cerr << "sweep " << g.name << ": " << runs.size() << " runs, " << jobs << " at a time; records in " << g.db << "\n";
    }
    // Under Slurm the scheduler signals every process of the task itself: nothing to forward.
    pool.forward_signals = std::getenv("SLURM_JOB_ID") == nullptr;
    StoreLedger ledger(store, g.name);
    const sweep::PoolResult r = sweep::run_pool(g, runs, wanted, pool, ledger, std::cerr);
    if (lock >= 0) ::close(lock);
    if (r.exit_code <= 1) print_summary(g, runs, r);
    return r.exit_code;
  });
}

}  // namespace starling::cli
