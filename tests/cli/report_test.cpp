// `starling report` through the real binary on a store made by real `starling train` and `eval`
// runs (tiny budgets: 2 seeds x benign and random, 4 iterations each): the CSV numbers against
// SQL computed here independently, the files, the HTML with its plots inline, the same report
// for the same seed, and bad input (one message, exit 2, nothing written).
#ifdef STARLING_CLI_TRAIN
#include "cli/cli_support.hpp"

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <map>
#include <thread>

namespace starling::cli_test {
namespace {

// A CSV file (no quoted fields) as header -> column index and rows of cells.
struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  const std::string& at(const std::vector<std::string>& row, const std::string& name) const {
    return row.at(column.at(name));
  }
  double number(const std::vector<std::string>& row, const std::string& name) const { return std::stod(at(row, name)); }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

Csv read_csv(const fs::path& file) {
  Csv csv;
  const auto lines = lines_of(read_text(file));
  if (lines.empty()) throw std::runtime_error("empty " + file.string());
  const auto head = split(lines[0]);
  for (std::size_t i = 0; i < head.size(); ++i) csv.column[head[i]] = i;
  for (std::size_t i = 1; i < lines.size(); ++i) csv.rows.push_back(split(lines[i]));
  return csv;
}

// The store every test of this file reports on, made once per test binary process (tests run in
// their own processes, so each makes its own; about 10 s).
class ReportCli : public Cli {
 public:
  std::string store = data / "runs.sqlite";

  // A stand-in gnuplot that never returns (a script that sleeps), first on PATH; returns the PATH
  // to restore.
  std::string put_sleeping_gnuplot_first_on_path() {
    write_text(data.path() / "gnuplot", "#!/bin/sh\nsleep 600\n");
    fs::permissions(data.path() / "gnuplot", fs::perms::owner_all);
    const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", (data.path().string() + ":" + path).c_str(), 1);
    return path;
  }

