// cli: the subcommands. Each takes the arguments after its name and returns the exit status.
#pragma once

#include <string>
#include <vector>

namespace starling::cli {

// The run store of every command that records or reads runs (simulate, train, eval, runs, report,
// replay) when --db names none: one file, so a train run, its eval and their report meet.
inline constexpr const char* kDefaultDb = "results/starling.sqlite";

int simulate_command(const std::vector<std::string>& args);
int scenario_command(const std::vector<std::string>& args);
int train_command(const std::vector<std::string>& args);
int eval_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
int replay_command(const std::vector<std::string>& args);
int report_command(const std::vector<std::string>& args);
int export_command(const std::vector<std::string>& args);
int merge_command(const std::vector<std::string>& args);
int runs_command(const std::vector<std::string>& args);
int detect_command(const std::vector<std::string>& args);

}  // namespace starling::cli
