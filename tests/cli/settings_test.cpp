// Every setting is one row of its Def's table (core/setting.hpp): this walks the tables of every
// Def `starling train` takes (TrainDef, PpoDef, LcfDef, EnvDef, VehicleDef, AttackDef) and checks
// each surface against the row: --help lists the flag once with its whole help (wrapped between
// words), the flag and the INI key refuse each bound's outside neighbour with the one message
// format and accept the inside ones, and a run's stored config_ini holds every key once with its
// default and reads back through --config. The Python surface is tests/python/test_settings.py.
#ifdef STARLING_CLI_TRAIN
#include "attack/attacker.hpp"
#include "cli/cli_support.hpp"
#include "env/environment.hpp"
#include "learn/trainer.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <type_traits>

namespace starling::cli_test {
namespace {

struct Row {
  std::string table;
  SettingInfo info;
  double def = 0;
  bool is_bool = false;
};

#define STARLING_TEST_ROW(field, type, def, key, py, unit, range, help)                                       \
  rows.push_back(Row{table, SettingInfo{key, py, unit, ::starling::Range::range, help, #type},                 \
                     static_cast<double>(def), std::is_same_v<type, bool>});

std::vector<Row> train_rows() {
  std::vector<Row> rows;
  std::string table = "TrainDef";
  STARLING_TRAIN_SETTINGS(STARLING_TEST_ROW)
  table = "PpoDef";
  STARLING_PPO_SETTINGS(STARLING_TEST_ROW)
  table = "LcfDef";
  STARLING_LCF_SETTINGS(STARLING_TEST_ROW)
  table = "EnvDef";
  STARLING_ENV_SETTINGS(STARLING_TEST_ROW)
  table = "VehicleDef";
  STARLING_VEHICLE_SETTINGS(STARLING_TEST_ROW)
  table = "AttackDef";
  STARLING_ATTACK_SETTINGS(STARLING_TEST_ROW)
  return rows;
}

// A double as text that reads back as exactly it.
std::string exact(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Whether v lies in the row's declared range, written here from the row's fields alone.
bool declared(const Row& r, double v) {
  const Range& g = r.info.range;
  if (!std::isfinite(v)) return false;
  if (g.has_off && v == g.off) return true;
  return (g.lo_open ? v > g.lo : v >= g.lo) && (g.hi_open ? v < g.hi : v <= g.hi);
}

struct Probe {
  std::string text;  // as given to the flag
  double value;
};

// The values on either side of each finite bound (and of the off value): integers one apart,
// doubles one ulp apart; an infinite upper bound of a double is probed with inf.
std::vector<Probe> neighbours(const Row& r) {
  const Range& g = r.info.range;
  const bool integer = r.info.integer();
  std::vector<Probe> out;
  auto add = [&](double v) {
    out.push_back({integer ? std::to_string(static_cast<long long>(v)) : exact(v), v});
  };
  auto around = [&](double b) {
    if (integer) {
      add(b - 1), add(b), add(b + 1);
    } else {
      add(std::nextafter(b, -INFINITY)), add(b), add(std::nextafter(b, INFINITY));
    }
  };
  if (std::isfinite(g.lo)) around(g.lo);
  if (std::isfinite(g.hi)) around(g.hi);
  else if (!integer && !std::isfinite(g.lo)) add(INFINITY);  // an unbounded double: finite only
  if (g.has_off) around(g.off);
  if (r.info.type == "std::uint64_t") {
    // boost reads "-1" into an unsigned as 2^64 - 1; only the lower bound is probed.
    std::erase_if(out, [](const Probe& p) { return p.value < -1; });
  }
  return out;
}

std::vector<std::string> dry_run(const std::string& scenario_dir, std::vector<std::string> extra) {
  std::vector<std::string> a{"train", "--dry-run", "--scenario", scenario_dir, "--attack", "random"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::string collapse(const std::string& text) {
  std::istringstream in(text);
  std::string word, out;
  while (in >> word) out += (out.empty() ? "" : " ") + word;
  return out;
}

TEST_F(Cli, EveryTrainSettingIsOneFlagInTheHelpWithItsWholeHelp) {
  const std::vector<Row> rows = train_rows();
  ASSERT_GE(rows.size(), 50u);
  const std::string scn = scenario("intersection");

  // --help: every row's flag once, its help whole (no word split by the wrapping), <= 100 columns.
  const Result help = run_starling({"train", "--help"}, work.path());
  ASSERT_EQ(help.exit_code, 0) << help;
  const std::string flat = collapse(help.out);
  for (const Row& r : rows) {
    const std::string flag = "--" + std::string(r.info.key) + " ";
    std::size_t count = 0;
    for (const std::string& line : lines_of(help.out)) {
      if (line.rfind("  " + flag, 0) == 0 || line == "  --" + std::string(r.info.key)) ++count;
    }
    EXPECT_EQ(count, 1u) << flag << " listed " << count << " times in\n" << help.out;
    EXPECT_NE(flat.find(collapse(std::string(r.info.help))), std::string::npos) << r.info.key << "'s help is not whole";
  }
  for (const std::string& line : lines_of(help.out)) {
    if (line.size() > 100) {
      EXPECT_EQ(line.find(' ', line.find_first_not_of(' ')), std::string::npos) << line;
    }
  }
  for (const char* section : {"Training loop:", "Scenario and environment:", "Attacker:", "PPO (every algorithm):",
                              "CoPO (--algo copo only):", "Network and precision:", "Output:"}) {
    EXPECT_NE(help.out.find(std::string("\n") + section + "\n"), std::string::npos) << section;
  }

}

TEST_F(Cli, EveryTrainSettingRefusesItsBoundsOutsideNeighboursOnEverySurface) {
  const std::vector<Row> rows = train_rows();
  const std::string scn = scenario("intersection");
  // Each bound's neighbours, as a flag and as an INI key: outside refused naming the flag in the
  // one format, inside accepted (all inside values of one side together).
  std::vector<std::string> low_inside, high_inside{"--dual-clip", "0"};
  std::size_t refused = 0;
  std::set<std::string> ini_checked;
  for (const Row& r : rows) {
    if (r.is_bool) {
      if (r.info.range.is_switch) continue;
      const std::string flag = "--" + std::string(r.info.key);
      expect_error(dry_run(scn, {flag, "maybe"}), {flag});
      continue;
    }
    const std::string flag = "--" + std::string(r.info.key), want = flag + " must be ";
    for (const Probe& p : neighbours(r)) {
      if (declared(r, p.value)) {
        const bool low = std::isfinite(r.info.range.lo) && std::fabs(p.value - r.info.range.lo) <= 1;
        (low ? low_inside : high_inside).insert((low ? low_inside : high_inside).end(), {flag, p.text});
        continue;
      }
      SCOPED_TRACE(r.table + " " + flag + " " + p.text);
      const Result e = expect_error(dry_run(scn, {flag, p.text}), {want, ", got "});
      // The INI key goes through the same parser and check: once per table (every key's
      // acceptance is the stored configuration's read-back, below).
      if (!ini_checked.count(r.table)) {
        ini_checked.insert(r.table);
        const fs::path ini = data / "bad.ini";
        write_text(ini, std::string(r.info.key) + " = " + p.text + "\n");
        const Result f = expect_error(dry_run(scn, {"--config", ini.string()}), {want, ", got "});
        EXPECT_EQ(e.err, f.err) << "flag and INI key refused differently";
      }
      ++refused;
    }
  }
  EXPECT_GE(refused, 50u);
  // A flag given twice is refused by boost, so each side keeps the last value of a flag only.
  auto dedupe = [](const std::vector<std::string>& args) {
    std::map<std::string, std::string> last;
    std::vector<std::string> order;
    for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
      if (!last.count(args[i])) order.push_back(args[i]);
      last[args[i]] = args[i + 1];
    }
    std::vector<std::string> out;
    for (const auto& k : order) out.insert(out.end(), {k, last[k]});
    return out;
  };
  for (const auto& side : {dedupe(low_inside), dedupe(high_inside)}) {
    const Result ok = run_starling(dry_run(scn, side), work.path());
    EXPECT_EQ(ok.exit_code, 0) << ok;
  }
}

TEST_F(Cli, EveryTrainSettingIsStoredOnceWithItsDefaultAndReadsBack) {
  const std::vector<Row> rows = train_rows();
  const std::string scn = scenario("intersection");

  // The stored configuration: every row's key once, with its default, and it reads back.
  const Result run = run_starling({"train", "--scenario", scn, "--agents", "2", "--horizon", "20", "--env-steps", "16",
                                   "--steps-per-iteration", "16", "--minibatch", "16", "--epochs", "1", "--hidden", "8",
                                   "--db", db, "--checkpoint-dir", work / "ck"},
                                  work.path());
  ASSERT_EQ(run.exit_code, 0) << run;
  const std::string ini = Db(db).one("SELECT config_ini FROM runs");
  const std::map<std::string, std::string> given = {{"agents", "2"}, {"horizon", "20"}, {"env-steps", "16"},
                                                    {"steps-per-iteration", "16"}, {"minibatch", "16"},
                                                    {"epochs", "1"}, {"hidden", "8"}};
  for (const Row& r : rows) {
    const std::string key(r.info.key);
    std::size_t count = 0;
    std::string value;
    for (const std::string& line : lines_of(ini)) {
      if (line.rfind(key + " = ", 0) == 0) ++count, value = line.substr(key.size() + 3);
    }
    EXPECT_EQ(count, 1u) << key << " in\n" << ini;
    if (given.count(key)) {
      EXPECT_EQ(value, given.at(key)) << key;
    } else if (r.is_bool) {
      EXPECT_EQ(value, r.def != 0 ? "true" : "false") << key;
    } else if (r.info.integer()) {
      EXPECT_EQ(value, std::to_string(static_cast<long long>(r.def))) << key;
    } else if (!value.empty()) {
      EXPECT_EQ(std::stod(value), r.def) << key << " = " << value;
    }
  }
  const fs::path stored = data / "stored.ini";
  write_text(stored, ini);
  const Result back = run_starling({"train", "--dry-run", "--config", stored.string()}, work.path());
  EXPECT_EQ(back.exit_code, 0) << back;
}

}  // namespace
}  // namespace starling::cli_test
#endif
