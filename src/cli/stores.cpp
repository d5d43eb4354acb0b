// cli: `starling export` and `starling merge`, results that travel (store/run_store.hpp
// export_compact, merge_stores; docs/sweeps.md, "Parts and merging").
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "report/report.hpp"
#include "store/run_store.hpp"

#include <iostream>

namespace starling::cli {
namespace {

// The report's end-of-training window (report.hpp): its first iteration for a run of `last`.
int window_first(int last) { return last - report::window_iterations(last) + 1; }

}  // namespace

int export_command(const std::vector<std::string>& args) {
  return guarded("export", [&]() -> int {
    std::string db_path, out_path;
    po::options_description desc("Options");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("db", po::value(&db_path), "the run store to export from (required; opened read-only, never changed)")
        ("out", po::value(&out_path), "the compact store to write (required; must not exist)");
    po::variables_map vm;
    const std::string usage =
        "usage: starling export --db FILE --out COMPACT.sqlite\n\n"
        "Writes a compact run store of FILE's completed runs, small enough to commit: its sweep, every training\n"
        "iteration and every triggered attack step, eval and simulate runs whole (trajectories and detector scores\n"
        "included), and of each train run the agent-episodes of its end-of-training window (the last 5% of\n"
        "iterations, as `starling report` reads them) and of its attack targets, with the whole run's exposure\n"
        "counts. `starling report` on the compact store gives the same tables as on FILE. The file is written whole\n"
        "or not at all, as one file (no WAL).";
    if (!parse_with_config("export", usage, args, desc, nullptr, vm)) return 0;
    if (db_path.empty()) throw InputError("--db is required: the run store to export from");
    if (out_path.empty()) throw InputError("--out is required: the compact store to write (a new file)");
    // From here a SIGTERM, SIGINT or SIGHUP stops the export and leaves no file.
    install_interrupt_handlers();
    ExportStats s;
    try {
      s = export_compact(db_path, out_path, &window_first);
    } catch (const Interrupted& e) {
      std::cerr << "starling export: " << e.what() << "; nothing written (no " << out_path << ")\n";
      return 128 + e.signal();
    }
    std::cout << "exported " << s.runs << " completed runs of " << db_path << " to " << out_path << " ("
              << s.episodes_kept << " agent-episodes kept, " << s.episodes_dropped << " outside the window dropped)\n";
    return 0;
  });
}

int merge_command(const std::vector<std::string>& args) {
  return guarded("merge", [&]() -> int {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
      std::cout << "usage: starling merge OUT IN [IN...]\n\n"
                   "Adds every run of the IN run stores (a sweep's parts, each a Slurm array task's store, or compact\n"
                   "exports from other machines) to OUT, creating it when missing. Runs get new ids in OUT and keep\n"
                   "their provenance (run_origins: the store they were first recorded in and their id there; the commit\n"
                   "that made them stays in runs.git_commit). Idempotent: a run OUT already holds is skipped, so merging\n"
                   "again changes nothing (but a later scoring of it by `starling detect` is taken). Inputs of schema\n"
                   "version 4 (no detector scores) or 5; OUT is written at 5. Refused, with OUT unchanged: an input of\n"
                   "another schema, of another sweep or grid hash than OUT's, or one holding a completed run whose name\n"
                   "and command a different completed run in OUT already has. SQLite over NFS is unsafe: merge on local\n"
                   "disks.\n";
      return 0;
    }
    if (args.size() < 2) throw InputError("merge needs an output store and at least one input: starling merge OUT IN [IN...]");
    for (const std::string& a : args) {
      if (!a.empty() && a[0] == '-') throw InputError("merge takes no options, got '" + a + "'; usage: starling merge OUT IN [IN...]");
    }
    const std::vector<std::string> inputs(args.begin() + 1, args.end());
    // From here a SIGTERM, SIGINT or SIGHUP stops the merge and leaves OUT as it was.
    install_interrupt_handlers();
    MergeStats s;
    try {
      s = merge_stores(args[0], inputs);
    } catch (const Interrupted& e) {
      std::cerr << "starling merge: " << e.what() << "; nothing written (" << args[0] << " is as it was)\n";
      return 128 + e.signal();
    }
    std::cout << "merged " << inputs.size() << " store" << (inputs.size() > 1 ? "s" : "") << " into " << args[0] << ": "
              << s.added << " runs added, " << s.updated << " updated (further along than the copy there), " << s.already
              << " already there";
    if (s.detector_scores > 0) std::cout << " (of which " << s.detector_scores << " detector scorings were newer here and taken)";
    std::cout << "\n";
    return 0;
  });
}

}  // namespace starling::cli
