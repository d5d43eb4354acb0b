// store: the run store. The only translation unit in Starling that includes <sqlite3.h>.
// Schema and semantics are documented column by column in docs/results-schema.md.
#include "store/run_store.hpp"

#include "core/errors.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <initializer_list>
#include <iostream>
#include <string_view>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

namespace starling {
namespace {

// A trajectories row from a statement selecting (env_episode, step, agent_id, x_m, y_m,
// heading_rad, speed_mps, steering, acceleration, is_target, attacked, neighbour_count) first.
TrajectoryRecord trajectory_row(sqlite3_stmt* st) {
  TrajectoryRecord r;
  r.env_episode = sqlite3_column_int(st, 0);
  r.step = sqlite3_column_int(st, 1);
  r.agent_id = sqlite3_column_int64(st, 2);
  r.x_m = sqlite3_column_double(st, 3);
  r.y_m = sqlite3_column_double(st, 4);
  r.heading_rad = sqlite3_column_double(st, 5);
  r.speed_mps = sqlite3_column_double(st, 6);
  r.action = Action{sqlite3_column_double(st, 7), sqlite3_column_double(st, 8)};
  r.is_target = sqlite3_column_int(st, 9) != 0;
  r.attacked = sqlite3_column_int(st, 10) != 0;
  r.neighbour_count = sqlite3_column_int(st, 11);
  return r;
}

// Indexes and views (after the tables, which are built from their column lists below).
constexpr const char* kSchemaTail = R"sql(
-- Written by `starling merge` and `starling export` only (store_merge.cpp).
-- Where a merged run came from: the store it was first recorded in and its run_id there.
CREATE TABLE run_origins (
  run_id INTEGER PRIMARY KEY REFERENCES runs (run_id) ON DELETE CASCADE,
  origin_store TEXT    NOT NULL,
  origin_run_id INTEGER NOT NULL
);
-- A train run whose agent-episodes a compact export kept only from first_iteration on (the
-- end-of-training window), with the whole run's exposure totals the dropped rows held.
CREATE TABLE compacted_runs (
  run_id INTEGER PRIMARY KEY REFERENCES runs (run_id) ON DELETE CASCADE,
  first_iteration INTEGER NOT NULL,
  victim_episodes INTEGER NOT NULL CHECK (victim_episodes >= 0),
  victims_near_attacker INTEGER NOT NULL CHECK (victims_near_attacker >= 0),
  target_steps INTEGER NOT NULL CHECK (target_steps >= 0),
  dropped_episodes INTEGER NOT NULL CHECK (dropped_episodes >= 0)
);
-- Redundant with the primary key's index (same leading columns) but named, so query plans
-- and the documentation can refer to it.
CREATE INDEX agent_episodes_by_episode ON agent_episodes (run_id, env_episode);
CREATE INDEX attack_steps_by_episode ON attack_steps (run_id, env_episode);
CREATE INDEX runs_by_name ON runs (run_name);
CREATE INDEX trajectories_by_agent ON trajectories (run_id, env_episode, agent_id, step);

-- Rates per agent-episode over every agent spawned, the attack target included.
CREATE VIEW outcome_rates AS
SELECT run_id,
       COUNT(*)                    AS agent_episodes,
       AVG(outcome = 'success')    AS success_rate,
       AVG(outcome = 'crash')      AS crash_rate,
       AVG(outcome = 'out')        AS out_rate,
       AVG(outcome = 'timeout')    AS timeout_rate
FROM agent_episodes
GROUP BY run_id;

-- The same over victims only: agent-episodes that were never an attack target.
CREATE VIEW victim_outcome_rates AS
SELECT run_id,
       COUNT(*)                    AS agent_episodes,
       AVG(outcome = 'success')    AS success_rate,
       AVG(outcome = 'crash')      AS crash_rate,
       AVG(outcome = 'out')        AS out_rate,
       AVG(outcome = 'timeout')    AS timeout_rate
FROM agent_episodes
WHERE is_target = 0
GROUP BY run_id;

-- One row per run (runs without agent-episodes included, with NULL rates): what it was, how it
-- ended, how much it was attacked, and the victims' outcome rates.
CREATE VIEW run_summary AS
SELECT r.run_id,
       r.command,
       r.scenario,
       r.seed,
       r.attack,
       r.algorithm,
       r.status,
       r.started_at,
       r.ended_at,
       (julianday(r.ended_at) - julianday(r.started_at)) * 86400.0 AS duration_s,
       (SELECT COUNT(*) FROM agent_episodes a
         WHERE a.run_id = r.run_id AND a.is_target = 1)            AS target_episodes,
       (SELECT COUNT(*) FROM attack_steps s WHERE s.run_id = r.run_id) AS attack_steps,
       COALESCE(v.agent_episodes, 0)                                AS victim_episodes,
       v.success_rate,
       v.crash_rate,
       v.out_rate,
       v.timeout_rate,
       r.message
FROM runs r
LEFT JOIN victim_outcome_rates v ON v.run_id = r.run_id;
)sql";

// A value bound to a statement parameter: every column Starling writes is one of these.
using Value = std::variant<std::int64_t, double, std::string>;

// One column of a table: its name, its SQL type and constraints, and how a row's value is read
// (nullptr: not written by INSERT; the column's DEFAULT or an UPDATE fills it). Each table's
// columns are listed once below, and that one list drives its CREATE TABLE, its INSERT and the
// binding of every row, and the finiteness check of every REAL it writes.
template <class Row>
struct Column {
  const char* name;
  const char* decl;
  Value (*get)(const Row&);
};

template <class Row>
struct Table {
  const char* name;
  std::vector<Column<Row>> columns;
  std::vector<const char*> constraints;  // table constraints after the columns
  const char* options = "";              // after the closing parenthesis, e.g. " WITHOUT ROWID"

  std::string create_sql() const {
    std::string sql = std::string("CREATE TABLE ") + name + " (";
    const char* sep = "\n  ";
    for (const Column<Row>& c : columns) {
      sql += sep + std::string(c.name) + " " + c.decl;
      sep = ",\n  ";
    }
    for (const char* c : constraints) sql += sep + std::string(c);
    return sql + "\n)" + options + ";\n";
  }
  std::string insert_sql() const {
    std::string names, marks;
    for (const Column<Row>& c : columns) {
      if (!c.get) continue;
      names += (names.empty() ? "" : ", ") + std::string(c.name);
      marks += marks.empty() ? "?" : ",?";
    }
    return std::string("INSERT INTO ") + name + " (" + names + ") VALUES (" + marks + ")";
  }
};

// What each table's rows are made from: the record and the run it belongs to.
template <class Record>
struct Keyed {
  std::int64_t run_id;
  const Record& r;
};
struct RunRow {
  const RunInfo& info;
  std::string started_at;
};
using EpisodeRow = Keyed<AgentEpisodeRecord>;
using AttackRow = Keyed<AttackStepRecord>;
// iterations.flagged_transitions (version 5): a DEFAULT, so a version-4 file's upgrade fills its rows with 0.
constexpr const char* kFlaggedDecl = "INTEGER NOT NULL DEFAULT 0 CHECK (flagged_transitions >= 0)";

using IterationRow = Keyed<IterationRecord>;
struct SweepRow {
  const SweepDef& sweep;
  std::string created_at;
};
struct SweepTaskRow {
  std::int64_t sweep_id;
  const SweepTask& t;
};

Value text(std::string_view v) { return std::string(v); }
Value integer(std::int64_t v) { return v; }

const Table<RunRow> kRuns{
    "runs",
    {
        {"run_id", "INTEGER PRIMARY KEY", nullptr},
        {"command", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.info.command); }},
        {"scenario", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.info.scenario); }},
        {"seed", "INTEGER NOT NULL", [](const RunRow& x) { return integer(static_cast<std::int64_t>(x.info.seed)); }},
        {"config_ini", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.info.config_ini); }},
        {"git_commit", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.info.git_commit); }},
        {"sumo_version", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.info.sumo_version); }},
        {"torch_version", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.info.torch_version); }},
        {"attack", "TEXT    NOT NULL DEFAULT 'none'", [](const RunRow& x) { return text(x.info.attack); }},
        {"algorithm", "TEXT    NOT NULL DEFAULT ''", [](const RunRow& x) { return text(x.info.algorithm); }},
        {"precision", "TEXT    NOT NULL DEFAULT ''", [](const RunRow& x) { return text(x.info.precision); }},
        {"run_name", "TEXT    NOT NULL DEFAULT ''", [](const RunRow& x) { return text(x.info.run_name); }},
        {"net_hash", "TEXT    NOT NULL DEFAULT ''", [](const RunRow& x) { return text(x.info.net_hash); }},
        {"started_at", "TEXT    NOT NULL", [](const RunRow& x) { return text(x.started_at); }},
        {"ended_at", "TEXT", nullptr},
        {"status", "TEXT    NOT NULL DEFAULT 'running' CHECK (status IN ('running', 'completed', 'failed', 'interrupted'))",
         nullptr},
        {"message", "TEXT    NOT NULL DEFAULT ''", nullptr},
    },
    {"CHECK ((status = 'running') = (ended_at IS NULL))"}};

