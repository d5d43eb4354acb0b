// `starling simulate` runs that succeed: determinism of what is recorded, config files and flags,
// the printed summary against the database, --help.
#include "cli/cli_support.hpp"

#include <regex>

namespace starling::cli_test {
namespace {

// Every column of agent_episodes except run_id, in a fixed order.
constexpr const char* kEpisodeColumns =
    "iteration, env_episode, agent_id, spawn_index, is_target, outcome, episode_return, length_steps, distance_m, "
    "route_progress_m, attacked_steps, steps_near_attacker, spawn_lane, exit_edge, spawn_step";
constexpr const char* kAttackColumns =
    "env_episode, step, target_agent, neighbour_count, mean_nb_steering, mean_nb_acceleration, clean_steering, "
    "clean_acceleration, applied_steering, applied_acceleration";

std::int64_t printed_run_id(const Result& r) {
  std::smatch m;
  const std::regex re(R"(recorded in .* as run (\d+);)");
  if (!std::regex_search(r.out, m, re)) return -1;
  return std::stoll(m[1]);
}

struct Recorded {
  std::uint64_t episodes_hash = 0, attacks_hash = 0;
  std::size_t episodes = 0, attacks = 0;
};

// Runs simulate into a fresh database and hashes what it recorded.
Recorded simulate_and_hash(Cli& t, const std::string& name, std::vector<std::string> args) {
  const std::string db = t.work / (name + ".sqlite");
  std::vector<std::string> a{"simulate", "--scenario", scenario("intersection"), "--db", db, "--quiet"};
  a.insert(a.end(), args.begin(), args.end());
  const Result r = run_starling(a, t.work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  Recorded rec;
  if (r.exit_code != 0) return rec;
  Db d(db);
  EXPECT_EQ(d.one("SELECT status FROM runs"), "completed");
  const auto eps = d.rows(std::string("SELECT ") + kEpisodeColumns + " FROM agent_episodes ORDER BY env_episode, agent_id");
  const auto atk = d.rows(std::string("SELECT ") + kAttackColumns + " FROM attack_steps ORDER BY env_episode, step, target_agent");
  rec.episodes_hash = fnv1a(eps);
  rec.attacks_hash = fnv1a(atk);
  rec.episodes = eps.size();
  rec.attacks = atk.size();
  return rec;
}

TEST_F(Cli, RandomDriverIsDeterministicPerSeed) {
  const std::vector<std::string> base{"--driver", "random", "--episodes", "1", "--horizon", "200", "--max-agent-steps", "300"};
  auto with_seed = [&](const char* seed) {
    auto a = base;
    a.insert(a.end(), {"--seed", seed});
    return a;
  };
  const Recorded a = simulate_and_hash(*this, "a", with_seed("7"));
  const Recorded b = simulate_and_hash(*this, "b", with_seed("7"));
  const Recorded c = simulate_and_hash(*this, "c", with_seed("8"));
  ASSERT_GT(a.episodes, 30u) << "at least the 30 agents at reset end an agent-episode";
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.episodes_hash, b.episodes_hash) << "same seed, same agent_episodes";
  EXPECT_NE(a.episodes_hash, c.episodes_hash) << "another seed, other agent_episodes";
  EXPECT_EQ(a.attacks, 0u);
}

TEST_F(Cli, AttackedLaneKeeperIsDeterministicPerSeed) {
  const std::vector<std::string> base{"--driver", "lane-keeper", "--attack", "random", "--attack-threshold", "1",
                                      "--episodes", "1", "--horizon", "200", "--max-agent-steps", "300"};
  auto with_seed = [&](const char* seed) {
    auto a = base;
    a.insert(a.end(), {"--seed", seed});
    return a;
  };
  const Recorded a = simulate_and_hash(*this, "a", with_seed("7"));
  const Recorded b = simulate_and_hash(*this, "b", with_seed("7"));
  const Recorded c = simulate_and_hash(*this, "c", with_seed("8"));
  ASSERT_GT(a.episodes, 0u);
  ASSERT_GT(a.attacks, 0u) << "the attacker triggered at least once";
  EXPECT_EQ(a.episodes_hash, b.episodes_hash);
  EXPECT_EQ(a.attacks, b.attacks);
  EXPECT_EQ(a.attacks_hash, b.attacks_hash) << "same seed, same attack_steps";
  EXPECT_NE(a.attacks_hash, c.attacks_hash) << "another seed, other attack_steps";
  EXPECT_NE(a.episodes_hash, c.episodes_hash) << "another seed, other agent_episodes";
}

// The printed table row for one group of agent-episodes, formatted from SQL counts.
std::string expected_row(const Db& d, std::int64_t run, const char* label, const std::string& where) {
  const std::string from = " FROM agent_episodes WHERE run_id = " + std::to_string(run) + where;
  const long n = static_cast<long>(d.number("SELECT count(*)" + from));
  const auto rate = [&](const char* outcome) {
    const double k = d.number("SELECT count(*)" + from + " AND outcome = '" + outcome + "'");
    return n ? k / static_cast<double>(n) : 0.0;
  };
  char buf[200];
  std::snprintf(buf, sizeof buf, "%-16s %9ld %8.3f %8.3f %8.3f %8.3f", label, n, rate("success"), rate("crash"), rate("out"),
                rate("timeout"));
  return buf;
}

TEST_F(Cli, SummaryMatchesDatabase) {
  // Two runs in one file, so the summary must be computed for its own run only.
  for (const bool attacked : {false, true}) {
    SCOPED_TRACE(attacked ? "attacked" : "benign");
    std::vector<std::string> a{"simulate", "--scenario", scenario("intersection"), "--db", db, "--driver", "random",
                               "--episodes", "2", "--horizon", "150", "--max-agent-steps", "200", "--agents", "20", "--seed", "3"};
    if (attacked) a.insert(a.end(), {"--attack", "anti-correlated", "--attack-threshold", "0", "--attack-target", "persistent"});
    const Result r = run_starling(a, work.path());
    ASSERT_EQ(r.exit_code, 0) << r;
    const std::int64_t run = printed_run_id(r);
    ASSERT_EQ(run, attacked ? 2 : 1) << r;
    EXPECT_NE(r.out.find("run " + std::to_string(run) + " (intersection, driver random, attack " +
                         (attacked ? "anti-correlated" : "none") + ", 2 episodes, seed 3)"),
              std::string::npos)
        << r;
    Db d(db);
    EXPECT_EQ(d.one("SELECT status FROM runs WHERE run_id = " + std::to_string(run)), "completed");
    EXPECT_EQ(d.one("SELECT max(env_episode) FROM agent_episodes WHERE run_id = " + std::to_string(run)), "1");
    const auto table = lines_of(r.out);
    const auto has_line = [&](const std::string& line) {
      return std::find(table.begin(), table.end(), line) != table.end();
    };
    if (attacked) {
      const std::string victims = expected_row(d, run, "victims", " AND is_target = 0");
      const std::string targets = expected_row(d, run, "targets", " AND is_target = 1");
      EXPECT_TRUE(has_line(victims)) << "expected '" << victims << "'\n" << r;
      EXPECT_TRUE(has_line(targets)) << "expected '" << targets << "'\n" << r;
      EXPECT_GT(d.number("SELECT count(*) FROM agent_episodes WHERE is_target = 1 AND run_id = " + std::to_string(run)), 0);
      const std::string steps = d.one("SELECT count(*) FROM attack_steps WHERE run_id = " + std::to_string(run));
      const std::string rs = std::to_string(run);
      const std::string target_steps = d.one("SELECT SUM(length_steps) FROM agent_episodes WHERE is_target = 1 AND run_id = " + rs);
      const std::string all_steps = d.one("SELECT SUM(length_steps) FROM agent_episodes WHERE run_id = " + rs);
      char share[32];
      std::snprintf(share, sizeof share, "%.2f%%", 100.0 * std::stod(steps) / std::stod(target_steps));
      EXPECT_TRUE(has_line("triggered attack steps: " + steps + " (" + share + " of the targets' " + target_steps + " steps, " +
                           [&] {
                             char b[32];
                             std::snprintf(b, sizeof b, "%.4f%%", 100.0 * std::stod(steps) / std::stod(all_steps));
                             return std::string(b);
                           }() +
                           " of all " + all_steps + " agent steps)"))
          << "expected " << steps << " attack steps\n" << r;
      EXPECT_NE(steps, "0");
      EXPECT_EQ(r.out.find("the attack never fired"), std::string::npos) << r;
    } else {
      EXPECT_EQ(r.out.find("victims"), std::string::npos) << r;
      EXPECT_EQ(r.out.find("triggered attack steps"), std::string::npos) << r;
    }
    const std::string all = expected_row(d, run, "all", "");
    EXPECT_TRUE(has_line(all)) << "expected '" << all << "'\n" << r;
    // The victims' rates also agree with the documented view.
    const std::string run_s = std::to_string(run);
    const double n = d.number("SELECT victim_episodes FROM run_summary WHERE run_id = " + run_s);
    const double s = d.number("SELECT success_rate FROM run_summary WHERE run_id = " + run_s);
    const double k = d.number("SELECT count(*) FROM agent_episodes WHERE outcome = 'success' AND is_target = 0 AND run_id = " + run_s);
    EXPECT_DOUBLE_EQ(s, k / n);
  }
}

// An attack whose trigger never fires says so, why, and what raises the dose (issue 21): 6 cars
// can never give a target more than 30 neighbours.
TEST_F(Cli, AnAttackThatNeverFiresEndsWithAWarningThatSaysWhy) {
  const Result r = run_starling({"simulate", "--scenario", scenario("intersection"), "--db", db, "--driver", "lane-keeper",
                                 "--episodes", "1", "--horizon", "30", "--agents", "6", "--seed", "2", "--attack",
                                 "anti-correlated", "--attack-threshold", "30"},
                                work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(Db(db).one("SELECT COUNT(*) FROM attack_steps"), "0");
  EXPECT_NE(r.out.find("triggered attack steps: 0 (0.00% of the targets'"), std::string::npos) << r;
  EXPECT_NE(r.out.find("warning: the attack never fired: no target had more than 30 neighbours within 10 m"), std::string::npos)
      << r;
  EXPECT_NE(r.out.find("lower --attack-threshold"), std::string::npos) << r;
}

TEST_F(Cli, ConfigFileValuesUsedAndFlagsOverride) {
  const std::string cfg = data / "run.ini";
  write_text(cfg, "# a simulate config\nscenario = " + scenario("intersection") +
                      "\ndriver = lane-keeper\nepisodes = 2\nseed = 5\nagents = 4\nhorizon = 100\nmax-agent-steps = 150\nfriction-mu = 0.9\n");
  // Config alone: its values are used.
  Result r = run_starling({"simulate", "--config", cfg, "--db", db, "--quiet"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  {
    Db d(db);
    EXPECT_EQ(d.one("SELECT max(env_episode) FROM agent_episodes WHERE run_id = 1"), "1");
    EXPECT_EQ(d.one("SELECT seed FROM runs WHERE run_id = 1"), "5");
    for (const char* ep : {"0", "1"}) {
      EXPECT_EQ(d.one(std::string("SELECT count(*) FROM agent_episodes WHERE run_id = 1 AND spawn_step = 0 AND env_episode = ") + ep), "4")
          << "agents = 4 at reset";
    }
    const std::string ini = d.one("SELECT config_ini FROM runs WHERE run_id = 1");
    for (const char* line : {"episodes = 2\n", "seed = 5\n", "agents = 4\n", "horizon = 100\n", "driver = lane-keeper\n", "friction-mu = 0.9\n"}) {
      EXPECT_NE(ini.find(line), std::string::npos) << "config_ini lacks " << line << ini;
    }
  }
  // Flags win over the file.
  r = run_starling({"simulate", "--config", cfg, "--db", db, "--quiet", "--episodes", "1", "--seed", "6"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  Db d(db);
  EXPECT_EQ(d.one("SELECT max(env_episode) FROM agent_episodes WHERE run_id = 2"), "0");
  EXPECT_EQ(d.one("SELECT seed FROM runs WHERE run_id = 2"), "6");
  const std::string ini = d.one("SELECT config_ini FROM runs WHERE run_id = 2");
  EXPECT_NE(ini.find("\nepisodes = 1\n"), std::string::npos) << ini;
  EXPECT_EQ(ini.find("episodes = 2"), std::string::npos) << ini;
  EXPECT_NE(ini.find("\nseed = 6\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("\nagents = 4\n"), std::string::npos) << "values the flags did not touch stay the file's\n" << ini;
  EXPECT_EQ(ini.rfind("[simulate]\n", 0), 0u) << ini;
}

TEST_F(Cli, ResolvedConfigRepeatsTheRun) {
  // runs.config_ini is "enough to repeat the run": feeding it back as --config records the same rows.
  const std::string db1 = work / "one.sqlite", db2 = work / "two.sqlite";
  Result r = run_starling({"simulate", "--scenario", scenario("intersection"), "--db", db1, "--quiet", "--driver", "random",
                           "--seed", "11", "--agents", "6", "--horizon", "80", "--max-agent-steps", "120"},
                          work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  std::string ini;
  std::vector<std::vector<std::string>> first;
  {
    Db d(db1);
    ini = d.one("SELECT config_ini FROM runs");
    first = d.rows(std::string("SELECT ") + kEpisodeColumns + " FROM agent_episodes ORDER BY env_episode, agent_id");
  }
  // The stored text names the first database; point it at the second.
  const std::string from = "db = " + db1 + "\n";
  const auto p = ini.find(from);
  ASSERT_NE(p, std::string::npos) << ini;
  ini.replace(p, from.size(), "db = " + db2 + "\n");
  const std::string cfg = data / "repeat.ini";
  write_text(cfg, ini);
  r = run_starling({"simulate", "--config", cfg}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  Db d(db2);
  EXPECT_EQ(d.rows(std::string("SELECT ") + kEpisodeColumns + " FROM agent_episodes ORDER BY env_episode, agent_id"), first);
}

TEST_F(Cli, HelpListsKeyOptions) {
  Result r = run_starling({"simulate", "--help"}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  for (const char* opt : {"usage: starling simulate", "--scenario", "--driver", "--episodes", "--seed", "--db", "--config",
                          "--agents", "--horizon", "--neighbour-radius", "--friction-mu", "--sumo-option", "--attack ", "--attack-target",
                          "--attack-index", "--attackers", "--attack-threshold", "--attack-radius", "--attack-weight"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << "simulate --help lacks " << opt << "\n" << r;
  }
  EXPECT_TRUE(listing(work.path()).empty()) << "--help runs nothing";

  r = run_starling({"--help"}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  for (const char* cmd : {"simulate", "scenario check", "train", "eval"}) EXPECT_NE(r.out.find(cmd), std::string::npos) << r;

  r = run_starling({"scenario", "check", "--help"}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("usage: starling scenario check DIR"), std::string::npos) << r;
}

TEST_F(Cli, DefaultDatabaseIsUnderResults) {
  fs::create_directory(work.path() / "results");
  const Result r = run_starling({"simulate", "--scenario", scenario("intersection"), "--quiet", "--agents", "2", "--horizon", "20",
                                 "--max-agent-steps", "60"},
                                work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::is_regular_file(work.path() / "results/starling.sqlite")) << r;
  EXPECT_NE(r.out.find("recorded in results/starling.sqlite as run 1"), std::string::npos) << r;
}

// A --sumo-option reaches SUMO: the FCD output it asks for is written (src/sim/sumo_bridge.cpp
// appends EnvDef::extra_options after the testbed's own options).
TEST_F(Cli, SumoOptionReachesSumo) {
  const std::string fcd = work / "fcd.xml";
  const Result r = run_starling({"simulate", "--scenario", scenario("intersection"), "--db", db, "--quiet", "--agents", "2",
                                 "--horizon", "10", "--max-agent-steps", "30", "--sumo-option=--fcd-output=" + fcd},
                                work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  ASSERT_TRUE(fs::is_regular_file(fcd)) << "SUMO did not write the --fcd-output file\n" << r;
  EXPECT_NE(read_text(fcd).find("<fcd-export"), std::string::npos);
}

}  // namespace
}  // namespace starling::cli_test
