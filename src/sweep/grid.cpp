// sweep: grid files read, expanded, named and hashed, and the decisions about a run (grid.hpp).
#include "sweep/grid.hpp"

#include "core/errors.hpp"
#include "core/hash.hpp"

#include <algorithm>
#include <utility>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace starling::sweep {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_list(const std::string& value) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= value.size()) {
    const auto comma = value.find(',', start);
    const std::string item = trim(value.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse_u64(const std::string& text, std::uint64_t* out) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), *out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

bool parse_int(const std::string& text, int lo, int hi, int* out) {
  std::uint64_t v = 0;
  if (!parse_u64(text, &v) || v < static_cast<std::uint64_t>(lo) || v > static_cast<std::uint64_t>(hi)) return false;
  *out = static_cast<int>(v);
  return true;
}

// Keys of [train] the sweep sets itself for every run.
const std::set<std::string> kOwnedKeys = {"scenario", "algo", "attack", "seed", "db", "checkpoint-dir",
                                          "run-name", "resume", "config", "dry-run", "help"};
// Keys of [train] that would be one file or run for all of the grid's runs.
const std::set<std::string> kPerRunKeys = {"log-csv", "run"};

// A path written in the grid file, as the sweep uses it: relative to the grid file's folder
// (lexically joined and normalised), an absolute one as written.
std::string resolved(const std::filesystem::path& grid_dir, const std::string& written) {
  const std::filesystem::path p(written);
  if (p.is_absolute()) return written;
  return (grid_dir / p).lexically_normal().string();
}

}  // namespace

