#include "cli/options.hpp"

#include "core/errors.hpp"

#include <cstdint>
#include <filesystem>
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
    const po::parsed_options from_args = parser.run();
    if (!positional) {
      // Without a positional description boost drops stray words silently; every setting is a flag.
      for (const auto& o : from_args.options) {
        if (o.position_key >= 0 || o.string_key.empty()) {
          const std::string word = o.original_tokens.empty() ? std::string("?") : o.original_tokens.front();
          throw InputError("unexpected argument '" + word + "': every setting is a --flag (e.g. --scenario DIR)");
        }
      }
    }
    po::store(from_args, vm);
    if (vm.count("help")) {
      std::cout << usage << "\n" << desc << "\n";
      return false;
    }
    std::vector<po::option> given = from_args.options;
    if (vm.count("config")) {
      const std::string file = vm["config"].as<std::string>();
      if (std::filesystem::is_directory(file)) {
        throw InputError("config file '" + file + "' is a directory; pass an INI file (e.g. configs/simulate.ini)");
      }
      std::ifstream in(file);
      if (!in) throw InputError("config file '" + file + "' cannot be read; check the path (e.g. configs/simulate.ini)");
      if (in.peek() == 0xEF) {  // a UTF-8 byte order mark would become part of the first key
        char bom[3] = {};
        in.read(bom, 3);
        if (!(bom[1] == '\xBB' && bom[2] == '\xBF')) {
          in.clear();
          in.seekg(0);
        }
      }
      try {
        std::istringstream text(without_own_section(in, command));
        const po::parsed_options from_file = po::parse_config_file(text, desc, false);
        given.insert(given.end(), from_file.options.begin(), from_file.options.end());
        po::store(from_file, vm);
      } catch (const po::error& e) {
        throw InputError("config file '" + file + "': " + e.what() + " (keys are the long option names of `starling " +
                         command + " --help`)");
      }
    }
    // boost reads "-1" into an unsigned option as 2^64 - 1; a negative count or seed is refused.
    for (const auto& o : given) {
      const auto it = vm.find(o.string_key);
      if (it == vm.end() || !boost::any_cast<std::uint64_t>(&it->second.value())) continue;
      for (const std::string& v : o.value) {
        const auto first = v.find_first_not_of(" \t");
        if (first != std::string::npos && v[first] == '-') {
          throw InputError("--" + o.string_key + " must be a non-negative integer, got " + v);
        }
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