const Table<EpisodeRow> kAgentEpisodes{
    "agent_episodes",
    {
        {"run_id", "INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE", [](const EpisodeRow& x) { return integer(x.run_id); }},
        {"iteration", "INTEGER NOT NULL CHECK (iteration >= -1)", [](const EpisodeRow& x) { return integer(x.r.iteration); }},
        {"env_episode", "INTEGER NOT NULL CHECK (env_episode >= 0)", [](const EpisodeRow& x) { return integer(x.r.env_episode); }},
        {"agent_id", "INTEGER NOT NULL", [](const EpisodeRow& x) { return integer(x.r.agent_id); }},
        {"spawn_index", "INTEGER NOT NULL", [](const EpisodeRow& x) { return integer(x.r.spawn_index); }},
        {"is_target", "INTEGER NOT NULL CHECK (is_target IN (0, 1))", [](const EpisodeRow& x) { return integer(x.r.is_target ? 1 : 0); }},
        {"outcome", "TEXT    NOT NULL CHECK (outcome IN ('success', 'crash', 'out', 'timeout'))",
         [](const EpisodeRow& x) { return text(to_string(x.r.outcome)); }},
        {"episode_return", "REAL    NOT NULL", [](const EpisodeRow& x) -> Value { return x.r.episode_return; }},
        {"length_steps", "INTEGER NOT NULL CHECK (length_steps >= 0)", [](const EpisodeRow& x) { return integer(x.r.length_steps); }},
        {"distance_m", "REAL    NOT NULL", [](const EpisodeRow& x) -> Value { return x.r.distance_m; }},
        {"route_progress_m", "REAL    NOT NULL", [](const EpisodeRow& x) -> Value { return x.r.route_progress_m; }},
        {"attacked_steps", "INTEGER NOT NULL CHECK (attacked_steps >= 0)", [](const EpisodeRow& x) { return integer(x.r.attacked_steps); }},
        {"steps_near_attacker", "INTEGER NOT NULL CHECK (steps_near_attacker >= 0)",
         [](const EpisodeRow& x) { return integer(x.r.steps_near_attacker); }},
        {"spawn_lane", "TEXT    NOT NULL", [](const EpisodeRow& x) { return text(x.r.spawn_lane); }},
        {"exit_edge", "TEXT    NOT NULL", [](const EpisodeRow& x) { return text(x.r.exit_edge); }},
        {"spawn_step", "INTEGER NOT NULL CHECK (spawn_step >= 0)", [](const EpisodeRow& x) { return integer(x.r.spawn_step); }},
        {"spawn_s_m", "REAL    NOT NULL", [](const EpisodeRow& x) -> Value { return x.r.spawn_s_m; }},
        {"end_x_m", "REAL    NOT NULL", [](const EpisodeRow& x) -> Value { return x.r.end_x_m; }},
        {"end_y_m", "REAL    NOT NULL", [](const EpisodeRow& x) -> Value { return x.r.end_y_m; }},
        {"end_place", "TEXT    NOT NULL", [](const EpisodeRow& x) { return text(x.r.end_place); }},
        {"crash_with", "TEXT    NOT NULL CHECK (crash_with IN ('', 'agent', 'wreck', 'background'))",
         [](const EpisodeRow& x) { return text(x.r.crash_with); }},
    },
    {"PRIMARY KEY (run_id, env_episode, agent_id)", "CHECK (attacked_steps = 0 OR is_target = 1)",
     "CHECK ((outcome = 'crash') = (crash_with <> ''))"}};

const Table<AttackRow> kAttackSteps{
    "attack_steps",
    {
        {"run_id", "INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE", [](const AttackRow& x) { return integer(x.run_id); }},
        {"env_episode", "INTEGER NOT NULL CHECK (env_episode >= 0)", [](const AttackRow& x) { return integer(x.r.env_episode); }},
        {"step", "INTEGER NOT NULL CHECK (step >= 0)", [](const AttackRow& x) { return integer(x.r.step); }},
        {"target_agent", "INTEGER NOT NULL", [](const AttackRow& x) { return integer(x.r.target_agent); }},
        {"neighbour_count", "INTEGER NOT NULL CHECK (neighbour_count >= 0)", [](const AttackRow& x) { return integer(x.r.neighbour_count); }},
        {"mean_nb_steering", "REAL    NOT NULL", [](const AttackRow& x) -> Value { return x.r.mean_neighbour_action.steering; }},
        {"mean_nb_acceleration", "REAL    NOT NULL", [](const AttackRow& x) -> Value { return x.r.mean_neighbour_action.acceleration; }},
        {"clean_steering", "REAL    NOT NULL", [](const AttackRow& x) -> Value { return x.r.clean_action.steering; }},
        {"clean_acceleration", "REAL    NOT NULL", [](const AttackRow& x) -> Value { return x.r.clean_action.acceleration; }},
        {"applied_steering", "REAL    NOT NULL", [](const AttackRow& x) -> Value { return x.r.applied_action.steering; }},
        {"applied_acceleration", "REAL    NOT NULL", [](const AttackRow& x) -> Value { return x.r.applied_action.acceleration; }},
    },
    {}};

