// cli: option plumbing shared by the subcommands: INI config files (--config) overridden by flags,
// the resolved configuration rendered back to INI for the run record, and the error boundary.
#pragma once

#include "core/setting.hpp"

#include <boost/program_options.hpp>

#include <functional>
#include <memory>
#include <ostream>
#include <utility>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace starling::cli {

namespace po = boost::program_options;

// A command's flags in help sections (scenario, attacker, PPO, CoPO, precision, output, ...):
// parsed as one set, printed section by section in the order the sections were first asked for.
class FlagSections {
 public:
  // The section of that caption, created on first use.
  po::options_description& section(const std::string& caption);
  // Every section's flags, for parsing (built on first call; add no flag after it).
  po::options_description& all();
  void print(std::ostream& out) const;

 private:
  std::vector<std::pair<std::string, std::unique_ptr<po::options_description>>> sections_;
  std::unique_ptr<po::options_description> all_;
};

// Prints the flags of desc, each with its help wrapped at word boundaries to 100 columns.
void print_flags(std::ostream& out, const po::options_description& desc);

// Parses args (after the subcommand) against desc, reading --config FILE first if given; flags on
// the command line win over the file. Prints help and returns false when --help was asked.
bool parse_with_config(const std::string& command, const std::string& usage, const std::vector<std::string>& args,
                       po::options_description& desc, po::positional_options_description* positional,
                       po::variables_map& vm);
// The same over sections; --help prints them section by section.
bool parse_with_config(const std::string& command, const std::string& usage, const std::vector<std::string>& args,
                       FlagSections& sections, po::positional_options_description* positional, po::variables_map& vm);

// Every option's final value as INI text (key = value), in declaration order: values exactly as
// they read back (decimals in the shortest form that rereads as the identical double), a
// repeated option once per value, each on its own line. help, config and resume are not
// settings and are left out. InputError for a value a config file cannot carry ('#', a line
// break, leading or trailing blanks).
std::string resolved_config_ini(const po::options_description& desc, const po::variables_map& vm);

// The settings on which two resolved configurations (INI text as above, sections ignored)
// differ, keys in `ignore` (and help, config, resume) left out: one "--key: the run has 'a', this invocation 'b'" line each
// ("(not set)" for a key missing on one side), sorted by key.
std::vector<std::string> config_differences(const std::string& stored_ini, const std::string& given_ini,
                                            const std::set<std::string>& ignore);

// Shortest text that reads back as the identical double (plain decimals for everyday
// magnitudes: 0.0003, 7.77777777; exponents outside them: 1e+30).
std::string double_text(double d);

// An option whose default is the value its Def field holds when declared (the struct's own
// default), so that a default lives in one place; --help shows it as config_ini stores it
// (doubles in the shortest round-trip text, bools as true / false).
template <class T>
po::typed_value<T>* from_def(T* field) {
  if constexpr (std::is_same_v<T, double>) {
    return po::value(field)->default_value(*field, double_text(*field));
  } else if constexpr (std::is_same_v<T, bool>) {
    return po::value(field)->default_value(*field, *field ? "true" : "false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    return po::value(field)->default_value(*field);
  } else {
    return po::value(field)->default_value(*field, std::to_string(*field));
  }
}

// A flag per row of a Def's table (core/setting.hpp): --key, its default from the Def, its help
// with the range and unit. Bool rows take true / false, except switch rows (Range::flag()).
// `only` picks rows (all when null).
template <class Def>
void add_settings(po::options_description& desc, Def& def, bool (*only)(const SettingInfo&) = nullptr) {
  Def::visit_settings(def, [&](const SettingInfo& s, auto& field) {
    using T = std::decay_t<decltype(field)>;
    if (only && !only(s)) return;
    const std::string key(s.key), help = setting_help(s);
    if constexpr (std::is_same_v<T, bool>) {
      if (s.range.is_switch) {
        // A switch: `--key` alone sets it; `--key=true|false` (a sweep's grid, a config file) says so explicitly.
        desc.add_options()(key.c_str(), po::value<bool>(&field)->default_value(field, field ? "true" : "false")->implicit_value(true, "true"), help.c_str());
        return;
      }
    }
    desc.add_options()(key.c_str(), from_def(&field), help.c_str());
  });
}

// The integer value of `key = N` in a stored configuration (config_ini text); nullopt when the
// key is absent or its value is not an integer.
std::optional<long long> config_integer(const std::string& ini, const std::string& key);
// The text of `key = value` in a stored configuration (its first occurrence); nullopt when absent.
std::optional<std::string> config_value(const std::string& ini, const std::string& key);
// A double as an error message shows it: the shortest text that rereads as it ("0.5", "inf", "nan").
std::string number_text(double v);

// Runs body, turning InputError into "starling <command>: error: ..." + exit 2 and other
// failures into exit 1.
int guarded(const std::string& command, const std::function<int()>& body);

}  // namespace starling::cli
