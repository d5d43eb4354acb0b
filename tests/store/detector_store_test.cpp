// Schema version 5, the detectors' scores (detector_runs, detector_cars, detector_steps): the
// upgrade of version-4 files (a hand-made one and the study's committed parts, written by an older
// build), readers of version 4, replace-on-rerun, and merge / export carrying the scores. Read back
// with raw SQL on a second connection; every expected value is written out by hand.
#include "store/report_queries.hpp"
#include "store/run_store.hpp"

#include "core/errors.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace starling {
namespace {

namespace fs = std::filesystem;
using TempDir = testing::TempDir;

// A second connection; every value of a query as text, rows joined by '\n' and columns by '|'.
class Sql {
 public:
  explicit Sql(const std::string& path, int flags = SQLITE_OPEN_READWRITE) {
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) ADD_FAILURE() << "cannot open " << path;
    sqlite3_busy_timeout(db_, 10000);
  }
  ~Sql() { sqlite3_close_v2(db_); }
  Sql(const Sql&) = delete;
  Sql& operator=(const Sql&) = delete;

  std::string rows(const std::string& sql) const {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sqlite3_errmsg(db_) << "\n" << sql;
      return "";
    }
    std::string out;
    while (sqlite3_step(st) == SQLITE_ROW) {
      if (!out.empty()) out += "\n";
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const unsigned char* t = sqlite3_column_text(st, c);
        if (c) out += '|';
        out += t ? reinterpret_cast<const char*>(t) : "NULL";
      }
    }
    sqlite3_finalize(st);
    return out;
  }
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) ADD_FAILURE() << (err ? err : "?") << "\n" << sql;
    sqlite3_free(err);
  }

 private:
  sqlite3* db_ = nullptr;
};

RunInfo info(const std::string& command, const std::string& attack, const std::string& name = "") {
  RunInfo i;
  i.command = command;
  i.scenario = "intersection";
  i.config_ini = "[" + command + "]\nmax-brake = 17.7\n";
  i.seed = 3;
  i.git_commit = "abc";
  i.attack = attack;
  i.run_name = name;
  return i;
}

TrajectoryRecord traj(int episode, int step, std::int64_t agent, bool target, bool attacked) {
  TrajectoryRecord r;
  r.env_episode = episode;
  r.step = step;
  r.agent_id = agent;
  r.x_m = 10.0 * static_cast<double>(agent) + step;
  r.y_m = 1.5;
  r.heading_rad = 0.25;
  r.speed_mps = 5.0 + step;
  r.action = {0.125, 0.5};
  r.is_target = target;
  r.attacked = attacked;
  return r;
}

// One run: env episode 0, agents 1 and 2 at steps 1-3; agent 2 is the target, attacked at step 2.
std::int64_t record_run(RunStore& s, const std::string& name = "") {
  const std::int64_t id = s.begin_run(info("simulate", "anti-correlated", name));
  for (int step = 1; step <= 3; ++step) {
    s.add(traj(0, step, 1, false, false));
    s.add(traj(0, step, 2, true, step == 2));
  }
  AttackStepRecord a;
  a.env_episode = 0;
  a.step = 2;
  a.target_agent = 2;
  a.clean_action = {-0.25, 0.75};
  a.applied_action = {0.125, 0.5};
  s.add(a);
  s.end_run(RunStatus::Completed);
  return id;
}

// Scores of that run: agent 2's step 2 scores `hit`, the rest 0 or a little.
DetectorScores scores(const std::string& detector, double hit, const std::string& settings = "radius = 10\n") {
  DetectorScores d;
  d.detector = detector;
  d.settings = settings;
  d.cars = {{0, 1, 0.125, 2, false, false}, {0, 2, hit, 2, true, true}};
  d.steps = {{0, 1, 1, 0.0}, {0, 1, 2, 0.0}, {0, 2, 1, 0.125}, {0, 2, 2, hit}};
  return d;
}

// A version-4 file as a version-4 build leaves it: version 5 is version 4 plus the three tables.
void downgrade_to_v4(const std::string& path) {
  Sql db(path);
  db.exec("DROP TABLE detector_steps; DROP TABLE detector_cars; DROP TABLE detector_runs;"
          " ALTER TABLE iterations DROP COLUMN flagged_transitions; PRAGMA user_version = 4;");
}

const char* const kV4Tables[] = {"runs", "agent_episodes", "attack_steps", "iterations", "trajectories",
                                 "sweeps", "sweep_runs", "run_origins", "compacted_runs"};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  for (std::istringstream in(text); std::getline(in, line);) out.push_back(line);
  return out;
}