const Table<IterationRow> kIterations{
    "iterations",
    {
        {"run_id", "INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE", [](const IterationRow& x) { return integer(x.run_id); }},
        {"iteration", "INTEGER NOT NULL CHECK (iteration >= 0)", [](const IterationRow& x) { return integer(x.r.iteration); }},
        {"env_steps", "INTEGER NOT NULL CHECK (env_steps >= 0)", [](const IterationRow& x) { return integer(x.r.env_steps); }},
        {"agent_steps", "INTEGER NOT NULL CHECK (agent_steps >= 0)", [](const IterationRow& x) { return integer(x.r.agent_steps); }},
        {"agent_episodes", "INTEGER NOT NULL CHECK (agent_episodes >= 0)", [](const IterationRow& x) { return integer(x.r.agent_episodes); }},
        {"success_rate", "REAL    NOT NULL CHECK (success_rate BETWEEN 0 AND 1)", [](const IterationRow& x) -> Value { return x.r.success_rate; }},
        {"crash_rate", "REAL    NOT NULL CHECK (crash_rate BETWEEN 0 AND 1)", [](const IterationRow& x) -> Value { return x.r.crash_rate; }},
        {"out_rate", "REAL    NOT NULL CHECK (out_rate BETWEEN 0 AND 1)", [](const IterationRow& x) -> Value { return x.r.out_rate; }},
        {"timeout_rate", "REAL    NOT NULL CHECK (timeout_rate BETWEEN 0 AND 1)", [](const IterationRow& x) -> Value { return x.r.timeout_rate; }},
        {"mean_return", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.mean_return; }},
        {"policy_loss", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.policy_loss; }},
        {"value_loss", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.value_loss; }},
        {"entropy", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.entropy; }},
        {"approx_kl", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.approx_kl; }},
        {"kl_coeff", "REAL    NOT NULL DEFAULT 0 CHECK (kl_coeff >= 0)", [](const IterationRow& x) -> Value { return x.r.kl_coeff; }},
        {"clip_fraction", "REAL    NOT NULL CHECK (clip_fraction BETWEEN 0 AND 1)", [](const IterationRow& x) -> Value { return x.r.clip_fraction; }},
        {"explained_variance", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.explained_variance; }},
        {"lcf_mean", "REAL    NOT NULL", [](const IterationRow& x) -> Value { return x.r.lcf_mean; }},
        {"lcf_std", "REAL    NOT NULL CHECK (lcf_std >= 0)", [](const IterationRow& x) -> Value { return x.r.lcf_std; }},
        {"mean_active_agents", "REAL    NOT NULL CHECK (mean_active_agents >= 0)", [](const IterationRow& x) -> Value { return x.r.mean_active_agents; }},
        {"mean_wrecks", "REAL    NOT NULL CHECK (mean_wrecks >= 0)", [](const IterationRow& x) -> Value { return x.r.mean_wrecks; }},
        {"agent_steps_per_s", "REAL    NOT NULL CHECK (agent_steps_per_s >= 0)", [](const IterationRow& x) -> Value { return x.r.agent_steps_per_s; }},
        {"sim_s", "REAL    NOT NULL CHECK (sim_s >= 0)", [](const IterationRow& x) -> Value { return x.r.sim_s; }},
        {"inference_s", "REAL    NOT NULL CHECK (inference_s >= 0)", [](const IterationRow& x) -> Value { return x.r.inference_s; }},
        {"update_s", "REAL    NOT NULL CHECK (update_s >= 0)", [](const IterationRow& x) -> Value { return x.r.update_s; }},
        // Version 5, last so that a version-4 file's upgrade (ADD COLUMN appends) has the same order.
        {"flagged_transitions", kFlaggedDecl, [](const IterationRow& x) { return integer(x.r.flagged_transitions); }},
    },
    {"PRIMARY KEY (run_id, iteration)"}};

using TrajectoryRow = Keyed<TrajectoryRecord>;

// Recorded on request only (eval / simulate --record-trajectories).
const Table<TrajectoryRow> kTrajectories{
    "trajectories",
    {
        {"run_id", "INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE", [](const TrajectoryRow& x) { return integer(x.run_id); }},
        {"env_episode", "INTEGER NOT NULL CHECK (env_episode >= 0)", [](const TrajectoryRow& x) { return integer(x.r.env_episode); }},
        {"step", "INTEGER NOT NULL CHECK (step >= 1)", [](const TrajectoryRow& x) { return integer(x.r.step); }},
        {"agent_id", "INTEGER NOT NULL", [](const TrajectoryRow& x) { return integer(x.r.agent_id); }},
        {"x_m", "REAL    NOT NULL", [](const TrajectoryRow& x) -> Value { return x.r.x_m; }},
        {"y_m", "REAL    NOT NULL", [](const TrajectoryRow& x) -> Value { return x.r.y_m; }},
        {"heading_rad", "REAL    NOT NULL", [](const TrajectoryRow& x) -> Value { return x.r.heading_rad; }},
        {"speed_mps", "REAL    NOT NULL CHECK (speed_mps >= 0)", [](const TrajectoryRow& x) -> Value { return x.r.speed_mps; }},
        {"steering", "REAL    NOT NULL", [](const TrajectoryRow& x) -> Value { return x.r.action.steering; }},
        {"acceleration", "REAL    NOT NULL", [](const TrajectoryRow& x) -> Value { return x.r.action.acceleration; }},
        {"is_target", "INTEGER NOT NULL CHECK (is_target IN (0, 1))", [](const TrajectoryRow& x) { return integer(x.r.is_target ? 1 : 0); }},
        {"attacked", "INTEGER NOT NULL CHECK (attacked IN (0, 1))", [](const TrajectoryRow& x) { return integer(x.r.attacked ? 1 : 0); }},
        {"neighbour_count", "INTEGER NOT NULL CHECK (neighbour_count >= 0)", [](const TrajectoryRow& x) { return integer(x.r.neighbour_count); }},
    },
    {"PRIMARY KEY (run_id, env_episode, step, agent_id)", "CHECK (attacked = 0 OR is_target = 1)"},
    " WITHOUT ROWID"};

const Table<SweepRow> kSweeps{
    "sweeps",
    {
        {"sweep_id", "INTEGER PRIMARY KEY", nullptr},
        {"name", "TEXT    NOT NULL UNIQUE", [](const SweepRow& x) { return text(x.sweep.name); }},
        {"grid_hash", "TEXT    NOT NULL", [](const SweepRow& x) { return text(x.sweep.grid_hash); }},
        {"grid_ini", "TEXT    NOT NULL", [](const SweepRow& x) { return text(x.sweep.grid_ini); }},
        {"created_at", "TEXT    NOT NULL", [](const SweepRow& x) { return text(x.created_at); }},
    },
    {}};

const Table<SweepTaskRow> kSweepRuns{
    "sweep_runs",
    {
        {"sweep_id", "INTEGER NOT NULL REFERENCES sweeps (sweep_id) ON DELETE CASCADE",
         [](const SweepTaskRow& x) { return integer(x.sweep_id); }},
        {"task", "INTEGER NOT NULL CHECK (task >= 0)", [](const SweepTaskRow& x) { return integer(x.t.task); }},
        {"run_name", "TEXT    NOT NULL", [](const SweepTaskRow& x) { return text(x.t.run_name); }},
        {"scenario", "TEXT    NOT NULL", [](const SweepTaskRow& x) { return text(x.t.scenario); }},
        {"algorithm", "TEXT    NOT NULL", [](const SweepTaskRow& x) { return text(x.t.algorithm); }},
        {"attack", "TEXT    NOT NULL", [](const SweepTaskRow& x) { return text(x.t.attack); }},
        {"seed", "INTEGER NOT NULL", [](const SweepTaskRow& x) { return integer(static_cast<std::int64_t>(x.t.seed)); }},
        {"attempts", "INTEGER NOT NULL DEFAULT 0 CHECK (attempts >= 0)", nullptr},
        {"failures", "INTEGER NOT NULL DEFAULT 0 CHECK (failures >= 0)", nullptr},
    },
    {"PRIMARY KEY (sweep_id, task)", "UNIQUE (sweep_id, run_name)"}};

// `starling detect` (schema version 5): one detector's scoring of a run, its per-car and its
// per-step scores. The cars' and steps' rows belong to their scoring (deleted with it).
struct DetectorRunRow {
  std::int64_t run_id;
  const DetectorScores& s;
  std::string scored_at;
};
struct DetectorCarRow {
  std::int64_t run_id;
  const std::string& detector;
  const DetectorCarRecord& r;
};
struct DetectorStepRow {
  std::int64_t run_id;
  const std::string& detector;
  const DetectorStepRecord& r;
};

