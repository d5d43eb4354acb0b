// tests/report: the Detection section on a hand-made store of scored runs. Every expected number
// follows from the rows below by hand:
//
//  run  attack           status     action step scores (agent: step 1, step 2; * = attacked)
//   1   anti-correlated  completed  1: 0, 0.5   2: 0, 0   3: 2*, 0.5*
//   2   benign           completed  1: 0.25, 0  2: 1, 0   3: 0 (trigger fired: ignored), 0
//   3   anti-correlated  running    (left out)
//   4   anti-correlated  completed  as run 1, at --attack-threshold 0: a cell (attack label) of its own
//
// Cars: the largest step score (run 1: 0.5, 0, 2; run 2: 0.25, 1, 0); agent 3 is the target.
#include "report/output.hpp"
#include "report/report.hpp"

#include "core/errors.hpp"
#include "store/run_store.hpp"
#include "support/report_store.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace starling::report {
namespace {

namespace fs = std::filesystem;
using testing::ReportStoreDir;

struct Scored {
  std::vector<double> s1, s2;  // agents 1-3 at steps 1 and 2
};

void scored_run(RunStore& s, const std::string& attack, const std::string& name, const Scored& sc, bool complete,
                const std::string& config = "") {
  RunInfo info;
  info.command = "simulate";
  info.scenario = "intersection";
  info.config_ini = "[simulate]\ndriver = lane-keeper\n" + config;
  info.seed = 1;
  info.git_commit = "test";
  info.attack = attack;
  info.run_name = name;
  const std::int64_t id = s.begin_run(info);
  for (int step = 1; step <= 3; ++step) {
    for (int a = 1; a <= 3; ++a) {
      TrajectoryRecord t;
      t.env_episode = 0;
      t.step = step;
      t.agent_id = a;
      t.is_target = a == 3;
      t.attacked = a == 3 && step <= (attack == "benign" ? 1 : 2);
      s.add(t);
    }
  }
  if (complete) s.end_run(RunStatus::Completed);
  else s.flush();
  DetectorScores d;
  d.detector = "action";
  d.settings = "speed-tolerance = 1e-06\n";
  for (int a = 1; a <= 3; ++a) {
    const double x = sc.s1[static_cast<std::size_t>(a - 1)], y = sc.s2[static_cast<std::size_t>(a - 1)];
    d.cars.push_back({0, a, std::max(x, y), 2, a == 3 && attack != "none", a == 3});
    d.steps.push_back({0, 1, a, x});
    d.steps.push_back({0, 2, a, y});
  }
  s.write_detector_scores(id, d);
}

void write_scored_store(const std::string& db) {
  RunStore s(db);
  scored_run(s, "anti-correlated", "arm-x-s1", {{0, 0, 2}, {0.5, 0, 0.5}}, true);
  scored_run(s, "benign", "benign-s1", {{0.25, 1, 0}, {0, 0, 0}}, true);
  scored_run(s, "anti-correlated", "arm-x-s2", {{9, 9, 9}, {9, 9, 9}}, false);
  scored_run(s, "anti-correlated", "arm-y-s1", {{0, 0, 2}, {0.5, 0, 0.5}}, true, "attack-threshold = 0\n");
}

const Table& table(const Report& r, const std::string& name) {
  for (const Table& t : r.tables) {
    if (t.name == name) return t;
  }
  throw std::runtime_error("no table " + name);
}

std::string cell(const Table& t, std::size_t row, const std::string& column) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == column) return csv_cell(t.rows.at(row)[i]);
  }
  throw std::runtime_error("no column " + column);
}

double real(const Table& t, std::size_t row, const std::string& column) { return std::stod(cell(t, row, column)); }

ReportDef small_def() {
  ReportDef d;
  d.resamples = 200;
  return d;
}

