// store: results that travel: `starling export` (a compact store of completed runs, small enough
// to commit) and `starling merge` (stores of a sweep's parts, or of several machines, combined).
// See run_store.hpp (export_compact, merge_stores) and docs/sweeps.md, "Parts and merging".
//
// Both work in SQL on their own connections: the inputs are ATTACHed read-only and rows move
// with INSERT ... SELECT, each table's columns read from the schema itself (PRAGMA table_info),
// so no column list is written twice. Each writes a temporary file and renames it into place
// only when everything passed: a refused, failed or interrupted call (SIGTERM, SIGINT, SIGHUP:
// Interrupted) leaves no output and changes nothing. An existing output is held exclusively
// while it is merged into: its WAL folded into it and the file back in rollback mode first, so
// no -wal of the old file is ever applied to the new one; refused while another process has it
// open. A temporary file left by a killed merge or export is removed by the next one.
#include "store/run_store.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "store/sqlite_uri.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <tuple>
#include <variant>
#include <signal.h>
#include <unistd.h>
#include <vector>

namespace starling {
namespace {

namespace fs = std::filesystem;

// A connection of its own, closed on every path out.
class Db {
 public:
  Db(const std::string& path, int flags, const std::string& shown) : shown_(shown) {
    if (sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_URI, nullptr) != SQLITE_OK) {
      const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close_v2(db_);
      db_ = nullptr;
      throw InputError("run store '" + shown + "' cannot be opened (" + msg + "); check the path and its permissions");
    }
    sqlite3_busy_timeout(db_, 10000);
    // A handled signal stops the statement in progress (SQLITE_INTERRUPT), then Interrupted.
    sqlite3_progress_handler(db_, 10000, [](void*) -> int { return interrupt_signal() != 0 ? 1 : 0; }, nullptr);
  }
  ~Db() { sqlite3_close_v2(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  sqlite3* get() const { return db_; }

  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : sqlite3_errmsg(db_);
      sqlite3_free(err);
      throw_if_interrupted("");
      throw SimulationError("store: " + msg + " in '" + shown_ + "' (running: " + sql.substr(0, 120) + ")");
    }
  }
  // Rows of a query with integer/text parameters bound in order.
  template <class OnRow>
  void rows(const std::string& sql, const std::vector<std::variant<std::int64_t, std::string>>& params, OnRow&& on_row) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      throw SimulationError("store: cannot prepare a query on '" + shown_ + "': " + sqlite3_errmsg(db_));
    }
    for (std::size_t i = 0; i < params.size(); ++i) {
      const int k = static_cast<int>(i) + 1;
      if (const auto* v = std::get_if<std::int64_t>(&params[i])) {
        sqlite3_bind_int64(st, k, *v);
      } else {
        sqlite3_bind_text(st, k, std::get<std::string>(params[i]).c_str(), -1, SQLITE_TRANSIENT);
      }
    }
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) on_row(st);
    const std::string msg = sqlite3_errmsg(db_);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) throw_if_interrupted("");
    if (rc != SQLITE_DONE) throw SimulationError("store: query failed on '" + shown_ + "': " + msg);
  }
  void run(const std::string& sql, const std::vector<std::variant<std::int64_t, std::string>>& params) {
    rows(sql, params, [](sqlite3_stmt*) {});
  }
  std::int64_t integer(const std::string& sql, const std::vector<std::variant<std::int64_t, std::string>>& params = {}) {
    std::int64_t v = 0;
    rows(sql, params, [&](sqlite3_stmt* st) { v = sqlite3_column_int64(st, 0); });
    return v;
  }

 private:
  sqlite3* db_ = nullptr;
  std::string shown_;
};

std::string text(sqlite3_stmt* st, int c) {
  const unsigned char* t = sqlite3_column_text(st, c);
  return t ? reinterpret_cast<const char*>(t) : "";
}

// An SQL string literal.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A read-only URI for ATTACH: mode=ro, or immutable where the folder cannot be written (an
// archived store on a read-only mount: SQLite could not make a WAL store's -shm there).
std::string read_only_uri(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  return store_detail::sqlite_uri(path, ::access(dir.c_str(), W_OK) == 0 ? "mode=ro" : "immutable=1");
}