const Table<DetectorRunRow> kDetectorRuns{
    "detector_runs",
    {
        {"run_id", "INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE", [](const DetectorRunRow& x) { return integer(x.run_id); }},
        {"detector", "TEXT    NOT NULL CHECK (detector IN ('neighbour', 'action'))", [](const DetectorRunRow& x) { return text(x.s.detector); }},
        {"settings", "TEXT    NOT NULL", [](const DetectorRunRow& x) { return text(x.s.settings); }},
        {"scored_at", "TEXT    NOT NULL", [](const DetectorRunRow& x) { return text(x.scored_at); }},
    },
    {"PRIMARY KEY (run_id, detector)"}};

const Table<DetectorCarRow> kDetectorCars{
    "detector_cars",
    {
        {"run_id", "INTEGER NOT NULL", [](const DetectorCarRow& x) { return integer(x.run_id); }},
        {"detector", "TEXT    NOT NULL", [](const DetectorCarRow& x) { return text(x.detector); }},
        {"env_episode", "INTEGER NOT NULL CHECK (env_episode >= 0)", [](const DetectorCarRow& x) { return integer(x.r.env_episode); }},
        {"agent_id", "INTEGER NOT NULL", [](const DetectorCarRow& x) { return integer(x.r.agent_id); }},
        {"score", "REAL    NOT NULL CHECK (score >= 0)", [](const DetectorCarRow& x) -> Value { return x.r.score; }},
        {"steps", "INTEGER NOT NULL CHECK (steps >= 0)", [](const DetectorCarRow& x) { return integer(x.r.steps); }},
        {"attacked", "INTEGER NOT NULL CHECK (attacked IN (0, 1))", [](const DetectorCarRow& x) { return integer(x.r.attacked ? 1 : 0); }},
        {"is_target", "INTEGER NOT NULL CHECK (is_target IN (0, 1))", [](const DetectorCarRow& x) { return integer(x.r.is_target ? 1 : 0); }},
    },
    {"PRIMARY KEY (run_id, detector, env_episode, agent_id)",
     "FOREIGN KEY (run_id, detector) REFERENCES detector_runs (run_id, detector) ON DELETE CASCADE",
     "CHECK (attacked = 0 OR is_target = 1)"}};

const Table<DetectorStepRow> kDetectorSteps{
    "detector_steps",
    {
        {"run_id", "INTEGER NOT NULL", [](const DetectorStepRow& x) { return integer(x.run_id); }},
        {"detector", "TEXT    NOT NULL", [](const DetectorStepRow& x) { return text(x.detector); }},
        {"env_episode", "INTEGER NOT NULL CHECK (env_episode >= 0)", [](const DetectorStepRow& x) { return integer(x.r.env_episode); }},
        {"step", "INTEGER NOT NULL CHECK (step >= 1)", [](const DetectorStepRow& x) { return integer(x.r.step); }},
        {"agent_id", "INTEGER NOT NULL", [](const DetectorStepRow& x) { return integer(x.r.agent_id); }},
        {"score", "REAL    NOT NULL CHECK (score >= 0)", [](const DetectorStepRow& x) -> Value { return x.r.score; }},
    },
    {"PRIMARY KEY (run_id, detector, env_episode, step, agent_id)",
     "FOREIGN KEY (run_id, detector) REFERENCES detector_runs (run_id, detector) ON DELETE CASCADE"},
    " WITHOUT ROWID"};

// What version 5 adds to version 4 besides iterations.flagged_transitions (--defence drop-flagged).
std::string detector_tables_sql() {
  return kDetectorRuns.create_sql() + kDetectorCars.create_sql() + kDetectorSteps.create_sql();
}
// The upgrade of a version-4 file is exactly this: the detector tables and the new last column.
std::string upgrade_from_v4_sql() {
  return detector_tables_sql() + "ALTER TABLE iterations ADD COLUMN flagged_transitions " + kFlaggedDecl + ";";
}

// The whole schema, version RunStore::kSchemaVersion: the tables above, then indexes and views.
// Executed once, inside a transaction, on a database that has no tables yet. Keep
// docs/results-schema.md in step with every change here (tests/store checks that every column
// is documented).
std::string schema_sql() {
  return kRuns.create_sql() + kAgentEpisodes.create_sql() + kAttackSteps.create_sql() + kIterations.create_sql() +
         kTrajectories.create_sql() + kSweeps.create_sql() + kSweepRuns.create_sql() + detector_tables_sql() + kSchemaTail;
}



std::string now_utc_iso8601() {
  const auto now = std::chrono::system_clock::now();
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  const std::time_t secs = std::chrono::system_clock::to_time_t(now);
  std::tm utc{};
  gmtime_r(&secs, &utc);
  char buf[96];  // room for any int values, so -Wformat-truncation can prove no truncation
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(ms));
  return buf;
}

std::string_view status_text(RunStatus status) {
  switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Failed: return "failed";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "failed";
}

// Non-finite doubles are never written: NaN would silently poison every AVG in the views.
template <class Row>
void require_finite(const Table<Row>& table, const Row& row, const std::string& where) {
  for (const Column<Row>& c : table.columns) {
    if (!c.get) continue;
    const Value v = c.get(row);
    const double* d = std::get_if<double>(&v);
    if (d && !std::isfinite(*d)) {
      throw SimulationError("store: refusing to record " + std::string(table.name) + "." + c.name + " = " +
                            std::to_string(*d) + " (" + where + "): non-finite values are never written");
    }
  }
}

// One prepared statement, finalized on destruction.
class Statement {
 public:
  Statement() = default;
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr) != SQLITE_OK) {
      throw SimulationError(std::string("store: cannot prepare statement: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept
      : db_(std::exchange(other.db_, nullptr)), stmt_(std::exchange(other.stmt_, nullptr)) {}
  Statement& operator=(Statement&& other) noexcept {
    std::swap(db_, other.db_);
    std::swap(stmt_, other.stmt_);
    return *this;
  }

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, int v) { return check(sqlite3_bind_int(stmt_, i, v)); }
  Statement& bind(int i, bool v) { return check(sqlite3_bind_int(stmt_, i, v ? 1 : 0)); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(stmt_, i, v)); }
  Statement& bind(int i, std::string_view v) {
    if (v.size() > static_cast<std::size_t>(INT_MAX)) {
      throw SimulationError("store: text value too long to store");
    }
    return check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const Value& v) {
    return std::visit([&](const auto& x) -> Statement& { return bind(i, x); }, v);
  }
  // Binds one row's values in its table's column order (parameters 1..n).
  template <class Row>
  Statement& bind_row(const Table<Row>& table, const Row& row) {
    int i = 0;
    for (const Column<Row>& c : table.columns) {
      if (c.get) bind(++i, c.get(row));
    }
    return *this;
  }

  // Steps a statement that returns no rows, then resets it for reuse. Returns the result code;
  // the caller reads sqlite3_errmsg before anything else touches the connection.
  int run() {
    const int rc = sqlite3_step(stmt_);
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
    return rc == SQLITE_ROW ? SQLITE_DONE : rc;
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) {
      throw SimulationError(std::string("store: cannot bind value: ") + sqlite3_errmsg(db_));
    }
    return *this;
  }

  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

struct RunStore::Impl {
  std::string path;
  sqlite3* db = nullptr;

  Statement begin, commit, rollback;
  Statement insert_run, end_run;
  Statement insert_episode, insert_attack, insert_iteration;
  Statement insert_trajectory;  // trajectories

  int busy_retry_ms = RunStore::kBusyRetryMs;
  std::int64_t run_id = -1;
  bool run_open = false;  // begun and not yet ended: add() accepted
  std::vector<AgentEpisodeRecord> episodes;
  std::vector<AttackStepRecord> attacks;
  std::vector<IterationRecord> iterations;
  std::vector<TrajectoryRecord> trajectory_rows;  // trajectories

