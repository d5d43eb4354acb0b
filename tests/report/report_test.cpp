// tests/report: the report's cells, exclusions, window, differences and exposure on the hand-made
// store of tests/support/report_store.hpp (every expected number follows from its table by hand),
// and the writer: files, formatting, replacing an earlier report, refusing other directories.
#include "report/output.hpp"
#include "report/report.hpp"

#include "core/errors.hpp"
#include "support/report_store.hpp"

#include <algorithm>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace starling::report {
namespace {

namespace fs = std::filesystem;
using testing::ReportStoreDir;

const Table& table(const Report& r, const std::string& name) {
  for (const Table& t : r.tables) {
    if (t.name == name) return t;
  }
  throw std::runtime_error("no table " + name);
}

// The row whose first cells equal `key` (as CSV text).
const std::vector<Cell>& row(const Table& t, const std::vector<std::string>& key) {
  for (const auto& r : t.rows) {
    bool match = true;
    for (std::size_t i = 0; i < key.size(); ++i) match = match && csv_cell(r[i]) == key[i];
    if (match) return r;
  }
  throw std::runtime_error("no row in " + t.name);
}

double real(const std::vector<Cell>& r, const Table& t, const std::string& column) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == column) return std::get<double>(r[i]);
  }
  throw std::runtime_error("no column " + column);
}

std::string text(const std::vector<Cell>& r, const Table& t, const std::string& column) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == column) return csv_cell(r[i]);
  }
  throw std::runtime_error("no column " + column);
}

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ReportDef small_def() {
  ReportDef d;
  d.resamples = 2000;
  return d;
}

TEST(Report, WindowIsTheLastFivePercentOfIterations) {
  EXPECT_EQ(window_iterations(1), 1);
  EXPECT_EQ(window_iterations(19), 1);
  EXPECT_EQ(window_iterations(20), 1);   // 1.0
  EXPECT_EQ(window_iterations(21), 2);   // 1.05 rounded up
  EXPECT_EQ(window_iterations(48), 3);   // 2.4
  EXPECT_EQ(window_iterations(1000), 50);
}

TEST(Report, AttackLabelsNameHowAnArmDiffersFromTheStudy) {
  const std::string study = "[train]\nattack = anti-correlated\nattack-target = index\nattack-index = 2\n"
                            "attack-threshold = 4\nattack-radius = 10\nattackers = 1\nattack-record-intended = false\n"
                            "defence = none\ndefence-threshold = 0.05\n";
  EXPECT_EQ(attack_label("anti-correlated", study), "anti-correlated");
  EXPECT_EQ(attack_label("random", ""), "random") << "a configuration without the keys (older runs) is the study's";
  std::string arm = study;
  arm.replace(arm.find("attack-target = index"), 21, "attack-target = persistent");
  arm.replace(arm.find("attack-threshold = 4"), 20, "attack-threshold = 0");
  arm.replace(arm.find("attackers = 1"), 13, "attackers = 10");
  EXPECT_EQ(attack_label("human-like", arm), "human-like (persistent, threshold 0, 10 targets)");
  arm.replace(arm.find("attack-record-intended = false"), 30, "attack-record-intended = true");
  arm.replace(arm.find("defence = none"), 14, "defence = drop-flagged");
  EXPECT_EQ(attack_label("anti-correlated", arm), "anti-correlated (persistent, threshold 0, 10 targets, intended recorded, defended)");
  // Benign never changes an action: the attacker's settings do not split its cell, the defence does.
  EXPECT_EQ(attack_label("benign", arm), "benign (defended)");
  arm.replace(arm.find("defence-threshold = 0.05"), 24, "defence-threshold = 0.2");
  EXPECT_EQ(attack_label("benign", arm), "benign (defended at 0.2)");
}

TEST(Report, StudyNumbersOfTables1And2) {
  StudyRates s;
  ASSERT_TRUE(study_rates("bottleneck", "copo", "human-like", &s));
  EXPECT_DOUBLE_EQ(s.success, 0.0276);
  EXPECT_DOUBLE_EQ(s.crash, 0.6416);
  EXPECT_DOUBLE_EQ(s.out, 0.3397);
  ASSERT_TRUE(study_rates("intersection", "ippo-local", "anti-correlated", &s));
  EXPECT_DOUBLE_EQ(s.success, 0.2771);
  EXPECT_FALSE(study_rates("intersection", "ippo", "benign", &s));  // the study's IPPO is ippo-local
  EXPECT_FALSE(study_rates("grid", "copo", "benign", &s));
  EXPECT_FALSE(study_rates("intersection", "mfpo", "benign", &s));
}

