#include "cli/options.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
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

po::options_description& FlagSections::section(const std::string& caption) {
  if (all_) throw std::logic_error("FlagSections: a section asked for after all()");
  for (auto& [c, d] : sections_) {
    if (c == caption) return *d;
  }
  sections_.emplace_back(caption, std::make_unique<po::options_description>());
  return *sections_.back().second;
}

po::options_description& FlagSections::all() {
  if (!all_) {
    all_ = std::make_unique<po::options_description>();
    for (auto& [c, d] : sections_) {
      for (const auto& o : d->options()) all_->add(o);
    }
  }
  return *all_;
}

namespace {
constexpr std::size_t kHelpWidth = 100, kFlagColumn = 34;

// Words of text laid out from column `indent` to kHelpWidth, breaking only between words (a word
// longer than the line stays whole).
void wrap_words(std::ostream& out, const std::string& text, std::size_t column, std::size_t indent) {
  std::istringstream words(text);
  std::string word;
  bool first = true;
  while (words >> word) {
    if (!first && column + 1 + word.size() > kHelpWidth) {
      out << "\n" << std::string(indent, ' ');
      column = indent;
      first = true;
    }
    if (!first) {
      out << ' ';
      ++column;
    }
    out << word;
    column += word.size();
    first = false;
  }
  out << "\n";
}
}  // namespace

void print_flags(std::ostream& out, const po::options_description& desc) {
  for (const auto& o : desc.options()) {
    std::string name = "  ";
    const std::string shortname = o->canonical_display_name(po::command_line_style::allow_dash_for_short);
    if (shortname.size() == 2 && shortname[0] == '-') name += shortname + ", ";  // "-h"; a long-only flag has none
    name += "--" + o->long_name();
    const std::string param = o->format_parameter();
    if (!param.empty()) name += " " + param;
    out << name;
    std::size_t column = name.size();
    if (column + 2 > kFlagColumn) {
      out << "\n" << std::string(kFlagColumn, ' ');
    } else {
      out << std::string(kFlagColumn - column, ' ');
    }
    wrap_words(out, o->description(), kFlagColumn, kFlagColumn);
  }
}

void FlagSections::print(std::ostream& out) const {
  for (const auto& [caption, d] : sections_) {
    out << "\n" << caption << ":\n";
    print_flags(out, *d);
  }
}

namespace {
bool parse_flags(const std::string& command, const std::vector<std::string>& args, po::options_description& desc,
                 po::positional_options_description* positional, po::variables_map& vm,
                 const std::function<void()>& print_help) {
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
      print_help();
      return false;
    }
    std::vector<po::option> given = from_args.options;
    if (vm.count("config")) {
      const std::string file = vm["config"].as<std::string>();
      if (std::filesystem::is_directory(file)) {
        throw InputError("config file '" + file + "' is a directory; pass an INI file of settings (one `key = value` per line, the flags' names without --; docs/learning.md)");
      }
      std::ifstream in(file);
      if (!in) throw InputError("config file '" + file + "' cannot be read; check the path and its permissions");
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
      // boost reads an empty value (--overlap '', "lr-anneal =" or "lr-anneal = # off" in a file)
      // into a bool option as true; a setting left empty is refused instead.
      if (it != vm.end() && boost::any_cast<bool>(&it->second.value())) {
        for (const std::string& v : o.value) {
          if (v.find_first_not_of(" \t") == std::string::npos) {
            throw InputError("--" + o.string_key + " is given without a value; write true or false");
          }
        }
      }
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
}  // namespace

bool parse_with_config(const std::string& command, const std::string& usage, const std::vector<std::string>& args,
                       po::options_description& desc, po::positional_options_description* positional,
                       po::variables_map& vm) {
  return parse_flags(command, args, desc, positional, vm, [&] {
    std::cout << usage << "\n\n";
    print_flags(std::cout, desc);
  });
}

bool parse_with_config(const std::string& command, const std::string& usage, const std::vector<std::string>& args,
                       FlagSections& sections, po::positional_options_description* positional, po::variables_map& vm) {
  return parse_flags(command, args, sections.all(), positional, vm, [&] {
    std::cout << usage << "\n";
    sections.print(std::cout);
    std::cout << "\nEvery flag can also be set as `name = value` in the --config INI file (keys as above, or under a\n"
                 "[" << command << "] section, the form runs.config_ini records); flags on the command line win over it.\n";
  });
}

namespace {
// Options that say what to do with a run rather than how it runs: never stored.
bool is_action_option(const std::string& name) {
  return name == "help" || name == "config" || name == "resume" || name == "dry-run";
}

}  // namespace

// std::to_chars guarantees the round trip.
std::string double_text(double d) {
  char buf[400];
  const double a = std::fabs(d);
  const bool plain = a == 0 || (a >= 1e-5 && a < 1e16);
  const auto res = plain ? std::to_chars(buf, buf + sizeof buf, d, std::chars_format::fixed)
                         : std::to_chars(buf, buf + sizeof buf, d);
  if (res.ec != std::errc()) throw std::logic_error("cannot render a double");
  return std::string(buf, res.ptr);
}

namespace {
// One option's value(s) as INI values: one entry per occurrence (repeated options repeated).
// Every option type Starling declares is rendered exactly; any other is a programming error.
std::vector<std::string> value_texts(const std::string& name, const boost::any& v) {
  if (auto p = boost::any_cast<std::string>(&v)) return {*p};
  if (auto vs = boost::any_cast<std::vector<std::string>>(&v)) return *vs;
  if (auto b = boost::any_cast<bool>(&v)) return {*b ? "true" : "false"};
  if (auto d = boost::any_cast<double>(&v)) return {double_text(*d)};
  if (auto i = boost::any_cast<int>(&v)) return {std::to_string(*i)};
  if (auto l = boost::any_cast<long>(&v)) return {std::to_string(*l)};
  if (auto ll = boost::any_cast<long long>(&v)) return {std::to_string(*ll)};
  if (auto u = boost::any_cast<unsigned>(&v)) return {std::to_string(*u)};
  if (auto ul = boost::any_cast<unsigned long>(&v)) return {std::to_string(*ul)};
  if (auto ull = boost::any_cast<unsigned long long>(&v)) return {std::to_string(*ull)};
  throw std::logic_error("option --" + name + " has a type resolved_config_ini cannot render");
}

// key -> values, in file order, of INI text (section headers, comments and blank lines skipped).
std::map<std::string, std::vector<std::string>> ini_values(const std::string& ini) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(ini);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[first] == '[') continue;
    const auto eq = line.find('=', first);
    auto trim = [](std::string t) {
      const auto a = t.find_first_not_of(" \t\r");
      if (a == std::string::npos) return std::string();
      const auto b = t.find_last_not_of(" \t\r");
      return t.substr(a, b - a + 1);
    };
    if (eq == std::string::npos) {
      out[trim(line)].push_back("");
      continue;
    }
    out[trim(line.substr(first, eq - first))].push_back(trim(line.substr(eq + 1)));
  }
  return out;
}