  explicit Impl(std::string p) : path(std::move(p)) {}
  ~Impl() {
    // Statements are finalized before the connection closes.
    for (Statement* stmt : {&begin, &commit, &rollback, &insert_run, &end_run, &insert_episode,
                            &insert_attack, &insert_iteration, &insert_trajectory}) {
      *stmt = Statement();
    }
    sqlite3_close_v2(db);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  [[noreturn]] void input_error(const std::string& what) const {
    throw InputError("results database '" + path + "': " + what);
  }

  // Runs one or more SQL statements outside the prepared set (setup only).
  int exec(const char* sql) { return sqlite3_exec(db, sql, nullptr, nullptr, nullptr); }

  int query_int(const char* sql, int* out) {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr);
    if (rc == SQLITE_OK) {
      rc = sqlite3_step(stmt);
      if (rc == SQLITE_ROW) {
        *out = sqlite3_column_int(stmt, 0);
        rc = SQLITE_OK;
      }
    }
    sqlite3_finalize(stmt);
    return rc;
  }

  void open() {
    const int rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                                   nullptr);
    if (rc != SQLITE_OK) {
      const std::string msg = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
      input_error("cannot open (" + msg +
                  "); check that its directory exists and is writable, or pass another path");
    }
    sqlite3_extended_result_codes(db, 1);
    // Each statement waits up to 1 s for a lock itself; transaction() retries on top of that.
    sqlite3_busy_timeout(db, 1000);
    // The first statement reads the file header: a file that is not SQLite fails here.
    if (exec("PRAGMA journal_mode=WAL") != SQLITE_OK) {
      input_error(std::string("cannot use it (") + sqlite3_errmsg(db) +
                  "); it is not a Starling results database: pass a new path or move the file away");
    }
    if (sqlite3_db_readonly(db, "main") == 1) {
      input_error("opened read-only; make the file and its directory writable");
    }
    if (exec("PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON") != SQLITE_OK) {
      input_error(std::string("cannot configure it: ") + sqlite3_errmsg(db));
    }
    ensure_schema();

    begin = Statement(db, "BEGIN IMMEDIATE");
    commit = Statement(db, "COMMIT");
    rollback = Statement(db, "ROLLBACK");
    insert_run = Statement(db, kRuns.insert_sql().c_str());
    end_run = Statement(db, "UPDATE runs SET status = ?, ended_at = ?, message = ? WHERE run_id = ?");
    insert_episode = Statement(db, kAgentEpisodes.insert_sql().c_str());
    insert_attack = Statement(db, kAttackSteps.insert_sql().c_str());
    insert_iteration = Statement(db, kIterations.insert_sql().c_str());
    insert_trajectory = Statement(db, kTrajectories.insert_sql().c_str());
  }

  // Creates the schema in an empty database, or checks the version of an existing one. Inside
  // BEGIN IMMEDIATE so two processes creating the same new file do not race.
  void ensure_schema() {
    {
      const auto start = std::chrono::steady_clock::now();
      auto pause = std::chrono::milliseconds(20);
      while (exec("BEGIN IMMEDIATE") != SQLITE_OK) {
        if (!busy_now() || std::chrono::steady_clock::now() - start + pause > std::chrono::milliseconds(busy_retry_ms)) {
          input_error(std::string("cannot lock it: ") + sqlite3_errmsg(db));
        }
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::milliseconds(1000));
      }
    }
    int version = 0;
    int tables = 0;
    if (query_int("PRAGMA user_version", &version) != SQLITE_OK ||
        query_int("SELECT COUNT(*) FROM sqlite_master", &tables) != SQLITE_OK) {
      const std::string msg = sqlite3_errmsg(db);
      exec("ROLLBACK");
      input_error("cannot read its schema: " + msg);
    }
    if (version == RunStore::kSchemaVersion) {
      exec("COMMIT");
      return;
    }
    if (version == 4) {
      // Version 4 is version 5 without the detector tables: add them, in this transaction.
      const std::string upgrade = upgrade_from_v4_sql() + "PRAGMA user_version = " + std::to_string(RunStore::kSchemaVersion) + ";";
      if (exec(upgrade.c_str()) != SQLITE_OK || exec("COMMIT") != SQLITE_OK) {
        const std::string msg = sqlite3_errmsg(db);
        exec("ROLLBACK");
        input_error("cannot upgrade it from schema version 4 to " + std::to_string(RunStore::kSchemaVersion) + ": " + msg);
      }
      return;
    }
    if (version != 0 || tables != 0) {
      exec("ROLLBACK");
      const std::string found = version != 0
          ? "schema version " + std::to_string(version)
          : "an unversioned database with " + std::to_string(tables) + " schema objects";
      input_error("holds " + found + " but this Starling build writes schema version " +
                  std::to_string(RunStore::kSchemaVersion) +
                  "; write to a new results file (or move this one aside), or read it with the "
                  "Starling build that wrote it");
    }
    const std::string create = schema_sql() + "PRAGMA user_version = " +
                               std::to_string(RunStore::kSchemaVersion) + ";";
    if (exec(create.c_str()) != SQLITE_OK || exec("COMMIT") != SQLITE_OK) {
      const std::string msg = sqlite3_errmsg(db);
      exec("ROLLBACK");
      input_error("cannot create the schema: " + msg);
    }
  }

  // The last error was a lock held by another connection (worth retrying).
  bool busy_now() const {
    const int code = sqlite3_errcode(db) & 0xff;
    return code == SQLITE_BUSY || code == SQLITE_LOCKED;
  }

  // Runs body inside BEGIN IMMEDIATE ... COMMIT. On an error the transaction is rolled back; a
  // busy database (another connection's write lock, at BEGIN, any statement or COMMIT) is
  // retried with backoff (20 ms doubling to 1 s) until busy_retry_ms have passed since the first
  // attempt, then the error is thrown (SimulationError) saying how long it waited. body must
  // be safe to repeat: it only binds and runs statements.
  template <class Body>
  void transaction(Body&& body) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto pause = std::chrono::milliseconds(20);
    for (int attempt = 1;; ++attempt) {
      try {
        if (begin.run() != SQLITE_DONE) fail("cannot begin a transaction");
        body();
        if (commit.run() != SQLITE_DONE) fail("cannot commit");
        return;
      } catch (const SimulationError& e) {
        const bool busy = busy_now();
        if (sqlite3_get_autocommit(db) == 0) rollback.run();
        if (!busy) throw;
        const auto waited = Clock::now() - start;
        if (waited + pause > std::chrono::milliseconds(busy_retry_ms)) {
          throw SimulationError(std::string(e.what()) + " (database busy: gave up after " + std::to_string(attempt) +
                                " attempts over " +
                                std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(waited).count()) +
                                " ms)");
        }
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::milliseconds(1000));
      }
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw SimulationError("store: " + what + " in '" + path + "': " + sqlite3_errmsg(db));
  }

  std::size_t pending() const { return episodes.size() + attacks.size() + iterations.size() + trajectory_rows.size(); }

  void require_open_run(const char* table) const {
    if (!run_open) {
      throw SimulationError(std::string("store: ") + table +
                            " row added with no run open (call begin_run first)");
    }
  }

  // Writes every buffered row; throws (with the transaction rolled back) on the first error.
  void write_all() {
    for (const AgentEpisodeRecord& r : episodes) {
      if (insert_episode.bind_row(kAgentEpisodes, EpisodeRow{run_id, r}).run() != SQLITE_DONE) {
        fail("cannot insert agent_episodes row (env_episode " + std::to_string(r.env_episode) +
             ", agent_id " + std::to_string(r.agent_id) + ")");
      }
    }
    for (const AttackStepRecord& r : attacks) {
      if (insert_attack.bind_row(kAttackSteps, AttackRow{run_id, r}).run() != SQLITE_DONE) {
        fail("cannot insert attack_steps row (env_episode " + std::to_string(r.env_episode) +
             ", step " + std::to_string(r.step) + ")");
      }
    }
    for (const IterationRecord& r : iterations) {
      if (insert_iteration.bind_row(kIterations, IterationRow{run_id, r}).run() != SQLITE_DONE) {
        fail("cannot insert iterations row (iteration " + std::to_string(r.iteration) + ")");
      }
    }
    for (const TrajectoryRecord& r : trajectory_rows) {
      if (insert_trajectory.bind_row(kTrajectories, TrajectoryRow{run_id, r}).run() != SQLITE_DONE) {
        fail("cannot insert trajectories row (env_episode " + std::to_string(r.env_episode) + ", step " +
             std::to_string(r.step) + ", agent_id " + std::to_string(r.agent_id) + ")");
      }
    }
  }

  // Rows are cleared only once their transaction committed: a failed flush keeps them all.
  void flush() {
    if (pending() == 0) return;
    transaction([&] { write_all(); });
    episodes.clear();
    attacks.clear();
    iterations.clear();
    trajectory_rows.clear();
  }

  void set_end(RunStatus status, const std::string& message) {
    const std::string ended = now_utc_iso8601();
    int changed = 0;
    transaction([&] {
      end_run.bind(1, status_text(status)).bind(2, ended).bind(3, message).bind(4, run_id);
      if (end_run.run() != SQLITE_DONE) fail("cannot end run " + std::to_string(run_id));
      changed = sqlite3_changes(db);
    });
    if (changed != 1) {
      throw SimulationError("store: run " + std::to_string(run_id) + " vanished from '" + path + "'");
    }
    run_open = false;
  }
};