// The input must be a Starling run store of this build's schema.
void require_store(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("run store '" + path + "' does not exist; pass the SQLite file your runs wrote");
  if (fs::is_directory(path, ec)) throw InputError("run store '" + path + "' is a directory; pass the SQLite file inside it");
  if (!fs::is_regular_file(path, ec)) throw InputError("run store '" + path + "' is not a regular file");
  Db db(read_only_uri(path), SQLITE_OPEN_READONLY, path);
  std::int64_t version = -1;
  try {
    version = db.integer("PRAGMA user_version");
  } catch (const SimulationError&) {
    throw InputError("'" + path + "' is not a Starling run store (" + sqlite3_errmsg(db.get()) +
                     "): it is damaged or not an SQLite database; pass the store your runs wrote");
  }
  if (version < RunStore::kOldestReadableVersion || version > RunStore::kSchemaVersion) {
    throw InputError("run store '" + path + "' holds schema version " + std::to_string(version) + ", not one this build reads (" +
                     std::to_string(RunStore::kOldestReadableVersion) + " to " + std::to_string(RunStore::kSchemaVersion) +
                     "); merge or export it with the Starling build that wrote it");
  }
}

// Whether the attached schema `schema` has table `table` (a version-4 store has no detector tables).
bool has_table(Db& db, const std::string& schema, const std::string& table) {
  return db.integer("SELECT COUNT(*) FROM " + schema + ".sqlite_master WHERE type = 'table' AND name = ?", {table}) > 0;
}

// The folder an output goes into must exist and be writable (a read-only mount, no permission).
void require_writable_folder(const std::string& out, const char* what) {
  std::error_code ec;
  const fs::path dir = fs::path(out).parent_path().empty() ? fs::path(".") : fs::path(out).parent_path();
  if (!fs::is_directory(dir, ec)) throw InputError("the folder '" + dir.string() + "' of " + what + " '" + out + "' does not exist; create it or pass another path");
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError("cannot write into the folder '" + dir.string() + "' of " + what + " '" + out + "' (" + std::strerror(errno) +
                     "); pass a path in a writable folder");
  }
}

// A -wal or -journal beside a path that holds no store is an orphan of a store deleted while it was
// open: renamed into place, a new file would have that journal applied to it (a damaged store).
void require_no_orphan_journal(const std::string& out) {
  std::error_code ec;
  for (const char* tail : {"-wal", "-journal"}) {
    if (fs::exists(out + tail, ec)) {
      throw InputError("'" + out + tail + "' exists but '" + out + "' does not (left by a store deleted while it was open); "
                       "SQLite would apply it to the new store: remove it, or pass another path");
    }
  }
}

// The columns of a table, in schema order, run_id excluded when asked.
std::vector<std::string> columns(Db& db, const std::string& schema, const std::string& table, bool without_run_id) {
  std::vector<std::string> out;
  db.rows("PRAGMA " + schema + ".table_info(" + table + ")", {}, [&](sqlite3_stmt* st) {
    const std::string c = text(st, 1);
    if (!(without_run_id && c == "run_id")) out.push_back(c);
  });
  return out;
}

// The columns of main's table that src's has too, in main's order: a version-4 input lacks
// iterations.flagged_transitions, which then takes its default.
std::vector<std::string> shared_columns(Db& db, const std::string& table, bool without_run_id) {
  const std::vector<std::string> theirs = columns(db, "src", table, without_run_id);
  std::vector<std::string> out;
  for (const std::string& c : columns(db, "main", table, without_run_id)) {
    if (std::find(theirs.begin(), theirs.end(), c) != theirs.end()) out.push_back(c);
  }
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& c : v) s += (s.empty() ? "" : ", ") + c;
  return s;
}

const char* const kSqliteTails[] = {"", "-wal", "-shm", "-journal"};

// Temporary files of earlier merges or exports into `final` whose process is gone (SIGKILL, a
// power cut): <final>.tmp-<pid> and its -wal, -shm and -journal.
void remove_dead_temporaries(const std::string& final_path) {
  std::error_code ec;
  const fs::path dir = fs::path(final_path).parent_path().empty() ? fs::path(".") : fs::path(final_path).parent_path();
  const std::string stem = fs::path(final_path).filename().string() + ".tmp-";
  std::vector<fs::path> dead;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(stem, 0) != 0) continue;
    std::string pid = name.substr(stem.size());
    for (const char* tail : {"-wal", "-shm", "-journal"}) {
      const std::string t = tail;
      if (pid.size() > t.size() && pid.compare(pid.size() - t.size(), t.size(), t) == 0) pid.resize(pid.size() - t.size());
    }
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) dead.push_back(it->path());
  }
  for (const fs::path& p : dead) fs::remove(p, ec);
}

