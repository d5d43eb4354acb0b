// sweep: grid files and what a sweep decides. A grid file (configs/*.ini, docs/sweeps.md) names
// the axes (scenarios, algorithms, attacks, seeds) and the settings every run shares; it expands
// into runs with stable names and task indexes. Pure logic: no processes, no storage.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace starling::sweep {

// One `key = value` of a [train] section, in file order (a key may repeat, e.g. sumo-option).
using Setting = std::pair<std::string, std::string>;

// Paths written in a grid file (the scenario axis, [sweep] out and db) are relative to the grid
// file's folder (absolute ones stay as written), joined and normalised lexically ("configs" +
// "../sumo_scenarios/x" = "sumo_scenarios/x"); the defaults below and the command line's --out
// are relative to the working directory, like every path a command is given (docs/sweeps.md).
struct Grid {
  std::string file;            // as given
  std::string name;            // [sweep] name; default: the file's stem
  std::string out;             // [sweep] out, resolved; default results/sweeps/<name>
  std::string db;              // [sweep] db, resolved; default <out>/sweep.sqlite
  int retries = 1;             // [sweep] retries: a failed run is started again this many times
  int eval_episodes = 0;       // [sweep] eval-episodes: eval of each final checkpoint (0 = none)
  std::vector<std::string> scenarios, algorithms, attacks;  // as written (the grid's identity, its hash)
  std::vector<std::string> scenario_paths;  // scenarios resolved against the grid file's folder
  std::vector<std::uint64_t> seeds;
  std::vector<Setting> train;  // [train]
  std::vector<std::pair<std::string, std::vector<Setting>>> train_by_algo;  // [train.<algo>]
  // Optional arm axis (replaces the attack axis): each arm is a named attack with its own
  // settings ([arm.<name>]: `attack = ...`, optionally `algo = ...` to run it for some algorithms
  // only, and any [train] key), so one grid holds arms that differ in several settings at once.
  struct Arm {
    std::string name, attack;
    std::vector<std::string> algorithms;  // empty: every algorithm of the algo axis
    std::vector<Setting> settings;        // replace [train] and [train.<algo>] keys of the same name
  };
  std::vector<Arm> arms;  // in axis order; empty: no arm axis
};

// One run of the expanded grid.
struct GridRun {
  int task = 0;                // index in the expansion (SLURM_ARRAY_TASK_ID)
  std::string name;            // <scenario folder name>-<algo>-<attack or arm>-s<seed>
  std::string scenario, algorithm, attack;  // scenario as the grid writes it
  std::string arm;             // the arm's name; "" without an arm axis
  std::string scenario_path;      // the scenario folder its runs are given (Grid::scenario_paths)
  std::uint64_t seed = 0;
  std::vector<Setting> settings;  // [train] with [train.<algo>] applied (its keys replace [train]'s)
  std::string checkpoint_dir;     // <out>/runs/<name>: `starling train --checkpoint-dir <out>/runs --run-name <name>`
  std::string log;                // <out>/logs/<name>.log
};

// Reads and checks a grid file. InputError naming the file, line and what is wrong: unknown
// section or key, an empty or missing axis, a repeated axis value, a seed that is not a
// non-negative integer (ranges "1-8" allowed), a [train] key the sweep owns (scenario, algo,
// attack, seed, db, checkpoint-dir, run-name, resume, config, dry-run, help; log-csv and run,
// which one file or id for every run cannot be), a [train.<algo>] of an algorithm not on the algo axis,
// an arm axis beside an attack axis, an arm without its [arm.<name>] section (or one without
// `attack`), an [arm.<name>] of an arm not on the axis or restricted to an algorithm not on it.
Grid read_grid(const std::string& path);

// The runs in task order: scenarios x algorithms x attacks (or arms) x seeds, seeds innermost;
// an arm restricted to some algorithms is left out of the others.
std::vector<GridRun> expand(const Grid& grid);

// The grid as normalised text: what makes its results (axes in order, settings sorted by key,
// eval-episodes), not where they go (out, db) or how failures are retried. Two grid files with
// the same normalised text are the same sweep.
std::string normalised(const Grid& grid);
// FNV-1a 64 of normalised(grid), 16 hex digits.
std::string grid_hash(const Grid& grid);

// A run's final checkpoint, <checkpoint_dir>/latest-<algorithm>.ckpt (and beside it the train
// and eval locks, <checkpoint>.lock and <checkpoint>.eval.lock).
std::string checkpoint_of(const GridRun& run);

// The `starling train` arguments of a run (after the subcommand): its axis values (the scenario
// as its path), --db, --checkpoint-dir <out>/runs, --run-name, then every setting as --key=value.
std::vector<std::string> train_args(const Grid& grid, const GridRun& run);

// What the sweep does next with a run, from what the store and the disk say about it.
struct RunFacts {
  std::string train_status;    // latest train run's status; "" = none
  std::string eval_status;     // latest eval run's status; "" = none
  bool checkpoint_exists = false;
  bool lock_held = false;      // another process trains it now (its checkpoint lock is held)
  int failures = 0;            // failures the sweep has seen
  bool eval_lock_held = false; // another process evaluates it now (<checkpoint>.eval.lock is held)
};
enum class Action { Done, Train, Resume, Eval, Busy, GaveUp };
Action next_action(const Grid& grid, const RunFacts& facts);
// The state as `--status` shows it: done, pending, running, killed, interrupted, failed,
// gave-up, eval-pending.
std::string state_label(const Grid& grid, const RunFacts& facts);

}  // namespace starling::sweep
