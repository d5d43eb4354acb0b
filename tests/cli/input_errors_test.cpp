// Every bad input to `starling` ends with one clear "starling ...: error: ..." message naming what
// is wrong, exit status 2, and no result: no database file, nothing new in the working directory.
#include "cli/cli_support.hpp"

namespace starling::cli_test {
namespace {

TEST_F(Cli, ErrorUnknownSubcommand) {
  const Result r = expect_error({"frobnicate"}, {"unknown command 'frobnicate'"});
  EXPECT_EQ(r.err.rfind("starling: error: ", 0), 0u) << r;
}

TEST_F(Cli, ErrorNoSubcommandPrintsUsage) {
  const Result r = run_starling({}, work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("usage: starling <command>"), std::string::npos) << r;
}

TEST_F(Cli, ErrorUnknownOption) {
  expect_error(simulate(scenario("intersection"), {"--bogus-flag", "3"}), {"--bogus-flag", "starling simulate: error: "});
}

TEST_F(Cli, ErrorUnknownDriver) {
  expect_error(simulate(scenario("intersection"), {"--driver", "warp-drive"}), {"unknown driver 'warp-drive'", "lane-keeper"});
}

TEST_F(Cli, ErrorUnknownAttack) {
  expect_error(simulate(scenario("intersection"), {"--attack", "nuke"}), {"unknown attack action 'nuke'", "human-like"});
}

TEST_F(Cli, ErrorUnknownScenarioAction) {
  expect_error({"scenario", "inspect", scenario("intersection")}, {"unknown scenario action 'inspect'"});
}

TEST_F(Cli, ErrorMissingScenario) {
  expect_error({"simulate", "--db", db}, {"--scenario", "required"});
}

TEST_F(Cli, ErrorScenarioDirMissing) {
  const std::string dir = data / "no_such_scenario";
  expect_error(simulate(dir), {"'" + dir + "' does not exist"});
}

TEST_F(Cli, ErrorScenarioWithoutManifest) {
  const fs::path dir = copy_scenario(data, "intersection");
  fs::remove(dir / "scenario.ini");
  expect_error(simulate(dir.string()), {(dir / "scenario.ini").string(), "is missing"});
}

TEST_F(Cli, ErrorManifestUnknownKey) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "horizon = 1000", "horizon = 1000\ncolour = red");
  expect_error(simulate(dir.string()), {(dir / "scenario.ini").string(), "colour"});
}

TEST_F(Cli, ErrorManifestMissingAgents) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "agents = 30", "");
  expect_error(simulate(dir.string()), {(dir / "scenario.ini").string(), "agents", "required"});
}

TEST_F(Cli, ErrorManifestZeroAgents) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "agents = 30", "agents = 0");
  expect_error(simulate(dir.string()), {"agents must be at least 1, got 0"});
}

TEST_F(Cli, ErrorManifestNetMissing) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "net = intersection.net.xml", "net = nowhere.net.xml");
  expect_error(simulate(dir.string()), {"net file", "nowhere.net.xml", "does not exist"});
}

TEST_F(Cli, ErrorManifestSpawnLaneNotInNet) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "lanes = in_n_0 ", "lanes = in_q_7 ");
  const Result r = expect_error(simulate(dir.string()), {"spawn lane 'in_q_7' is not in the net"});
  EXPECT_EQ(r.err.find("in_n_0'"), std::string::npos) << "only the bad lane is named\n" << r;
}

TEST_F(Cli, ErrorGarbageNet) {
  const fs::path dir = copy_scenario(data, "intersection");
  write_text(dir / "intersection.net.xml", "<net version=\"1.20\"><edge id=\"x\" <<< this is not XML &&&\n");
  // SUMO prints its own diagnostics first; ours must follow exactly once.
  expect_error(simulate(dir.string()), {"SUMO could not start", (dir / "intersection.sumocfg").string(), (dir / "intersection.net.xml").string()}, true);
}

TEST_F(Cli, ErrorConfigMissing) {
  const std::string cfg = data / "absent.ini";
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"config file '" + cfg + "' cannot be read"});
}