Grid read_grid(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError("grid file '" + path + "' is a directory; pass an INI file (e.g. configs/smoke.ini)");
  std::ifstream in(path);
  if (!in) throw InputError("grid file '" + path + "' cannot be read; check the path (e.g. configs/smoke.ini)");
  Grid g;
  g.file = path;
  const std::filesystem::path grid_dir = std::filesystem::path(path).parent_path();
  g.name = std::filesystem::path(path).stem().string();
  bool has_out = false, has_db = false;
  std::set<std::string> axes_seen;
  std::string section;
  std::vector<Setting>* train = nullptr;
  std::vector<std::string> arm_axis;
  std::vector<Grid::Arm> arm_sections;
  Grid::Arm* arm = nullptr;  // the [arm.<name>] being read
  int line_no = 0;
  auto fail = [&](const std::string& what) -> void {
    throw InputError("grid file '" + path + "' line " + std::to_string(line_no) + ": " + what);
  };
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    if (line_no == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw = raw.substr(3);
    const auto hash = raw.find('#');
    const std::string line = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (line.empty() || line[0] == ';') continue;
    if (line.front() == '[') {
      if (line.back() != ']') fail("a section header ends with ']': " + line);
      section = trim(line.substr(1, line.size() - 2));
      train = nullptr;
      arm = nullptr;
      if (section.rfind("arm.", 0) == 0) {
        const std::string name = section.substr(4);
        if (name.empty() || name.find_first_of("/ \t") != std::string::npos) fail("[" + section + "]: an arm's name is one word without '/'");
        for (const Grid::Arm& a : arm_sections) {
          if (a.name == name) fail("section [" + section + "] appears twice");
        }
        arm_sections.push_back(Grid::Arm{name, "", {}, {}});
        arm = &arm_sections.back();
        train = &arm->settings;
      } else if (section == "train") {
        train = &g.train;
      } else if (section.rfind("train.", 0) == 0) {
        const std::string algo = section.substr(6);
        for (const auto& [a, s] : g.train_by_algo) {
          if (a == algo) fail("section [" + section + "] appears twice");
        }
        g.train_by_algo.emplace_back(algo, std::vector<Setting>{});
        train = &g.train_by_algo.back().second;
      } else if (section != "sweep" && section != "axes") {
        fail("unknown section [" + section + "]; a grid has [sweep], [axes], [train], [train.<algo>] and [arm.<name>] sections");
      }
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) fail("expected `key = value`, got '" + line + "'");
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (key.empty()) fail("a setting needs a key before '='");
    if (section.empty()) fail("'" + key + "' stands before any section; put it under [sweep], [axes] or [train]");
    if (arm && (key == "attack" || key == "algo")) {
      if (key == "attack") {
        if (!arm->attack.empty()) fail("[" + section + "] attack is given twice");
        if (value.empty() || value.find(',') != std::string::npos) fail("[" + section + "] attack names one attack, got '" + value + "'");
        arm->attack = value;
      } else {
        if (!arm->algorithms.empty()) fail("[" + section + "] algo is given twice; list all its algorithms on one line");
        for (const std::string& a : split_list(value)) {
          if (a.empty()) fail("[" + section + "] algo has an empty value");
          arm->algorithms.push_back(a);
        }
      }
      continue;
    }
    if (train) {
      if (kOwnedKeys.count(key)) {
        fail("[" + section + "] " + key +
             " is set by the sweep for every run (axes: scenario, algo, attack, seed; [sweep] out/db for the rest); remove it");
      }
      if (kPerRunKeys.count(key)) {
        fail("[" + section + "] " + key + " would be the same for every run of the grid; remove it (the runs' iterations are "
             "in the sweep's store: `starling runs --db <db> --run R --follow`)");
      }
      train->emplace_back(key, value);
      continue;
    }
    if (section == "sweep") {
      if (key == "name") {
        if (value.empty() || value.find_first_of("/ \t") != std::string::npos) fail("[sweep] name must be one word without '/', got '" + value + "'");
        g.name = value;
      } else if (key == "out") {
        if (value.empty()) fail("[sweep] out must name a folder");
        g.out = resolved(grid_dir, value);
        has_out = true;
      } else if (key == "db") {
        if (value.empty()) fail("[sweep] db must name a file");
        g.db = resolved(grid_dir, value);
        has_db = true;
      } else if (key == "retries") {
        if (!parse_int(value, 0, 100, &g.retries)) fail("[sweep] retries must be an integer in 0..100, got '" + value + "'");
      } else if (key == "eval-episodes") {
        if (!parse_int(value, 0, 100000, &g.eval_episodes)) fail("[sweep] eval-episodes must be an integer in 0..100000, got '" + value + "'");
      } else {
        fail("unknown [sweep] key '" + key + "'; the keys are name, out, db, retries, eval-episodes");
      }
      continue;
    }
    // [axes]
    if (!axes_seen.insert(key).second) fail("axis '" + key + "' is given twice; list all its values on one line");
    const std::vector<std::string> items = split_list(value);
    std::set<std::string> unique;
    for (const std::string& item : items) {
      if (item.empty()) fail("axis '" + key + "' has an empty value (a stray comma, or no values at all)");
      if (!unique.insert(item).second) fail("axis '" + key + "' lists '" + item + "' twice");
    }
    if (key == "scenario") {
      g.scenarios = items;
      g.scenario_paths.clear();
      for (const std::string& item : items) g.scenario_paths.push_back(resolved(grid_dir, item));
    } else if (key == "algo") {
      g.algorithms = items;
    } else if (key == "attack") {
      g.attacks = items;
    } else if (key == "arm") {
      for (const std::string& item : items) {
        if (item.find_first_of("/ \t") != std::string::npos) fail("arm '" + item + "' must be one word without '/'");
      }
      arm_axis = items;
    } else if (key == "seed") {
      std::set<std::uint64_t> seen;
      for (const std::string& item : items) {
        const auto dash = item.find('-', 1);
        std::uint64_t lo = 0, hi = 0;
        const bool ok = dash == std::string::npos
                            ? parse_u64(item, &lo) && (hi = lo, true)
                            : parse_u64(trim(item.substr(0, dash)), &lo) && parse_u64(trim(item.substr(dash + 1)), &hi) && lo <= hi;
        if (!ok) fail("seed '" + item + "' is not a non-negative integer or a range such as 1-8");
        if (hi - lo >= 100000) fail("seed range '" + item + "' has more than 100000 seeds");
        for (std::uint64_t s = lo;; ++s) {
          if (!seen.insert(s).second) fail("seed " + std::to_string(s) + " is listed twice");
          g.seeds.push_back(s);
          if (s == hi) break;
        }
      }
    } else {
      fail("unknown axis '" + key + "'; the axes are scenario, algo, attack (or arm), seed");
    }
  }
  line_no = 0;
  auto need = [&](bool present, const char* axis) {
    if (!present) {
      throw InputError("grid file '" + path + "': axis '" + axis + "' is missing; list its values under [axes], e.g. " + axis +
                       " = ...");
    }
  };
  need(!g.scenarios.empty(), "scenario");
  need(!g.algorithms.empty(), "algo");
  const std::string where = "grid file '" + path + "': ";
  if (!arm_axis.empty() && !g.attacks.empty()) {
    throw InputError(where + "it has both an attack axis and an arm axis; each arm names its attack ([arm.<name>] attack = ...), "
                     "so drop the attack axis");
  }
  if (arm_axis.empty()) {
    need(!g.attacks.empty(), "attack");
    if (!arm_sections.empty()) throw InputError(where + "section [arm." + arm_sections.front().name + "] needs an arm axis: list the arms under [axes], arm = ...");
  }
  need(!g.seeds.empty(), "seed");
  for (const std::string& name : arm_axis) {
    const auto it = std::find_if(arm_sections.begin(), arm_sections.end(), [&](const Grid::Arm& a) { return a.name == name; });
    if (it == arm_sections.end()) throw InputError(where + "arm '" + name + "' has no [arm." + name + "] section naming its attack");
    if (it->attack.empty()) throw InputError(where + "[arm." + name + "] has no attack; add attack = benign, random, anti-correlated or human-like");
    for (const std::string& a : it->algorithms) {
      if (std::find(g.algorithms.begin(), g.algorithms.end(), a) == g.algorithms.end()) {
        throw InputError(where + "[arm." + name + "] algo lists '" + a + "', which the algo axis does not");
      }
    }
    g.arms.push_back(*it);
  }
  for (const Grid::Arm& a : arm_sections) {
    if (std::find(arm_axis.begin(), arm_axis.end(), a.name) == arm_axis.end()) {
      throw InputError(where + "section [arm." + a.name + "] is for an arm the arm axis does not list");
    }
  }
  for (const auto& [algo, settings] : g.train_by_algo) {
    if (std::find(g.algorithms.begin(), g.algorithms.end(), algo) == g.algorithms.end()) {
      throw InputError("grid file '" + path + "': section [train." + algo + "] is for an algorithm the algo axis does not list");
    }
  }
  std::set<std::string> names;
  for (const std::string& s : g.scenarios) {
    const std::string n = std::filesystem::path(s).lexically_normal().filename().string();
    if (n.empty() || n == "." || n == "..") throw InputError("grid file '" + path + "': scenario '" + s + "' names no folder");
    if (!names.insert(n).second) {
      throw InputError("grid file '" + path + "': two scenarios are both named '" + n + "'; run names must tell them apart");
    }
  }
  if (!has_out) g.out = "results/sweeps/" + g.name;
  if (!has_db) g.db = (std::filesystem::path(g.out) / "sweep.sqlite").string();
  return g;
}

