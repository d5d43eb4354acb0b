// store: the run store, the only code that includes SQLite. It owns the results database:
// runs, agent-episodes, attack steps, training iterations, on request trajectories, and the
// detectors' scores of `starling detect` (docs/results-schema.md).
// WAL journal, prepared statements, rows buffered in memory and written by flush() in one
// transaction, so a killed run leaves a valid database holding everything flushed so far.
//
// Not thread-safe: one RunStore per thread (several processes may share one file; WAL and the
// busy retry serialise their writes). A run left 'running' with no live process was killed (or
// the store destroyed without end_run); a run ended 'interrupted' was stopped by a signal.
//
// Contention: every write transaction that finds the database busy (another connection holds
// the write lock) is rolled back and retried with backoff until kBusyRetryMs have passed since
// its first attempt; only then does it fail. Rows stay buffered until they commit.
#pragma once

#include "core/records.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starling {

struct RunInfo {
  std::string command;         // "simulate", "train", "eval"
  std::string scenario;        // scenario directory name
  std::string config_ini;      // the whole resolved configuration, INI text
  std::uint64_t seed = 0;
  std::string git_commit;      // of the starling build
  std::string sumo_version;
  std::string torch_version;   // empty when built without LibTorch
  std::string attack = "none"; // target action of the attacker: none, benign, random, anti-correlated, human-like
  std::string algorithm;       // victim algorithm of train/eval runs; empty for simulate
  std::string precision;       // train/eval: the compute precision and why ("bf16 (auto: ...)"); empty for simulate
  std::string run_name;        // the sweep's name for the run (--run-name); empty outside sweeps
  std::string net_hash;        // FNV-1a 64 of the scenario's .net.xml as the run read it (hex); "" = not recorded
};

// One run of a sweep's expanded grid (`starling sweep`): task index (SLURM_ARRAY_TASK_ID),
// stable name, and its axis values (scenario as the grid names the folder).
struct SweepTask {
  int task = 0;
  std::string run_name, scenario, algorithm, attack;
  std::uint64_t seed = 0;
};

// A sweep as recorded: its name, the hash of its normalised grid and that grid's text.
struct SweepDef {
  std::string name, grid_hash, grid_ini;
  std::vector<SweepTask> tasks;
};

// What the store holds about one task of a sweep (RunStore::sweep_state): how often the sweep
// started it and saw it fail, and the latest train and eval runs of its name (-1 = none).
struct SweepTaskState {
  SweepTask task;
  int attempts = 0, failures = 0;
  std::int64_t train_run = -1;
  std::string train_status, train_message, train_config;
  int last_iteration = -1;       // of the train run's recorded iterations; -1 = none
  double last_success = 0.0;     // that iteration's success rate
  std::int64_t train_env_steps = 0;  // of the train run: MAX(iterations.env_steps)
  double train_seconds = 0.0;        // completed train run: the sum over its iterations of their
                                     // agent steps over their agent_steps_per_s, so a resumed run's
                                     // downtime is not counted (ended_at - started_at when no
                                     // iteration has a rate); 0 otherwise
  std::int64_t eval_run = -1;
  std::string eval_status;
};

// Interrupted: stopped by SIGTERM, SIGINT or SIGHUP after flushing what it had computed.
enum class RunStatus { Running, Completed, Failed, Interrupted };

// A run row as stored (RunStore::find_run).
struct StoredRun {
  std::string command, scenario, config_ini, attack, algorithm, status, net_hash;
  std::uint64_t seed = 0;
};

