// cli: the `starling` command. Parses arguments and configs, validates them at the boundary, and
// wires the layers together; it owns no simulation, storage or learning logic itself.
#include "cli/commands.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: starling <command> [options]\n\n"
    "Starling: a SUMO co-simulation testbed for action-poisoning attacks on multi-agent RL driving.\n\n"
    "commands:\n"
    "  simulate         drive a scenario with scripted drivers (random, idle, lane-keeper), optionally attacked\n"
    "  scenario check   validate a scenario folder (manifest, net, junction types, spawn lanes, exits) and\n"
    "                   drive a lone lane-keeper along every route\n"
    "  train            train victims (ippo, ippo-local, mfpo, copo), optionally attacked\n"
    "  eval             evaluate a trained checkpoint\n"
    "  sweep            run a grid of train runs (scenarios x algorithms x attacks x seeds) on every core,\n"
    "                   resumably, or emit it as a Slurm job array\n"
    "  replay           play a recorded episode in sumo-gui (on the display, or PNG frames / MP4 headless)\n"
    "  detect           score a recorded run's cars with the defender's detectors (neighbour-consistency monitor,\n"
    "                   action-consistency check), store the scores and print their ROC AUC against the attack\n"
    "  report           report a run store: rates per (scenario, algorithm, attack) over seeds with intervals,\n"
    "                   paired differences to benign, attack exposure, learning curves (Markdown, CSV, HTML)\n"
    "  export           write a compact store of a store's completed runs, small enough to commit\n"
    "  merge            combine run stores (a sweep's parts, other machines' exports) into one\n"
    "  runs             list a store's runs, or one run's env episodes (outcomes, attack steps, replayable),\n"
    "                   or follow a train run's success curve (--follow)\n\n"
    "Every command's run store is results/starling.sqlite unless --db names another.\n"
    "`starling <command> --help` explains each command's options.";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage << "\n";
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage << "\n";
    return 0;
  }
  if (command == "simulate") return starling::cli::simulate_command(args);
  if (command == "scenario") return starling::cli::scenario_command(args);
  if (command == "train") return starling::cli::train_command(args);
  if (command == "eval") return starling::cli::eval_command(args);
  if (command == "sweep") return starling::cli::sweep_command(args);
  if (command == "replay") return starling::cli::replay_command(args);
  if (command == "report") return starling::cli::report_command(args);
  if (command == "export") return starling::cli::export_command(args);
  if (command == "merge") return starling::cli::merge_command(args);
  if (command == "runs") return starling::cli::runs_command(args);
  if (command == "detect") return starling::cli::detect_command(args);
  std::cerr << "starling: error: unknown command '" << command << "'; commands are simulate, scenario, train, eval, sweep, replay, detect, report, export, merge, runs "
            << "(see `starling --help`)\n";
  return 2;
}