std::vector<GridRun> expand(const Grid& g) {
  std::vector<GridRun> runs;
  for (std::size_t si = 0; si < g.scenarios.size(); ++si) {
    const std::string& scenario = g.scenarios[si];
    const std::string scenario_name = std::filesystem::path(scenario).lexically_normal().filename().string();
    for (const std::string& algo : g.algorithms) {
      std::vector<Setting> settings;
      const std::vector<Setting>* own = nullptr;
      for (const auto& [a, s] : g.train_by_algo) {
        if (a == algo) own = &s;
      }
      for (const Setting& s : g.train) {
        const bool replaced =
            own && std::any_of(own->begin(), own->end(), [&](const Setting& o) { return o.first == s.first; });
        if (!replaced) settings.push_back(s);
      }
      if (own) settings.insert(settings.end(), own->begin(), own->end());
      // The attack axis, or the arms that run for this algorithm (each with its own settings).
      struct Column {
        std::string label, attack, arm;
        std::vector<Setting> settings;
      };
      std::vector<Column> columns;
      if (g.arms.empty()) {
        for (const std::string& attack : g.attacks) columns.push_back({attack, attack, "", settings});
      }
      for (const Grid::Arm& a : g.arms) {
        if (!a.algorithms.empty() && std::find(a.algorithms.begin(), a.algorithms.end(), algo) == a.algorithms.end()) continue;
        Column c{a.name, a.attack, a.name, {}};
        for (const Setting& s : settings) {
          const bool replaced = std::any_of(a.settings.begin(), a.settings.end(), [&](const Setting& o) { return o.first == s.first; });
          if (!replaced) c.settings.push_back(s);
        }
        c.settings.insert(c.settings.end(), a.settings.begin(), a.settings.end());
        columns.push_back(std::move(c));
      }
      for (const Column& column : columns) {
        for (std::uint64_t seed : g.seeds) {
          GridRun r;
          r.task = static_cast<int>(runs.size());
          r.name = scenario_name + "-" + algo + "-" + column.label + "-s" + std::to_string(seed);
          r.scenario = scenario;
          r.scenario_path = si < g.scenario_paths.size() ? g.scenario_paths[si] : scenario;
          r.algorithm = algo;
          r.attack = column.attack;
          r.arm = column.arm;
          r.seed = seed;
          r.settings = column.settings;
          r.checkpoint_dir = (std::filesystem::path(g.out) / "runs" / r.name).string();
          r.log = (std::filesystem::path(g.out) / "logs" / (r.name + ".log")).string();
          runs.push_back(std::move(r));
        }
      }
    }
  }
  return runs;
}