// Results that travel (docs/sweeps.md, "Parts and merging"). Both open their inputs read-only
// and write nothing unless every check passes (a new or refused output is removed).
struct ExportStats {
  int runs = 0;                       // completed runs copied
  std::int64_t episodes_kept = 0, episodes_dropped = 0;
};
// Writes a new store at dst (which must not exist) holding src's sweep and its completed runs:
// every iterations row and attack step, eval and simulate runs whole (trajectories included),
// and of each train run the agent-episodes of iterations >= first_iteration(its last iteration)
// plus every attack target's, with the dropped rows' exposure totals in compacted_runs.
ExportStats export_compact(const std::string& src, const std::string& dst, int (*first_iteration)(int last_iteration));
struct MergeStats {
  int added = 0, already = 0;  // runs copied; runs out already held (merging again changes nothing)
  int updated = 0;             // runs out held in an earlier state (not completed, fewer rows), replaced
  int detector_scores = 0;     // of runs out already held: a detector's scores out lacked or held
                               // from an earlier scoring (detector_runs.scored_at), copied or replaced
};
// Adds every run of each input to out (created when missing) with new run ids and its origin
// (run_origins: the input's file name and run id, or the origin the input already recorded),
// its detector scores included. Inputs may be of schema version 4 (no detector tables) or 5; out
// is written at version 5 (an existing version-4 out is upgraded, as RunStore does).
// Refuses (InputError, out unchanged) an input of another schema, of another sweep or grid hash
// than out's, or one whose run has the name and command of a different completed run in out.
// A run out already holds (same command, name, start and configuration) is skipped, unless out's
// copy is not completed and the input's is further along (another status, more rows): then the
// input's rows replace it under out's run id (a part merged while it ran, merged again later).
MergeStats merge_stores(const std::string& out, const std::vector<std::string>& inputs);

class RunStore {
 public:
  // Stored in PRAGMA user_version; a database of any other version is refused.
  // 3: runs.run_name, the sweeps, sweep_runs and trajectories tables
  // 4: run_origins and compacted_runs (starling merge / export), iterations.kl_coeff, runs.net_hash
  // 5: detector_runs, detector_cars and detector_steps (`starling detect`)
  static constexpr int kSchemaVersion = 5;
  // The oldest version this build reads (ReportReader, merge, export) and upgrades when it opens
  // one to write: version 4 is version 5 without the detector tables, so opening a version-4 file
  // here creates them and sets user_version 5, in one transaction (docs/results-schema.md).
  static constexpr int kOldestReadableVersion = 4;
  static bool readable_version(int v) { return v >= kOldestReadableVersion && v <= kSchemaVersion; }
  // How long a write transaction that finds the database busy is retried (rolled back, then
  // begun again with backoff from 20 ms to 1 s) before it fails; docs/results-schema.md.
  static constexpr int kBusyRetryMs = 60'000;

  // Opens (creating if needed) the database at path and its schema, upgrading a version-4 file
  // to version 5 in place. Throws InputError when the path cannot be opened or holds a database
  // of another schema.
  explicit RunStore(const std::string& path);
  // Flushes if it can (a failure is reported on stderr, never thrown). Does not end the run: a
  // run without end_run stays 'running', exactly as if the process had been killed.
  ~RunStore();
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  // Flushes rows still buffered for a previous run, then inserts and commits the run row
  // (status running, start time now) and returns its run_id. The seed is stored as a signed
  // 64-bit integer (seeds >= 2^63 wrap to negative values; cast back to uint64 to recover).
  std::int64_t begin_run(const RunInfo& info);
  // Reopens train run `run_id` to append to it (`starling train --resume`): in one transaction,
  // deletes what it recorded after the checkpoint being resumed (iterations rows after
  // `iteration`, agent_episodes of later iterations or of env episodes >= next_env_episode,
  // attack_steps of env episodes >= next_env_episode), and sets it running again (ended_at NULL,
  // message ''). It is then the open run, as after begin_run. Throws InputError when the database
  // holds no such run, or it is not a train run of `algorithm`, before changing anything.
  // When config_ini is not empty it replaces runs.config_ini (the resumed run's configuration,
  // which may differ from the stored one in its budget only; the CLI checks that).
  void resume_run(std::int64_t run_id, const std::string& algorithm, int iteration, int next_env_episode,
                  const std::string& config_ini = "");
  // The trajectories rows of one env episode of a run, by step then agent_id (empty when none
  // were recorded). Reads only what was flushed.
  std::vector<TrajectoryRecord> trajectory(std::int64_t run_id, int env_episode);
  // The stored row of run_id; nullopt when the database holds no such run. Reads only.
  std::optional<StoredRun> find_run(std::int64_t run_id);