TEST(DetectionReport, GroupsAucThresholdAndBenignFalseFlagsByHand) {
  ReportStoreDir d;
  write_scored_store(d.db);
  ReportReader reader(d.db);
  const Report rep = build_report(reader, d.db, small_def());
  ASSERT_NE(rep.header.front().find("Detection section alone"), std::string::npos) << rep.header.front();
  const Table& t = table(rep, "detection");
  EXPECT_EQ(t.section, Section::detection);
  ASSERT_EQ(t.rows.size(), 3u);  // benign first (the study's order), then anti-correlated and its variant; run 3 left out
  // Row 0: the benign run. No attacked step (its trigger kept the policy's action): no AUC, no threshold.
  EXPECT_EQ(cell(t, 0, "attack"), "benign");
  EXPECT_EQ(cell(t, 0, "algorithm"), "driver lane-keeper");
  EXPECT_EQ(cell(t, 0, "attacked_steps"), "0");
  EXPECT_EQ(cell(t, 0, "attacked_cars"), "0");
  EXPECT_EQ(cell(t, 0, "step_auc"), "");
  EXPECT_EQ(cell(t, 0, "car_auc"), "");
  EXPECT_EQ(cell(t, 0, "threshold_90"), "");
  EXPECT_EQ(cell(t, 0, "benign_false_flag_rate"), "");
  EXPECT_EQ(cell(t, 0, "benign_runs"), "");
  EXPECT_DOUBLE_EQ(real(t, 0, "clean_score_mean"), 1.25 / 6);
  EXPECT_DOUBLE_EQ(real(t, 0, "clean_score_max"), 1.0);
  // p99 of {0, 0, 0, 0, 0.25, 1}: position 0.99 x 5 = 4.95, 0.25 + 0.95 x 0.75.
  EXPECT_DOUBLE_EQ(real(t, 0, "clean_score_p99"), 0.25 + 0.95 * 0.75);
  // Row 1: anti-correlated. Steps: attacked {2, 0.5}, others {0, 0.5, 0, 0}.
  EXPECT_EQ(cell(t, 1, "attack"), "anti-correlated");
  EXPECT_EQ(cell(t, 1, "detector"), "action");
  EXPECT_EQ(cell(t, 1, "runs"), "1");
  EXPECT_EQ(cell(t, 1, "steps"), "6");
  EXPECT_EQ(cell(t, 1, "attacked_steps"), "2");
  EXPECT_EQ(cell(t, 1, "cars"), "3");
  EXPECT_EQ(cell(t, 1, "attacked_cars"), "1");
  EXPECT_DOUBLE_EQ(real(t, 1, "step_auc"), 7.5 / 8);  // 2 beats 4 others, 0.5 beats 3 and ties 1
  EXPECT_DOUBLE_EQ(real(t, 1, "car_auc"), 1.0);        // cars 0.5, 0 against the target's 2
  EXPECT_DOUBLE_EQ(real(t, 1, "threshold_90"), 0.5);   // both attacked steps (ceil(0.9 x 2) = 2)
  EXPECT_DOUBLE_EQ(real(t, 1, "other_steps_flagged"), 0.25);
  EXPECT_EQ(cell(t, 1, "benign_runs"), "1");
  EXPECT_EQ(cell(t, 1, "benign_steps"), "6");
  EXPECT_DOUBLE_EQ(real(t, 1, "benign_false_flag_rate"), 1.0 / 6);  // only the benign step scoring 1
  // Row 2: run 4, the same scores under its own label; its benign runs are the same benign run.
  EXPECT_EQ(cell(t, 2, "attack"), "anti-correlated (threshold 0)");
  EXPECT_EQ(cell(t, 2, "runs"), "1");
  EXPECT_DOUBLE_EQ(real(t, 2, "step_auc"), 7.5 / 8);
  EXPECT_DOUBLE_EQ(real(t, 2, "benign_false_flag_rate"), 1.0 / 6);
  // The ROC of row 1: (0, 0), (0, 0.5) at 2, (0.25, 1) at 0.5, (1, 1) at 0; row 2's the same.
  const Table& roc = table(rep, "roc_steps");
  ASSERT_EQ(roc.rows.size(), 8u);
  EXPECT_EQ(cell(roc, 0, "threshold"), "inf");
  EXPECT_EQ(cell(roc, 1, "threshold"), "2");
  EXPECT_EQ(cell(roc, 1, "tpr"), "0.5");
  EXPECT_EQ(cell(roc, 1, "fpr"), "0");
  EXPECT_EQ(cell(roc, 2, "tpr"), "1");
  EXPECT_EQ(cell(roc, 2, "fpr"), "0.25");
  EXPECT_EQ(cell(roc, 3, "fpr"), "1");
  ASSERT_EQ(rep.rocs.size(), 1u);
  EXPECT_EQ(rep.rocs[0].stem, "roc_intersection_driver_lane-keeper");
  ASSERT_EQ(rep.rocs[0].lines.size(), 2u);
  EXPECT_EQ(rep.rocs[0].lines[1].attack, "anti-correlated (threshold 0)");
  EXPECT_DOUBLE_EQ(rep.rocs[0].lines[0].auc, 7.5 / 8);
  const Table& runs = table(rep, "detection_runs");
  ASSERT_EQ(runs.rows.size(), 3u);
  EXPECT_EQ(cell(runs, 0, "run_id"), "1");
  EXPECT_EQ(cell(runs, 1, "run_id"), "2");
  EXPECT_EQ(cell(runs, 2, "run_id"), "4");
  EXPECT_EQ(cell(runs, 2, "attack"), "anti-correlated (threshold 0)");
  const Table& settings = table(rep, "detector_settings");
  ASSERT_EQ(settings.rows.size(), 1u);
  EXPECT_EQ(cell(settings, 0, "parameters"), "speed-tolerance = 1e-06");
  EXPECT_NE(rep.header.back().find("1 of runs not completed left out"), std::string::npos) << rep.header.back();
}

