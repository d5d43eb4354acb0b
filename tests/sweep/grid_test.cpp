// Grid files: parsing, refusals, expansion order and names, the normalised text and its hash,
// and the decision table of what a sweep does next with a run.
#include "sweep/grid.hpp"

#include "core/errors.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace starling;
using namespace starling::sweep;

// A grid file in a temporary directory of its own (removed with it).
class GridFile {
 public:
  explicit GridFile(const std::string& text, const std::string& name = "g.ini") : path_(dir_.file(name)) {
    std::ofstream(path_) << text;
  }
  const std::string& path() const { return path_; }

 private:
  starling::testing::TempDir dir_{"starling_grid"};
  std::string path_;
};

const char* kGrid = R"(# a comment
[sweep]
name = demo
retries = 2

[axes]
scenario = sumo_scenarios/intersection, sumo_scenarios/roundabout
algo = ippo-local, copo   # trailing comment
attack = benign, random
seed = 1-2, 7

[train]
env-steps = 1000
lr = 0.0003
sumo-option = --a=1
sumo-option = --b=2

[train.copo]
env-steps = 800
)";

// The message of the InputError read_grid throws for `text`, or "" when it accepts it.
std::string refusal(const std::string& text) {
  GridFile f(text);
  try {
    read_grid(f.path());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Grid, ReadsAxesSettingsAndDefaults) {
  GridFile f(kGrid);
  const Grid g = read_grid(f.path());
  EXPECT_EQ(g.name, "demo");
  EXPECT_EQ(g.retries, 2);
  EXPECT_EQ(g.eval_episodes, 0);
  EXPECT_EQ(g.out, "results/sweeps/demo");
  EXPECT_EQ(g.db, "results/sweeps/demo/sweep.sqlite");
  EXPECT_EQ(g.scenarios, (std::vector<std::string>{"sumo_scenarios/intersection", "sumo_scenarios/roundabout"}));
  EXPECT_EQ(g.algorithms, (std::vector<std::string>{"ippo-local", "copo"}));
  EXPECT_EQ(g.seeds, (std::vector<std::uint64_t>{1, 2, 7}));
  ASSERT_EQ(g.train.size(), 4u);
  EXPECT_EQ(g.train[3], (Setting{"sumo-option", "--b=2"}));
  ASSERT_EQ(g.train_by_algo.size(), 1u);
  EXPECT_EQ(g.train_by_algo[0].first, "copo");
}

TEST(Grid, ExpandsInTaskOrderWithStableNamesAndPerAlgorithmSettings) {
  GridFile f(kGrid);
  const Grid g = read_grid(f.path());
  const std::vector<GridRun> runs = expand(g);
  ASSERT_EQ(runs.size(), 2u * 2u * 2u * 3u);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].task, static_cast<int>(i));
  // Seeds innermost, then attacks, algorithms, scenarios.
  EXPECT_EQ(runs[0].name, "intersection-ippo-local-benign-s1");
  EXPECT_EQ(runs[2].name, "intersection-ippo-local-benign-s7");
  EXPECT_EQ(runs[3].name, "intersection-ippo-local-random-s1");
  EXPECT_EQ(runs[6].name, "intersection-copo-benign-s1");
  EXPECT_EQ(runs[12].name, "roundabout-ippo-local-benign-s1");
  EXPECT_EQ(runs[23].name, "roundabout-copo-random-s7");
  EXPECT_EQ(runs[23].checkpoint_dir, "results/sweeps/demo/runs/roundabout-copo-random-s7");
  EXPECT_EQ(runs[23].log, "results/sweeps/demo/logs/roundabout-copo-random-s7.log");
  // [train.copo] replaces env-steps for copo runs only; repeated keys stay repeated.
  auto value = [](const GridRun& r, const std::string& key) {
    std::string out;
    for (const auto& [k, v] : r.settings) {
      if (k == key) out += (out.empty() ? "" : "|") + v;
    }
    return out;
  };
  EXPECT_EQ(value(runs[0], "env-steps"), "1000");
  EXPECT_EQ(value(runs[6], "env-steps"), "800");
  EXPECT_EQ(value(runs[6], "lr"), "0.0003");
  EXPECT_EQ(value(runs[6], "sumo-option"), "--a=1|--b=2");
  const std::vector<std::string> args = train_args(g, runs[6]);
  // The scenario relative to the grid file's folder; the default out relative to the working
  // directory; train writes the run's checkpoints to <checkpoint-dir>/<run name>/ = checkpoint_dir.
  const std::string grid_dir = std::filesystem::path(f.path()).parent_path().string();
  EXPECT_EQ(runs[6].scenario, "sumo_scenarios/intersection");
  EXPECT_EQ(runs[6].scenario_path, grid_dir + "/sumo_scenarios/intersection");
  EXPECT_EQ(runs[6].checkpoint_dir, "results/sweeps/demo/runs/intersection-copo-benign-s1");
  const std::vector<std::string> head = {"--scenario", grid_dir + "/sumo_scenarios/intersection", "--algo", "copo", "--attack",
                                         "benign", "--seed", "1", "--db", "results/sweeps/demo/sweep.sqlite",
                                         "--checkpoint-dir", "results/sweeps/demo/runs", "--run-name",
                                         "intersection-copo-benign-s1"};
  ASSERT_GE(args.size(), head.size());
  EXPECT_EQ(std::vector<std::string>(args.begin(), args.begin() + static_cast<long>(head.size())), head);
  EXPECT_NE(std::find(args.begin(), args.end(), "--env-steps=800"), args.end());
}