TEST_F(Cli, ErrorConfigUnknownKey) {
  const std::string cfg = data / "bad.ini";
  write_text(cfg, "episodes = 1\nwarp-factor = 9\n");
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"config file '" + cfg + "'", "warp-factor"});
}

TEST_F(Cli, ErrorConfigBadValue) {
  const std::string cfg = data / "bad.ini";
  write_text(cfg, "episodes = many\n");
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"config file '" + cfg + "'", "episodes"});
}

TEST_F(Cli, ErrorConfigKeyOfAnotherSection) {
  // Keys under [simulate] are simulate's; keys under another section are not.
  const std::string cfg = data / "sections.ini";
  write_text(cfg, "[simulate]\nepisodes = 1\n[train]\niterations = 5\n");
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"config file '" + cfg + "'", "train.iterations"});
}

TEST_F(Cli, ErrorConfigSectionValueChecked) {
  const std::string cfg = data / "sections.ini";
  write_text(cfg, "# own section\n[simulate]\nepisodes = 0\n");
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"--episodes must be at least 1, got 0"});
}

TEST_F(Cli, ErrorZeroEpisodes) {
  expect_error(simulate(scenario("intersection"), {"--episodes", "0"}), {"--episodes must be at least 1, got 0"});
}

TEST_F(Cli, ErrorNonNumericEpisodes) {
  expect_error(simulate(scenario("intersection"), {"--episodes", "two"}), {"episodes", "two"});
}

TEST_F(Cli, ErrorNegativeNeighbourRadius) {
  expect_error(simulate(scenario("intersection"), {"--neighbour-radius", "-1"}), {"--neighbour-radius must be a finite number > 0, got -1"});
}

TEST_F(Cli, ErrorBadFrictionMu) {
  for (const char* mu : {"-0.1", "2.5", "nan", "inf"}) {
    expect_error(simulate(scenario("intersection"), {"--friction-mu", mu}), {"--friction-mu must be 0 (off) or in (0, 2]"});
  }
  expect_error(simulate(scenario("intersection"), {"--friction-mu", "grippy"}), {"friction-mu", "grippy"});
  const std::string cfg = data / "mu.ini";
  write_text(cfg, "friction-mu = 3\n");
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"--friction-mu must be 0 (off)", "got 3"});
}

TEST_F(Cli, ErrorTooManyAgents) {
  // intersection: 8 spawn lanes x 6 slots = 48.
  expect_error(simulate(scenario("intersection"), {"--agents", "49"}), {"agents = 49", "only 48 spawn slots"});
}

TEST_F(Cli, ErrorNegativeAttackRadius) {
  expect_error(simulate(scenario("intersection"), {"--attack", "random", "--attack-radius", "-1"}), {"--attack-radius", "-1"});
}

TEST_F(Cli, ErrorNegativeAttackThreshold) {
  expect_error(simulate(scenario("intersection"), {"--attack", "random", "--attack-threshold", "-1"}), {"--attack-threshold", "-1"});
}

TEST_F(Cli, ErrorAttackWeightAboveOne) {
  expect_error(simulate(scenario("intersection"), {"--attack", "human-like", "--attack-weight", "1.5"}),
               {"--attack-weight", "1.5", "[0, 1]"});
}

TEST_F(Cli, ErrorMoreAttackersThanAgents) {
  // The manifest's 30 agents.
  expect_error(simulate(scenario("intersection"), {"--attack", "random", "--attackers", "31"}), {"--attackers", "31", "30"});
}

TEST_F(Cli, ErrorUnknownAttackTarget) {
  expect_error(simulate(scenario("intersection"), {"--attack", "random", "--attack-target", "everyone"}), {"'everyone'"});
}