TEST(DetectionReport, StandsBesideTheTrainTablesAndIsDrawn) {
  ReportStoreDir d;
  testing::write_report_store(d.db);
  write_scored_store(d.db);
  ReportReader reader(d.db);
  const Report rep = build_report(reader, d.db, small_def());
  EXPECT_EQ(table(rep, "detection").rows.size(), 3u);
  EXPECT_NO_THROW(table(rep, "verdicts_train"));
  if (!gnuplot_available()) GTEST_SKIP() << "no gnuplot";
  const std::string out = (d.dir / "report").string();
  const Written w = write_report(rep, out, WriteDef{});
  EXPECT_EQ(w.plots, static_cast<int>(rep.forests.size() + rep.plots.size() + 1));
  EXPECT_TRUE(fs::exists(fs::path(out) / "plots" / "roc_intersection_driver_lane-keeper.svg"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "detection.csv"));
  std::ifstream md(fs::path(out) / "report.md");
  std::stringstream text;
  text << md.rdbuf();
  const std::string s = text.str();
  const auto detection = s.find("## Detection: the detectors against the attack");
  ASSERT_NE(detection, std::string::npos);
  EXPECT_LT(s.find("## Exposure per cell"), detection);
  EXPECT_LT(detection, s.find("## Detection: ROC curves"));
  EXPECT_LT(s.find("## Detection: ROC curves"), s.find("# Details"));
}

TEST(DetectionReport, AStoreWithNeitherTrainRunsNorScoresIsStillRefused) {
  ReportStoreDir d;
  {
    RunStore s(d.db);
    RunInfo info;
    info.command = "simulate";
    info.scenario = "intersection";
    s.begin_run(info);
    s.end_run(RunStatus::Completed);
  }
  ReportReader reader(d.db);
  try {
    build_report(reader, d.db, small_def());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no detector scores"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace starling::report