TEST(Grid, HashIgnoresWhereResultsGoAndKeyOrderButNotWhatMakesThem) {
  GridFile a(kGrid);
  std::string moved = kGrid;
  moved.replace(moved.find("retries = 2"), 11, "retries = 0\nout = elsewhere\ndb = x.sqlite");
  // Settings in another order: the same sweep.
  std::string reordered = moved;
  reordered.replace(reordered.find("env-steps = 1000\nlr = 0.0003"), 28, "lr = 0.0003\nenv-steps = 1000");
  GridFile b(reordered);
  EXPECT_EQ(grid_hash(read_grid(a.path())), grid_hash(read_grid(b.path())));
  EXPECT_EQ(grid_hash(read_grid(a.path())).size(), 16u);
  // Another seed, another axis order or another setting: another grid.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"seed = 1-2, 7", "seed = 1-3, 7"}, {"attack = benign, random", "attack = random, benign"},
           {"lr = 0.0003", "lr = 0.0004"}, {"env-steps = 800", "env-steps = 801"}}) {
    std::string changed = kGrid;
    changed.replace(changed.find(from), from.size(), to);
    GridFile c(changed);
    EXPECT_NE(grid_hash(read_grid(a.path())), grid_hash(read_grid(c.path()))) << from << " -> " << to;
  }
  // The hash is FNV-1a 64 of the normalised text, computed here independently.
  const std::string text = normalised(read_grid(a.path()));
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(grid_hash(read_grid(a.path())), hex);
  EXPECT_NE(text.find("seed = 1, 2, 7"), std::string::npos) << text;
}