// Every row of every version-4 table, in rowid/key order, over version 4's columns (version 5 adds
// iterations.flagged_transitions at the end): what an upgrade must leave as it was. The new
// column, where present, must hold 0 in rows version 4 wrote.
std::string v4_content(const Sql& db) {
  std::string out;
  for (const char* t : kV4Tables) {
    std::string cols;
    for (const std::string& c : split_lines(db.rows(std::string("SELECT name FROM pragma_table_info('") + t + "')"))) {
      if (c != "flagged_transitions") cols += (cols.empty() ? "" : ", ") + c;
    }
    out += std::string(t) + ":\n" + db.rows("SELECT " + cols + " FROM " + t + " ORDER BY 1, 2, 3") + "\n";
  }
  if (db.rows("SELECT COUNT(*) FROM pragma_table_info('iterations') WHERE name = 'flagged_transitions'") == "1") {
    out += "flagged: " + db.rows("SELECT COUNT(*) FROM iterations WHERE flagged_transitions <> 0") + "\n";
  } else {
    out += "flagged: 0\n";
  }
  return out;
}

// The committed parts of one grid (the intersection's: parts of different grids are not merged).
std::vector<std::string> committed_parts() {
  std::vector<std::string> out;
  for (const auto& f : fs::directory_iterator(fs::path(STARLING_SOURCE_DIR) / "results" / "study" / "study_intersection")) {
    const std::string n = f.path().filename().string();
    if (n.rfind("part-", 0) == 0 && f.path().extension() == ".sqlite") out.push_back(f.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(DetectorStore, AVersion4FileIsUpgradedInPlaceKeepingItsRows) {
  TempDir tmp;
  const std::string path = tmp.file("v4.sqlite");
  {
    RunStore s(path);
    record_run(s);
  }
  downgrade_to_v4(path);
  std::string before;
  {
    Sql db(path);
    ASSERT_EQ(db.rows("PRAGMA user_version"), "4");
    ASSERT_EQ(db.rows("SELECT count(*) FROM sqlite_master WHERE name LIKE 'detector_%'"), "0");
    before = v4_content(db);
  }
  {
    RunStore s(path);  // a writer opening it upgrades it
    EXPECT_EQ(s.run_trajectories(1).size(), 6u);
    s.write_detector_scores(1, scores("action", 0.75));
  }
  Sql db(path);
  EXPECT_EQ(db.rows("PRAGMA user_version"), "5");
  EXPECT_EQ(v4_content(db), before);
  EXPECT_EQ(db.rows("SELECT name FROM sqlite_master WHERE name LIKE 'detector_%' AND type = 'table' ORDER BY name"),
            "detector_cars\ndetector_runs\ndetector_steps");
  EXPECT_EQ(db.rows("SELECT count(*) FROM detector_steps"), "4");
  // The upgraded file's tables are the new file's, column for column.
  const std::string fresh = tmp.file("fresh.sqlite");
  { RunStore s(fresh); }
  Sql f(fresh);
  for (const char* t : {"detector_runs", "detector_cars", "detector_steps"}) {
    const std::string q = std::string("SELECT sql FROM sqlite_master WHERE name = '") + t + "'";
    EXPECT_EQ(db.rows(q), f.rows(q)) << t;
  }
}

TEST(DetectorStore, TheStudysCommittedVersion4PartsAreReadMergedAndUpgraded) {
  const std::vector<std::string> parts = committed_parts();
  ASSERT_FALSE(parts.empty()) << "no results/study/study_intersection/part-*.sqlite";
  TempDir tmp;
  std::vector<std::string> copies;
  std::int64_t runs = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    // Read where they lie, immutable (nothing written beside them), then copied: never changed.
    Sql part("file:" + fs::absolute(parts[i]).string() + "?immutable=1", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
    ASSERT_EQ(part.rows("PRAGMA user_version"), "4") << parts[i] << ": the committed parts are version 4";
    runs += std::stoll(part.rows("SELECT count(*) FROM runs"));
    copies.push_back(tmp.file("part" + std::to_string(i) + ".sqlite"));
    fs::copy_file(parts[i], copies.back());
  }
  // The report's reader opens a version-4 store and finds no detector rows in it.
  {
    ReportReader reader(copies.front());
    EXPECT_FALSE(reader.runs().empty());
    EXPECT_TRUE(reader.detection_runs().empty());
  }
  EXPECT_EQ(Sql(copies.front()).rows("PRAGMA user_version"), "4") << "reading does not upgrade";
  // tools/study_report.sh: the parts merged into a new store, which is version 5.
  const std::string merged = tmp.file("merged.sqlite");
  const MergeStats m = merge_stores(merged, copies);
  EXPECT_EQ(m.added, runs);
  Sql out(merged);
  EXPECT_EQ(out.rows("PRAGMA user_version"), "5");
  EXPECT_EQ(out.rows("SELECT count(*) FROM runs"), std::to_string(runs));
  EXPECT_EQ(out.rows("SELECT count(*) FROM detector_runs"), "0");
  // Merging into an existing version-4 store upgrades it (as any writer would), keeping its runs.
  ASSERT_GE(copies.size(), 2u);
  const std::string into = copies.front();
  const std::string n0 = Sql(into).rows("SELECT count(*) FROM runs");
  const std::string own = "SELECT * FROM agent_episodes WHERE run_id <= " + n0 + " ORDER BY 1, 2, 3";
  const std::string own_before = Sql(into).rows(own);
  const MergeStats again = merge_stores(into, {copies[1]});
  EXPECT_EQ(again.added, std::stoll(Sql(copies[1]).rows("SELECT count(*) FROM runs")));
  Sql up(into);
  EXPECT_EQ(up.rows("PRAGMA user_version"), "5");
  EXPECT_EQ(up.rows("SELECT count(*) FROM sqlite_master WHERE name LIKE 'detector_%' AND type = 'table'"), "3");
  EXPECT_EQ(up.rows(own), own_before);
  // A writer upgrading a copy keeps every row of it.
  const std::string last = copies.back();
  const std::string rows_before = v4_content(Sql(last));
  { RunStore s(last); }
  EXPECT_EQ(Sql(last).rows("PRAGMA user_version"), "5");
  EXPECT_EQ(v4_content(Sql(last)), rows_before);
}

TEST(DetectorStore, ScoringARunAgainReplacesThatDetectorsRowsOnly) {
  TempDir tmp;
  const std::string path = tmp.file("x.sqlite");
  RunStore s(path);
  const std::int64_t a = record_run(s), b = record_run(s);
  const RunStore::DetectorReplaced first = s.write_detector_scores(a, scores("action", 0.75));
  EXPECT_FALSE(first.replaced);
  s.write_detector_scores(a, scores("neighbour", 2.5));
  s.write_detector_scores(b, scores("action", 0.5));
  const std::string first_at = Sql(path).rows("SELECT scored_at FROM detector_runs WHERE run_id = 1 AND detector = 'action'");
  // Run a's action scores again, with fewer rows and another setting.
  DetectorScores again = scores("action", 1.25, "speed-tolerance = 1e-06\n");
  again.steps.pop_back();
  again.cars.pop_back();
  const RunStore::DetectorReplaced second = s.write_detector_scores(a, again);
  EXPECT_TRUE(second.replaced);
  EXPECT_EQ(second.scored_at, first_at);
  EXPECT_EQ(second.cars, 2);
  EXPECT_EQ(second.steps, 4);
  Sql db(path);
  EXPECT_EQ(db.rows("SELECT settings FROM detector_runs WHERE run_id = 1 AND detector = 'action'"), "speed-tolerance = 1e-06\n");
  EXPECT_EQ(db.rows("SELECT env_episode, step, agent_id, score FROM detector_steps WHERE run_id = 1 AND detector = 'action'"
                    " ORDER BY step, agent_id"),
            "0|1|1|0.0\n0|1|2|0.0\n0|2|1|0.125");
  EXPECT_EQ(db.rows("SELECT agent_id, score, steps, attacked, is_target FROM detector_cars WHERE run_id = 1 AND detector = 'action'"),
            "1|0.125|2|0|0");
  // The other detector of run a and the other run are untouched.
  EXPECT_EQ(db.rows("SELECT count(*), max(score) FROM detector_steps WHERE run_id = 1 AND detector = 'neighbour'"), "4|2.5");
  EXPECT_EQ(db.rows("SELECT count(*), max(score) FROM detector_steps WHERE run_id = 2"), "4|0.5");
  EXPECT_EQ(db.rows("SELECT agent_id, score, steps, attacked, is_target FROM detector_cars WHERE run_id = 2 ORDER BY agent_id"),
            "1|0.125|2|0|0\n2|0.5|2|1|1");
  // Deleting a run takes its scores with it.
  Sql w(path);
  w.exec("PRAGMA foreign_keys = ON; DELETE FROM runs WHERE run_id = 1");
  EXPECT_EQ(w.rows("SELECT count(*) FROM detector_runs WHERE run_id = 1"), "0");
  EXPECT_EQ(w.rows("SELECT count(*) FROM detector_cars WHERE run_id = 1"), "0");
  EXPECT_EQ(w.rows("SELECT count(*) FROM detector_steps WHERE run_id = 1"), "0");
}

TEST(DetectorStore, BadScoresAndDetectorsAreRefusedWritingNothing) {
  TempDir tmp;
  const std::string path = tmp.file("x.sqlite");
  RunStore s(path);
  const std::int64_t a = record_run(s);
  DetectorScores bad = scores("action", std::nan(""));
  EXPECT_THROW(s.write_detector_scores(a, bad), SimulationError);
  bad = scores("action", -1.0);
  EXPECT_THROW(s.write_detector_scores(a, bad), SimulationError);
  EXPECT_THROW(s.write_detector_scores(a, scores("oracle", 1.0)), InputError);
  EXPECT_THROW(s.write_detector_scores(99, scores("action", 1.0)), InputError);
  // A car key given twice fails inside the transaction: nothing of it stays, the earlier scores do.
  s.write_detector_scores(a, scores("action", 0.75));
  DetectorScores twice = scores("action", 3.0);
  twice.cars.push_back(twice.cars.front());
  EXPECT_THROW(s.write_detector_scores(a, twice), SimulationError);
  Sql db(path);
  EXPECT_EQ(db.rows("SELECT count(*) FROM detector_runs"), "1");
  EXPECT_EQ(db.rows("SELECT max(score) FROM detector_steps"), "0.75");
}

TEST(DetectorStore, RunTrajectoriesJoinTheCleanActionOfAttackedSteps) {
  TempDir tmp;
  RunStore s(tmp.file("x.sqlite"));
  const std::int64_t a = record_run(s, "sim-a");
  const std::vector<SampledTrajectoryRecord> rows = s.run_trajectories(a);
  ASSERT_EQ(rows.size(), 6u);
  int with_clean = 0;
  for (const SampledTrajectoryRecord& r : rows) {
    if (!r.has_clean) continue;
    ++with_clean;
    EXPECT_EQ(r.row.step, 2);
    EXPECT_EQ(r.row.agent_id, 2);
    EXPECT_EQ(r.clean.steering, -0.25);
    EXPECT_EQ(r.clean.acceleration, 0.75);
  }
  EXPECT_EQ(with_clean, 1);
  // Ordered by (env_episode, step, agent_id).
  EXPECT_EQ(rows[2].row.step, 2);
  EXPECT_EQ(rows[2].row.agent_id, 1);
  EXPECT_EQ(s.runs_named("sim-a"), std::vector<std::int64_t>{a});
  EXPECT_TRUE(s.runs_named("sim-b").empty());
}

TEST(DetectorStore, MergeAndExportCarryTheScores) {
  TempDir tmp;
  const std::string a = tmp.file("a.sqlite"), out = tmp.file("out.sqlite"), compact = tmp.file("compact.sqlite");
  {
    RunStore s(a);
    record_run(s, "r1");
    record_run(s, "r2");
    s.write_detector_scores(2, scores("action", 0.75));
    s.write_detector_scores(2, scores("neighbour", 2.5));
  }
  const char* const dump =
      "SELECT r.run_name, d.detector, d.settings, d.scored_at,"
      " (SELECT group_concat(c.agent_id || ':' || c.score || ':' || c.steps || ':' || c.attacked || ':' || c.is_target, ',')"
      "  FROM detector_cars c WHERE c.run_id = d.run_id AND c.detector = d.detector),"
      " (SELECT group_concat(t.step || ':' || t.agent_id || ':' || t.score, ',')"
      "  FROM detector_steps t WHERE t.run_id = d.run_id AND t.detector = d.detector)"
      " FROM detector_runs d JOIN runs r USING (run_id) ORDER BY r.run_name, d.detector";
  const std::string expected = Sql(a).rows(dump);
  ASSERT_NE(expected.find("r2|action|radius = 10\n|"), std::string::npos) << expected;
  {
    const MergeStats m = merge_stores(out, {a});
    EXPECT_EQ(m.added, 2);
    EXPECT_EQ(Sql(out).rows(dump), expected);
  }
  {  // again: nothing changes
    const MergeStats m = merge_stores(out, {a});
    EXPECT_EQ(m.already, 2);
    EXPECT_EQ(m.detector_scores, 0);
    EXPECT_EQ(Sql(out).rows(dump), expected);
  }
  {  // run r1 scored after the first merge, r2's action scores redone: merged again, they arrive
    RunStore s(a);
    s.write_detector_scores(1, scores("action", 0.5));
    s.write_detector_scores(2, scores("action", 1.5));
  }
  const std::string rescored = Sql(a).rows(dump);
  ASSERT_NE(rescored, expected);
  {
    const MergeStats m = merge_stores(out, {a});
    EXPECT_EQ(m.already, 2);
    EXPECT_EQ(m.detector_scores, 2);
    EXPECT_EQ(Sql(out).rows(dump), rescored);
    EXPECT_EQ(Sql(out).rows("SELECT count(*) FROM detector_steps"), "12");
  }
  {  // export keeps them (simulate runs are copied whole)
    export_compact(a, compact, [](int last) { return last; });
    EXPECT_EQ(Sql(compact).rows(dump), rescored);
  }
}

}  // namespace
}  // namespace starling
