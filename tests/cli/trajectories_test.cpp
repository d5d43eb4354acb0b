// `--record-trajectories`: simulate (and eval, in train_runs_test) store one trajectories row per
// live agent per env step, consistent with the agent-episodes and attack steps of the same run,
// without changing anything else that is recorded.
#include "cli/cli_support.hpp"

namespace starling::cli_test {
namespace {

constexpr const char* kEpisodeColumns =
    "env_episode, agent_id, is_target, outcome, episode_return, length_steps, distance_m, attacked_steps, spawn_step";

TEST_F(Cli, SimulateRecordsTrajectoriesConsistentWithItsEpisodesAndAttacks) {
  const std::vector<std::string> base{"--agents", "8", "--horizon", "60", "--hard-stop", "150", "--episodes", "2",
                                      "--attack", "anti-correlated", "--attack-threshold", "0", "--seed", "3"};
  const std::string with = work / "with.sqlite", without = work / "without.sqlite";
  auto args = [&](const std::string& file, bool record) {
    std::vector<std::string> a{"simulate", "--scenario", scenario("intersection"), "--db", file, "--quiet"};
    a.insert(a.end(), base.begin(), base.end());
    if (record) a.push_back("--record-trajectories");
    return a;
  };
  Result r = run_starling(args(with, true), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  r = run_starling(args(without, false), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;

  Db w(with), wo(without);
  EXPECT_EQ(wo.one("SELECT count(*) FROM trajectories"), "0") << "recorded only on request";
  const std::string episodes = std::string("SELECT ") + kEpisodeColumns + " FROM agent_episodes ORDER BY env_episode, agent_id";
  EXPECT_EQ(fnv1a(w.rows(episodes)), fnv1a(wo.rows(episodes))) << "recording changes nothing else";
  EXPECT_EQ(w.one("SELECT count(*) FROM attack_steps"), wo.one("SELECT count(*) FROM attack_steps"));
  ASSERT_GT(w.number("SELECT count(*) FROM attack_steps"), 0.0);
  EXPECT_NE(w.one("SELECT config_ini FROM runs").find("record-trajectories = true"), std::string::npos);

  // One row per step an agent acted: its first at the step after it spawned, none missing.
  EXPECT_EQ(w.number("SELECT count(*) FROM trajectories"), w.number("SELECT sum(length_steps) FROM agent_episodes"));
  EXPECT_EQ(w.one("SELECT count(*) FROM agent_episodes a JOIN (SELECT env_episode, agent_id, min(step) AS first,"
                  " max(step) AS last, count(*) AS n FROM trajectories GROUP BY env_episode, agent_id) t"
                  " USING (env_episode, agent_id)"
                  " WHERE t.first = a.spawn_step + 1 AND t.n = a.length_steps AND t.last - t.first + 1 = t.n"),
            w.one("SELECT count(*) FROM agent_episodes"));
  // Both episodes recorded.
  EXPECT_EQ(w.one("SELECT count(DISTINCT env_episode) FROM trajectories"), "2");
  // The attacked rows are exactly the attack steps, with their executed action and neighbour count.
  EXPECT_EQ(w.one("SELECT count(*) FROM trajectories WHERE attacked = 1"), w.one("SELECT count(*) FROM attack_steps"));
  EXPECT_EQ(w.one("SELECT count(*) FROM trajectories t JOIN attack_steps s ON s.env_episode = t.env_episode"
                  " AND s.step = t.step AND s.target_agent = t.agent_id WHERE t.attacked = 1"
                  " AND t.steering = s.applied_steering AND t.acceleration = s.applied_acceleration"
                  " AND t.neighbour_count = s.neighbour_count"),
            w.one("SELECT count(*) FROM attack_steps"));
  // Per agent-episode: attacked rows = attacked_steps; target rows belong to target agent-episodes only.
  EXPECT_EQ(w.one("SELECT count(*) FROM agent_episodes a WHERE attacked_steps = (SELECT count(*) FROM trajectories t"
                  " WHERE t.env_episode = a.env_episode AND t.agent_id = a.agent_id AND t.attacked = 1)"),
            w.one("SELECT count(*) FROM agent_episodes"));
  EXPECT_EQ(w.one("SELECT count(*) FROM trajectories t JOIN agent_episodes a USING (env_episode, agent_id)"
                  " WHERE t.is_target = 1 AND a.is_target = 0"),
            "0");
  // Speeds within the vehicle's limit (80 km/h); poses move at most top speed x 0.1 s (plus the
  // footprint centre's lead on a turn) between consecutive steps.
  EXPECT_LE(w.number("SELECT max(speed_mps) FROM trajectories"), 80.0 / 3.6 + 1e-9);
  EXPECT_LE(w.number("SELECT max((b.x_m - a.x_m) * (b.x_m - a.x_m) + (b.y_m - a.y_m) * (b.y_m - a.y_m))"
                     " FROM trajectories a JOIN trajectories b ON b.env_episode = a.env_episode"
                     " AND b.agent_id = a.agent_id AND b.step = a.step + 1"),
            (80.0 / 3.6 * 0.1 * 1.5) * (80.0 / 3.6 * 0.1 * 1.5));
}

}  // namespace
}  // namespace starling::cli_test