TEST(Grid, BadGridsAreRefusedNamingLineAndFix) {
  const std::string axes = "[axes]\nscenario = s\nalgo = ippo\nattack = benign\nseed = 1\n";
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"[axes]\nalgo = ippo\nattack = benign\nseed = 1\n", "axis 'scenario' is missing"},
      {"[axes]\nscenario = s\nalgo =\nattack = benign\nseed = 1\n", "axis 'algo' has an empty value"},
      {"[axes]\nscenario = s\nalgo = ippo,,copo\nattack = benign\nseed = 1\n", "line 3: axis 'algo' has an empty value"},
      {"[axes]\nscenario = s\nalgo = ippo, ippo\nattack = benign\nseed = 1\n", "lists 'ippo' twice"},
      {"[axes]\nscenario = s\nalgo = ippo\nattack = benign\nseed = -1\n", "seed '-1' is not a non-negative integer"},
      {"[axes]\nscenario = s\nalgo = ippo\nattack = benign\nseed = 3-1\n", "seed '3-1'"},
      {"[axes]\nscenario = s\nalgo = ippo\nattack = benign\nseed = 1, 1\n", "lists '1' twice"},
      {"[axes]\nscenario = s\nalgo = ippo\nattack = benign\nseed = 1-2, 2\n", "seed 2 is listed twice"},
      {axes + "colour = red\n", "unknown axis 'colour'"},
      {axes + "[trian]\nlr = 1\n", "unknown section [trian]"},
      {axes + "[sweep]\njobs = 4\n", "unknown [sweep] key 'jobs'"},
      {axes + "[sweep]\nretries = many\n", "retries must be an integer"},
      {axes + "[train]\nseed = 3\n", "[train] seed is set by the sweep"},
      {axes + "[train]\ndb = x.sqlite\n", "[train] db is set by the sweep"},
      {axes + "[train]\nlog-csv = x.csv\n", "[train] log-csv would be the same for every run of the grid; remove it"},
      {axes + "[train.ippo]\nrun = 3\n", "[train.ippo] run would be the same for every run"},
      {axes + "[train.copo]\nlr = 1\n", "[train.copo] is for an algorithm the algo axis does not list"},
      {axes + "[train]\njust words\n", "line 7: expected `key = value`"},
      {"lr = 1\n" + axes, "line 1: 'lr' stands before any section"},
      {"[axes]\nscenario = a/x, b/x\nalgo = ippo\nattack = benign\nseed = 1\n", "both named 'x'"},
  };
  for (const Case& c : cases) {
    const std::string msg = refusal(c.text);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "grid:\n" << c.text << "message: " << msg;
    EXPECT_NE(msg.find("grid file '"), std::string::npos) << msg;
  }
  EXPECT_EQ(refusal(axes), "");
  EXPECT_NE(refusal("").find("missing"), std::string::npos);
  try {
    read_grid("/nonexistent/grid.ini");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos);
  }
}

// Arms: named attacks with settings of their own, replacing the attack axis; an arm may run for
// some algorithms only; its keys replace [train] and [train.<algo>] keys of the same name.
TEST(Grid, ArmsCarryTheirOwnAttackAndSettings) {
  GridFile f(R"([sweep]
name = dose
[axes]
scenario = s/intersection
algo = ippo-local, copo
arm = benign, anti-t0, persistent-x3
seed = 1-2
[train]
env-steps = 300
attack-threshold = 4
[train.copo]
env-steps = 200
[arm.benign]
attack = benign
[arm.anti-t0]
attack = anti-correlated
attack-threshold = 0
[arm.persistent-x3]
attack = human-like
algo = ippo-local
attack-target = persistent
attackers = 3
attack-threshold = 0
)");
  const Grid g = read_grid(f.path());
  ASSERT_EQ(g.arms.size(), 3u);
  const std::vector<GridRun> runs = expand(g);
  // ippo-local: 3 arms x 2 seeds; copo: the two arms not restricted to ippo-local.
  ASSERT_EQ(runs.size(), 10u);
  EXPECT_EQ(runs[0].name, "intersection-ippo-local-benign-s1");
  EXPECT_EQ(runs[2].name, "intersection-ippo-local-anti-t0-s1");
  EXPECT_EQ(runs[2].attack, "anti-correlated");
  EXPECT_EQ(runs[2].arm, "anti-t0");
  EXPECT_EQ(runs[5].name, "intersection-ippo-local-persistent-x3-s2");
  EXPECT_EQ(runs[5].attack, "human-like");
  EXPECT_EQ(runs[6].name, "intersection-copo-benign-s1");
  EXPECT_EQ(runs[9].name, "intersection-copo-anti-t0-s2");
  for (const GridRun& r : runs) EXPECT_EQ(r.task, &r - runs.data());
  auto value = [](const GridRun& r, const std::string& key) {
    std::string out;
    int n = 0;
    for (const auto& [k, v] : r.settings) {
      if (k == key) {
        out = v;
        ++n;
      }
    }
    EXPECT_LE(n, 1) << key << " of " << r.name << " appears " << n << " times";
    return out;
  };
  EXPECT_EQ(value(runs[0], "attack-threshold"), "4");
  EXPECT_EQ(value(runs[2], "attack-threshold"), "0");
  EXPECT_EQ(value(runs[4], "attackers"), "3");
  EXPECT_EQ(value(runs[4], "attack-target"), "persistent");
  EXPECT_EQ(value(runs[9], "env-steps"), "200");
  EXPECT_EQ(value(runs[9], "attack-threshold"), "0");
  // The train arguments carry the arm's attack and settings.
  const std::vector<std::string> args = train_args(g, runs[4]);
  EXPECT_NE(std::find(args.begin(), args.end(), "human-like"), args.end());
  EXPECT_NE(std::find(args.begin(), args.end(), "--attackers=3"), args.end());
  // An arm's settings are part of the grid's identity; a grid without arms hashes as before.
  std::string text = normalised(g);
  EXPECT_NE(text.find("[arm.persistent-x3]\nattack = human-like\nalgo = ippo-local\n"), std::string::npos) << text;
  GridFile no_arms(kGrid);
  EXPECT_EQ(normalised(read_grid(no_arms.path())).find("arm"), std::string::npos);
}