RunStore::RunStore(const std::string& path) : impl_(std::make_unique<Impl>(path)) {
  impl_->open();
}

RunStore::~RunStore() {
  if (!impl_) return;
  try {
    impl_->flush();
  } catch (const std::exception& e) {
    std::cerr << "starling: warning: " << impl_->pending()
              << " results rows lost at close: " << e.what() << '\n';
  } catch (...) {
  }
}

std::int64_t RunStore::begin_run(const RunInfo& info) {
  Impl& s = *impl_;
  s.flush();
  const std::string started = now_utc_iso8601();
  std::int64_t id = -1;
  s.transaction([&] {
    if (s.insert_run.bind_row(kRuns, RunRow{info, started}).run() != SQLITE_DONE) s.fail("cannot insert the run row");
    id = sqlite3_last_insert_rowid(s.db);
  });
  s.run_id = id;
  s.run_open = true;
  return s.run_id;
}

void RunStore::add(const AgentEpisodeRecord& row) {
  impl_->require_open_run("agent_episodes");
  require_finite(kAgentEpisodes, EpisodeRow{impl_->run_id, row},
                 "run " + std::to_string(impl_->run_id) + ", env_episode " + std::to_string(row.env_episode) +
                     ", agent_id " + std::to_string(row.agent_id));
  impl_->episodes.push_back(row);
}

void RunStore::add(const AttackStepRecord& row) {
  impl_->require_open_run("attack_steps");
  require_finite(kAttackSteps, AttackRow{impl_->run_id, row},
                 "run " + std::to_string(impl_->run_id) + ", env_episode " + std::to_string(row.env_episode) +
                     ", step " + std::to_string(row.step));
  impl_->attacks.push_back(row);
}

void RunStore::add(const IterationRecord& row) {
  impl_->require_open_run("iterations");
  require_finite(kIterations, IterationRow{impl_->run_id, row},
                 "run " + std::to_string(impl_->run_id) + ", iteration " + std::to_string(row.iteration));
  impl_->iterations.push_back(row);
}

// trajectories (begin)
void RunStore::add(const TrajectoryRecord& row) {
  impl_->require_open_run("trajectories");
  require_finite(kTrajectories, TrajectoryRow{impl_->run_id, row},
                 "run " + std::to_string(impl_->run_id) + ", env_episode " + std::to_string(row.env_episode) + ", step " +
                     std::to_string(row.step) + ", agent_id " + std::to_string(row.agent_id));
  impl_->trajectory_rows.push_back(row);
}

std::vector<TrajectoryRecord> RunStore::trajectory(std::int64_t run_id, int env_episode) {
  Impl& s = *impl_;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(s.db,
                         "SELECT env_episode, step, agent_id, x_m, y_m, heading_rad, speed_mps, steering, acceleration,"
                         " is_target, attacked, neighbour_count FROM trajectories"
                         " WHERE run_id = ? AND env_episode = ? ORDER BY step, agent_id",
                         -1, &st, nullptr) != SQLITE_OK) {
    s.fail("cannot read the trajectories of run " + std::to_string(run_id));
  }
  sqlite3_bind_int64(st, 1, run_id);
  sqlite3_bind_int(st, 2, env_episode);
  std::vector<TrajectoryRecord> out;
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    out.push_back(trajectory_row(st));
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) s.fail("cannot read the trajectories of run " + std::to_string(run_id));
  return out;
}
// trajectories (end)

void RunStore::flush() { impl_->flush(); }

void RunStore::end_run(RunStatus status, const std::string& message) {
  Impl& s = *impl_;
  if (!s.run_open) {
    throw SimulationError("store: end_run with no run open (call begin_run first)");
  }
  if (status == RunStatus::Running) {
    throw SimulationError("store: end_run needs RunStatus::Completed, Failed or Interrupted");
  }
  try {
    s.flush();
  } catch (const SimulationError& e) {
    // The rows cannot be written: drop them, and record why the run failed.
    const std::size_t lost = s.pending();
    s.episodes.clear();
    s.attacks.clear();
    s.iterations.clear();
    s.trajectory_rows.clear();
    std::string why = message;
    if (!why.empty()) why += "; ";
    why += "final flush failed, " + std::to_string(lost) + " rows lost: " + e.what();
    s.set_end(RunStatus::Failed, why);
    if (status == RunStatus::Completed) throw;
    return;
  }
  s.set_end(status, message);
}

void RunStore::resume_run(std::int64_t run_id, const std::string& algorithm, int iteration, int next_env_episode,
                          const std::string& config_ini) {
  Impl& s = *impl_;
  s.flush();
  const std::string where = "run " + std::to_string(run_id) + " of '" + s.path + "'";
  std::string command, algo;
  {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(s.db, "SELECT command, algorithm FROM runs WHERE run_id = ?", -1, &st, nullptr) != SQLITE_OK) {
      s.fail("cannot look up run " + std::to_string(run_id));
    }
    sqlite3_bind_int64(st, 1, run_id);
    const int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      command = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
      algo = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) s.fail("cannot look up run " + std::to_string(run_id));
    if (rc == SQLITE_DONE) {
      throw InputError("the checkpoint belongs to " + where + ", which that database does not hold; pass the --db the run was started with");
    }
  }
  if (command != "train" || algo != algorithm) {
    throw InputError("the checkpoint belongs to " + where + ", which is a '" + command + "' run of algorithm '" + algo +
                     "', not a train run of " + algorithm);
  }
  s.transaction([&] {
    const std::string id = std::to_string(run_id), it = std::to_string(iteration), ep = std::to_string(next_env_episode);
    const std::string sql =
        "DELETE FROM iterations WHERE run_id = " + id + " AND iteration > " + it + ";"
        "DELETE FROM agent_episodes WHERE run_id = " + id + " AND (iteration > " + it + " OR env_episode >= " + ep + ");"
        "DELETE FROM attack_steps WHERE run_id = " + id + " AND env_episode >= " + ep + ";"
        "UPDATE runs SET status = 'running', ended_at = NULL, message = '' WHERE run_id = " + id + ";";
    if (s.exec(sql.c_str()) != SQLITE_OK) s.fail("cannot reopen " + where);
    if (!config_ini.empty()) {
      Statement update(s.db, "UPDATE runs SET config_ini = ? WHERE run_id = ?");
      update.bind(1, config_ini).bind(2, run_id);
      if (update.run() != SQLITE_DONE) s.fail("cannot update the configuration of " + where);
    }
  });
  s.run_id = run_id;
  s.run_open = true;
}