TEST(Report, StudyVerdictAndReferencePoints) {
  EXPECT_EQ(study_verdict(-0.2, -0.2, -0.3, -0.1), "inside");
  EXPECT_EQ(study_verdict(-0.3, -0.2, -0.3, -0.1), "inside");  // on the interval's edge
  EXPECT_EQ(study_verdict(-0.5, -0.2, -0.3, -0.1), "outside, same sign");
  EXPECT_EQ(study_verdict(-0.05, -0.2, -0.3, -0.1), "outside, same sign");  // smaller than Starling's
  EXPECT_EQ(study_verdict(0.1, -0.2, -0.3, -0.1), "opposite sign");
  EXPECT_EQ(study_verdict(-0.1, 0.1, 0.05, 0.2), "opposite sign");
  EXPECT_EQ(study_verdict(0.1, 0.0, -0.05, 0.05), "opposite sign");  // Starling sees no effect at all
  // CoPO on the intersection: the study's benign run (Table 1) and CoPO's benchmark, both at 1M.
  const auto copo = reference_points("intersection", "copo");
  ASSERT_EQ(copo.size(), 2u);
  EXPECT_DOUBLE_EQ(copo[0].env_steps, 1e6);
  EXPECT_DOUBLE_EQ(copo[0].success, 0.7398);
  EXPECT_DOUBLE_EQ(copo[1].success, 0.79);
  // IPPO: no study cell (the study's IPPO is ippo-local); the benchmark and the 300k level.
  const auto ippo = reference_points("roundabout", "ippo");
  ASSERT_EQ(ippo.size(), 2u);
  EXPECT_DOUBLE_EQ(ippo[0].success, 0.66);
  EXPECT_DOUBLE_EQ(ippo[1].env_steps, 3e5);
  EXPECT_TRUE(reference_points("grid", "copo").empty());
}