std::string normalised(const Grid& g) {
  auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
  };
  auto settings = [](std::vector<Setting> v) {
    std::stable_sort(v.begin(), v.end(), [](const Setting& a, const Setting& b) { return a.first < b.first; });
    std::string out;
    for (const auto& [k, val] : v) out += k + " = " + val + "\n";
    return out;
  };
  std::string seeds;
  for (std::uint64_t s : g.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  std::string out = "[sweep]\nname = " + g.name + "\neval-episodes = " + std::to_string(g.eval_episodes) + "\n[axes]\nscenario = " +
                    list(g.scenarios) + "\nalgo = " + list(g.algorithms) + "\nattack = " + list(g.attacks) + "\nseed = " + seeds +
                    "\n[train]\n" + settings(g.train);
  auto by_algo = g.train_by_algo;
  std::sort(by_algo.begin(), by_algo.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [algo, s] : by_algo) out += "[train." + algo + "]\n" + settings(s);
  // Arms (a grid without them normalises as before: its hash is unchanged).
  if (!g.arms.empty()) {
    std::vector<std::string> names;
    for (const Grid::Arm& a : g.arms) names.push_back(a.name);
    out += "[axes]\narm = " + list(names) + "\n";
    auto arms = g.arms;
    std::sort(arms.begin(), arms.end(), [](const Grid::Arm& a, const Grid::Arm& b) { return a.name < b.name; });
    for (const Grid::Arm& a : arms) {
      out += "[arm." + a.name + "]\nattack = " + a.attack + "\nalgo = " + list(a.algorithms) + "\n" + settings(a.settings);
    }
  }
  return out;
}

std::string grid_hash(const Grid& g) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(normalised(g))));
  return buf;
}

std::vector<std::string> train_args(const Grid& g, const GridRun& r) {
  // The run's checkpoints go to <checkpoint-dir>/<run name>/ = r.checkpoint_dir.
  std::vector<std::string> args = {"--scenario", r.scenario_path, "--algo", r.algorithm, "--attack", r.attack,
                                   "--seed", std::to_string(r.seed), "--db", g.db, "--checkpoint-dir",
                                   (std::filesystem::path(g.out) / "runs").string(), "--run-name", r.name};
  for (const auto& [k, v] : r.settings) args.push_back("--" + k + "=" + v);
  return args;
}

Action next_action(const Grid& g, const RunFacts& f) {
  if (f.lock_held || f.eval_lock_held) return Action::Busy;
  const bool eval_done = g.eval_episodes == 0 || f.eval_status == "completed";
  if (f.train_status == "completed" && eval_done) return Action::Done;
  if (f.failures > g.retries) return Action::GaveUp;
  if (f.train_status.empty()) return Action::Train;
  if (f.train_status == "completed") return Action::Eval;
  // running (with no process holding it: killed), interrupted or failed
  return f.checkpoint_exists ? Action::Resume : Action::Train;
}

std::string state_label(const Grid& g, const RunFacts& f) {
  switch (next_action(g, f)) {
    case Action::Done: return "done";
    case Action::Busy: return "running";
    case Action::GaveUp: return "gave-up";
    // An eval row left 'running' while no process holds its lock was killed.
    case Action::Eval:
      return f.eval_status.empty() ? "eval-pending" : f.eval_status == "running" ? "eval-killed" : "eval-" + f.eval_status;
    case Action::Train:
    case Action::Resume:
      if (f.train_status.empty()) return f.failures > 0 ? "failed" : "pending";
      if (f.train_status == "running") return "killed";
      return f.train_status;  // interrupted, failed
  }
  return "?";
}

std::string checkpoint_of(const GridRun& run) {
  return (std::filesystem::path(run.checkpoint_dir) / ("latest-" + run.algorithm + ".ckpt")).string();
}

}  // namespace starling::sweep
