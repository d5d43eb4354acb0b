// cli: `starling report`, the read-only report of a run store: per (scenario, algorithm, attack)
// cell over its seeds, victims' and targets' rates at the end of training and from eval runs,
// paired differences to benign, the attack's exposure and learning curves (src/report).
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "report/output.hpp"
#include "report/report.hpp"
#include "store/report_queries.hpp"

#include <filesystem>
#include <iostream>

namespace starling::cli {

int report_command(const std::vector<std::string>& args) {
  return guarded("report", [&]() -> int {
    const report::ReportDef defaults;
    report::ReportDef def;
    std::string db_path = kDefaultDb, out_dir;
    bool no_plots = false;
    po::options_description desc("Options (each can also be set as `name = value` in the --config INI file)");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("db", from_def(&db_path), "run store to report on (opened read-only, never changed; the same default for every command)")
        ("out", po::value(&out_dir), "directory the report is written to (default: `report` next to the --db file). "
                                     "It is replaced as a whole if it holds an earlier report; any other non-empty "
                                     "directory is refused")
        ("resamples", po::value(&def.resamples)->default_value(defaults.resamples),
         "bootstrap resamples per interval (100..1000000)")
        ("bootstrap-seed", po::value(&def.bootstrap_seed)->default_value(defaults.bootstrap_seed),
         "seed of the bootstrap; the same seed and store give the same report")
        ("no-plots", po::bool_switch(&no_plots), "skip the learning-curve plots (then gnuplot is not needed)")
        ("allow-mixed-commits", po::bool_switch(&def.allow_mixed_commits),
         "report runs of several commits (runs.git_commit) together; by default a store that mixes them is refused, "
         "since a study's runs should all come from one build");
    po::variables_map vm;
    const std::string usage =
        "usage: starling report [--db FILE] [--out DIR] [--resamples N] [--bootstrap-seed K] [--no-plots]\n\n"
        "Reports a run store's completed train runs, grouped into cells (scenario, algorithm, attack) whose replicates\n"
        "are the runs of different seeds (the latest run of a seed counts; runs left out are listed with the reason),\n"
        "and the eval runs of the same scenario, algorithm, attack and seed:\n"
        "  - victims' success/crash/out (target cars excluded) and the target cars' own rates, at the end of training\n"
        "    (agent-episodes of each run's last 5% of iterations, at least one) and from eval runs when present;\n"
        "  - per cell: mean, interquartile mean and a 95% percentile bootstrap interval over the seeds, next to the\n"
        "    study's number (An, Yang & Choi 2024, Tables 1-2) where it has the cell;\n"
        "  - per attack: the paired, seed-matched difference attack minus benign with its bootstrap interval, next\n"
        "    to the attack's exposure (triggered steps, their share of the target's and of all steps, victims near an\n"
        "    attacked car), and an aggregate over scenarios (stratified bootstrap);\n"
        "  - learning curves: success vs env steps per scenario and algorithm, one line per attack with a band.\n"
        "Writes DIR/report.md, DIR/report.html (self-contained, plots inline), one CSV per table and\n"
        "DIR/plots/*.svg|png (gnuplot, Debian's gnuplot-nox), all at once at the end: a failure leaves no partial\n"
        "report. Method: docs/report.md.";
    if (!parse_with_config("report", usage, args, desc, nullptr, vm)) return 0;
    if (db_path.empty()) throw InputError("--db must name the run store of your train/eval runs (e.g. " + std::string(kDefaultDb) + ")");
    if (def.resamples < 100 || def.resamples > 1'000'000) {
      throw InputError("--resamples must be in 100..1000000 (at least 100 for a 95% interval), got " +
                       std::to_string(def.resamples));
    }
    if (out_dir.empty()) {
      const std::filesystem::path parent = std::filesystem::path(db_path).parent_path();
      out_dir = (parent.empty() ? std::filesystem::path("report") : parent / "report").string();
    }
    // Every check before any work: plots need gnuplot, the store must be one, --out must be usable.
    if (!no_plots && !report::gnuplot_available()) {
      throw InputError("gnuplot is not on PATH; install Debian's gnuplot-nox (tools/install_deps.sh) or pass "
                       "--no-plots");
    }
    ReportReader reader(db_path);
    report::check_out_dir(out_dir);
    const report::Report rep = report::build_report(reader, db_path, def);
    std::cerr << "report: " << rep.header.front() << "\nreport: writing " << rep.tables.size() << " tables"
              << (no_plots ? "" : " and " + std::to_string(rep.forests.size() + rep.plots.size() + rep.doses.size() + rep.rocs.size()) + " plots") << "\n";
    report::WriteDef wdef;
    wdef.plots = !no_plots;
    // From here a SIGTERM, SIGINT or SIGHUP stops the write between files and leaves nothing.
    install_interrupt_handlers();
    report::Written w;
    try {
      w = report::write_report(rep, out_dir, wdef);
    } catch (const Interrupted& e) {
      std::cerr << "starling report: " << e.what() << "; nothing written (" << out_dir << " is as it was)\n";
      return 128 + e.signal();
    }
    std::cout << "report written to " << out_dir << ": report.md, report.html, " << w.csv_files << " CSV files";
    if (wdef.plots) std::cout << ", " << w.plots << " plots (plots/*.svg, *.png)";
    std::cout << "\n";
    return 0;
  });
}

}  // namespace starling::cli
