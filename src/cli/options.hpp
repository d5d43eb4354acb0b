// cli: option plumbing shared by the subcommands: INI config files (--config) overridden by flags,
// the resolved configuration rendered back to INI for the run record, and the error boundary.
#pragma once

#include <boost/program_options.hpp>

#include <functional>
#include <string>
#include <vector>

namespace starling::cli {

namespace po = boost::program_options;

// Parses args (after the subcommand) against desc, reading --config FILE first if given; flags on
// the command line win over the file. Prints help and returns false when --help was asked.
bool parse_with_config(const std::string& command, const std::string& usage, const std::vector<std::string>& args,
                       po::options_description& desc, po::positional_options_description* positional,
                       po::variables_map& vm);

// Every option's final value as INI text (key = value), in declaration order.
std::string resolved_config_ini(const po::options_description& desc, const po::variables_map& vm);

// Runs body, turning InputError into "starling <command>: error: ..." + exit 2 and other
// failures into exit 1.
int guarded(const std::string& command, const std::function<int()>& body);

}  // namespace starling::cli