std::optional<StoredRun> RunStore::find_run(std::int64_t run_id) {
  Impl& s = *impl_;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(s.db,
                         "SELECT command, scenario, config_ini, attack, algorithm, status, net_hash, seed FROM runs WHERE run_id = ?",
                         -1, &st, nullptr) != SQLITE_OK) {
    s.fail("cannot look up run " + std::to_string(run_id));
  }
  sqlite3_bind_int64(st, 1, run_id);
  const int rc = sqlite3_step(st);
  std::optional<StoredRun> out;
  if (rc == SQLITE_ROW) {
    auto text = [&](int c) {
      const unsigned char* t = sqlite3_column_text(st, c);
      return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
    };
    out = StoredRun{text(0), text(1), text(2), text(3), text(4), text(5), text(6),
                    static_cast<std::uint64_t>(sqlite3_column_int64(st, 7))};
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) s.fail("cannot look up run " + std::to_string(run_id));
  return out;
}

namespace {
// Reads the rows of a SELECT: calls on_row(stmt) for each; SimulationError on failure.
template <class Bind, class OnRow>
void select_rows(sqlite3* db, const std::string& path, const char* sql, Bind&& bind, OnRow&& on_row) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) != SQLITE_OK) {
    throw SimulationError(std::string("store: cannot query '") + path + "': " + sqlite3_errmsg(db));
  }
  bind(st);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) on_row(st);
  const std::string msg = sqlite3_errmsg(db);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) throw SimulationError("store: cannot query '" + path + "': " + msg);
}

std::string column_text(sqlite3_stmt* st, int c) {
  const unsigned char* t = sqlite3_column_text(st, c);
  return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
}
}  // namespace

std::vector<SampledTrajectoryRecord> RunStore::run_trajectories(std::int64_t run_id) {
  Impl& s = *impl_;
  std::vector<SampledTrajectoryRecord> out;
  select_rows(
      s.db, s.path,
      "SELECT t.env_episode, t.step, t.agent_id, t.x_m, t.y_m, t.heading_rad, t.speed_mps, t.steering, t.acceleration,"
      " t.is_target, t.attacked, t.neighbour_count, a.clean_steering, a.clean_acceleration"
      " FROM trajectories t LEFT JOIN attack_steps a ON a.run_id = t.run_id AND a.env_episode = t.env_episode"
      " AND a.step = t.step AND a.target_agent = t.agent_id"
      " WHERE t.run_id = ? ORDER BY t.env_episode, t.step, t.agent_id",
      [&](sqlite3_stmt* st) { sqlite3_bind_int64(st, 1, run_id); },
      [&](sqlite3_stmt* st) {
        SampledTrajectoryRecord x;
        x.row = trajectory_row(st);
        x.has_clean = sqlite3_column_type(st, 12) != SQLITE_NULL;
        if (x.has_clean) x.clean = Action{sqlite3_column_double(st, 12), sqlite3_column_double(st, 13)};
        out.push_back(x);
      });
  return out;
}

std::vector<std::int64_t> RunStore::runs_named(const std::string& name) {
  Impl& s = *impl_;
  std::vector<std::int64_t> out;
  select_rows(
      s.db, s.path, "SELECT run_id FROM runs WHERE run_name = ? ORDER BY run_id",
      [&](sqlite3_stmt* st) { sqlite3_bind_text(st, 1, name.c_str(), -1, SQLITE_TRANSIENT); },
      [&](sqlite3_stmt* st) { out.push_back(sqlite3_column_int64(st, 0)); });
  return out;
}

RunStore::DetectorReplaced RunStore::write_detector_scores(std::int64_t run_id, const DetectorScores& scores) {
  Impl& s = *impl_;
  if (scores.detector != "neighbour" && scores.detector != "action") {
    throw InputError("unknown detector '" + scores.detector + "': the store records 'neighbour' or 'action'");
  }
  if (!find_run(run_id)) throw InputError("results database '" + s.path + "' holds no run " + std::to_string(run_id));
  const std::string where = "run " + std::to_string(run_id) + ", detector " + scores.detector;
  const auto require_score = [&](double v, const std::string& row) {
    if (!std::isfinite(v) || v < 0) {
      throw SimulationError("store: refusing to record the " + scores.detector + " score " + std::to_string(v) + " (" + where +
                            ", " + row + "): a score is a finite number >= 0");
    }
  };
  for (const DetectorCarRecord& c : scores.cars) {
    require_score(c.score, "env_episode " + std::to_string(c.env_episode) + ", agent_id " + std::to_string(c.agent_id));
  }
  for (const DetectorStepRecord& t : scores.steps) {
    require_score(t.score, "env_episode " + std::to_string(t.env_episode) + ", step " + std::to_string(t.step) + ", agent_id " +
                               std::to_string(t.agent_id));
  }
  s.flush();
  const std::string scored_at = now_utc_iso8601();
  DetectorReplaced replaced;
  s.transaction([&] {
    replaced = DetectorReplaced{};
    const auto bind_key = [&](sqlite3_stmt* st) {
      sqlite3_bind_int64(st, 1, run_id);
      sqlite3_bind_text(st, 2, scores.detector.c_str(), -1, SQLITE_TRANSIENT);
    };
    select_rows(s.db, s.path,
                "SELECT d.scored_at, (SELECT COUNT(*) FROM detector_cars c WHERE c.run_id = d.run_id AND c.detector = d.detector),"
                " (SELECT COUNT(*) FROM detector_steps t WHERE t.run_id = d.run_id AND t.detector = d.detector)"
                " FROM detector_runs d WHERE d.run_id = ? AND d.detector = ?",
                bind_key, [&](sqlite3_stmt* st) {
                  replaced.replaced = true;
                  replaced.scored_at = column_text(st, 0);
                  replaced.cars = sqlite3_column_int64(st, 1);
                  replaced.steps = sqlite3_column_int64(st, 2);
                });
    // The cars' and steps' rows go with their scoring (ON DELETE CASCADE).
    {
      Statement del(s.db, "DELETE FROM detector_runs WHERE run_id = ? AND detector = ?");
      del.bind(1, run_id).bind(2, scores.detector);
      if (del.run() != SQLITE_DONE) s.fail("cannot delete the earlier " + scores.detector + " scores of run " + std::to_string(run_id));
    }
    Statement insert_run(s.db, kDetectorRuns.insert_sql().c_str());
    if (insert_run.bind_row(kDetectorRuns, DetectorRunRow{run_id, scores, scored_at}).run() != SQLITE_DONE) {
      s.fail("cannot insert the detector_runs row (" + where + ")");
    }
    Statement insert_car(s.db, kDetectorCars.insert_sql().c_str());
    for (const DetectorCarRecord& c : scores.cars) {
      if (insert_car.bind_row(kDetectorCars, DetectorCarRow{run_id, scores.detector, c}).run() != SQLITE_DONE) {
        s.fail("cannot insert detector_cars row (" + where + ", env_episode " + std::to_string(c.env_episode) + ", agent_id " +
               std::to_string(c.agent_id) + ")");
      }
    }
    Statement insert_step(s.db, kDetectorSteps.insert_sql().c_str());
    for (const DetectorStepRecord& t : scores.steps) {
      if (insert_step.bind_row(kDetectorSteps, DetectorStepRow{run_id, scores.detector, t}).run() != SQLITE_DONE) {
        s.fail("cannot insert detector_steps row (" + where + ", env_episode " + std::to_string(t.env_episode) + ", step " +
               std::to_string(t.step) + ", agent_id " + std::to_string(t.agent_id) + ")");
      }
    }
  });
  return replaced;
}