TEST_F(Cli, ErrorSumoOptionsTheTestbedOwns) {
  // Each would hang (TraCI server), desynchronise SUMO from the environment, write outside the run
  // or replace the manifest's files; both the "--key value" and "--key=value" forms are refused.
  const std::vector<std::pair<std::string, std::string>> owned = {
      {"--remote-port", "8813"}, {"--num-clients", "2"},  {"--step-length", "0.2"},       {"--begin", "5"},
      {"--end", "100"},          {"--save-configuration", "x.sumocfg"}, {"--save-template", "t.xml"},
      {"--seed", "3"},           {"--net-file", "other.net.xml"},       {"-c", "other.sumocfg"}};
  for (const auto& [key, value] : owned) {
    SCOPED_TRACE(key);
    expect_error(simulate(scenario("intersection"), {"--sumo-option=" + key + "=" + value}), {"--sumo-option " + key, "is refused"});
    expect_error(simulate(scenario("intersection"), {"--sumo-option=" + key, "--sumo-option=" + value}), {"--sumo-option " + key + " is refused"});
  }
  EXPECT_FALSE(fs::exists(work / "x.sumocfg"));
  EXPECT_FALSE(fs::exists(work / "t.xml"));
}

TEST_F(Cli, ErrorNegativeSeed) {
  expect_error(simulate(scenario("intersection"), {"--seed", "-1"}), {"--seed must be a non-negative integer, got -1"});
  const std::string cfg = data / "seed.ini";
  write_text(cfg, "seed = -7\n");
  expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"--seed must be a non-negative integer, got -7"});
}

TEST_F(Cli, ErrorStrayPositionalWord) {
  expect_error(simulate(scenario("intersection"), {"fast"}), {"unexpected argument 'fast'"});
}

TEST_F(Cli, ErrorConfigIsADirectory) {
  expect_error(simulate(scenario("intersection"), {"--config", data.path().string()}),
               {"config file '" + data.path().string() + "' is a directory"});
}

TEST_F(Cli, ConfigWithByteOrderMarkReadsItsFirstKey) {
  // With the BOM kept, the first key would be "\xEF\xBB\xBFepisodes", an unknown option; stripped,
  // it is episodes and its value is checked.
  const std::string cfg = data / "bom.ini";
  write_text(cfg, "\xEF\xBB\xBF" "episodes = 0\n");
  const Result r = expect_error(simulate(scenario("intersection"), {"--config", cfg}), {"--episodes must be at least 1, got 0"});
  EXPECT_EQ(r.err.find("unrecognised"), std::string::npos) << r;
}

TEST_F(Cli, ErrorAttackIndexThatCanNeverFire) {
  // 30 agents at reset plus at most one spawn per step of a 20-step horizon: spawn indices 0..49.
  const int agents = 30, horizon = 20, bound = agents + horizon;
  auto args = [&](int index, const std::string& mode) {
    return std::vector<std::string>{"simulate", "--scenario", scenario("intersection"), "--db", db, "--horizon",
                                    std::to_string(horizon), "--hard-stop", "60", "--quiet", "--attack", "random",
                                    "--attack-target", mode, "--attack-index", std::to_string(index)};
  };
  expect_error(args(bound, "index"), {"--attack-index = " + std::to_string(bound) + " can never fire",
                                      "at most " + std::to_string(bound) + " cars"});
  expect_error(args(100000, "index"), {"--attack-index = 100000 can never fire"});
  // The last possible index is accepted and the run completes.
  const Result r = run_starling(args(bound - 1, "index"), work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
}

TEST_F(Cli, ErrorDbDirectoryMissing) {
  db = data / "no_such_dir/r.sqlite";
  expect_error(simulate(scenario("intersection")), {"--db directory", data / "no_such_dir", "does not exist"});
  EXPECT_FALSE(fs::exists(data / "no_such_dir"));
}

TEST_F(Cli, ErrorDbNotAStarlingDatabase) {
  // An existing file that is not a results database is refused, and left as it was.
  db = data / "notes.sqlite";
  write_text(db, "just some text, not SQLite\n");
  const Result r = run_starling(simulate(scenario("intersection")), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find(db), std::string::npos) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_EQ(read_text(db), "just some text, not SQLite\n");
}

}  // namespace
// A path that is a directory where a file is wanted says so (issue 18 item 12: a checkpoint
// directory "did not exist", a --db directory said "check that its directory exists"), for every
// command that takes one.
TEST_F(Cli, ErrorCheckpointOrDbThatIsADirectorySaysSo) {
  const fs::path dir = data.path() / "a folder";
  fs::create_directories(dir);
  expect_error({"simulate", "--scenario", scenario("intersection"), "--db", dir.string(), "--horizon", "100", "--quiet"},
               {"--db '" + dir.string() + "' is a directory", "name the SQLite file inside it"});
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"replay", "--db", dir.string(), "--run", "1"}, {"runs", "--db", dir.string()},
        {"report", "--db", dir.string()}, {"export", "--db", dir.string(), "--out", work / "x.sqlite"},
        {"merge", work / "m.sqlite", dir.string()}, {"detect", "--db", dir.string(), "--run", "1"}}) {
    const Result r = expect_error(args, {dir.string() + "' is"});
    EXPECT_EQ(r.err.find("does not exist"), std::string::npos) << r;
  }