// A temporary file beside `final` (same filesystem, so the rename is atomic), removed unless kept.
class TempStore {
 public:
  explicit TempStore(const std::string& final_path)
      : path_(final_path + ".tmp-" + std::to_string(static_cast<long long>(::getpid()))) {
    remove_dead_temporaries(final_path);
    remove_all();
  }
  ~TempStore() {
    if (!kept_) remove_all();
  }
  const std::string& path() const { return path_; }
  void keep_as(const std::string& final_path) {
    std::error_code ec;
    fs::rename(path_, final_path, ec);
    if (ec) throw SimulationError("cannot move '" + path_ + "' to '" + final_path + "': " + ec.message());
    kept_ = true;
  }

 private:
  void remove_all() {
    std::error_code ec;
    for (const char* tail : kSqliteTails) fs::remove(path_ + tail, ec);
  }
  std::string path_;
  bool kept_ = false;
};

// An existing merge output held for the merge: its WAL (a killed writer's last transactions
// included) folded into the file and the file back in rollback mode, so no -wal of it is left to
// be applied to the merged copy that replaces it, then an exclusive lock until that copy is in
// place. Refused while another process has the store open (a sweep or a train writing to it).
class OutputHold {
 public:
  explicit OutputHold(const std::string& out) : db_(out, SQLITE_OPEN_READWRITE, out) {
    const auto busy = [&]() {
      return InputError("'" + out + "' is open in another process (a sweep, train or eval writing to it?); merge into it "
                        "when that has ended, or into a new file");
    };
    sqlite3_busy_timeout(db_.get(), 2000);
    std::string mode;
    try {
      db_.rows("PRAGMA journal_mode=DELETE", {}, [&](sqlite3_stmt* st) { mode = text(st, 0); });
    } catch (const SimulationError&) {
      throw busy();
    }
    if (mode != "delete") throw busy();
    try {
      db_.exec("BEGIN EXCLUSIVE");
    } catch (const SimulationError&) {
      throw busy();
    }
  }
  // The store's bytes as they are under the lock (rollback mode, no journal: consistent).
  void copy_to(const std::string& path) {
    std::error_code ec;
    fs::copy_file(db_path(), path, fs::copy_options::overwrite_existing, ec);
    if (ec) throw SimulationError("cannot copy '" + db_path() + "' to '" + path + "': " + ec.message());
  }
  ~OutputHold() {
    char* err = nullptr;
    sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, &err);
    sqlite3_free(err);
  }

 private:
  std::string db_path() const { return sqlite3_db_filename(db_.get(), "main"); }
  Db db_;
};

// Seals a finished output: one file (rollback journal, not WAL), so it can be committed and read
// from a read-only checkout.
void seal(Db& db) { db.exec("PRAGMA journal_mode=DELETE"); }

// The tables of a run's rows, parents before children (detector_runs before its cars and steps).
const char* const kChildTables[] = {"agent_episodes", "attack_steps",  "iterations",     "trajectories",
                                    "compacted_runs", "detector_runs", "detector_cars", "detector_steps"};
const char* const kDetectorTables[] = {"detector_runs", "detector_cars", "detector_steps"};

}  // namespace

