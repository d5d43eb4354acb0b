// tests/store: the report's read-only queries on the hand-made store of
// tests/support/report_store.hpp (expected values from its table), and what they refuse.
#include "store/report_queries.hpp"

#include "core/errors.hpp"
#include "support/report_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <sstream>

namespace starling {
namespace {

using testing::ReportStoreDir;

std::string bytes_of(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReportQueries, RunsOutcomesExposureAndCurves) {
  ReportStoreDir d;
  testing::write_report_store(d.db);
  ReportReader r(d.db);
  const auto runs = r.runs();
  ASSERT_EQ(runs.size(), 8u);  // the simulate run is not listed
  EXPECT_EQ(runs[0].run_id, 1);
  EXPECT_EQ(runs[0].command, "train");
  EXPECT_EQ(runs[0].scenario, "intersection");
  EXPECT_EQ(runs[0].algorithm, "ippo");
  EXPECT_EQ(runs[0].attack, "benign");
  EXPECT_EQ(runs[0].status, "completed");
  EXPECT_EQ(runs[0].seed, 1u);
  EXPECT_EQ(runs[0].last_iteration, 20);
  EXPECT_EQ(runs[1].last_iteration, 21);
  EXPECT_EQ(runs[1].env_steps, 32 * 21);
  EXPECT_EQ(runs[6].env_steps, 0);
  EXPECT_EQ(runs[3].status, "failed");
  EXPECT_EQ(runs[6].command, "eval");
  EXPECT_EQ(runs[6].last_iteration, 0);

  // Run 2 from iteration 20: victims s c s s, target s.
  const RunOutcomes o2 = r.outcomes(2, 20);
  EXPECT_EQ(o2.victims.episodes, 4);
  EXPECT_EQ(o2.victims.success, 3);
  EXPECT_EQ(o2.victims.crash, 1);
  EXPECT_EQ(o2.victims.out, 0);
  EXPECT_EQ(o2.targets.episodes, 1);
  EXPECT_EQ(o2.targets.success, 1);
  // From iteration 21 only: s s and the target.
  EXPECT_EQ(r.outcomes(2, 21).victims.episodes, 2);
  // All of run 1 (iteration >= -1): s s s s c o and the target c.
  const RunOutcomes o1 = r.outcomes(1, -1);
  EXPECT_EQ(o1.victims.episodes, 6);
  EXPECT_EQ(o1.victims.success, 4);
  EXPECT_EQ(o1.victims.out, 1);
  EXPECT_EQ(o1.targets.crash, 1);

  // Run 5: 3 attack steps, target 10 steps, 100 x 20 agent steps, 4 victims, one near.
  const RunExposure e5 = r.exposure(5);
  EXPECT_EQ(e5.triggered_steps, 3);
  EXPECT_EQ(e5.target_steps, 10);
  EXPECT_EQ(e5.agent_steps, 2000);
  EXPECT_EQ(e5.victim_episodes, 4);
  EXPECT_EQ(e5.victims_near_attacker, 1);
  // Eval run 7 has no iterations: all agent steps are its agent-episodes' 3 x 5 + 10.
  const RunExposure e7 = r.exposure(7);
  EXPECT_EQ(e7.triggered_steps, 2);
  EXPECT_EQ(e7.agent_steps, 25);
  EXPECT_EQ(e7.victims_near_attacker, 1);
  EXPECT_EQ(r.exposure(6).triggered_steps, 0);

  const auto c = r.curve(2);
  ASSERT_EQ(c.size(), 21u);
  EXPECT_EQ(c[20].iteration, 21);
  EXPECT_EQ(c[20].env_steps, 32 * 21);
  EXPECT_DOUBLE_EQ(c[20].success_rate, 0.21 + 0.002);
  EXPECT_TRUE(r.curve(7).empty());
}

TEST(ReportQueries, NeverWritesTheStore) {
  ReportStoreDir d;
  testing::write_report_store(d.db);
  const std::string before = bytes_of(d.db);
  {
    ReportReader r(d.db);
    for (const auto& run : r.runs()) {
      r.outcomes(run.run_id, -1);
      r.exposure(run.run_id);
      r.curve(run.run_id);
    }
  }
  EXPECT_EQ(bytes_of(d.db), before);
}

TEST(ReportQueries, RefusesWhatIsNotARunStore) {
  ReportStoreDir d;
  const auto refused = [](const std::string& path, const std::string& phrase) {
    try {
      ReportReader r(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  refused((d.dir / "missing.sqlite").string(), "does not exist");
  refused(d.dir.string(), "is not a file");
  const std::string text = (d.dir / "notes.txt").string();
  std::ofstream(text) << "not a database, just text long enough to be read as a header ................\n";
  refused(text, "is not a Starling run store");
  // An SQLite file of another application (no Starling schema, user_version 0).
  const std::string other = (d.dir / "other.sqlite").string();
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE runs (x INTEGER)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  refused(other, "schema version " + std::to_string(RunStore::kSchemaVersion));
  // The right version number but a table missing.
  ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, ("PRAGMA user_version = " + std::to_string(RunStore::kSchemaVersion)).c_str(), nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  refused(other, "no table 'agent_episodes'");
}

}  // namespace
}  // namespace starling
