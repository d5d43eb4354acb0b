#include "cli/options.hpp"

#include "core/errors.hpp"

#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>

namespace starling::cli {

namespace {
// A config file may hold its keys at the top or under a [<command>] section (the form stored in
// runs.config_ini, so a recorded configuration can be fed back with --config). Section headers are
// resolved here: keys of the own section become the plain option names, keys of any other section
// become "section.key" and are refused as unknown options.
std::string without_own_section(std::istream& in, const std::string& command) {
  std::ostringstream out;
  std::string prefix;  // "" at the top and in the own section
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      out << line << "\n";
      continue;
    }
    if (line[first] == '[') {
      const auto close = line.find(']', first);
      const std::string name = close == std::string::npos ? line.substr(first + 1) : line.substr(first + 1, close - first - 1);
      prefix = name == command ? "" : name + ".";
      out << "\n";  // keep line numbers
      continue;
    }
    out << prefix << line.substr(first) << "\n";
  }
  return out.str();
}
}  // namespace

bool parse_with_config(const std::string& command, const std::string& usage, const std::vector<std::string>& args,
                       po::options_description& desc, po::positional_options_description* positional,
                       po::variables_map& vm) {
  try {
    po::command_line_parser parser(args);
    parser.options(desc);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << usage << "\n" << desc << "\n";
      return false;
    }
    if (vm.count("config")) {
      const std::string file = vm["config"].as<std::string>();
      std::ifstream in(file);
      if (!in) throw InputError("config file '" + file + "' cannot be read; check the path (e.g. configs/simulate.ini)");
      try {
        std::istringstream text(without_own_section(in, command));
        po::store(po::parse_config_file(text, desc, false), vm);
      } catch (const po::error& e) {
        throw InputError("config file '" + file + "': " + e.what() + " (keys are the long option names of `starling " +
                         command + " --help`)");
      }
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string(e.what()) + " (see `starling " + command + " --help`)");
  }
  return true;
}

namespace {
std::string value_text(const boost::any& v) {
  std::ostringstream out;
  if (auto p = boost::any_cast<std::string>(&v)) out << *p;
  else if (auto i = boost::any_cast<int>(&v)) out << *i;
  else if (auto u = boost::any_cast<std::uint64_t>(&v)) out << *u;
  else if (auto d = boost::any_cast<double>(&v)) out << *d;
  else if (auto b = boost::any_cast<bool>(&v)) out << (*b ? "true" : "false");
  else if (auto vs = boost::any_cast<std::vector<std::string>>(&v)) {
    for (std::size_t k = 0; k < vs->size(); ++k) out << (k ? " " : "") << (*vs)[k];
  } else out << "?";
  return out.str();
}
}  // namespace

std::string resolved_config_ini(const po::options_description& desc, const po::variables_map& vm) {
  std::ostringstream out;
  for (const auto& opt : desc.options()) {
    const std::string& name = opt->long_name();
    if (name == "help" || name == "config") continue;
    const auto it = vm.find(name);
    if (it == vm.end() || it->second.empty()) continue;
    out << name << " = " << value_text(it->second.value()) << "\n";
  }
  return out.str();
}

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "starling " << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "starling " << command << ": failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace starling::cli