#ifdef STARLING_CLI_TRAIN
  expect_error({"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--env-steps", "64", "--db", dir.string(),
                "--checkpoint-dir", work / "ck"},
               {"--db '" + dir.string() + "' is a directory"});
  expect_error({"eval", "--checkpoint", dir.string(), "--scenario", scenario("intersection"), "--episodes", "1", "--db", db},
               {"checkpoint " + dir.string() + " is a directory", "pass the checkpoint file in it"});
  // --resume of a named run whose checkpoint path (<checkpoint-dir>/<run name>/latest-ippo.ckpt) is a directory.
  fs::create_directories(dir / "r" / "latest-ippo.ckpt");
  write_text(data / "existing.sqlite", "");
  expect_error({"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--env-steps", "64", "--db",
                data / "existing.sqlite", "--checkpoint-dir", dir.string(), "--run-name", "r", "--resume"},
               {"checkpoint " + (dir / "r" / "latest-ippo.ckpt").string() + " is a directory"});
#endif
}

#ifdef STARLING_CLI_TRAIN
// boost reads an empty value into a bool option as true: `--overlap ''`, or `lr-anneal =` (and
// `lr-anneal = # off`, the comment stripped) in a config file, silently turned the setting on.
TEST_F(Cli, ErrorBoolSettingWithoutAValue) {
  const std::vector<std::string> train{"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--env-steps", "64",
                                       "--db", db, "--checkpoint-dir", work / "ck", "--dry-run"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = train;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expect_error(with({"--overlap", ""}), {"--overlap is given without a value; write true or false"});
  expect_error(with({"--lr-anneal", ""}), {"--lr-anneal is given without a value"});
  write_text(data / "c.ini", "lr-anneal = # off for the A/B\n");
  expect_error(with({"--config", data / "c.ini"}), {"--lr-anneal is given without a value"});
  // Spelled out, both values are taken.
  for (const char* v : {"false", "true"}) EXPECT_EQ(run_starling(with({std::string("--lr-anneal=") + v}), work.path()).exit_code, 0);
}

// --defence names its choices and its threshold's range (docs/defence.md).
TEST_F(Cli, ErrorDefenceAndItsThreshold) {
  const std::vector<std::string> train{"train", "--scenario", scenario("intersection"), "--algo", "ippo-local", "--env-steps", "64",
                                       "--db", db, "--checkpoint-dir", work / "ck", "--dry-run"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = train;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expect_error(with({"--defence", "drop"}), {"--defence 'drop' is not a defence: pass none or drop-flagged"});
  expect_error(with({"--defence", "drop-flagged", "--defence-threshold", "0"}), {"--defence-threshold"});
  expect_error(with({"--defence", "drop-flagged", "--defence-threshold", "5"}), {"--defence-threshold"});
  EXPECT_EQ(run_starling(with({"--defence", "drop-flagged", "--defence-threshold", "0.2"}), work.path()).exit_code, 0);
}
#endif

}  // namespace starling::cli_test