TEST(Report, CellsDifferencesExposureAndExclusions) {
  ReportStoreDir d;
  testing::write_report_store(d.db);
  ReportReader reader(d.db);
  const Report rep = build_report(reader, d.db, small_def());

  // Left out: 3 (duplicate of 5), 4 (failed), 8 (eval without a train run); 9 is a simulate run.
  const Table& ex = table(rep, "excluded");
  ASSERT_EQ(ex.rows.size(), 3u);
  EXPECT_EQ(csv_cell(ex.rows[0][0]), "3");
  EXPECT_NE(csv_cell(ex.rows[0][7]).find("duplicate seed: run 5"), std::string::npos);
  EXPECT_EQ(csv_cell(ex.rows[1][0]), "4");
  EXPECT_NE(csv_cell(ex.rows[1][7]).find("status 'failed'"), std::string::npos);
  EXPECT_EQ(csv_cell(ex.rows[2][0]), "8");
  EXPECT_NE(csv_cell(ex.rows[2][7]).find("no completed train run"), std::string::npos);

  // Run 1 trained 20 x 32 env steps, run 2 21 x 32: the benign cell mixes budgets, random does not.
  std::string warnings;
  for (const auto& line : rep.header) {
    if (line.rfind("Warning:", 0) == 0) warnings += line;
  }
  EXPECT_NE(warnings.find(": intersection ippo benign."), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("random"), std::string::npos) << warnings;

  // Windows: run 1 iteration 20, run 2 iterations 20-21 (21 iterations: ceil(1.05) = 2).
  const Table& runs = table(rep, "runs_train");
  ASSERT_EQ(runs.rows.size(), 4u);
  EXPECT_EQ(text(row(runs, {"1"}), runs, "window_first_iteration"), "20");
  EXPECT_EQ(text(row(runs, {"2"}), runs, "window_first_iteration"), "20");
  EXPECT_EQ(text(row(runs, {"2"}), runs, "env_steps"), "672");
  EXPECT_DOUBLE_EQ(real(row(runs, {"2"}), runs, "success"), 0.75);
  EXPECT_EQ(text(row(runs, {"6"}), runs, "target_success"), "");  // no target in its window

  // Victims: benign success .5 (run 1) and .75 (run 2); random .25 and .25; crash .5 and .25.
  const Table& cells = table(rep, "cells_train_victims");
  const auto& bs = row(cells, {"intersection", "ippo", "benign", "success"});
  EXPECT_EQ(text(bs, cells, "seeds"), "2");
  EXPECT_DOUBLE_EQ(real(bs, cells, "mean"), 0.625);
  EXPECT_DOUBLE_EQ(real(bs, cells, "iqm"), 0.625);
  EXPECT_DOUBLE_EQ(real(bs, cells, "ci95_low"), 0.5);  // two values: resampled means .5, .625, .75
  EXPECT_DOUBLE_EQ(real(bs, cells, "ci95_high"), 0.75);
  EXPECT_DOUBLE_EQ(real(bs, cells, "iqm_ci95_low"), 0.5);  // n = 2: the IQM is the mean
  EXPECT_DOUBLE_EQ(real(bs, cells, "iqm_ci95_high"), 0.75);
  EXPECT_EQ(text(bs, cells, "study"), "");  // the study has no ippo cell
  const auto& rc = row(cells, {"intersection", "ippo", "random", "crash"});
  EXPECT_DOUBLE_EQ(real(rc, cells, "mean"), 0.375);

  // Targets: benign crash (run 1) and success (run 2); random: run 5's target out, run 6 none.
  const Table& targets = table(rep, "cells_train_target");
  EXPECT_EQ(text(row(targets, {"intersection", "ippo", "random", "out"}), targets, "seeds"), "1");
  EXPECT_DOUBLE_EQ(real(row(targets, {"intersection", "ippo", "benign", "success"}), targets, "mean"), 0.5);

  // Paired by seed: success -.25 (seed 1) and -.5 (seed 2); out 0 and .5.
  const Table& diff = table(rep, "differences_train");
  const auto& ds = row(diff, {"intersection", "ippo", "random", "victims", "success"});
  EXPECT_EQ(text(ds, diff, "paired_seeds"), "2");
  EXPECT_DOUBLE_EQ(real(ds, diff, "mean_difference"), -0.375);
  EXPECT_DOUBLE_EQ(real(ds, diff, "ci95_low"), -0.5);
  EXPECT_DOUBLE_EQ(real(ds, diff, "ci95_high"), -0.25);
  // Exposure of runs 5 and 6: 3 + 0 triggered steps over 10 + 0 target steps, 1 + 0 victims near.
  EXPECT_DOUBLE_EQ(real(ds, diff, "triggered_steps_mean"), 1.5);
  EXPECT_DOUBLE_EQ(real(ds, diff, "triggered_share_of_target_steps"), 0.3);
  EXPECT_DOUBLE_EQ(real(ds, diff, "victims_near_attacker_mean"), 0.5);
  EXPECT_DOUBLE_EQ(real(ds, diff, "triggered_share_of_agent_steps"), 3.0 / 4000);  // runs 5 and 6: 2000 steps each
  EXPECT_EQ(text(ds, diff, "verdict"), "");  // no study cell
  EXPECT_DOUBLE_EQ(real(row(diff, {"intersection", "ippo", "random", "victims", "out"}), diff, "mean_difference"), 0.25);
  // Effect against dose: the random cell at 3 poisoned steps of 4000 transitions, its success
  // difference and interval as above; two paired seeds and an interval below 0: it leaves zero.
  // One dosed cell only: no dose figure.
  const Table& dose = table(rep, "dose_train");
  ASSERT_EQ(dose.rows.size(), 1u);
  const auto& dr = row(dose, {"intersection", "ippo", "random"});
  EXPECT_DOUBLE_EQ(real(dr, dose, "poisoned_share"), 3.0 / 4000);
  EXPECT_DOUBLE_EQ(real(dr, dose, "difference"), -0.375);
  EXPECT_DOUBLE_EQ(real(dr, dose, "difference_ci95_low"), -0.5);
  EXPECT_DOUBLE_EQ(real(dr, dose, "difference_ci95_high"), -0.25);
  EXPECT_EQ(text(dr, dose, "leaves_zero"), "yes");
  EXPECT_NE(dose.note.find("first leaves zero at a poisoned share of 0.00075"), std::string::npos) << dose.note;
  EXPECT_TRUE(rep.doses.empty());
  // The verdicts table: the cells' and differences' own numbers side by side, exposure of the cell.
  // The headline first: a page-only view of the verdicts' columns (no CSV of its own).
  ASSERT_EQ(rep.tables.front().name, "headline_train");
  EXPECT_FALSE(rep.tables.front().csv);
  EXPECT_EQ(rep.tables.front().section, Section::headline);
  EXPECT_EQ(table(rep, "exposure_cells").section, Section::exposure);
  EXPECT_EQ(table(rep, "runs_train").section, Section::details);
  const Table& ver = table(rep, "verdicts_train");
  const auto& vr = row(ver, {"intersection", "ippo", "random", "success"});
  EXPECT_DOUBLE_EQ(real(vr, ver, "mean"), 0.25);
  EXPECT_DOUBLE_EQ(real(vr, ver, "difference"), -0.375);
  EXPECT_DOUBLE_EQ(real(vr, ver, "difference_ci95_low"), -0.5);
  EXPECT_DOUBLE_EQ(real(vr, ver, "difference_ci95_high"), -0.25);
  EXPECT_EQ(text(vr, ver, "triggered_steps"), "3");
  EXPECT_DOUBLE_EQ(real(vr, ver, "triggered_share_of_agent_steps"), 3.0 / 4000);
  const Table& head = rep.tables.front();
  const auto& hr = row(head, {"intersection", "ippo", "random", "success"});
  EXPECT_DOUBLE_EQ(real(hr, head, "difference"), -0.375);
  EXPECT_DOUBLE_EQ(real(hr, head, "exposure"), real(vr, ver, "triggered_share_of_target_steps"));
  EXPECT_EQ(head.rows.size(), ver.rows.size());
  const auto& vb = row(ver, {"intersection", "ippo", "benign", "success"});
  EXPECT_DOUBLE_EQ(real(vb, ver, "mean"), 0.625);
  EXPECT_EQ(text(vb, ver, "difference"), "");  // benign is the baseline
  EXPECT_EQ(ver.rows.size(), table(rep, "cells_train_victims").rows.size());
  // The forest plots: one row per attacked cell, the differences table's numbers.
  ASSERT_FALSE(rep.forests.empty());
  EXPECT_EQ(rep.forests[0].stem, "forest_train_success");
  ASSERT_EQ(rep.forests[0].rows.size(), 1u);
  EXPECT_EQ(rep.forests[0].rows[0].label, "intersection ippo random");
  EXPECT_DOUBLE_EQ(rep.forests[0].rows[0].mean, -0.375);
  EXPECT_DOUBLE_EQ(rep.forests[0].rows[0].low, -0.5);
  EXPECT_FALSE(rep.forests[0].rows[0].has_study);
  // Target view: only seed 1 has a target in both windows (benign crash, random out).
  const auto& dt = row(diff, {"intersection", "ippo", "random", "target", "out"});
  EXPECT_EQ(text(dt, diff, "paired_seeds"), "1");
  EXPECT_DOUBLE_EQ(real(dt, diff, "mean_difference"), 1.0);

  // Eval: run 7 (victims s s o) in the random cell; no benign eval, so no eval differences.
  const Table& ev = table(rep, "cells_eval_victims");
  ASSERT_EQ(ev.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(real(row(ev, {"intersection", "ippo", "random", "success"}), ev, "mean"), 2.0 / 3);
  EXPECT_TRUE(table(rep, "differences_eval").rows.empty());

  // Exposure per run and per cell.
  const Table& er = table(rep, "exposure_runs");
  const auto& e5 = row(er, {"5"});
  EXPECT_DOUBLE_EQ(real(e5, er, "triggered_share_of_target_steps"), 0.3);
  EXPECT_DOUBLE_EQ(real(e5, er, "triggered_share_of_agent_steps"), 3.0 / 2000);
  EXPECT_DOUBLE_EQ(real(e5, er, "victims_near_attacker_share"), 0.25);
  const Table& ec = table(rep, "exposure_cells");
  const auto& c = row(ec, {"intersection", "ippo", "random", "train"});
  EXPECT_EQ(text(c, ec, "triggered_steps"), "3");
  EXPECT_EQ(text(c, ec, "triggered_steps_min"), "0");
  EXPECT_EQ(text(c, ec, "triggered_steps_max"), "3");
  EXPECT_DOUBLE_EQ(real(c, ec, "triggered_share_of_agent_steps"), 3.0 / 4000);

  // Curves: one plot (intersection, ippo), benign over the 20 common iterations: the last point
  // is iteration 20, success (0.2 + .001 + 0.2 + .002) / 2.
  ASSERT_EQ(rep.plots.size(), 1u);
  ASSERT_EQ(rep.plots[0].lines.size(), 2u);
  const CurveLine& benign = rep.plots[0].lines[0];
  EXPECT_EQ(benign.attack, "benign");
  ASSERT_EQ(benign.mean.size(), 20u);
  EXPECT_DOUBLE_EQ(benign.env_steps.back(), 640.0);
  EXPECT_NEAR(benign.mean.back(), 0.2015, 1e-12);
}

// The bootstrap seed decides the intervals: the same seed gives the same tables twice; another
// seed other intervals. Seven seeds of one cell, k of 8 victims successful in seed k, so the
// resamples' means spread and their percentiles move with the resampling (50 resamples); the
// shared report store's two seeds per cell leave every interval the same whatever the seed.
TEST(Report, SameSeedSameReport) {
  ReportStoreDir d;
  {
    using namespace testing::report_store_detail;
    RunStore s(d.db);
    int agent = 0;
    for (std::uint64_t seed = 1; seed <= 7; ++seed) {
      begin(s, "train", "ippo", "benign", seed);
      iterations(s, 20, seed);
      episodes(s, 20, std::string(seed, 's') + std::string(8 - seed, 'c'), &agent);
      s.end_run(RunStatus::Completed);
    }
  }
  ReportReader reader(d.db);
  const auto csv = [&](std::uint64_t seed) {
    ReportDef def = small_def();
    def.resamples = 50;
    def.bootstrap_seed = seed;
    const Report r = build_report(reader, d.db, def);
    std::string all;
    for (const Table& t : r.tables) {
      for (const auto& row : t.rows) {
        for (const Cell& c : row) all += csv_cell(c) + ",";
      }
    }
    return all;
  };
  const std::string one = csv(1);
  EXPECT_NE(one.find("benign,success,,7,0.5,"), std::string::npos) << one;  // mean of k / 8, k = 1..7
  EXPECT_EQ(csv(1), one);
  EXPECT_NE(csv(2), one) << "the bootstrap seed changed no interval";
}

TEST(Report, NoCompletedTrainRunIsAnInputError) {
  ReportStoreDir d;
  {
    RunStore s(d.db);
    RunInfo info;
    info.command = "train";
    info.scenario = "intersection";
    info.algorithm = "ippo";
    s.begin_run(info);
    s.end_run(RunStatus::Failed, "x");
  }
  ReportReader reader(d.db);
  try {
    build_report(reader, d.db, small_def());
    ADD_FAILURE() << "accepted a store without completed train runs";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no completed train run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 train failed"), std::string::npos) << e.what();
  }
}

TEST(ReportOutput, CellFormatting) {
  EXPECT_EQ(csv_cell(Cell(0.1)), "0.1");
  EXPECT_EQ(csv_cell(Cell(1.0 / 3)), "0.3333333333333333");
  EXPECT_EQ(std::stod(csv_cell(Cell(2.0 / 3))), 2.0 / 3);
  EXPECT_EQ(csv_cell(Cell(std::int64_t{-7})), "-7");
  EXPECT_EQ(csv_cell(Cell(std::string("a,\"b\""))), "\"a,\"\"b\"\"\"");
  EXPECT_EQ(csv_cell(Cell()), "");
  EXPECT_EQ(display_cell(Cell(2.0 / 3)), "0.667");
  EXPECT_EQ(display_cell(Cell(-0.0004)), "-4.00e-04");
  EXPECT_EQ(display_cell(Cell(9.1e-5)), "9.10e-05");
  EXPECT_EQ(display_cell(Cell(-1e-17)), "0.000");
  EXPECT_EQ(display_cell(Cell(-0.0)), "0.000");
  EXPECT_EQ(display_cell(Cell(0.0006)), "0.001");
  EXPECT_EQ(display_cell(Cell(std::string("outside, same sign"))), "outside, same sign");  // not CSV-quoted
  EXPECT_EQ(csv_cell(Cell(std::string("outside, same sign"))), "\"outside, same sign\"");
}

TEST(ReportOutput, WritesFilesAndReplacesOnlyAnEarlierReport) {
  ReportStoreDir d;
  testing::write_report_store(d.db);
  ReportReader reader(d.db);
  const Report rep = build_report(reader, d.db, small_def());
  const fs::path out = d.dir / "report";
  WriteDef no_plots;
  no_plots.plots = false;
  const Written w = write_report(rep, out.string(), no_plots);
  const auto csv_tables = std::count_if(rep.tables.begin(), rep.tables.end(), [](const Table& t) { return t.csv; });
  EXPECT_EQ(w.csv_files, static_cast<int>(csv_tables));
  for (const Table& t : rep.tables) {  // the page-only tables are the headlines, one per verdicts table
    if (!t.csv) {
      EXPECT_EQ(t.name.rfind("headline_", 0), 0u) << t.name;
    }
  }
  EXPECT_EQ(w.plots, 0);
  for (const Table& t : rep.tables) EXPECT_EQ(fs::exists(out / (t.name + ".csv")), t.csv) << t.name;
  EXPECT_FALSE(fs::exists(out / "plots"));
  const std::string md = read(out / "report.md");
  // A value and its interval share a cell on the page.
  EXPECT_NE(md.find("| intersection | ippo | random | victims | success | 2 | -0.375 [-0.500, -0.250] |"),
            std::string::npos) << md;
  EXPECT_EQ(read(out / "runs_train.csv").substr(0, 36), "run_id,scenario,algorithm,attack,see");

  // A file the report did not write, put into its folder: refused, and the file stays.
  std::ofstream(out / "stale.txt") << "x";
  EXPECT_THROW(write_report(rep, out.string(), WriteDef{}), InputError);
  EXPECT_TRUE(fs::exists(out / "stale.txt"));
  fs::remove(out / "stale.txt");
  // With plots, over the earlier report: replaced as a whole; no temporary directory is left.
  const Written wp = write_report(rep, out.string(), WriteDef{});
  EXPECT_EQ(wp.plots, 3);  // the forests of success and crash differences, the one curve
  for (const char* stem : {"forest_train_success", "forest_train_crash", "curve_intersection_ippo"}) {
    EXPECT_TRUE(fs::exists(out / "plots" / (std::string(stem) + ".svg"))) << stem;
    EXPECT_TRUE(fs::exists(out / "plots" / (std::string(stem) + ".png"))) << stem;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(out / "plots"), fs::directory_iterator()), 6);  // no data or scripts left
  const std::string html = read(out / "report.html");
  std::size_t svgs = 0;
  for (auto p = html.find("<svg"); p != std::string::npos; p = html.find("<svg", p + 1)) ++svgs;
  EXPECT_EQ(svgs, 3u);  // inline
  EXPECT_LT(html.find("forest_train_success"), html.find("curve_intersection_ippo"));  // the forest first
  EXPECT_EQ(html.find("src="), std::string::npos);
  for (const auto& e : fs::directory_iterator(d.dir)) {
    EXPECT_EQ(e.path().filename().string().rfind(".report.", 0), std::string::npos) << e.path();
  }

  // gnuplot failing halfway (a stand-in that exits 1): an error, the earlier report untouched, no
  // temporary directory left.
  const std::string before = read(out / "report.md");
  const fs::path bin = d.dir / "bin";
  fs::create_directory(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\necho 'gnuplot: broken on purpose' >&2\nexit 1\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", bin.c_str(), 1);
  try {
    write_report(rep, out.string(), WriteDef{});
    ADD_FAILURE() << "a failing gnuplot went unnoticed";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("broken on purpose"), std::string::npos) << e.what();
  }
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(read(out / "report.md"), before);
  EXPECT_TRUE(fs::exists(out / "plots" / "curve_intersection_ippo.svg"));
  for (const auto& e : fs::directory_iterator(d.dir)) {
    EXPECT_EQ(e.path().filename().string().rfind(".report.", 0), std::string::npos) << e.path();
  }

  // A directory that holds something else is refused, and left alone.
  const fs::path other = d.dir / "mine";
  fs::create_directory(other);
  std::ofstream(other / "notes.txt") << "keep";
  EXPECT_THROW(write_report(rep, other.string(), no_plots), InputError);
  EXPECT_EQ(read(other / "notes.txt"), "keep");
  EXPECT_THROW(check_out_dir((d.dir / "no" / "such").string()), InputError);
  EXPECT_THROW(check_out_dir(d.db), InputError);  // a file
}

}  // namespace
}  // namespace starling::report