ExportStats export_compact(const std::string& src, const std::string& dst, int (*first_iteration)(int)) {
  require_store(src);
  std::error_code ec;
  if (fs::exists(dst, ec)) throw InputError("'" + dst + "' exists; export writes a new file: pass another path");
  require_writable_folder(dst, "the export");
  require_no_orphan_journal(dst);
  ExportStats stats;
  TempStore tmp(dst);
  { RunStore create(tmp.path()); }  // the schema
  {
    Db db(tmp.path(), SQLITE_OPEN_READWRITE, dst);
    db.exec("PRAGMA foreign_keys=ON");
    db.exec("ATTACH DATABASE " + quoted(read_only_uri(src)) + " AS src");
    db.exec("BEGIN IMMEDIATE");
    db.exec("INSERT INTO sweeps SELECT * FROM src.sweeps");
    db.exec("INSERT INTO sweep_runs SELECT * FROM src.sweep_runs");
    db.exec("INSERT INTO runs SELECT * FROM src.runs WHERE status = 'completed'");
    db.exec("INSERT INTO run_origins SELECT * FROM src.run_origins WHERE run_id IN (SELECT run_id FROM runs)");
    {
      const std::string cols = joined(shared_columns(db, "iterations", false));
      db.exec("INSERT INTO iterations (" + cols + ") SELECT " + cols + " FROM src.iterations WHERE run_id IN (SELECT run_id FROM runs)");
    }
    db.exec("INSERT INTO attack_steps SELECT * FROM src.attack_steps WHERE run_id IN (SELECT run_id FROM runs)");
    db.exec("INSERT INTO trajectories SELECT * FROM src.trajectories WHERE run_id IN (SELECT run_id FROM runs)");
    db.exec("INSERT INTO compacted_runs SELECT * FROM src.compacted_runs WHERE run_id IN (SELECT run_id FROM runs)");
    if (has_table(db, "src", "detector_runs")) {  // schema version 5
      for (const char* table : kDetectorTables) {
        db.exec(std::string("INSERT INTO ") + table + " SELECT * FROM src." + table + " WHERE run_id IN (SELECT run_id FROM runs)");
      }
    }
    // Train runs: the window and every target's agent-episodes; the rest whole.
    std::vector<std::tuple<std::int64_t, std::string, std::int64_t>> runs;  // id, command, last iteration
    db.rows("SELECT r.run_id, r.command, COALESCE((SELECT MAX(i.iteration) FROM iterations i WHERE i.run_id = r.run_id), 0)"
            " FROM runs r ORDER BY r.run_id",
            {}, [&](sqlite3_stmt* st) { runs.emplace_back(sqlite3_column_int64(st, 0), text(st, 1), sqlite3_column_int64(st, 2)); });
    for (const auto& [id, command, last] : runs) {
      ++stats.runs;
      const bool compact = command == "train" && last > 0 &&
                           db.integer("SELECT COUNT(*) FROM compacted_runs WHERE run_id = ?", {id}) == 0;
      const std::int64_t first = compact ? first_iteration(static_cast<int>(last)) : -1;
      db.run("INSERT INTO agent_episodes SELECT * FROM src.agent_episodes WHERE run_id = ?1 AND (iteration >= ?2 OR is_target = 1)",
             {id, first});
      const std::int64_t total = db.integer("SELECT COUNT(*) FROM src.agent_episodes WHERE run_id = ?", {id});
      const std::int64_t kept = db.integer("SELECT COUNT(*) FROM agent_episodes WHERE run_id = ?", {id});
      stats.episodes_kept += kept;
      stats.episodes_dropped += total - kept;
      if (compact) {
        db.run("INSERT INTO compacted_runs SELECT ?1, ?2,"
               " (SELECT COUNT(*) FROM src.agent_episodes WHERE run_id = ?1 AND is_target = 0),"
               " (SELECT COUNT(*) FROM src.agent_episodes WHERE run_id = ?1 AND is_target = 0 AND steps_near_attacker > 0),"
               " (SELECT COALESCE(SUM(length_steps), 0) FROM src.agent_episodes WHERE run_id = ?1 AND is_target = 1), ?3",
               {id, first, total - kept});
      }
    }
    db.exec("COMMIT");
    db.exec("DETACH DATABASE src");
    db.exec("VACUUM");
    seal(db);
  }
  throw_if_interrupted("");  // up to the rename a signal leaves nothing; after it the export is whole
  tmp.keep_as(dst);
  return stats;
}