// Two stored values are the same setting when equal as text, or as numbers (a configuration
// stored by an older build wrote 0.0003 where this one might write 3e-04).
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  auto number = [](const std::string& t, double* out) {
    if (t.empty()) return false;
    char* end = nullptr;
    *out = std::strtod(t.c_str(), &end);
    return end == t.c_str() + t.size();
  };
  double x = 0, y = 0;
  return number(a, &x) && number(b, &y) && x == y;
}

bool same_values(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!same_value(a[k], b[k])) return false;
  }
  return true;
}

std::string shown(const std::vector<std::string>* v) {
  if (!v) return "(not set)";
  std::string out;
  for (std::size_t k = 0; k < v->size(); ++k) out += (k ? ", '" : "'") + (*v)[k] + "'";
  return out;
}
}  // namespace

std::string resolved_config_ini(const po::options_description& desc, const po::variables_map& vm) {
  std::ostringstream out;
  for (const auto& opt : desc.options()) {
    const std::string& name = opt->long_name();
    if (is_action_option(name)) continue;
    const auto it = vm.find(name);
    if (it == vm.end() || it->second.empty()) continue;
    for (const std::string& value : value_texts(name, it->second.value())) {
      // What the config-file parser could not read back as the same value.
      if (value.find('#') != std::string::npos || value.find('\n') != std::string::npos ||
          (!value.empty() && (value.front() == ' ' || value.front() == '\t' || value.back() == ' ' || value.back() == '\t'))) {
        throw InputError("--" + name + " value '" + value +
                         "' cannot be recorded in runs.config_ini (a '#', a line break or leading/trailing blanks "
                         "would not read back the same); drop them");
      }
      out << name << " = " << value << "\n";
    }
  }
  return out.str();
}

std::vector<std::string> config_differences(const std::string& stored_ini, const std::string& given_ini,
                                            const std::set<std::string>& ignore) {
  const auto stored = ini_values(stored_ini), given = ini_values(given_ini);
  std::set<std::string> keys;
  for (const auto& [k, v] : stored) keys.insert(k);
  for (const auto& [k, v] : given) keys.insert(k);
  std::vector<std::string> out;
  for (const std::string& k : keys) {
    // Action options never count (a configuration stored by an older build may hold resume = false).
    if (ignore.count(k) || is_action_option(k)) continue;
    const auto a = stored.find(k), b = given.find(k);
    const std::vector<std::string>* va = a == stored.end() ? nullptr : &a->second;
    const std::vector<std::string>* vb = b == given.end() ? nullptr : &b->second;
    if (va && vb && same_values(*va, *vb)) continue;
    out.push_back("--" + k + ": the run has " + shown(va) + ", this invocation " + shown(vb));
  }
  return out;
}

std::optional<long long> config_integer(const std::string& ini, const std::string& key) {
  const std::string text = "\n" + ini, k = "\n" + key + " = ";
  const auto p = text.find(k);
  if (p == std::string::npos) return std::nullopt;
  try {
    return std::stoll(text.substr(p + k.size()));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<std::string> config_value(const std::string& ini, const std::string& key) {
  const std::string text = "\n" + ini, k = "\n" + key + " = ";
  const auto p = text.find(k);
  if (p == std::string::npos) return std::nullopt;
  const auto begin = p + k.size();
  const auto end = text.find('\n', begin);
  std::string v = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  if (!v.empty() && v.back() == '\r') v.pop_back();
  return v;
}

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "starling " << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "starling " << command << ": failed: " << exception_text(e) << "\n";
    return 1;
  }
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace starling::cli
