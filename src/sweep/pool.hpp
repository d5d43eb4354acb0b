// sweep: the local process pool of `starling sweep` (docs/sweeps.md). run_pool starts each run
// the grid decides on (next_action) as a `starling train` / `eval` child process of its own
// (libsumo holds one simulation per process), --jobs at a time, its stdout and stderr appended to
// the run's log file; it retries, skips runs busy elsewhere, keeps a --deadline and forwards a
// stop signal. Children get SIGTERM when the pool's process dies (PR_SET_PDEATHSIG), so a killed
// sweep leaves no orphans training on. What the run store says and records goes through the
// caller's RunLedger: src/sweep touches no storage.
#pragma once

#include "sweep/grid.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace starling::sweep {

// What the run store holds about one task of the sweep, as the pool reads it.
struct TaskRecord {
  std::int64_t train_run = -1, eval_run = -1;  // the task's latest train and eval runs; -1 = none
  std::string train_status, eval_status;      // their status ("running", "completed", ...)
  int failures = 0;                            // failures the sweep counted
  std::int64_t train_env_steps = 0;            // the train run's env steps so far
  double train_seconds = 0;                    // a completed train run's wall time; 0 otherwise
};

// The pool's access to the run store, implemented by the caller over it.
class RunLedger {
 public:
  virtual ~RunLedger() = default;
  virtual std::vector<TaskRecord> read() = 0;  // every task of the grid, in task order
  // Marks a run row left 'running' by a killed process as killed, with why.
  virtual void mark_killed(std::int64_t run_id, const std::string& why) = 0;
  // Counts a start (failed = false) or a failure (failed = true) of the task.
  virtual void count_attempt(int task, bool failed) = 0;
};

// A task's facts for next_action / state_label: the record plus its checkpoint and locks on disk.
RunFacts facts_of(const GridRun& run, const TaskRecord& record);

// Env steps per second of each (scenario, algorithm), measured over the completed train runs:
// their env steps over their wall time.
std::map<std::pair<std::string, std::string>, double> measured_rates(const std::vector<GridRun>& runs,
                                                                    const std::vector<TaskRecord>& records);

// The cost of a grid before it runs (`starling sweep --estimate`): every wanted task that is not
// done, at its (scenario, algorithm)'s rate, list-scheduled in task order onto `jobs` slots as
// run_pool starts them (a train its budget, a resume what is left, an eval its episodes at 1100
// env steps each, as the deadline's estimate).
struct Rate {
  double env_steps_per_s = 0;
  std::string source;  // where it was measured, for the table
};
using Rates = std::map<std::pair<std::string, std::string>, Rate>;
struct CostLine {
  std::string scenario, algorithm;
  int runs = 0;             // tasks with work left
  double env_steps = 0;     // their env steps left (evals' included)
  Rate rate;
  double run_seconds = 0;   // their time, one after another
};
struct Cost {
  std::vector<CostLine> lines;  // per (scenario, algorithm), in grid order
  double run_seconds = 0;       // every run one after another
  double wall_seconds = 0;      // on `jobs` slots
  int done = 0;                 // wanted tasks already done
};
// std::out_of_range when a (scenario, algorithm) with work left has no rate (the caller checks).
Cost sweep_cost(const Grid& grid, const std::vector<GridRun>& runs, const std::vector<int>& wanted,
                const std::vector<TaskRecord>& records, const Rates& rates, int jobs, long long default_env_steps);

struct PoolDef {
  int jobs = 1;                 // runs at once
  bool forward_signals = true;  // a stop signal is forwarded once to each child (false under Slurm)
  // Start no run whose estimate (its budget at the measured rate of its scenario and algorithm,
  // else `throughput` env steps per second, plus 10%) ends after this.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double throughput = 0;
  long long default_env_steps = 1'000'000;  // `starling train`'s budget where a run sets none
  // The `starling eval` arguments of a run (after the subcommand).
  std::function<std::vector<std::string>(const GridRun&)> eval_args;
};

struct PoolResult {
  int exit_code = 0;          // 0 every wanted run done (or deferred); 1 some gave up or are busy; 128 + signal
  int done = 0, busy = 0, deferred = 0;  // busy: running in another process; deferred: past the deadline
  std::vector<int> gave_up;   // tasks that failed retries + 1 times
  double seconds = 0;
};

// Runs the tasks in `wanted` until each is done, gave up or is busy elsewhere, or a handled
// signal arrives (core/interrupt.hpp). Writes one line per start, end, failure and minute (runs
// done, running, pending, time left) to `progress`; the summary is the caller's to print.
PoolResult run_pool(const Grid& grid, const std::vector<GridRun>& runs, const std::vector<int>& wanted,
                    const PoolDef& def, RunLedger& ledger, std::ostream& progress);

// The wall clock as HH:MM:SS, and a duration as 12s, 3m04s or 2h05m: the pool's progress lines.
std::string clock_text();
std::string duration_text(double seconds);

struct Exit {
  pid_t pid = -1;
  int code = 0;    // exit status; 128 + signal for a child killed by a signal
};

// Starts `program args...` with stdout and stderr appended to log (created, with its folder).
// Throws SimulationError when it cannot.
pid_t start_process(const std::string& program, const std::vector<std::string>& args, const std::string& log);

// Waits up to timeout_ms for any child to end; an Exit with pid -1 when none did.
Exit wait_any(int timeout_ms);

// This program's own executable (/proc/self/exe resolved).
std::string self_executable();

// Whether another process holds the exclusive flock of lock_file (false when it does not exist).
bool lock_held(const std::string& lock_file);

}  // namespace starling::sweep