  // `starling detect`. Every trajectories row of run_id by (env_episode, step, agent_id), each
  // with the clean action of the attack_steps row of the same env episode, step and target_agent
  // = agent_id when there is one. Reads only what was flushed.
  std::vector<SampledTrajectoryRecord> run_trajectories(std::int64_t run_id);
  // The run ids whose run_name is `name`, ascending (empty when none). Reads only.
  std::vector<std::int64_t> runs_named(const std::string& name);
  // What write_detector_scores replaced: the earlier scoring of that run and detector, if any.
  struct DetectorReplaced {
    bool replaced = false;
    std::string scored_at;        // the earlier detector_runs.scored_at
    std::int64_t cars = 0, steps = 0;  // its detector_cars and detector_steps rows
  };
  // Writes one detector's scores of run_id in one transaction: its earlier rows of that detector
  // (detector_runs, detector_cars, detector_steps) deleted, then detector_runs (scored_at now)
  // and every car and step row inserted. Needs no open run. Throws InputError for an unknown
  // detector or a run the database does not hold, SimulationError (nothing written) for a
  // non-finite or negative score or any SQLite failure.
  DetectorReplaced write_detector_scores(std::int64_t run_id, const DetectorScores& scores);
  // Buffered in memory for the run begun last; nothing is written until flush(). Throws
  // SimulationError (and buffers nothing) if no run is open or a double is NaN/inf, naming it.
  void add(const AgentEpisodeRecord& row);
  void add(const AttackStepRecord& row);
  void add(const IterationRecord& row);
  void add(const TrajectoryRecord& row);  // trajectories (eval / simulate --record-trajectories)
  // Writes all buffered rows in one transaction (BEGIN IMMEDIATE ... COMMIT). On error rolls
  // back, keeps the rows buffered and throws SimulationError with SQLite's message.
  void flush();
  // Flushes, then sets status (Completed, Failed or Interrupted), end time and message. If the
  // flush fails (after the busy retries) the run is recorded as failed with the flush error
  // appended to the message; that error is rethrown for Completed and swallowed for Failed and
  // Interrupted (the caller is already handling a failure or a signal).
  void end_run(RunStatus status, const std::string& message = "");

  // Sweeps. A database holds at most one sweep, and then only its runs: register_sweep records
  // the sweep and its tasks in an empty database, does nothing when it holds this very sweep
  // (same name and grid hash), and throws InputError (changing nothing) when it holds another
  // sweep, the same sweep of another grid, or runs no sweep made.
  void register_sweep(const SweepDef& sweep);
  // Every task of sweep `name` in task order, with its latest runs. Reads only.
  std::vector<SweepTaskState> sweep_state(const std::string& name);
  // Ends run `run_id` 'failed' with the message, if it is still 'running' (a killed process's row
  // that a sweep supersedes). Does nothing to a run that ended.
  void mark_killed(std::int64_t run_id, const std::string& message);
  // Counts a start (failed = false) or a failure (failed = true) of task `task` of sweep `name`.
  void count_attempt(const std::string& name, int task, bool failed);

  std::int64_t run_id() const;        // of the run begun last; -1 before begin_run
  bool run_open() const;              // a run was begun and not yet ended
  std::size_t pending_rows() const;   // rows buffered and not yet flushed
  // For tests: the busy retry budget of this store (default kBusyRetryMs).
  void set_busy_retry_ms(int ms);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling
