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
#include <vector>

namespace starling {
namespace {

// The whole schema, version RunStore::kSchemaVersion. Executed once, inside a transaction, on a
// database that has no tables yet. Keep docs/results-schema.md in step with every change here
// (tests/store checks that every column is documented).
constexpr const char* kSchemaSql = R"sql(
CREATE TABLE runs (
  run_id        INTEGER PRIMARY KEY,
  command       TEXT    NOT NULL,
  scenario      TEXT    NOT NULL,
  seed          INTEGER NOT NULL,
  config_ini    TEXT    NOT NULL,
  git_commit    TEXT    NOT NULL,
  sumo_version  TEXT    NOT NULL,
  torch_version TEXT    NOT NULL,
  attack        TEXT    NOT NULL DEFAULT 'none',
  algorithm     TEXT    NOT NULL DEFAULT '',
  precision     TEXT    NOT NULL DEFAULT '',
  started_at    TEXT    NOT NULL,
  ended_at      TEXT,
  status        TEXT    NOT NULL DEFAULT 'running'
                CHECK (status IN ('running', 'completed', 'failed', 'interrupted')),
  message       TEXT    NOT NULL DEFAULT '',
  CHECK ((status = 'running') = (ended_at IS NULL))
);

CREATE TABLE agent_episodes (
  run_id              INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  iteration           INTEGER NOT NULL CHECK (iteration >= -1),
  env_episode         INTEGER NOT NULL CHECK (env_episode >= 0),
  agent_id            INTEGER NOT NULL,
  spawn_index         INTEGER NOT NULL,
  is_target           INTEGER NOT NULL CHECK (is_target IN (0, 1)),
  outcome             TEXT    NOT NULL CHECK (outcome IN ('success', 'crash', 'out', 'timeout')),
  episode_return      REAL    NOT NULL,
  length_steps        INTEGER NOT NULL CHECK (length_steps >= 0),
  distance_m          REAL    NOT NULL,
  route_progress_m    REAL    NOT NULL,
  attacked_steps      INTEGER NOT NULL CHECK (attacked_steps >= 0),
  steps_near_attacker INTEGER NOT NULL CHECK (steps_near_attacker >= 0),
  spawn_lane          TEXT    NOT NULL,
  exit_edge           TEXT    NOT NULL,
  spawn_step          INTEGER NOT NULL CHECK (spawn_step >= 0),
  spawn_s_m           REAL    NOT NULL,
  end_x_m             REAL    NOT NULL,
  end_y_m             REAL    NOT NULL,
  end_place           TEXT    NOT NULL,
  crash_with          TEXT    NOT NULL CHECK (crash_with IN ('', 'agent', 'wreck', 'background')),
  PRIMARY KEY (run_id, env_episode, agent_id),
  CHECK (attacked_steps = 0 OR is_target = 1),
  CHECK ((outcome = 'crash') = (crash_with <> ''))
);

CREATE TABLE attack_steps (
  run_id               INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  env_episode          INTEGER NOT NULL CHECK (env_episode >= 0),
  step                 INTEGER NOT NULL CHECK (step >= 0),
  target_agent         INTEGER NOT NULL,
  neighbour_count      INTEGER NOT NULL CHECK (neighbour_count >= 0),
  mean_nb_steering     REAL    NOT NULL,
  mean_nb_acceleration REAL    NOT NULL,
  clean_steering       REAL    NOT NULL,
  clean_acceleration   REAL    NOT NULL,
  applied_steering     REAL    NOT NULL,
  applied_acceleration REAL    NOT NULL
);

CREATE TABLE iterations (
  run_id             INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  iteration          INTEGER NOT NULL CHECK (iteration >= 0),
  env_steps          INTEGER NOT NULL CHECK (env_steps >= 0),
  agent_steps        INTEGER NOT NULL CHECK (agent_steps >= 0),
  agent_episodes     INTEGER NOT NULL CHECK (agent_episodes >= 0),
  success_rate       REAL    NOT NULL CHECK (success_rate BETWEEN 0 AND 1),
  crash_rate         REAL    NOT NULL CHECK (crash_rate BETWEEN 0 AND 1),
  out_rate           REAL    NOT NULL CHECK (out_rate BETWEEN 0 AND 1),
  timeout_rate       REAL    NOT NULL CHECK (timeout_rate BETWEEN 0 AND 1),
  mean_return        REAL    NOT NULL,
  policy_loss        REAL    NOT NULL,
  value_loss         REAL    NOT NULL,
  entropy            REAL    NOT NULL,
  approx_kl          REAL    NOT NULL,
  clip_fraction      REAL    NOT NULL CHECK (clip_fraction BETWEEN 0 AND 1),
  explained_variance REAL    NOT NULL,
  lcf_mean           REAL    NOT NULL,
  lcf_std            REAL    NOT NULL CHECK (lcf_std >= 0),
  mean_active_agents REAL    NOT NULL CHECK (mean_active_agents >= 0),
  mean_wrecks        REAL    NOT NULL CHECK (mean_wrecks >= 0),
  agent_steps_per_s  REAL    NOT NULL CHECK (agent_steps_per_s >= 0),
  sim_s              REAL    NOT NULL CHECK (sim_s >= 0),
  inference_s        REAL    NOT NULL CHECK (inference_s >= 0),
  update_s           REAL    NOT NULL CHECK (update_s >= 0),
  PRIMARY KEY (run_id, iteration)
);

-- Redundant with the primary key's index (same leading columns) but named, so query plans
-- and the documentation can refer to it.
CREATE INDEX agent_episodes_by_episode ON agent_episodes (run_id, env_episode);
CREATE INDEX attack_steps_by_episode ON attack_steps (run_id, env_episode);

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
void require_finite(double value, const char* table, const char* field, const std::string& where) {
  if (!std::isfinite(value)) {
    throw SimulationError("store: refusing to record " + std::string(table) + "." + field + " = " +
                          std::to_string(value) + " (" + where +
                          "): non-finite values are never written");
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

  int busy_retry_ms = RunStore::kBusyRetryMs;
  std::int64_t run_id = -1;
  bool run_open = false;  // begun and not yet ended: add() accepted
  std::vector<AgentEpisodeRecord> episodes;
  std::vector<AttackStepRecord> attacks;
  std::vector<IterationRecord> iterations;

  explicit Impl(std::string p) : path(std::move(p)) {}
  ~Impl() {
    // Statements are finalized before the connection closes.
    for (Statement* stmt : {&begin, &commit, &rollback, &insert_run, &end_run, &insert_episode,
                            &insert_attack, &insert_iteration}) {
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
    insert_run = Statement(db,
        "INSERT INTO runs (command, scenario, seed, config_ini, git_commit, sumo_version,"
        " torch_version, started_at, attack, algorithm, precision, status, message) VALUES (?,?,?,?,?,?,?,?,?,?,?,'running','')");
    end_run = Statement(db, "UPDATE runs SET status = ?, ended_at = ?, message = ? WHERE run_id = ?");
    insert_episode = Statement(db,
        "INSERT INTO agent_episodes (run_id, iteration, env_episode, agent_id, spawn_index,"
        " is_target, outcome, episode_return, length_steps, distance_m, route_progress_m,"
        " attacked_steps, steps_near_attacker, spawn_lane, exit_edge, spawn_step, spawn_s_m,"
        " end_x_m, end_y_m, end_place, crash_with)"
        " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    insert_attack = Statement(db,
        "INSERT INTO attack_steps (run_id, env_episode, step, target_agent, neighbour_count,"
        " mean_nb_steering, mean_nb_acceleration, clean_steering, clean_acceleration,"
        " applied_steering, applied_acceleration) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
    insert_iteration = Statement(db,
        "INSERT INTO iterations (run_id, iteration, env_steps, agent_steps, agent_episodes,"
        " success_rate, crash_rate, out_rate, timeout_rate, mean_return, policy_loss, value_loss,"
        " entropy, approx_kl, clip_fraction, explained_variance, lcf_mean, lcf_std,"
        " mean_active_agents, mean_wrecks, agent_steps_per_s, sim_s, inference_s, update_s)"
        " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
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
    const std::string create = std::string(kSchemaSql) + "PRAGMA user_version = " +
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

  std::size_t pending() const { return episodes.size() + attacks.size() + iterations.size(); }

  void require_open_run(const char* table) const {
    if (!run_open) {
      throw SimulationError(std::string("store: ") + table +
                            " row added with no run open (call begin_run first)");
    }
  }

  // Writes every buffered row; throws (with the transaction rolled back) on the first error.
  void write_all() {
    for (const AgentEpisodeRecord& r : episodes) {
      insert_episode.bind(1, run_id).bind(2, r.iteration).bind(3, r.env_episode)
          .bind(4, r.agent_id).bind(5, r.spawn_index).bind(6, r.is_target)
          .bind(7, to_string(r.outcome)).bind(8, r.episode_return).bind(9, r.length_steps)
          .bind(10, r.distance_m).bind(11, r.route_progress_m).bind(12, r.attacked_steps)
          .bind(13, r.steps_near_attacker).bind(14, r.spawn_lane).bind(15, r.exit_edge)
          .bind(16, r.spawn_step).bind(17, r.spawn_s_m).bind(18, r.end_x_m).bind(19, r.end_y_m)
          .bind(20, r.end_place).bind(21, r.crash_with);
      if (insert_episode.run() != SQLITE_DONE) {
        fail("cannot insert agent_episodes row (env_episode " + std::to_string(r.env_episode) +
             ", agent_id " + std::to_string(r.agent_id) + ")");
      }
    }
    for (const AttackStepRecord& r : attacks) {
      insert_attack.bind(1, run_id).bind(2, r.env_episode).bind(3, r.step).bind(4, r.target_agent)
          .bind(5, r.neighbour_count).bind(6, r.mean_neighbour_action.steering)
          .bind(7, r.mean_neighbour_action.acceleration).bind(8, r.clean_action.steering)
          .bind(9, r.clean_action.acceleration).bind(10, r.applied_action.steering)
          .bind(11, r.applied_action.acceleration);
      if (insert_attack.run() != SQLITE_DONE) {
        fail("cannot insert attack_steps row (env_episode " + std::to_string(r.env_episode) +
             ", step " + std::to_string(r.step) + ")");
      }
    }
    for (const IterationRecord& r : iterations) {
      insert_iteration.bind(1, run_id).bind(2, r.iteration).bind(3, r.env_steps)
          .bind(4, r.agent_steps).bind(5, r.agent_episodes).bind(6, r.success_rate)
          .bind(7, r.crash_rate).bind(8, r.out_rate).bind(9, r.timeout_rate)
          .bind(10, r.mean_return).bind(11, r.policy_loss).bind(12, r.value_loss)
          .bind(13, r.entropy).bind(14, r.approx_kl).bind(15, r.clip_fraction)
          .bind(16, r.explained_variance).bind(17, r.lcf_mean).bind(18, r.lcf_std)
          .bind(19, r.mean_active_agents).bind(20, r.mean_wrecks)
          .bind(21, r.agent_steps_per_s).bind(22, r.sim_s).bind(23, r.inference_s)
          .bind(24, r.update_s);
      if (insert_iteration.run() != SQLITE_DONE) {
        fail("cannot insert iterations row (iteration " + std::to_string(r.iteration) + ")");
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
    s.insert_run.bind(1, info.command).bind(2, info.scenario)
        .bind(3, static_cast<std::int64_t>(info.seed)).bind(4, info.config_ini)
        .bind(5, info.git_commit).bind(6, info.sumo_version).bind(7, info.torch_version)
        .bind(8, started).bind(9, info.attack).bind(10, info.algorithm).bind(11, info.precision);
    if (s.insert_run.run() != SQLITE_DONE) s.fail("cannot insert the run row");
    id = sqlite3_last_insert_rowid(s.db);
  });
  s.run_id = id;
  s.run_open = true;
  return s.run_id;
}

void RunStore::add(const AgentEpisodeRecord& row) {
  impl_->require_open_run("agent_episodes");
  const std::string where = "run " + std::to_string(impl_->run_id) + ", env_episode " +
                            std::to_string(row.env_episode) + ", agent_id " +
                            std::to_string(row.agent_id);
  require_finite(row.episode_return, "agent_episodes", "episode_return", where);
  require_finite(row.distance_m, "agent_episodes", "distance_m", where);
  require_finite(row.route_progress_m, "agent_episodes", "route_progress_m", where);
  require_finite(row.spawn_s_m, "agent_episodes", "spawn_s_m", where);
  require_finite(row.end_x_m, "agent_episodes", "end_x_m", where);
  require_finite(row.end_y_m, "agent_episodes", "end_y_m", where);
  impl_->episodes.push_back(row);
}

void RunStore::add(const AttackStepRecord& row) {
  impl_->require_open_run("attack_steps");
  const std::string where = "run " + std::to_string(impl_->run_id) + ", env_episode " +
                            std::to_string(row.env_episode) + ", step " + std::to_string(row.step);
  require_finite(row.mean_neighbour_action.steering, "attack_steps", "mean_nb_steering", where);
  require_finite(row.mean_neighbour_action.acceleration, "attack_steps", "mean_nb_acceleration",
                 where);
  require_finite(row.clean_action.steering, "attack_steps", "clean_steering", where);
  require_finite(row.clean_action.acceleration, "attack_steps", "clean_acceleration", where);
  require_finite(row.applied_action.steering, "attack_steps", "applied_steering", where);
  require_finite(row.applied_action.acceleration, "attack_steps", "applied_acceleration", where);
  impl_->attacks.push_back(row);
}

void RunStore::add(const IterationRecord& row) {
  impl_->require_open_run("iterations");
  const std::string where =
      "run " + std::to_string(impl_->run_id) + ", iteration " + std::to_string(row.iteration);
  const std::pair<const char*, double> fields[] = {
      {"success_rate", row.success_rate},
      {"crash_rate", row.crash_rate},
      {"out_rate", row.out_rate},
      {"timeout_rate", row.timeout_rate},
      {"mean_return", row.mean_return},
      {"policy_loss", row.policy_loss},
      {"value_loss", row.value_loss},
      {"entropy", row.entropy},
      {"approx_kl", row.approx_kl},
      {"clip_fraction", row.clip_fraction},
      {"mean_active_agents", row.mean_active_agents},
      {"mean_wrecks", row.mean_wrecks},
      {"explained_variance", row.explained_variance},
      {"lcf_mean", row.lcf_mean},
      {"lcf_std", row.lcf_std},
      {"agent_steps_per_s", row.agent_steps_per_s},
      {"sim_s", row.sim_s},
      {"inference_s", row.inference_s},
      {"update_s", row.update_s},
  };
  for (const auto& [name, value] : fields) require_finite(value, "iterations", name, where);
  impl_->iterations.push_back(row);
}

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
                         "SELECT command, scenario, config_ini, attack, algorithm, status, seed FROM runs WHERE run_id = ?",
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
    out = StoredRun{text(0), text(1), text(2), text(3), text(4), text(5),
                    static_cast<std::uint64_t>(sqlite3_column_int64(st, 6))};
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) s.fail("cannot look up run " + std::to_string(run_id));
  return out;
}

void RunStore::set_busy_retry_ms(int ms) { impl_->busy_retry_ms = ms; }

std::int64_t RunStore::run_id() const { return impl_->run_id; }

std::size_t RunStore::pending_rows() const { return impl_->pending(); }

}  // namespace starling
