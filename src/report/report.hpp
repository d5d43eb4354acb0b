// report: `starling report`'s content. Reads a run store through store/report_queries (plain
// structs, no SQLite here), groups completed train runs into cells (scenario, algorithm, attack)
// of seed replicates, and builds the tables (rates at the end of training and from eval runs,
// paired differences to benign, exposure, an aggregate over scenarios, the study's numbers) and
// the learning curves. Writing them out is report/output.hpp. Method: docs/report.md.
#pragma once

#include "store/report_queries.hpp"

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace starling::report {

// The end-of-training window: the agent-episodes of the last kWindowFraction of a run's
// iterations, ceil(kWindowFraction * iterations), at least one iteration.
constexpr double kWindowFraction = 0.05;
int window_iterations(int iterations);

// The label of a run's attack in the report's cells: the attack, followed by how its attacker and
// the trainer's defence differ from the study's (target = the third car spawned, for its
// agent-episode only; trigger > 4 neighbours within 10 m; one target; the executed action
// recorded; no defence), read from the run's resolved configuration, e.g.
// "anti-correlated (persistent, threshold 0, 3 targets)". A study run's label is its attack
// alone. Benign and none runs never change an action: only the defence shows in their label.
std::string attack_label(const std::string& attack, const std::string& config_ini);

struct ReportDef {
  int resamples = 10'000;          // bootstrap resamples per interval (--resamples)
  std::uint64_t bootstrap_seed = 0;  // seed of every interval's stream (--bootstrap-seed)
  int max_curve_points = 100;      // learning-curve points per line (iterations thinned evenly)
  bool allow_mixed_commits = false;  // report runs of several commits together (--allow-mixed-commits)
};

// A table cell: text, an integer or a real (formatted by the writer: exact in CSV, rounded in
// Markdown and HTML); std::monostate is an empty cell (no value, e.g. no study number).
using Cell = std::variant<std::monostate, std::string, std::int64_t, double>;

// Where a table stands in report.md / report.html: the headline (the study's question answered)
// first, the figures after it, then exposure, then the details (per-run and per-cell tables,
// collapsed in the HTML page).
// Detection: the detectors' tables of `starling detect`'s scores, with their ROC figure after
// exposure (docs/report.md, "Detection").
enum class Section { headline, exposure, detection, details };

struct Table {
  std::string name;   // file stem of its CSV (cells_train_victims -> cells_train_victims.csv)
  std::string title;  // heading in report.md / report.html
  std::string note;   // one paragraph under the heading (may be empty)
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
  bool in_markdown = true;  // false: CSV only (long tables such as the curve points)
  bool csv = true;          // false: a page-only view of other tables' columns (the headline)
  Section section = Section::details;
};

// One line of a learning-curve plot: one attack's mean success over its seeds with an interval.
struct CurveLine {
  std::string attack;
  int seeds = 0;
  std::vector<double> env_steps, mean, low, high;  // per plotted point
};

// A published benign success level to mark on a learning curve (MetaDrive's platform).
struct ReferencePoint {
  double env_steps = 0, success = 0;
  std::string label;
};

// One plot: a (scenario, algorithm) with a line per attack.
struct CurvePlot {
  std::string scenario, algorithm;
  std::string stem;  // file stem: curve_<scenario>_<algorithm>
  std::vector<CurveLine> lines;
  std::vector<ReferencePoint> references;  // reference_points(scenario, algorithm)
};

// One row of a forest plot: a cell's paired attack-minus-benign difference with its interval,
// and the study's difference where it has one.
struct ForestRow {
  std::string label;  // "<scenario> <algorithm> <attack>"
  double mean = 0, low = 0, high = 0;
  bool has_study = false;
  double study = 0;
};

// Every paired difference of one command's victims for one metric (forest_<command>_<metric>).
struct ForestPlot {
  std::string stem, command, metric;
  std::vector<ForestRow> rows;
};

// Effect against dose (issue 20): one marker per attacked cell (victim algorithm x attack label) of
// one scenario, x = the poisoned share of all agent transitions trained on (log scale), y = the
// victims' paired success difference to benign at the end of training with its 95% interval.
struct DosePoint {
  std::string label;  // "<algorithm> <attack label>"
  std::string algorithm;
  double share = 0, mean = 0, low = 0, high = 0;
};
struct DosePlot {
  std::string stem, scenario;  // stem: dose_<scenario>
  std::vector<DosePoint> points;  // by share
};

// One step-level ROC curve: the pooled scored steps of one group of runs (its attack label) for
// one detector and its settings; points thinned for drawing (roc_steps.csv holds the same).
struct RocLine {
  std::string attack, detector;
  int settings = 0;   // detector_settings.csv id
  double auc = 0;     // step-level AUC
  std::vector<double> fpr, tpr;
};

// One ROC figure per (scenario, algorithm): a curve per attack x detector.
struct RocPlot {
  std::string scenario, algorithm;
  std::string stem;  // roc_<scenario>_<algorithm>
  std::vector<RocLine> lines;
};

struct Report {
  std::string db;               // the run store read
  std::vector<std::string> header;  // lines under the title: method, window, counts
  std::vector<Table> tables;    // in report order
  std::vector<CurvePlot> plots;
  std::vector<ForestPlot> forests;  // drawn before the curves: the figure a reader looks at first
  std::vector<DosePlot> doses;      // one per scenario with at least two dosed cells
  std::vector<RocPlot> rocs;        // the Detection section's figures (none without detector scores)
};

// Builds the report. InputError when the store holds no completed train run (naming how many
// runs it does hold and their states) and no detector scores of a completed run; with detector
// scores but no train run the report is the Detection section alone.
Report build_report(ReportReader& reader, const std::string& db, const ReportDef& def);

// The study's victims' success / crash / out at the end of training (An, Yang & Choi 2024,
// Tables 1 and 2; SPEC section 8), or false when the study has no such cell.
struct StudyRates {
  double success = 0.0, crash = 0.0, out = 0.0;
};
bool study_rates(const std::string& scenario, const std::string& algorithm, const std::string& attack,
                 StudyRates* out);

// The verdict on the study's attack-minus-benign difference against Starling's paired difference
// (its mean and 95% interval): "inside" when the study's value lies in [low, high], "outside, same
// sign" when it lies outside on the same side of 0 as Starling's mean, "opposite sign" otherwise.
std::string study_verdict(double study_difference, double mean, double low, double high);

// Benign success levels published for MetaDrive, marked on the learning curves: the study's
// benign run at 1M (Tables 1-2), CoPO's benchmark (best training success over 8 seeds at 1M,
// SPEC section 8) and MetaDrive IPPO's 300k level read off CoPO's curves (issue 17).
std::vector<ReferencePoint> reference_points(const std::string& scenario, const std::string& algorithm);

}  // namespace starling::report
