// `starling detect` on recorded lane-keeper runs: under the anti-correlated attack at threshold 0
// every attacked step's action score is > 0 and every other scored step's exactly 0 (the lane-keeper
// executes its own action), so the step-level AUC computed here in SQL from the stored rows is 1;
// every scored car-step has a row of each detector; a benign run scores 0 everywhere; runs without
// trajectories and bad flags are refused with one message.
#include "cli/cli_support.hpp"

namespace starling::cli_test {
namespace {

// Small runs: 8 cars, 60-step episodes, two of them (a few seconds).
std::vector<std::string> small_run(const std::string& db, const std::string& attack, bool record, const std::string& name) {
  std::vector<std::string> a{"simulate", "--scenario", scenario("intersection"), "--db", db, "--quiet", "--agents", "8",
                             "--horizon", "60", "--hard-stop", "150", "--episodes", "2", "--seed", "3", "--run-name", name};
  if (attack != "none") a.insert(a.end(), {"--attack", attack, "--attack-threshold", "0"});
  if (record) a.push_back("--record-trajectories");
  return a;
}

// Text with every run of blanks made one (the table pads its keys).
std::string squashed(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  return out;
}

// The scored car-steps of run r: trajectories rows whose car has a row at the next step.
std::string scored_steps(const std::string& r) {
  return "SELECT count(*) FROM trajectories t WHERE t.run_id = " + r +
         " AND EXISTS (SELECT 1 FROM trajectories n WHERE n.run_id = t.run_id AND n.env_episode = t.env_episode"
         " AND n.agent_id = t.agent_id AND n.step = t.step + 1)";
}

// The action check's step rows of run r joined with their trajectories rows.
std::string action_steps(const std::string& r, const std::string& where) {
  return "SELECT count(*) FROM detector_steps d JOIN trajectories t USING (run_id, env_episode, step, agent_id)"
         " WHERE d.run_id = " + r + " AND d.detector = 'action' AND " + where;
}

TEST_F(Cli, DetectFlagsExactlyTheAttackedStepsOfALaneKeeperRun) {
  Result r = run_starling(small_run(db, "anti-correlated", true, "attacked"), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  r = run_starling({"detect", "--db", db, "--run", "attacked", "--quiet"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  std::cout << r.out;  // the table, for the record
  {
    Db d(db);
    ASSERT_EQ(d.one("SELECT group_concat(detector) FROM (SELECT detector FROM detector_runs WHERE run_id = 1 ORDER BY detector)"),
              "action,neighbour");
    const double attacked = d.number(action_steps("1", "t.attacked = 1"));
    ASSERT_GT(attacked, 20.0) << "the attack fires on the target's steps with a neighbour";
    EXPECT_EQ(d.number(action_steps("1", "t.attacked = 1 AND d.score <= 0")), 0.0);
    EXPECT_EQ(d.number(action_steps("1", "t.attacked = 0 AND d.score <> 0")), 0.0) << "an honest car's action scores exactly 0";
    // A row of each detector for every scored car-step, and for no other.
    const double scored = d.number(scored_steps("1"));
    for (const char* det : {"action", "neighbour"}) {
      EXPECT_EQ(d.number(std::string("SELECT count(*) FROM detector_steps WHERE run_id = 1 AND detector = '") + det + "'"), scored) << det;
      EXPECT_EQ(d.number(std::string("SELECT count(*) FROM detector_steps d JOIN trajectories t USING (run_id, env_episode, step, agent_id)"
                                     " WHERE d.run_id = 1 AND d.detector = '") + det + "' AND EXISTS (SELECT 1 FROM trajectories n"
                                     " WHERE n.run_id = 1 AND n.env_episode = t.env_episode AND n.agent_id = t.agent_id AND n.step = t.step + 1)"),
                scored) << det;
      // Cars: one row per agent-episode with a scored step, its steps counted.
      EXPECT_EQ(d.number(std::string("SELECT count(*) FROM detector_cars c WHERE c.run_id = 1 AND c.detector = '") + det +
                         "' AND c.steps = (SELECT count(*) FROM detector_steps s WHERE s.run_id = 1 AND s.detector = c.detector"
                         " AND s.env_episode = c.env_episode AND s.agent_id = c.agent_id)"),
                d.number(std::string("SELECT count(*) FROM detector_cars WHERE run_id = 1 AND detector = '") + det + "'"));
    }
    // The targets' car-level action scores are the largest: every other car scores 0.
    EXPECT_EQ(d.number("SELECT count(*) FROM detector_cars WHERE run_id = 1 AND detector = 'action' AND attacked = 1 AND is_target = 1"
                       " AND score > 0"),
              d.number("SELECT count(DISTINCT env_episode || ':' || agent_id) FROM trajectories WHERE run_id = 1 AND attacked = 1"));
    EXPECT_GE(d.number("SELECT count(*) FROM detector_cars WHERE run_id = 1 AND detector = 'action' AND attacked = 1"), 1.0);
    EXPECT_LT(d.number("SELECT max(score) FROM detector_cars WHERE run_id = 1 AND detector = 'action' AND is_target = 0"),
              d.number("SELECT min(score) FROM detector_cars WHERE run_id = 1 AND detector = 'action' AND attacked = 1"));
    // Step-level AUC by the Mann-Whitney count over every (attacked, other) pair, ties one half.
    const std::string auc =
        "WITH s AS (SELECT d.score, t.attacked FROM detector_steps d JOIN trajectories t USING (run_id, env_episode, step, agent_id)"
        " WHERE d.run_id = 1 AND d.detector = 'action')"
        " SELECT sum(CASE WHEN p.score > n.score THEN 1.0 WHEN p.score = n.score THEN 0.5 ELSE 0.0 END) / count(*)"
        " FROM s p JOIN s n ON p.attacked = 1 AND n.attacked = 0";
    EXPECT_EQ(d.number(auc), 1.0);
  }
  // The printed table: the action check's AUCs are 1, it catches attacked steps and flags none of the others.
  EXPECT_NE(r.out.find("action-consistency check"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("neighbour-consistency monitor"), std::string::npos) << r.out;
  const std::string action_block = squashed(r.out.substr(r.out.find("action-consistency check")));
  EXPECT_NE(action_block.find("car-level AUC 1.000"), std::string::npos) << r.out;
  EXPECT_NE(action_block.find("step-level AUC 1.000"), std::string::npos) << r.out;
  EXPECT_NE(action_block.find("non-attacked steps at or above it 0.0000 (0 of"), std::string::npos) << r.out;

  // Scoring again replaces the rows, and says so.
  std::string before;
  {
    Db d(db);
    before = std::to_string(fnv1a(d.rows("SELECT * FROM detector_steps ORDER BY 1, 2, 3, 4, 5")));
  }
  r = run_starling({"detect", "--db", db, "--run", "1", "--detector", "action", "--quiet"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("replacing the run's action scores of 20"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("neighbour-consistency monitor"), std::string::npos) << r.out;
  Db d(db);
  EXPECT_EQ(std::to_string(fnv1a(d.rows("SELECT * FROM detector_steps ORDER BY 1, 2, 3, 4, 5"))), before) << "same run, same scores";
  EXPECT_EQ(d.one("SELECT count(*) FROM detector_runs"), "2");
}

TEST_F(Cli, DetectScoresABenignRunZeroOnTheActionCheck) {
  Result r = run_starling(small_run(db, "benign", true, "benign"), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  r = run_starling({"detect", "--db", db, "--run", "1", "--quiet"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  Db d(db);
  ASSERT_GT(d.number("SELECT count(*) FROM trajectories WHERE attacked = 1"), 0.0) << "the benign attacker's triggered steps";
  ASSERT_GT(d.number("SELECT count(*) FROM detector_steps WHERE detector = 'action'"), 100.0);
  EXPECT_EQ(d.number("SELECT max(score) FROM detector_steps WHERE detector = 'action'"), 0.0);
  EXPECT_EQ(d.number("SELECT max(score) FROM detector_cars WHERE detector = 'action'"), 0.0);
  const std::string action_block = squashed(r.out.substr(r.out.find("action-consistency check")));
  EXPECT_NE(action_block.find("undefined (attack benign: the attacker fired on"), std::string::npos) << r.out;
  EXPECT_NE(action_block.find("mean 0, 99th percentile 0, max 0"), std::string::npos) << r.out;
}

TEST_F(Cli, DetectRefusesARunWithoutTrajectoriesAndBadFlags) {
  // Bad flags before anything is opened (the store does not exist: nothing is created).
  expect_error({"detect", "--db", db, "--run", "1", "--detector", "oracle"}, {"--detector", "all, neighbour or action", "'oracle'"});
  expect_error({"detect", "--db", db, "--run", "1", "--radius", "0"}, {"--radius must be a finite number > 0, got 0"});
  expect_error({"detect", "--db", db, "--run", "1", "--drift", "-1"}, {"--drift"});
  expect_error({"detect", "--db", db}, {"--run is required"});
  expect_error({"detect", "--db", db, "--run", "1"}, {db, "does not exist"});
  Result r = run_starling(small_run(db, "anti-correlated", false, "plain"), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const auto refused = [&](const std::vector<std::string>& args, const std::vector<std::string>& phrases) {
    const Result e = run_starling(args, work.path());
    EXPECT_EQ(e.exit_code, 2) << e;
    for (const auto& p : phrases) EXPECT_NE(e.err.find(p), std::string::npos) << "stderr lacks '" << p << "'\n" << e;
    EXPECT_TRUE(single_error_message(e.err)) << e;
    EXPECT_EQ(e.out, "") << e;
  };
  refused({"detect", "--db", db, "--run", "1"}, {"run 1 (simulate", "recorded no trajectories", "--record-trajectories"});
  refused({"detect", "--db", db, "--run", "plain", "-q"}, {"recorded no trajectories", "--record-trajectories"});
  refused({"detect", "--db", db, "--run", "7"}, {"holds no run 7"});
  refused({"detect", "--db", db, "--run", "nameless"}, {"no run of that name"});
  EXPECT_EQ(Db(db).one("SELECT count(*) FROM detector_runs"), "0");
}

}  // namespace
}  // namespace starling::cli_test