TEST(Grid, BadArmsAreRefused) {
  const std::string base = "[axes]\nscenario = s\nalgo = ippo\nseed = 1\n";
  struct Case {
    std::string text, expect;
  } cases[] = {
      {base + "attack = benign\narm = a\n[arm.a]\nattack = benign\n", "both an attack axis and an arm axis"},
      {base + "arm = a\n", "arm 'a' has no [arm.a] section"},
      {base + "arm = a\n[arm.a]\nlr = 1\n", "[arm.a] has no attack"},
      {base + "arm = a\n[arm.a]\nattack = benign, random\n", "attack names one attack"},
      {base + "arm = a\n[arm.a]\nattack = benign\nalgo = copo\n", "[arm.a] algo lists 'copo'"},
      {base + "arm = a\n[arm.a]\nattack = benign\n[arm.b]\nattack = random\n", "[arm.b] is for an arm the arm axis does not list"},
      {base + "attack = benign\n[arm.a]\nattack = benign\n", "needs an arm axis"},
      {base + "arm = a\n[arm.a]\nattack = benign\nseed = 2\n", "[arm.a] seed is set by the sweep"},
      {base + "arm = a\n[arm.a]\nattack = benign\n[arm.a]\nattack = random\n", "[arm.a] appears twice"},
  };
  for (const Case& c : cases) {
    const std::string msg = refusal(c.text);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "grid:\n" << c.text << "message: " << msg;
  }
}