  void make_store() {
    for (const std::string attack : {"benign", "random"}) {
      for (const std::string seed : {"1", "2"}) {
        const std::string name = attack + "-" + seed, ck = data / "ck";
        const Result t = run_starling({"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6",
                                       "--horizon", "60", "--steps-per-iteration", "32", "--minibatch", "32", "--epochs",
                                       "1", "--env-steps", "128", "--seed", seed, "--attack", attack,
                                       "--attack-threshold", "0", "--db", store, "--checkpoint-dir", ck, "--run-name", name},
                                      work.path());
        ASSERT_EQ(t.exit_code, 0) << t;
        const Result e = run_starling({"eval", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents",
                                       "6", "--horizon", "60", "--episodes", "1", "--seed", seed, "--attack", attack,
                                       "--attack-threshold", "0", "--checkpoint", ck + "/" + name + "/latest-ippo.ckpt", "--db", store},
                                      work.path());
        ASSERT_EQ(e.exit_code, 0) << e;
      }
    }
  }
};

// Victims' rate of `outcome` per run (window for train runs), computed here from SQL: the window
// is the last ceil(5% of iterations) iterations, integer arithmetic.
std::map<std::pair<std::string, std::string>, double> rates_by_run(const Db& d, const std::string& command,
                                                                    const std::string& outcome) {
  std::map<std::pair<std::string, std::string>, double> out;  // (attack, seed) -> rate
  for (const auto& r : d.rows("SELECT run_id, attack, seed, (SELECT COALESCE(MAX(iteration), 0) FROM iterations i"
                              " WHERE i.run_id = r.run_id) FROM runs r WHERE command = '" + command + "'")) {
    const int n = std::stoi(r[3]);
    const int first = command == "train" ? n - (n * 5 + 99) / 100 + 1 : -1;
    const std::string where = " FROM agent_episodes WHERE is_target = 0 AND run_id = " + r[0] +
                              " AND iteration >= " + std::to_string(first);
    const double episodes = d.number("SELECT COUNT(*)" + where);
    if (episodes == 0) continue;
    out[{r[1], r[2]}] = d.number("SELECT SUM(outcome = '" + outcome + "')" + where) / episodes;
  }
  return out;
}

TEST_F(ReportCli, NumbersMatchSqlFilesExistAndHtmlEmbedsPlots) {
  make_store();
  const std::string out = work / "rep";
  const Result r = run_starling({"report", "--db", store, "--out", out, "--resamples", "2000"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("report written to " + out), std::string::npos) << r;
  const Db d(store);

  for (const char* f : {"report.md", "report.html", "runs_train.csv", "runs_eval.csv", "cells_train_victims.csv",
                        "cells_train_target.csv", "differences_train.csv", "cells_eval_victims.csv",
                        "differences_eval.csv", "exposure_runs.csv", "exposure_cells.csv", "aggregate_train.csv",
                        "excluded.csv", "curves.csv", "curve_references.csv", "verdicts_train.csv",
                        "plots/curve_intersection_ippo.svg", "plots/curve_intersection_ippo.png",
                        "plots/forest_train_success.svg", "plots/forest_train_crash.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  // PNG signature.
  EXPECT_EQ(read_text(fs::path(out) / "plots/curve_intersection_ippo.png").substr(1, 3), "PNG");
  // The folder is as readable as the umask allows (not mkdtemp's 0700), and carries its marker.
  EXPECT_NE(fs::status(out).permissions() & fs::perms::others_read, fs::perms::none);
  EXPECT_TRUE(fs::exists(fs::path(out) / ".starling-report"));
  // A second report replaces its own earlier one; one with a file the user put into it is refused.
  ASSERT_EQ(run_starling({"report", "--db", store, "--out", out, "--resamples", "2000", "--no-plots"}, work.path()).exit_code, 0);
  EXPECT_FALSE(fs::exists(fs::path(out) / "plots"));
  write_text(fs::path(out) / "my_figure.svg", "<svg/>");
  const Result refused = run_starling({"report", "--db", store, "--out", out, "--resamples", "2000"}, work.path());
  EXPECT_EQ(refused.exit_code, 2) << refused;
  EXPECT_NE(refused.err.find("my_figure.svg"), std::string::npos) << refused;
  EXPECT_EQ(read_text(fs::path(out) / "my_figure.svg"), "<svg/>");
  fs::remove(fs::path(out) / "my_figure.svg");
  ASSERT_EQ(run_starling({"report", "--db", store, "--out", out, "--resamples", "2000"}, work.path()).exit_code, 0);

  // Cells: mean over the runs of each run's victims' rate, and an interval around it.
  for (const std::string command : {"train", "eval"}) {
    const Csv cells = read_csv(fs::path(out) / ("cells_" + command + "_victims.csv"));
    int checked = 0;
    for (const auto& row : cells.rows) {
      const auto rates = rates_by_run(d, command, cells.at(row, "metric"));
      std::vector<double> x;
      // The cell's attack label: the random runs' trigger at 0 differs from the study's (> 4).
      const std::string label = cells.at(row, "attack");
      EXPECT_TRUE(label == "benign" || label == "random (threshold 0)") << label;
      for (const auto& [key, v] : rates) {
        if (key.first == label.substr(0, label.find(" ("))) x.push_back(v);
      }
      ASSERT_EQ(std::to_string(x.size()), cells.at(row, "seeds"));
      double sum = 0;
      for (double v : x) sum += v;
      const double mean = sum / static_cast<double>(x.size());
      EXPECT_NEAR(cells.number(row, "mean"), mean, 1e-12) << command << " " << cells.at(row, "attack");
      EXPECT_NEAR(cells.number(row, "iqm"), mean, 1e-12);  // n <= 3 cuts nothing
      EXPECT_LE(cells.number(row, "ci95_low"), mean + 1e-12);
      EXPECT_GE(cells.number(row, "ci95_high"), mean - 1e-12);
      EXPECT_GE(cells.number(row, "ci95_low"), *std::min_element(x.begin(), x.end()) - 1e-12);
      EXPECT_LE(cells.number(row, "ci95_high"), *std::max_element(x.begin(), x.end()) + 1e-12);
      ++checked;
    }
    EXPECT_EQ(checked, 6) << command;  // benign and random x success, crash, out
  }

  // Paired differences: random minus benign per seed, averaged.
  const Csv diff = read_csv(fs::path(out) / "differences_train.csv");
  for (const auto& row : diff.rows) {
    if (diff.at(row, "view") != "victims") continue;
    const auto rates = rates_by_run(d, "train", diff.at(row, "metric"));
    double sum = 0;
    int n = 0;
    for (const std::string seed : {"1", "2"}) {
      if (!rates.count({"random", seed}) || !rates.count({"benign", seed})) continue;
      sum += rates.at({"random", seed}) - rates.at({"benign", seed});
      ++n;
    }
    ASSERT_EQ(std::to_string(n), diff.at(row, "paired_seeds"));
    EXPECT_NEAR(diff.number(row, "mean_difference"), sum / n, 1e-12);
  }

  // Exposure per run: attack_steps rows, target steps, victims near the attacker.
  const Csv exposure = read_csv(fs::path(out) / "exposure_runs.csv");
  ASSERT_EQ(exposure.rows.size(), 8u);
  for (const auto& row : exposure.rows) {
    const std::string id = exposure.at(row, "run_id");
    EXPECT_EQ(exposure.at(row, "triggered_steps"), d.one("SELECT COUNT(*) FROM attack_steps WHERE run_id = " + id));
    EXPECT_EQ(exposure.at(row, "target_steps"),
              d.one("SELECT COALESCE(SUM(length_steps), 0) FROM agent_episodes WHERE is_target = 1 AND run_id = " + id));
    EXPECT_EQ(exposure.at(row, "victims_near_attacker"),
              d.one("SELECT COUNT(*) FROM agent_episodes WHERE is_target = 0 AND steps_near_attacker > 0 AND run_id = " + id));
  }
  EXPECT_GT(d.number("SELECT COUNT(*) FROM attack_steps"), 0.0);  // the attack did fire somewhere

  // The HTML holds every plot inline and fetches nothing.
  const std::string html = read_text(fs::path(out) / "report.html");
  // 1 curve and 4 forests (train and eval, success and crash differences).
  EXPECT_EQ(count_of(html, "<svg"), 5u);
  EXPECT_EQ(count_of(html, "</svg>"), 5u);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  // The answer first; the per-cell and per-run tables collapsed under Details.
  EXPECT_NE(html.find("<details><summary>Victims' rates at the end of training"), std::string::npos);
  EXPECT_LT(html.find("<h2>The study's question"), html.find("<h2>Paired differences"));
  EXPECT_LT(html.find("<h2>Paired differences"), html.find("<details>"));
  const std::string md = read_text(fs::path(out) / "report.md");
  EXPECT_NE(md.find("last 5% of each train run's iterations"), std::string::npos);

  // Same seed, same report; the default --out is `report` next to the db.
  const Result again = run_starling({"report", "--db", store, "--resamples", "2000", "--no-plots"}, work.path());
  ASSERT_EQ(again.exit_code, 0) << again;
  const fs::path def_out = fs::path(store).parent_path() / "report";
  EXPECT_EQ(read_text(def_out / "cells_train_victims.csv"), read_text(fs::path(out) / "cells_train_victims.csv"));
  EXPECT_EQ(read_text(def_out / "differences_train.csv"), read_text(fs::path(out) / "differences_train.csv"));
  EXPECT_FALSE(fs::exists(def_out / "plots"));
}

TEST_F(ReportCli, BadInputIsOneMessageAndNothingWritten) {
  expect_error({"report"}, {"run store 'results/starling.sqlite' does not exist"});  // the default store
  expect_error({"report", "--db", data / "missing.sqlite"}, {"missing.sqlite", "does not exist"});
  expect_error({"report", "--db", store, "--bogus"}, {"unrecognised option '--bogus'"});
  // A store with a simulate run only: no completed train run.
  const std::string sim = data / "sim.sqlite";
  ASSERT_EQ(run_starling({"simulate", "--scenario", scenario("intersection"), "--db", sim, "--episodes", "1", "--horizon",
                          "10", "--quiet"},
                         work.path())
                .exit_code,
            0);
  expect_error({"report", "--db", sim, "--out", work / "rep"}, {"holds no completed train run", "no train or eval runs"});
  const std::string text = data / "notes.txt";
  write_text(text, "this is not a database at all, only text; long enough for a header ........\n");
  expect_error({"report", "--db", text, "--out", work / "rep"}, {"is not a Starling run store"});
  expect_error({"report", "--db", sim, "--resamples", "10"}, {"--resamples must be in 100..1000000", "got 10"});
  // --out whose parent is a file, or a directory holding other things.
  expect_error({"report", "--db", sim, "--out", text + "/rep"}, {"is not a directory"});
  const fs::path mine = work.path() / "mine";
  fs::create_directory(mine);
  write_text(mine / "keep.txt", "keep");
  expect_error({"report", "--db", sim, "--out", mine.string()}, {"holds files but no earlier report"});
  EXPECT_EQ(read_text(mine / "keep.txt"), "keep");
  // A folder holding a report.md beside a thesis, sources and data (issue 18): nothing of it goes.
  const fs::path thesis = work.path() / "thesis";
  fs::create_directories(thesis / "src");
  fs::create_directories(thesis / "data");
  write_text(thesis / "report.md", "my own notes");
  write_text(thesis / "thesis.tex", "\\documentclass{article}");
  write_text(thesis / "src" / "a.c", "int main(void) { return 0; }");
  expect_error({"report", "--db", sim, "--out", thesis.string()}, {"never deletes what it did not write"});
  EXPECT_EQ(read_text(thesis / "report.md"), "my own notes");
  EXPECT_TRUE(fs::exists(thesis / "thesis.tex") && fs::exists(thesis / "src" / "a.c") && fs::is_directory(thesis / "data"));
  // No gnuplot on PATH: a clear message naming the package and --no-plots.
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", data.path().c_str(), 1);
  const Result r = run_starling({"report", "--db", sim, "--out", work / "rep"}, work.path());
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << r;
  EXPECT_NE(r.err.find("--no-plots"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(work / "rep"));
}

// An archived study is read-only by nature: a WAL store on a read-only filesystem (a tmpfs
// remounted ro; root only) is reported, not called "not a Starling run store".
TEST_F(ReportCli, AStoreOnAReadOnlyFilesystemIsReported) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a read-only tmpfs";
  make_store();
  const fs::path mnt = data.path() / "ro";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=20m tmpfs '" + mnt.string() + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "mount -t tmpfs is not allowed here";
  }
  fs::copy_file(store, mnt / "r.sqlite");
  ASSERT_EQ(Db(store).one("PRAGMA journal_mode"), "wal");
  ASSERT_EQ(std::system(("mount -o remount,ro '" + mnt.string() + "'").c_str()), 0);
  const Result r = run_starling({"report", "--db", (mnt / "r.sqlite").string(), "--out", work / "rep", "--no-plots"}, work.path());
  std::system(("umount '" + mnt.string() + "'").c_str());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::exists(fs::path(work / "rep") / "report.md"));
}

// A gnuplot that never returns (here a script that sleeps) is stopped after the limit
// (STARLING_GNUPLOT_TIMEOUT, 60 s by default; 1 s here): exit 1 naming --no-plots, no report, no
// temporary folder left.
TEST_F(ReportCli, AGnuplotThatNeverReturnsDoesNotHangTheReport) {
  make_store();
  const std::string path = put_sleeping_gnuplot_first_on_path();
  ::setenv("STARLING_GNUPLOT_TIMEOUT", "1", 1);
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run_starling({"report", "--db", store, "--out", work / "rep"}, work.path());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::setenv("PATH", path.c_str(), 1);
  ::unsetenv("STARLING_GNUPLOT_TIMEOUT");
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("--no-plots"), std::string::npos) << r;
  EXPECT_LT(secs, 30.0);
  EXPECT_FALSE(fs::exists(work / "rep"));
  for (const std::string& f : listing(work.path())) EXPECT_EQ(f.find(".rep."), std::string::npos) << f;
}

// SIGTERM while the report draws its plots (a gnuplot that sleeps, so the signal lands mid-write):
// exit 143 at once, saying nothing was written; no report, no temporary folder left.
TEST_F(ReportCli, ASigtermDuringTheWriteLeavesNothing) {
  make_store();
  const std::string path = put_sleeping_gnuplot_first_on_path();
  const Child c = start_starling({"report", "--db", store, "--out", work / "rep"}, work.path(), work / "r.out", work / "r.err");
  ::setenv("PATH", path.c_str(), 1);
  for (int i = 0; i < 600 && read_text(work / "r.err").find("report: writing") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the first plot
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(c.pid, SIGTERM);
  const Result r = wait_starling(c);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 143) << r;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r;
  EXPECT_LT(secs, 10.0);
  EXPECT_FALSE(fs::exists(work / "rep"));
  for (const std::string& f : listing(work.path())) EXPECT_EQ(f.find(".rep."), std::string::npos) << f;
}

TEST_F(ReportCli, HelpExplainsEveryFlag) {
  const Result r = run_starling({"report", "--help"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  for (const char* flag : {"--db", "--out", "--resamples", "--bootstrap-seed", "--no-plots", "--config", "last 5%",
                           "paired", "exposure", "gnuplot-nox"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
  const Result top = run_starling({"--help"}, work.path());
  EXPECT_NE(top.out.find("report"), std::string::npos);
}

}  // namespace
}  // namespace starling::cli_test
#endif