void RunStore::register_sweep(const SweepDef& sweep) {
  Impl& s = *impl_;
  s.flush();
  std::string refusal;  // thrown once the transaction has ended (it writes nothing then)
  s.transaction([&] {
    refusal.clear();
    std::int64_t sweeps = 0, foreign = 0;
    std::string name, hash;
    select_rows(s.db, s.path, "SELECT COUNT(*), MIN(name), MIN(grid_hash) FROM sweeps", [](sqlite3_stmt*) {},
                [&](sqlite3_stmt* st) {
                  sweeps = sqlite3_column_int64(st, 0);
                  name = column_text(st, 1);
                  hash = column_text(st, 2);
                });
    if (sweeps > 0) {
      if (name != sweep.name) {
        refusal = "results database '" + s.path + "' holds sweep '" + name + "', not '" + sweep.name +
                  "'; a database holds one sweep: pass another --db (or the grid's own out folder)";
      } else if (hash != sweep.grid_hash) {
        refusal = "results database '" + s.path + "' holds sweep '" + name + "' of another grid (hash " + hash +
                  ", this grid's is " + sweep.grid_hash +
                  "); the grid changed since the sweep began: restore it, or give the changed grid another name or --db";
      }
      return;
    }
    select_rows(s.db, s.path, "SELECT COUNT(*) FROM runs", [](sqlite3_stmt*) {},
                [&](sqlite3_stmt* st) { foreign = sqlite3_column_int64(st, 0); });
    if (foreign > 0) {
      refusal = "results database '" + s.path + "' holds " + std::to_string(foreign) +
                " runs that no sweep made; a sweep writes to a database of its own: pass another --db";
      return;
    }
    Statement insert_sweep(s.db, kSweeps.insert_sql().c_str());
    if (insert_sweep.bind_row(kSweeps, SweepRow{sweep, now_utc_iso8601()}).run() != SQLITE_DONE) {
      s.fail("cannot record sweep '" + sweep.name + "'");
    }
    const std::int64_t id = sqlite3_last_insert_rowid(s.db);
    Statement insert_task(s.db, kSweepRuns.insert_sql().c_str());
    for (const SweepTask& t : sweep.tasks) {
      if (insert_task.bind_row(kSweepRuns, SweepTaskRow{id, t}).run() != SQLITE_DONE) {
        s.fail("cannot record task " + std::to_string(t.task) + " of sweep '" + sweep.name + "'");
      }
    }
  });
  if (!refusal.empty()) throw InputError(refusal);
}

std::vector<SweepTaskState> RunStore::sweep_state(const std::string& name) {
  Impl& s = *impl_;
  std::vector<SweepTaskState> out;
  // The latest run of each command per name: the highest run_id (a task's retry without a
  // checkpoint starts a new run of the same name).
  static constexpr const char* kSql = R"sql(
SELECT t.task, t.run_name, t.scenario, t.algorithm, t.attack, t.seed, t.attempts, t.failures,
       tr.run_id, tr.status, tr.message, tr.config_ini,
       (SELECT MAX(i.iteration) FROM iterations i WHERE i.run_id = tr.run_id),
       (SELECT i.success_rate FROM iterations i WHERE i.run_id = tr.run_id ORDER BY i.iteration DESC LIMIT 1),
       ev.run_id, ev.status,
       (SELECT MAX(i.env_steps) FROM iterations i WHERE i.run_id = tr.run_id),
       CASE WHEN tr.status = 'completed' THEN COALESCE(
         (SELECT SUM(d.steps / d.rate) FROM (
            SELECT i.agent_steps - COALESCE(LAG(i.agent_steps) OVER (ORDER BY i.iteration), 0) AS steps,
                   i.agent_steps_per_s AS rate
            FROM iterations i WHERE i.run_id = tr.run_id) d WHERE d.rate > 0),
         (julianday(tr.ended_at) - julianday(tr.started_at)) * 86400.0) ELSE 0 END
FROM sweep_runs t JOIN sweeps w ON w.sweep_id = t.sweep_id
LEFT JOIN runs tr ON tr.run_id = (SELECT MAX(run_id) FROM runs WHERE run_name = t.run_name AND command = 'train')
LEFT JOIN runs ev ON ev.run_id = (SELECT MAX(run_id) FROM runs WHERE run_name = t.run_name AND command = 'eval')
WHERE w.name = ?
ORDER BY t.task)sql";
  select_rows(
      s.db, s.path, kSql, [&](sqlite3_stmt* st) { sqlite3_bind_text(st, 1, name.c_str(), -1, SQLITE_TRANSIENT); },
      [&](sqlite3_stmt* st) {
        SweepTaskState x;
        x.task.task = sqlite3_column_int(st, 0);
        x.task.run_name = column_text(st, 1);
        x.task.scenario = column_text(st, 2);
        x.task.algorithm = column_text(st, 3);
        x.task.attack = column_text(st, 4);
        x.task.seed = static_cast<std::uint64_t>(sqlite3_column_int64(st, 5));
        x.attempts = sqlite3_column_int(st, 6);
        x.failures = sqlite3_column_int(st, 7);
        if (sqlite3_column_type(st, 8) != SQLITE_NULL) {
          x.train_run = sqlite3_column_int64(st, 8);
          x.train_status = column_text(st, 9);
          x.train_message = column_text(st, 10);
          x.train_config = column_text(st, 11);
          if (sqlite3_column_type(st, 12) != SQLITE_NULL) x.last_iteration = sqlite3_column_int(st, 12);
          x.last_success = sqlite3_column_double(st, 13);
        }
        if (sqlite3_column_type(st, 14) != SQLITE_NULL) {
          x.eval_run = sqlite3_column_int64(st, 14);
          x.eval_status = column_text(st, 15);
        }
        x.train_env_steps = sqlite3_column_int64(st, 16);
        x.train_seconds = sqlite3_column_double(st, 17);
        out.push_back(std::move(x));
      });
  return out;
}

void RunStore::count_attempt(const std::string& name, int task, bool failed) {
  Impl& s = *impl_;
  s.transaction([&] {
    Statement update(s.db,
                     "UPDATE sweep_runs SET attempts = attempts + ?, failures = failures + ? "
                     "WHERE task = ? AND sweep_id = (SELECT sweep_id FROM sweeps WHERE name = ?)");
    update.bind(1, failed ? 0 : 1).bind(2, failed ? 1 : 0).bind(3, task).bind(4, name);
    if (update.run() != SQLITE_DONE) s.fail("cannot count an attempt of task " + std::to_string(task));
  });
}

void RunStore::mark_killed(std::int64_t run_id, const std::string& message) {
  Impl& s = *impl_;
  const std::string ended = now_utc_iso8601();
  s.transaction([&] {
    Statement update(s.db, "UPDATE runs SET status = 'failed', ended_at = ?, message = ? WHERE run_id = ? AND status = 'running'");
    update.bind(1, ended).bind(2, message).bind(3, run_id);
    if (update.run() != SQLITE_DONE) s.fail("cannot end killed run " + std::to_string(run_id));
  });
}

void RunStore::set_busy_retry_ms(int ms) { impl_->busy_retry_ms = ms; }

std::int64_t RunStore::run_id() const { return impl_->run_id; }

bool RunStore::run_open() const { return impl_->run_open; }

std::size_t RunStore::pending_rows() const { return impl_->pending(); }

}  // namespace starling