// Every path a grid file writes (scenarios, [sweep] out and db) is relative to the grid file's
// folder, joined and normalised lexically; absolute ones stay; the default out and db (not written
// in the file) stay relative to the working directory. The hash is of the grid as written.
TEST(Grid, PathsWrittenInTheFileAreRelativeToItsFolder) {
  const std::string text =
      "[sweep]\nname = rel\nout = ../results/rel\ndb = ../stores/rel.sqlite\n[axes]\n"
      "scenario = ../sumo_scenarios/intersection, /abs/where/roundabout, here\nalgo = ippo\nattack = benign\nseed = 1\n";
  GridFile f(text);
  const std::filesystem::path dir = std::filesystem::path(f.path()).parent_path();
  const Grid g = read_grid(f.path());
  const std::string up = dir.parent_path().string();  // dir + "/.." normalised
  EXPECT_EQ(g.out, up + "/results/rel");
  EXPECT_EQ(g.db, up + "/stores/rel.sqlite");
  EXPECT_EQ(g.scenarios, (std::vector<std::string>{"../sumo_scenarios/intersection", "/abs/where/roundabout", "here"}));
  EXPECT_EQ(g.scenario_paths, (std::vector<std::string>{up + "/sumo_scenarios/intersection", "/abs/where/roundabout",
                                                        dir.string() + "/here"}));
  const std::vector<GridRun> runs = expand(g);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name, "intersection-ippo-benign-s1");
  EXPECT_EQ(runs[1].scenario_path, "/abs/where/roundabout");
  EXPECT_EQ(runs[2].checkpoint_dir, up + "/results/rel/runs/here-ippo-benign-s1");
  EXPECT_EQ(train_args(g, runs[0])[1], up + "/sumo_scenarios/intersection");
  // A grid given by a relative path: its paths come out relative to the working directory, as
  // they would be written from it (configs/smoke.ini's ../sumo_scenarios/intersection ->
  // sumo_scenarios/intersection).
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.parent_path());
  const Grid rel = read_grid(dir.filename().string() + "/g.ini");
  std::filesystem::current_path(cwd);
  EXPECT_EQ(rel.scenario_paths[0], "sumo_scenarios/intersection");
  EXPECT_EQ(rel.scenario_paths[2], dir.filename().string() + "/here");
  EXPECT_EQ(rel.out, "results/rel");
  // Without out and db in the file: the defaults, relative to the working directory.
  GridFile d("[axes]\nscenario = x\nalgo = ippo\nattack = benign\nseed = 1\n");
  EXPECT_EQ(read_grid(d.path()).out, "results/sweeps/g");
  EXPECT_EQ(read_grid(d.path()).db, "results/sweeps/g/sweep.sqlite");
  // The same text in another folder is the same grid (the hash is of what is written).
  GridFile other(text);
  EXPECT_EQ(grid_hash(read_grid(other.path())), grid_hash(g));
}

TEST(Grid, NextActionCoversEveryStateOfARun) {
  Grid g;
  g.retries = 1;
  g.eval_episodes = 2;
  struct Case {
    RunFacts f;
    Action want;
    std::string label;
  } cases[] = {
      {{"", "", false, false, 0}, Action::Train, "pending"},
      {{"", "", false, false, 1}, Action::Train, "failed"},         // failed before it recorded a run
      {{"", "", false, false, 2}, Action::GaveUp, "gave-up"},       // failures > retries
      {{"running", "", true, true, 0}, Action::Busy, "running"},    // another process holds its lock
      {{"running", "", true, false, 0}, Action::Resume, "killed"},  // nobody holds it: it was killed
      {{"running", "", false, false, 0}, Action::Train, "killed"},  // killed before its first checkpoint
      {{"interrupted", "", true, false, 0}, Action::Resume, "interrupted"},
      {{"failed", "", true, false, 1}, Action::Resume, "failed"},
      {{"failed", "", true, false, 2}, Action::GaveUp, "gave-up"},
      {{"completed", "", true, false, 0}, Action::Eval, "eval-pending"},
      {{"completed", "running", true, false, 0}, Action::Eval, "eval-killed"},  // an eval that was killed (no lock held)
      {{"completed", "running", true, false, 0, true}, Action::Busy, "running"},  // an eval that runs now (its lock held)
      {{"completed", "failed", true, false, 2}, Action::GaveUp, "gave-up"},
      {{"completed", "completed", true, false, 0}, Action::Done, "done"},
      {{"completed", "completed", true, false, 5}, Action::Done, "done"},  // done is done, whatever came before
  };
  for (const Case& c : cases) {
    EXPECT_EQ(next_action(g, c.f), c.want) << c.label;
    EXPECT_EQ(state_label(g, c.f), c.label);
  }
  g.eval_episodes = 0;
  EXPECT_EQ(next_action(g, {"completed", "", true, false, 0}), Action::Done);
}

}  // namespace