MergeStats merge_stores(const std::string& out, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw InputError("name at least one input store after the output");
  std::error_code ec;
  for (const std::string& in : inputs) {
    require_store(in);
    if (fs::exists(out, ec) && fs::equivalent(in, out, ec)) throw InputError("input '" + in + "' is the output itself");
  }
  const bool existed = fs::exists(out, ec);
  if (existed) require_store(out);
  require_writable_folder(out, "the merge output");
  if (existed && ::access(out.c_str(), W_OK) != 0) {
    throw InputError("cannot write the merge output '" + out + "' (" + std::strerror(errno) + "); merge into a new file");
  }
  if (!existed) require_no_orphan_journal(out);
  MergeStats stats;
  std::optional<OutputHold> hold;
  if (existed) hold.emplace(out);
  TempStore tmp(out);
  if (hold) {
    hold->copy_to(tmp.path());
    // A version-4 out is upgraded in the copy, as any writer opening it would (the copy replaces out).
    if (Db(tmp.path(), SQLITE_OPEN_READONLY, out).integer("PRAGMA user_version") != RunStore::kSchemaVersion) {
      RunStore upgrade(tmp.path());
    }
  } else {
    RunStore create(tmp.path());
  }
  {
    Db db(tmp.path(), SQLITE_OPEN_READWRITE, out);
    db.exec("PRAGMA foreign_keys=ON");
    const std::vector<std::string> run_cols = columns(db, "main", "runs", true);
    for (const std::string& in : inputs) {
      throw_if_interrupted("");
      db.exec("ATTACH DATABASE " + quoted(read_only_uri(in)) + " AS src");
      db.exec("BEGIN IMMEDIATE");
      // One sweep per store: the same sweep (name and grid hash), or none on both sides.
      std::vector<std::pair<std::string, std::string>> mine, theirs;
      db.rows("SELECT name, grid_hash FROM main.sweeps", {}, [&](sqlite3_stmt* st) { mine.emplace_back(text(st, 0), text(st, 1)); });
      db.rows("SELECT name, grid_hash FROM src.sweeps", {}, [&](sqlite3_stmt* st) { theirs.emplace_back(text(st, 0), text(st, 1)); });
      const std::int64_t my_runs = db.integer("SELECT COUNT(*) FROM main.runs");
      if (!theirs.empty() && !mine.empty() && theirs != mine) {
        throw InputError("'" + in + "' holds sweep '" + theirs[0].first + "' (grid hash " + theirs[0].second +
                         ") but '" + out + "' holds sweep '" + mine[0].first + "' (grid hash " + mine[0].second +
                         "); merge only the parts of one sweep of one grid");
      }
      if (!theirs.empty() && mine.empty() && my_runs > 0) {
        throw InputError("'" + in + "' holds sweep '" + theirs[0].first + "' but '" + out +
                         "' holds runs no sweep made; merge a sweep's parts into a new file");
      }
      if (theirs.empty() && !mine.empty() && db.integer("SELECT COUNT(*) FROM src.runs") > 0) {
        throw InputError("'" + in + "' holds runs no sweep made but '" + out + "' holds sweep '" + mine[0].first +
                         "'; merge it into another file");
      }
      if (!theirs.empty() && mine.empty()) {
        db.exec("INSERT INTO main.sweeps SELECT * FROM src.sweeps");
        db.exec("INSERT INTO main.sweep_runs SELECT * FROM src.sweep_runs");
      } else if (!theirs.empty()) {
        // Counts of starts and failures: the larger, so merging a part again changes nothing.
        db.exec("UPDATE main.sweep_runs SET"
                " attempts = MAX(attempts, COALESCE((SELECT s.attempts FROM src.sweep_runs s WHERE s.task = sweep_runs.task), 0)),"
                " failures = MAX(failures, COALESCE((SELECT s.failures FROM src.sweep_runs s WHERE s.task = sweep_runs.task), 0))");
      }
      struct SrcRun {
        std::int64_t id;
        std::string command, name, started, config, status;
      };
      std::vector<SrcRun> runs;
      db.rows("SELECT run_id, command, run_name, started_at, config_ini, status FROM src.runs ORDER BY run_id", {},
              [&](sqlite3_stmt* st) {
                runs.push_back({sqlite3_column_int64(st, 0), text(st, 1), text(st, 2), text(st, 3), text(st, 4), text(st, 5)});
              });
      const std::string origin = fs::path(in).filename().string();
      const bool src_detectors = has_table(db, "src", "detector_runs");  // schema version 5
      // Every child row of src's run `from` under main's run `to`.
      auto copy_children = [&](std::int64_t to, std::int64_t from) {
        for (const char* table : kChildTables) {
          if (!src_detectors && std::string(table).rfind("detector_", 0) == 0) continue;
          const std::string cols = joined(shared_columns(db, table, true));
          db.run(std::string("INSERT INTO main.") + table + " (run_id, " + cols + ") SELECT ?, " + cols + " FROM src." + table +
                     " WHERE run_id = ?",
                 {to, from});
        }
      };
      for (const SrcRun& r : runs) {
        // The same run (merged before, or present in both inputs): nothing to do, unless this
        // input holds it further along (a part merged while the run ran, merged again after it
        // ended or resumed): then its rows replace the older copy's, under the same run id.
        std::int64_t existing = -1;
        std::string existing_status;
        db.rows("SELECT run_id, status FROM main.runs WHERE command = ? AND run_name = ? AND started_at = ? AND config_ini = ?",
                {r.command, r.name, r.started, r.config}, [&](sqlite3_stmt* st) {
                  existing = sqlite3_column_int64(st, 0);
                  existing_status = text(st, 1);
                });
        if (existing >= 0) {
          auto rows_of = [&](const std::string& schema, std::int64_t id) {
            return db.integer("SELECT (SELECT COUNT(*) FROM " + schema + ".iterations WHERE run_id = ?1) +"
                              " (SELECT COUNT(*) FROM " + schema + ".agent_episodes WHERE run_id = ?1)",
                              {id});
          };
          const bool further = existing_status != "completed" &&
                               (existing_status != r.status || rows_of("src", r.id) > rows_of("main", existing));
          if (!further) {
            ++stats.already;
            // Scores of a detector out lacks for this run, or scored earlier: the input's replace them.
            if (src_detectors) {
              std::vector<std::string> detectors;
              db.rows("SELECT s.detector FROM src.detector_runs s WHERE s.run_id = ?1 AND NOT EXISTS (SELECT 1 FROM"
                      " main.detector_runs m WHERE m.run_id = ?2 AND m.detector = s.detector AND m.scored_at >= s.scored_at)"
                      " ORDER BY s.detector",
                      {r.id, existing}, [&](sqlite3_stmt* st) { detectors.push_back(text(st, 0)); });
              for (const std::string& d : detectors) {
                // Its cars' and steps' rows go with it (ON DELETE CASCADE).
                db.run("DELETE FROM main.detector_runs WHERE run_id = ? AND detector = ?", {existing, d});
                for (const char* table : kDetectorTables) {
                  const std::string cols = joined(columns(db, "main", table, true));
                  db.run(std::string("INSERT INTO main.") + table + " (run_id, " + cols + ") SELECT ?, " + cols + " FROM src." +
                             table + " WHERE run_id = ? AND detector = ?",
                         {existing, r.id, d});
                }
                ++stats.detector_scores;
              }
            }
            continue;
          }
          for (const char* table : kChildTables) db.run(std::string("DELETE FROM main.") + table + " WHERE run_id = ?", {existing});
          db.run("UPDATE main.runs SET (" + joined(run_cols) + ") = (SELECT " + joined(run_cols) +
                     " FROM src.runs WHERE run_id = ?) WHERE run_id = ?",
                 {r.id, existing});
          copy_children(existing, r.id);
          ++stats.updated;
          continue;
        }
        if (!r.name.empty() && r.status == "completed" &&
            db.integer("SELECT COUNT(*) FROM main.runs WHERE command = ? AND run_name = ? AND status = 'completed'",
                       {r.command, r.name}) > 0) {
          throw InputError("'" + in + "' holds a completed " + r.command + " run named '" + r.name + "' (run " +
                           std::to_string(r.id) + ", started " + r.started + ") and '" + out +
                           "' already holds a different completed one of that name; a run name names one run: "
                           "keep one of the two stores' runs (re-export the other without it)");
        }
        db.run("INSERT INTO main.runs (" + joined(run_cols) + ") SELECT " + joined(run_cols) + " FROM src.runs WHERE run_id = ?",
               {r.id});
        const std::int64_t id = sqlite3_last_insert_rowid(db.get());
        copy_children(id, r.id);
        // Provenance: where the run was first recorded.
        db.run("INSERT INTO main.run_origins SELECT ?1, COALESCE((SELECT origin_store FROM src.run_origins WHERE run_id = ?2), ?3),"
               " COALESCE((SELECT origin_run_id FROM src.run_origins WHERE run_id = ?2), ?2)",
               {id, r.id, origin});
        ++stats.added;
      }
      db.exec("COMMIT");
      db.exec("DETACH DATABASE src");
    }
    seal(db);
  }
  throw_if_interrupted("");  // up to the rename a signal leaves out as it was; after it the merge is whole
  tmp.keep_as(out);
  return stats;
}

}  // namespace starling
