// store: read-only queries of `starling report`; see report_queries.hpp and docs/report.md.
#include "store/report_queries.hpp"

#include "core/errors.hpp"
#include "store/run_store.hpp"
#include "store/sqlite_uri.hpp"

#include <sqlite3.h>

#include <cctype>
#include <filesystem>
#include <initializer_list>

namespace starling {

namespace {

// One prepared query; binds integers and steps through rows.
class Query {
 public:
  Query(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw SimulationError(std::string("store: cannot prepare report query: ") + sqlite3_errmsg(db));
    }
  }
  ~Query() { sqlite3_finalize(stmt_); }
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;

  Query& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Query& bind(int i, const char* v) {
    sqlite3_bind_text(stmt_, i, v, -1, SQLITE_TRANSIENT);
    return *this;
  }
  bool next() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) throw SimulationError(std::string("store: report query failed: ") + sqlite3_errmsg(db_));
    return false;
  }
  std::int64_t integer(int c) const { return sqlite3_column_int64(stmt_, c); }
  bool is_null(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
  double real(int c) const { return sqlite3_column_double(stmt_, c); }
  std::string text(int c) const {
    const unsigned char* t = sqlite3_column_text(stmt_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

struct ReportReader::Impl {
  sqlite3* db = nullptr;
  bool detectors = false;  // schema version 5: the detector tables exist
  ~Impl() { sqlite3_close_v2(db); }
};

ReportReader::ReportReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  const auto refuse = [&](const std::string& why) {
    throw InputError("run store '" + path + "' " + why);
  };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) refuse("does not exist; pass the --db of your train/eval runs");
  if (!std::filesystem::is_regular_file(path, ec)) refuse("is not a file; pass the SQLite file your runs wrote");
  const auto read_version = [&]() {
    int v = -1;
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(impl_->db, "PRAGMA user_version", -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) {
      v = sqlite3_column_int(st, 0);
    }
    sqlite3_finalize(st);
    return v;
  };
  if (sqlite3_open_v2(path.c_str(), &impl_->db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    refuse(std::string("cannot be opened read-only (") + sqlite3_errmsg(impl_->db) + "); check its permissions");
  }
  sqlite3_busy_timeout(impl_->db, 5000);
  int version = read_version();
  if (version < 0 && (sqlite3_errcode(impl_->db) & 0xff) != SQLITE_NOTADB) {
    // A WAL store in a folder this process cannot write (an archived study, a read-only mount):
    // SQLite cannot create its -shm file. Opened as immutable, it is read as it lies on disk.
    sqlite3_close_v2(impl_->db);
    impl_->db = nullptr;
    const std::string uri = store_detail::sqlite_uri(path, "immutable=1");
    if (sqlite3_open_v2(uri.c_str(), &impl_->db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) == SQLITE_OK) {
      version = read_version();
    }
  }
  if (version < 0) {
    refuse(std::string("is not a Starling run store (") + sqlite3_errmsg(impl_->db) +
           "); pass the --db file written by starling train/eval");
  }
  if (!RunStore::readable_version(version)) {
    refuse("is not a Starling run store of schema version " + std::to_string(RunStore::kSchemaVersion) + " or " +
           std::to_string(RunStore::kOldestReadableVersion) + " (user_version is " + std::to_string(version) +
           "); pass the --db file written by starling train/eval of this build");
  }
  for (const char* table : {"runs", "agent_episodes", "attack_steps", "iterations"}) {
    Query q(impl_->db, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
    q.bind(1, table);
    if (!q.next() || q.integer(0) != 1) refuse(std::string("is not a Starling run store (no table '") + table + "')");
  }
  impl_->detectors = version >= 5;
}

ReportReader::~ReportReader() = default;

std::vector<ReportRun> ReportReader::runs() {
  Query q(impl_->db,
          "SELECT r.run_id, r.command, r.scenario, r.algorithm, r.attack, r.status, r.seed,"
          " COALESCE((SELECT MAX(i.iteration) FROM iterations i WHERE i.run_id = r.run_id), 0),"
          " COALESCE((SELECT MAX(i.env_steps) FROM iterations i WHERE i.run_id = r.run_id), 0), r.git_commit,"
          " COALESCE(r.run_name, ''), r.config_ini"
          " FROM runs r WHERE r.command IN ('train', 'eval') ORDER BY r.run_id");
  std::vector<ReportRun> out;
  while (q.next()) {
    ReportRun r;
    r.run_id = q.integer(0);
    r.command = q.text(1);
    r.scenario = q.text(2);
    r.algorithm = q.text(3);
    r.attack = q.text(4);
    r.status = q.text(5);
    r.seed = static_cast<std::uint64_t>(q.integer(6));
    r.last_iteration = static_cast<int>(q.integer(7));
    r.env_steps = q.integer(8);
    r.git_commit = q.text(9);
    r.run_name = q.text(10);
    r.config_ini = q.text(11);
    out.push_back(std::move(r));
  }
  return out;
}

RunOutcomes ReportReader::outcomes(std::int64_t run_id, int first_iteration) {
  Query q(impl_->db,
          "SELECT is_target, COUNT(*), SUM(outcome = 'success'), SUM(outcome = 'crash'), SUM(outcome = 'out'),"
          " SUM(outcome = 'timeout') FROM agent_episodes WHERE run_id = ? AND iteration >= ? GROUP BY is_target");
  q.bind(1, run_id).bind(2, static_cast<std::int64_t>(first_iteration));
  RunOutcomes out;
  while (q.next()) {
    OutcomeCounts& c = q.integer(0) == 1 ? out.targets : out.victims;
    c.episodes = q.integer(1);
    c.success = q.integer(2);
    c.crash = q.integer(3);
    c.out = q.integer(4);
    c.timeout = q.integer(5);
  }
  return out;
}

RunExposure ReportReader::exposure(std::int64_t run_id) {
  Query q(impl_->db,
          "SELECT (SELECT COUNT(*) FROM attack_steps WHERE run_id = ?1),"
          " COALESCE((SELECT target_steps FROM compacted_runs WHERE run_id = ?1),"
          "          (SELECT COALESCE(SUM(length_steps), 0) FROM agent_episodes WHERE run_id = ?1 AND is_target = 1)),"
          " COALESCE((SELECT MAX(agent_steps) FROM iterations WHERE run_id = ?1),"
          "          (SELECT COALESCE(SUM(length_steps), 0) FROM agent_episodes WHERE run_id = ?1)),"
          // A compact export (store_merge.cpp) kept the window's agent-episodes only, and the
          // whole run's victim counts in compacted_runs.
          " COALESCE((SELECT victim_episodes FROM compacted_runs WHERE run_id = ?1),"
          "          (SELECT COUNT(*) FROM agent_episodes WHERE run_id = ?1 AND is_target = 0)),"
          " COALESCE((SELECT victims_near_attacker FROM compacted_runs WHERE run_id = ?1),"
          "          (SELECT COUNT(*) FROM agent_episodes WHERE run_id = ?1 AND is_target = 0 AND steps_near_attacker > 0))");
  q.bind(1, run_id);
  RunExposure e;
  if (q.next()) {
    e.triggered_steps = q.integer(0);
    e.target_steps = q.integer(1);
    e.agent_steps = q.integer(2);
    e.victim_episodes = q.integer(3);
    e.victims_near_attacker = q.integer(4);
  }
  return e;
}

std::vector<CurvePoint> ReportReader::curve(std::int64_t run_id) {
  Query q(impl_->db, "SELECT iteration, env_steps, success_rate FROM iterations WHERE run_id = ? ORDER BY iteration");
  q.bind(1, run_id);
  std::vector<CurvePoint> out;
  while (q.next()) out.push_back({static_cast<int>(q.integer(0)), q.integer(1), q.real(2)});
  return out;
}

std::vector<RunListing> ReportReader::listing() {
  Query q(impl_->db,
          "SELECT r.run_id, COALESCE(r.run_name, ''), r.command, r.scenario, r.algorithm, r.attack, r.status, r.seed,"
          " r.started_at,"
          " COALESCE((SELECT MAX(i.iteration) FROM iterations i WHERE i.run_id = r.run_id), 0),"
          " COALESCE((SELECT MAX(i.env_steps) FROM iterations i WHERE i.run_id = r.run_id), 0),"
          " (SELECT COUNT(DISTINCT a.env_episode) FROM agent_episodes a WHERE a.run_id = r.run_id),"
          " CASE WHEN r.command = 'train'"
          "      THEN (SELECT i.success_rate FROM iterations i WHERE i.run_id = r.run_id ORDER BY i.iteration DESC LIMIT 1)"
          "      ELSE (SELECT AVG(a.outcome = 'success') FROM agent_episodes a WHERE a.run_id = r.run_id AND a.is_target = 0)"
          " END,"
          " (SELECT COUNT(*) FROM attack_steps s WHERE s.run_id = r.run_id),"
          " (SELECT COUNT(DISTINCT t.env_episode) FROM trajectories t WHERE t.run_id = r.run_id)"
          " FROM runs r ORDER BY r.run_id");
  std::vector<RunListing> out;
  while (q.next()) {
    RunListing r;
    r.run_id = q.integer(0);
    r.run_name = q.text(1);
    r.command = q.text(2);
    r.scenario = q.text(3);
    r.algorithm = q.text(4);
    r.attack = q.text(5);
    r.status = q.text(6);
    r.seed = static_cast<std::uint64_t>(q.integer(7));
    r.started_at = q.text(8);
    r.iterations = static_cast<int>(q.integer(9));
    r.env_steps = q.integer(10);
    r.episodes = q.integer(11);
    r.has_success = !q.is_null(12);
    r.success = q.real(12);
    r.triggered_steps = q.integer(13);
    r.recorded_episodes = q.integer(14);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<EpisodeListing> ReportReader::episodes(std::int64_t run_id) {
  {
    Query exists(impl_->db, "SELECT COUNT(*) FROM runs WHERE run_id = ?");
    exists.bind(1, run_id);
    if (!exists.next() || exists.integer(0) == 0) {
      Query last(impl_->db, "SELECT COALESCE(MIN(run_id), 0), COALESCE(MAX(run_id), 0) FROM runs");
      last.next();
      throw InputError("the store has no run " + std::to_string(run_id) + " (its runs: " +
                       (last.integer(1) > 0 ? std::to_string(last.integer(0)) + ".." + std::to_string(last.integer(1))
                                            : std::string("none")) +
                       "); `starling runs --db FILE` lists them");
    }
  }
  Query q(impl_->db,
          "SELECT a.env_episode, MAX(a.iteration),"
          " SUM(a.is_target = 0), SUM(a.is_target = 0 AND a.outcome = 'success'), SUM(a.is_target = 0 AND a.outcome = 'crash'),"
          " SUM(a.is_target = 0 AND a.outcome = 'out'), SUM(a.is_target = 0 AND a.outcome = 'timeout'),"
          " COALESCE(GROUP_CONCAT(CASE WHEN a.is_target = 1 THEN a.outcome END, ','), ''),"
          " (SELECT COUNT(*) FROM attack_steps s WHERE s.run_id = a.run_id AND s.env_episode = a.env_episode),"
          " EXISTS (SELECT 1 FROM trajectories t WHERE t.run_id = a.run_id AND t.env_episode = a.env_episode)"
          " FROM agent_episodes a WHERE a.run_id = ? GROUP BY a.env_episode ORDER BY a.env_episode");
  q.bind(1, run_id);
  std::vector<EpisodeListing> out;
  while (q.next()) {
    EpisodeListing e;
    e.env_episode = q.integer(0);
    e.iteration = static_cast<int>(q.integer(1));
    e.victims.episodes = q.integer(2);
    e.victims.success = q.integer(3);
    e.victims.crash = q.integer(4);
    e.victims.out = q.integer(5);
    e.victims.timeout = q.integer(6);
    e.target_outcomes = q.text(7);
    e.triggered_steps = q.integer(8);
    e.trajectories = q.integer(9) != 0;
    out.push_back(std::move(e));
  }
  return out;
}

std::optional<RunHead> ReportReader::run_head(std::int64_t run_id) {
  Query q(impl_->db,
          "SELECT run_id, COALESCE(run_name, ''), command, scenario, algorithm, attack, status, config_ini, seed"
          " FROM runs WHERE run_id = ?");
  q.bind(1, run_id);
  if (!q.next()) return std::nullopt;
  RunHead h;
  h.run_id = q.integer(0);
  h.run_name = q.text(1);
  h.command = q.text(2);
  h.scenario = q.text(3);
  h.algorithm = q.text(4);
  h.attack = q.text(5);
  h.status = q.text(6);
  h.config_ini = q.text(7);
  h.seed = static_cast<std::uint64_t>(q.integer(8));
  return h;
}

std::int64_t ReportReader::next_run_id() {
  Query q(impl_->db, "SELECT COALESCE(MAX(run_id), 0) + 1 FROM runs");
  q.next();
  return q.integer(0);
}

std::optional<StoredRun> ReportReader::find_run(std::int64_t run_id) {
  Query q(impl_->db, "SELECT command, scenario, config_ini, attack, algorithm, status, COALESCE(net_hash, ''), seed FROM runs WHERE run_id = ?");
  q.bind(1, run_id);
  if (!q.next()) return std::nullopt;
  return StoredRun{q.text(0), q.text(1), q.text(2), q.text(3), q.text(4), q.text(5), q.text(6), static_cast<std::uint64_t>(q.integer(7))};
}

std::vector<TrajectoryRecord> ReportReader::trajectory(std::int64_t run_id, int env_episode) {
  Query q(impl_->db,
          "SELECT env_episode, step, agent_id, x_m, y_m, heading_rad, speed_mps, steering, acceleration, is_target, attacked,"
          " neighbour_count FROM trajectories WHERE run_id = ? AND env_episode = ? ORDER BY step, agent_id");
  q.bind(1, run_id).bind(2, static_cast<std::int64_t>(env_episode));
  std::vector<TrajectoryRecord> out;
  while (q.next()) {
    TrajectoryRecord r;
    r.env_episode = static_cast<int>(q.integer(0));
    r.step = static_cast<int>(q.integer(1));
    r.agent_id = q.integer(2);
    r.x_m = q.real(3);
    r.y_m = q.real(4);
    r.heading_rad = q.real(5);
    r.speed_mps = q.real(6);
    r.action = Action{q.real(7), q.real(8)};
    r.is_target = q.integer(9) != 0;
    r.attacked = q.integer(10) != 0;
    r.neighbour_count = static_cast<int>(q.integer(11));
    out.push_back(r);
  }
  return out;
}

std::vector<DetectionRun> ReportReader::detection_runs() {
  std::vector<DetectionRun> out;
  if (!impl_->detectors) return out;
  Query q(impl_->db,
          "SELECT r.run_id, r.command, r.scenario, r.algorithm, r.attack, r.status, COALESCE(r.run_name, ''), r.config_ini, r.seed,"
          " d.detector, d.settings, d.scored_at FROM detector_runs d JOIN runs r ON r.run_id = d.run_id"
          " ORDER BY r.run_id, d.detector");
  while (q.next()) {
    DetectionRun d;
    d.run_id = q.integer(0);
    d.command = q.text(1);
    d.scenario = q.text(2);
    d.algorithm = q.text(3);
    d.attack = q.text(4);
    d.status = q.text(5);
    d.run_name = q.text(6);
    d.config_ini = q.text(7);
    d.seed = static_cast<std::uint64_t>(q.integer(8));
    d.detector = q.text(9);
    d.settings = q.text(10);
    d.scored_at = q.text(11);
    out.push_back(std::move(d));
  }
  return out;
}

DetectionScores ReportReader::detection_scores(std::int64_t run_id, const std::string& detector) {
  DetectionScores out;
  if (!impl_->detectors) return out;
  {
    Query q(impl_->db,
            "SELECT score, attacked FROM detector_cars WHERE run_id = ? AND detector = ? ORDER BY env_episode, agent_id");
    q.bind(1, run_id).bind(2, detector.c_str());
    while (q.next()) {
      out.car_scores.push_back(q.real(0));
      out.car_attacked.push_back(q.integer(1) != 0 ? 1 : 0);
    }
  }
  Query q(impl_->db,
          "SELECT d.score, t.attacked, d.env_episode, d.step, d.agent_id FROM detector_steps d LEFT JOIN trajectories t"
          " ON t.run_id = d.run_id AND t.env_episode = d.env_episode AND t.step = d.step AND t.agent_id = d.agent_id"
          " WHERE d.run_id = ? AND d.detector = ? ORDER BY d.env_episode, d.step, d.agent_id");
  q.bind(1, run_id).bind(2, detector.c_str());
  while (q.next()) {
    if (q.is_null(1)) {
      throw SimulationError("store: run " + std::to_string(run_id) + "'s " + detector + " score of env episode " +
                            std::to_string(q.integer(2)) + ", step " + std::to_string(q.integer(3)) + ", agent " +
                            std::to_string(q.integer(4)) + " has no trajectories row (a damaged store); score the run again");
    }
    out.step_scores.push_back(q.real(0));
    out.step_attacked.push_back(q.integer(1) != 0 ? 1 : 0);
  }
  return out;
}

}  // namespace starling
