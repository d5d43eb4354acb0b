// `starling train` and `starling eval` through the real binary: every algorithm end to end, resume
// equality (a run stopped or SIGKILLed and resumed records exactly what an uninterrupted run
// does), the database and checkpoint a SIGKILL leaves, the progress lines, and bad input.
// Tiny runs: 6 agents, 64 env steps per iteration, --minibatch 64 --epochs 2.
#ifdef STARLING_CLI_TRAIN
#include "cli/cli_support.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <regex>
#include <thread>

namespace starling::cli_test {
namespace {

// Every column but run_id (agent_episodes, attack_steps) or run_id and the wall-time columns
// (iterations), in a fixed order.
constexpr const char* kEpisodes =
    "SELECT iteration, env_episode, agent_id, spawn_index, is_target, outcome, episode_return, length_steps, distance_m,"
    " route_progress_m, attacked_steps, steps_near_attacker, spawn_lane, exit_edge, spawn_step FROM agent_episodes"
    " ORDER BY env_episode, agent_id";
constexpr const char* kAttacks =
    "SELECT env_episode, step, target_agent, neighbour_count, mean_nb_steering, mean_nb_acceleration, clean_steering,"
    " clean_acceleration, applied_steering, applied_acceleration FROM attack_steps ORDER BY env_episode, step, target_agent";
constexpr const char* kIterations =
    "SELECT iteration, env_steps, agent_steps, agent_episodes, success_rate, crash_rate, out_rate, timeout_rate,"
    " mean_return, policy_loss, value_loss, entropy, approx_kl, clip_fraction, explained_variance, lcf_mean, lcf_std"
    " FROM iterations ORDER BY iteration";

// `starling train` on the intersection, tiny, attacked (a random attacker that triggers whenever
// the target has a neighbour), into db with checkpoints in ckpt_dir/run-<id>/ (no --run-name).
std::vector<std::string> train_args(const std::string& algo, int env_steps, const std::string& db,
                                    const std::string& ckpt_dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"train", "--scenario", scenario("intersection"), "--algo", algo, "--agents", "6",
                             "--horizon", "200", "--steps-per-iteration", "64", "--minibatch", "64", "--epochs", "2",
                             "--env-steps", std::to_string(env_steps), "--seed", "5", "--checkpoint-every", "2",
                             "--attack", "random", "--attack-threshold", "0", "--db", db, "--checkpoint-dir", ckpt_dir};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// args with the value of option `name` (which must be there) replaced.
std::vector<std::string> with_option(std::vector<std::string> args, const std::string& name, const std::string& value) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == name) args[i + 1] = value;
  }
  return args;
}

struct Recorded {
  std::vector<std::vector<std::string>> episodes, attacks, iterations;
};

Recorded recorded(const std::string& db) {
  Db d(db);
  return {d.rows(kEpisodes), d.rows(kAttacks), d.rows(kIterations)};
}

void expect_same(const Recorded& a, const Recorded& b) {
  ASSERT_EQ(a.iterations.size(), b.iterations.size());
  for (std::size_t i = 0; i < a.iterations.size(); ++i) EXPECT_EQ(a.iterations[i], b.iterations[i]) << "iterations row " << i;
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) EXPECT_EQ(a.episodes[i], b.episodes[i]) << "agent_episodes row " << i;
  EXPECT_EQ(a.attacks.size(), b.attacks.size());
  EXPECT_TRUE(a.attacks == b.attacks) << "attack_steps differ";
}

// Runs train and expects success.
void train_ok(Cli& t, const std::vector<std::string>& args) {
  const Result r = run_starling(args, t.work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
}

// Resume equality: A runs 6 iterations uninterrupted (checkpoints after 2, 4, 6). B is stopped
// after the checkpoint at iteration 2 (its budget ends there) and resumed to 6. C is SIGKILLed
// once its first checkpoint exists (mid-run) and resumed. All three record the same rows.
TEST_F(Cli, TrainResumedAfterStopOrSigkillEqualsUninterrupted) {
  constexpr int kSteps = 6 * 64;
  const std::string a = work / "a.sqlite", b = work / "b.sqlite", c = work / "c.sqlite";
  train_ok(*this, train_args("ippo", kSteps, a, work / "ca"));
  const Recorded ra = recorded(a);
  ASSERT_EQ(ra.iterations.size(), 6u);
  ASSERT_GT(ra.attacks.size(), 0u);

  // B: stopped at iteration 2 (a budget of 2 iterations), resumed with the budget grown to 6. The
  // learning-rate decay reads the budget, so a grown budget equals an uninterrupted run only with
  // it off (docs/learning.md section 5): B and its reference A0 run with --lr-anneal false.
  const std::string a0 = work / "a0.sqlite";
  const std::vector<std::string> constant_lr{"--lr-anneal", "false"};
  train_ok(*this, train_args("ippo", kSteps, a0, work / "ca0", constant_lr));
  const Recorded ra0 = recorded(a0);
  EXPECT_NE(ra0.iterations[1], ra.iterations[1]) << "the decay (on by default) changes the second iteration's update";
  train_ok(*this, train_args("ippo", 2 * 64, b, work / "cb", constant_lr));
  {
    Db d(b);
    EXPECT_EQ(d.one("SELECT count(*) FROM iterations"), "2");
    EXPECT_EQ(d.one("SELECT status FROM runs"), "completed");
  }
  const Result rb = run_starling(train_args("ippo", kSteps, b, work / "cb", {"--resume", "--run", "1", "--lr-anneal", "false"}), work.path());
  ASSERT_EQ(rb.exit_code, 0) << rb;
  EXPECT_NE(rb.err.find("resuming run 1 at iteration 2/6 (128 env steps)"), std::string::npos) << rb;
  // The resumed process's progress lines count on from iteration 3 with the run's totals.
  EXPECT_NE(rb.err.find("\niter 3/6  s/c/o "), std::string::npos) << rb;
  EXPECT_EQ(rb.err.find("iter 2/6"), std::string::npos) << rb;
  {
    Db d(b);
    EXPECT_EQ(d.one("SELECT count(*) FROM runs"), "1") << "the resumed process continues run 1";
    EXPECT_EQ(d.one("SELECT status || ' ' || (ended_at IS NOT NULL) FROM runs"), "completed 1");
  }
  expect_same(ra0, recorded(b));

  // C (the defaults, decay on): SIGKILL once iteration 3 is flushed (the checkpoint of iteration 2 written; a fresh run
  // also writes one of iteration 0 before it starts), then resume.
  const Child child = start_starling(train_args("ippo", kSteps, c, work / "cc"), work.path(), work / "c.out", work / "c.err");
  bool exited = false;
  const auto t0 = std::chrono::steady_clock::now();
  auto flushed_iterations = [&]() -> long long {
    if (!fs::exists(c)) return -1;
    try {
      return std::stoll(Db(c).one("SELECT count(*) FROM iterations"));
    } catch (const std::exception&) {
      return -1;
    }
  };
  while (flushed_iterations() < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    int status = 0;
    if (::waitpid(child.pid, &status, WNOHANG) == child.pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(exited) << "the run ended before it could be killed:\n" << read_text(child.err_file);
  ASSERT_GE(flushed_iterations(), 3) << "iteration 3 not flushed within 60 s";
  ASSERT_EQ(::kill(child.pid, SIGKILL), 0);
  const Result killed = wait_starling(child);
  ASSERT_EQ(killed.exit_code, -1) << "the run finished before SIGKILL arrived; the test needs a longer run";
  int flushed = 0;
  {
    Db d(c);
    EXPECT_EQ(d.one("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(d.one("SELECT status FROM runs"), "running");
    flushed = std::stoi(d.one("SELECT count(*) FROM iterations"));
    EXPECT_GE(flushed, 3);
    EXPECT_LT(flushed, 6);
    EXPECT_EQ(d.one("SELECT max(iteration) FROM iterations"), std::to_string(flushed)) << "iterations 1..n, no gap";
    // Every flushed iteration's rows, and nothing of an unflushed one.
    const auto part = recorded(c);
    for (std::size_t i = 0; i < part.iterations.size(); ++i) EXPECT_EQ(part.iterations[i], ra.iterations[i]);
    EXPECT_EQ(d.one("SELECT count(*) FROM agent_episodes WHERE iteration > " + std::to_string(flushed)), "0");
    EXPECT_EQ(d.one("SELECT count(*) FROM agent_episodes"),
              Db(a).one("SELECT count(*) FROM agent_episodes WHERE iteration <= " + std::to_string(flushed)));
  }
  const Result rc = run_starling(train_args("ippo", kSteps, c, work / "cc", {"--resume", "--run", "1"}), work.path());
  ASSERT_EQ(rc.exit_code, 0) << rc;
  {
    Db d(c);
    EXPECT_EQ(d.one("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(d.one("SELECT count(*) || ' ' || status FROM runs"), "1 completed");
  }
  expect_same(ra, recorded(c));

  // A finished run cannot be resumed without a larger budget.
  const Result again = run_starling(train_args("ippo", kSteps, c, work / "cc", {"--resume", "--run", "1"}), work.path());
  EXPECT_EQ(again.exit_code, 2) << again;
  EXPECT_NE(again.err.find("already completed its 6 iterations"), std::string::npos) << again;
  EXPECT_EQ(Db(c).one("SELECT status FROM runs"), "completed");
}

// Each algorithm trains end to end and writes its records; eval of its checkpoint records
// agent-episodes with iteration -1.
TEST_F(Cli, EveryAlgorithmTrainsAndEvaluatesThroughTheBinary) {
  const std::string ckpts = work / "ck";
  for (const std::string algo : {"ippo", "ippo-local", "mfpo", "copo"}) {
    SCOPED_TRACE(algo);
    const std::string tdb = work / (algo + ".sqlite");
    // 100 env steps at 64 per iteration: ceil = 2 iterations, 128 env steps.
    // Named runs: each store's run 1 in a folder of its own, ckpts/<algo>/.
    const Result r = run_starling(train_args(algo, 100, tdb, ckpts, {"--run-name", algo}), work.path());
    ASSERT_EQ(r.exit_code, 0) << r;
    EXPECT_NE(r.out.find("run 1 trained " + algo + " on intersection (attack random, seed 5)"), std::string::npos) << r;
    EXPECT_NE(r.out.find("recorded in " + tdb + " as run 1"), std::string::npos) << r;
    // One progress line per iteration in a pipe, after the run's header and the columns' legend;
    // each line's values are the iteration's row (success, crash, out, return, entropy, KL, clip
    // fraction) at the line's precision, within 100 columns.
    const std::vector<std::string> err = lines_of(r.err);
    ASSERT_EQ(err.size(), 3u + 2u) << r;
    EXPECT_EQ(err[0], "run 1 (" + algo + "): 2 iterations of 64 env steps (128), checkpoints in " + ckpts + "/" + algo);
    EXPECT_EQ(err[1].rfind("per iteration: s/c/o = success/crash/out", 0), 0u) << err[1];
    const std::regex line(
        R"(^iter (\d)/2  s/c/o (\.\d{3}|1\.000)/(\.\d{3}|1\.000)/(\.\d{3}|1\.000) ret (-?\d+\.\d) ent (-?\d+\.\d\d) kl (-?\.\d{4}|-?\d+\.\d{4}) clip (\.\d{3}|1\.000)  \d+ sps \d+ s left$)");
    Db rows(tdb);
    for (int k = 1; k <= 2; ++k) {
      const std::string& l = err[static_cast<std::size_t>(2 + k)];
      std::smatch m;
      ASSERT_TRUE(std::regex_match(l, m, line)) << "unexpected stderr line: " << l;
      EXPECT_LE(l.size(), 100u) << l;
      EXPECT_EQ(m[1], std::to_string(k));
      const std::string where = " FROM iterations WHERE iteration = " + std::to_string(k);
      const auto near = [&](const std::string& shown, const std::string& column, double half_unit) {
        EXPECT_NEAR(std::stod(shown), rows.number("SELECT " + column + where), half_unit + 1e-12) << column << " in " << l;
      };
      near(m[2], "success_rate", 5e-4);
      near(m[3], "crash_rate", 5e-4);
      near(m[4], "out_rate", 5e-4);
      near(m[5], "mean_return", 5e-2);
      near(m[6], "entropy", 5e-3);
      near(m[7], "approx_kl", 5e-5);
      near(m[8], "clip_fraction", 5e-4);
    }
    EXPECT_NE(r.err.find(" 0 s left"), std::string::npos);
    {
      Db d(tdb);
      EXPECT_EQ(d.one("SELECT command || ' ' || status || ' ' || algorithm || ' ' || attack FROM runs"),
                "train completed " + algo + " random");
      EXPECT_NE(d.one("SELECT torch_version FROM runs"), "");
      EXPECT_EQ(d.one("SELECT group_concat(iteration || ':' || env_steps, ' ') FROM (SELECT * FROM iterations ORDER BY iteration)"),
                "1:64 2:128");
      EXPECT_EQ(d.one("SELECT count(*) FROM agent_episodes WHERE iteration NOT IN (1, 2)"), "0");
      // Each iteration's agent_episodes count is its rows; the checkpoint (and last) iteration
      // ends the env episode, so every agent spawned has its row (ids count up from 0).
      EXPECT_EQ(d.one("SELECT count(*) FROM iterations i WHERE agent_episodes !="
                      " (SELECT count(*) FROM agent_episodes e WHERE e.iteration = i.iteration)"),
                "0");
      EXPECT_GE(d.number("SELECT count(*) FROM agent_episodes WHERE iteration = 2"), 1.0);
      EXPECT_EQ(d.number("SELECT count(*) FROM agent_episodes"),
                d.number("SELECT sum(n) FROM (SELECT max(agent_id) + 1 AS n FROM agent_episodes GROUP BY env_episode)"));
      EXPECT_GT(d.number("SELECT count(*) FROM attack_steps"), 0.0);
      // 6 agents at reset; active + dying cars never exceed 6, so at most 6 samples per env step.
      EXPECT_LE(d.number("SELECT agent_steps FROM iterations WHERE iteration = 2"), 6.0 * 128);
      EXPECT_GT(d.number("SELECT agent_steps FROM iterations WHERE iteration = 2"), 3.0 * 128);
      EXPECT_LE(d.number("SELECT max(mean_active_agents + mean_wrecks) FROM iterations"), 6.0 + 1e-9);
      if (algo == "copo") {
        EXPECT_GT(d.number("SELECT min(lcf_std) FROM iterations"), 0.0);
      } else {
        EXPECT_EQ(d.number("SELECT max(abs(lcf_mean) + lcf_std) FROM iterations"), 0.0);
      }
    }
    const std::string edb = work / (algo + "_eval.sqlite");
    // No --algo: eval reads the algorithm from the checkpoint and records it.
    const Result e = run_starling({"eval", "--scenario", scenario("intersection"), "--agents", "6",
                                   "--horizon", "60", "--max-agent-steps", "120", "--episodes", "1", "--seed", "5",
                                   "--checkpoint", ckpts + "/" + algo + "/latest-" + algo + ".ckpt", "--db", edb, "--record-trajectories"},
                                  work.path());
    ASSERT_EQ(e.exit_code, 0) << e;
    Db d(edb);
    EXPECT_EQ(d.one("SELECT command || ' ' || status || ' ' || algorithm FROM runs"), "eval completed " + algo);
    EXPECT_NE(d.one("SELECT config_ini FROM runs").find("\nalgo = " + algo + "\n"), std::string::npos);
    EXPECT_GE(d.number("SELECT count(*) FROM agent_episodes"), 6.0);
    EXPECT_EQ(d.one("SELECT count(*) FROM agent_episodes WHERE iteration != -1"), "0");
    // One trajectories row per step each agent acted; training recorded none.
    EXPECT_EQ(d.number("SELECT count(*) FROM trajectories"), d.number("SELECT sum(length_steps) FROM agent_episodes"));
    EXPECT_EQ(Db(tdb).one("SELECT count(*) FROM trajectories"), "0");
  }
}

// Every numeric training flag is range-checked before anything starts (exit 2, the flag named,
// nothing written).
// --defence drop-flagged through the binary: iterations.flagged_transitions counts the flagged
// steps, which are attacked steps (at most one per attack_steps row, most of them caught); the
// attacker's benign twin flags nothing; the configuration records the defence.
TEST_F(Cli, DefendedTrainingRecordsItsFlaggedTransitions) {
  const std::string ckpts = work / "ck";
  const std::string attacked = work / "defended.sqlite", benign = work / "benign.sqlite";
  ASSERT_EQ(run_starling(with_option(train_args("ippo-local", 128, attacked, ckpts,
                                                {"--run-name", "d", "--defence", "drop-flagged", "--attackers", "2",
                                                 "--attack-target", "persistent"}),
                                     "--attack", "anti-correlated"),
                         work.path()).exit_code, 0);
  {
    Db d(attacked);
    const double flagged = d.number("SELECT SUM(flagged_transitions) FROM iterations");
    const double steps = d.number("SELECT COUNT(*) FROM attack_steps");
    EXPECT_GT(steps, 0);
    EXPECT_GT(flagged, steps / 2) << flagged << " of " << steps;
    EXPECT_LE(flagged, steps);
    EXPECT_EQ(d.number("SELECT COUNT(*) FROM runs WHERE config_ini LIKE '%defence = drop-flagged%'"), 1);
  }
  ASSERT_EQ(run_starling(with_option(train_args("ippo-local", 128, benign, ckpts, {"--run-name", "b", "--defence", "drop-flagged"}),
                                     "--attack", "benign"),
                         work.path()).exit_code, 0);
  Db b(benign);
  EXPECT_EQ(b.number("SELECT SUM(flagged_transitions) FROM iterations"), 0);
  EXPECT_EQ(b.number("SELECT COUNT(*) FROM iterations"), 2);
}

TEST_F(Cli, TrainFlagsAreRangeCheckedBeforeAnythingStarts) {
  const std::string ck = work / "ck";
  auto train = [&](std::vector<std::string> extra) { return train_args("ippo", 64, db, ck, std::move(extra)); };
  // Every numeric training flag is range-checked before anything starts.
  for (const char* lr : {"inf", "1e300", "nan", "0", "-0.1", "1.5"}) {
    expect_error(train({"--lr", lr}), {"--lr must be in (0, 1]"});
  }
  expect_error(train({"--clip", "inf"}), {"--clip must be", "inf"});
  expect_error(train({"--max-grad-norm", "nan"}), {"--max-grad-norm must be", "nan"});
  expect_error(with_option(train({}), "--epochs", "0"), {"--epochs must be in 1..1000, got 0"});
  expect_error(with_option(train({}), "--minibatch", "1"), {"--minibatch must be at least 2, got 1"});
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  expect_error(train({"--torch-threads", std::to_string(cores + 1)}),
               {"--torch-threads must be in 0..the machine's " + std::to_string(cores), "got " + std::to_string(cores + 1)});
  expect_error(train({"--torch-threads", "-1"}), {"--torch-threads", "got -1"});
  // --overlap's collector thread beside the update's threads must fit the cores (issue 23).
  if (cores >= 2) {
    expect_error(train({"--overlap", "true", "--torch-threads", std::to_string(cores)}),
                 {"--overlap true runs the collector's thread beside the update's " + std::to_string(cores) + " LibTorch",
                  "pass --torch-threads " + std::to_string(cores - 1) + " or --overlap false"});
    expect_error(train({"--overlap", "true", "--torch-threads", "0"}), {"LibTorch default of one thread per core"});
  }
  expect_error(with_option(train({}), "--seed", "-1"), {"--seed must be a non-negative integer, got -1"});
  // The PpoDef / LcfDef settings: each bound, the flag named.
  expect_error(train({"--gamma", "0"}), {"--gamma must be in (0, 1], got 0"});
  expect_error(train({"--gae-lambda", "1.5"}), {"--gae-lambda must be in [0, 1], got 1.5"});
  expect_error(train({"--adam-eps", "0"}), {"--adam-eps must be in (0, 1], got 0"});
  expect_error(train({"--vf-clip", "inf"}), {"--vf-clip must be a finite number", "got inf"});
  expect_error(train({"--vf-coef", "-1"}), {"--vf-coef must be a finite number >= 0, got -1"});
  expect_error(train({"--entropy-coef", "nan"}), {"--entropy-coef must be a finite number >= 0, got nan"});
  expect_error(train({"--init-log-std", "3"}), {"--init-log-std must be in [-10, 2], got 3"});
  expect_error(train({"--obs-clip", "0"}), {"--obs-clip must be in (0, 1e+06], got 0"});
  expect_error(train({"--hidden", "0"}), {"--hidden must be in 1..4096, got 0"});
  expect_error(train({"--layers", "17"}), {"--layers must be in 1..16, got 17"});
  expect_error(train({"--lcf-init-mean", "1"}), {"--lcf-init-mean must be in (-1, 1), got 1"});
  expect_error(train({"--lcf-init-std", "8"}), {"--lcf-init-std must be in (0, 7.38905609893065], got 8"});
  expect_error(train({"--lcf-lr", "2"}), {"--lcf-lr must be in (0, 1], got 2"});
  expect_error(train({"--lcf-iters", "-1"}), {"--lcf-iters must be in 0..1000, got -1"});
  expect_error(train({"--lcf-minibatch", "1"}), {"--lcf-minibatch must be 0 (= --minibatch) or at least 2, got 1"});
  expect_error(train({"--lcf-gamma-global", "1.01"}), {"--lcf-gamma-global must be in (0, 1], got 1.01"});
  expect_error(train({"--adv-norm", "maybe"}), {"adv-norm"});
  expect_error(train({"--precision", "fp16"}), {"--precision must be fp32, bf16 or auto, got 'fp16'"});
}

// Every learning setting reaches the run: stored in config_ini (defaults included), the network
// shape used (eval reads it from the checkpoint; flags that disagree are refused), the precision
// and why in runs.precision.
TEST_F(Cli, LearningSettingsAreRecordedAndTheNetworkShapeIsTheCheckpoints) {
  const std::string ck = work / "ck";
  const Result r = run_starling(train_args("ippo", 64, db, ck, {"--gamma", "0.98", "--hidden", "16", "--layers", "1",
                                                                "--adv-norm", "false", "--precision", "fp32"}),
                                work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  Db d(db);
  EXPECT_EQ(d.one("SELECT precision FROM runs"), "fp32 (asked for)");
  const std::string ini = d.one("SELECT config_ini FROM runs");
  for (const char* line : {"gamma = 0.98\n", "hidden = 16\n", "layers = 1\n", "adv-norm = false\n", "precision = fp32\n",
                           "gae-lambda = 0.95\n", "vf-clip = 10\n", "entropy-coef = 0\n", "init-log-std = 0\n",
                           "lcf-init-std = 0.1\n", "lcf-lr = 0.0001\n", "lcf-iters = 5\n", "lcf-gamma-global = 1\n"}) {
    EXPECT_NE(ini.find(line), std::string::npos) << "config_ini lacks " << line << ":\n" << ini;
  }
  auto eval = [&](std::vector<std::string> shape) {
    std::vector<std::string> a{"eval", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6",
                               "--horizon", "30", "--max-agent-steps", "60", "--episodes", "1",
                               "--checkpoint", ck + "/run-1/latest-ippo.ckpt", "--db", work / "eval.sqlite"};
    a.insert(a.end(), shape.begin(), shape.end());
    return a;
  };
  // A shape that disagrees with the checkpoint's: refused, naming the checkpoint's, nothing written.
  const Result refused = run_starling(eval({"--hidden", "16", "--layers", "2"}), work.path());
  EXPECT_EQ(refused.exit_code, 2) << refused;
  EXPECT_NE(refused.err.find("--layers 2 does not match checkpoint"), std::string::npos) << refused;
  EXPECT_NE(refused.err.find("whose networks have layers 1; drop --layers"), std::string::npos) << refused;
  EXPECT_FALSE(fs::exists(work / "eval.sqlite"));
  // Without the flags eval reads the shape (hidden 16, 1 layer) from the checkpoint and records it.
  const Result e = run_starling(eval({}), work.path());
  ASSERT_EQ(e.exit_code, 0) << e;
  EXPECT_EQ(Db(work / "eval.sqlite").one("SELECT precision FROM runs"), "fp32 (asked for)");
  const std::string eval_ini = Db(work / "eval.sqlite").one("SELECT config_ini FROM runs");
  EXPECT_NE(eval_ini.find("hidden = 16\n"), std::string::npos) << eval_ini;
  EXPECT_NE(eval_ini.find("layers = 1\n"), std::string::npos) << eval_ini;
  // The flags agreeing with the checkpoint are accepted.
  const Result same = run_starling(eval({"--hidden", "16", "--layers", "1"}), work.path());
  ASSERT_EQ(same.exit_code, 0) << same;
  EXPECT_EQ(Db(work / "eval.sqlite").one("SELECT COUNT(*) FROM runs"), "2");
}

TEST_F(Cli, TrainAndEvalRejectBadInputWritingNothing) {
  const std::string ck = work / "ck";
  auto train = [&](std::vector<std::string> extra) { return train_args("ippo", 64, db, ck, std::move(extra)); };
  expect_error(train_args("ppo", 64, db, ck), {"unknown algorithm 'ppo'"});
  expect_error(with_option(train({}), "--env-steps", "0"), {"--env-steps must be at least 1, got 0"});
  expect_error(with_option(train({}), "--steps-per-iteration", "0"), {"--steps-per-iteration must be in 1..1000000, got 0"});
  expect_error(with_option(train({}), "--checkpoint-every", "-1"), {"--checkpoint-every must be at least 0, got -1"});
  expect_error(train({"--resume"}), {"--resume needs the run to continue: --run-name NAME for a named run, --run ID"});
  expect_error(train({"--resume", "--run", "1"}), {"--resume: no checkpoint", "run-1/latest-ippo.ckpt"});
  expect_error(train({"--run", "1"}), {"--run only says which run --resume continues"});
  expect_error(train({"--run-name", "a/b"}), {"--run-name 'a/b' must be one folder name"});
  expect_error(train({"--run-name", "run-3"}), {"--run-name 'run-3' is the checkpoint folder of unnamed run 3"});
  expect_error(train({"--keep-checkpoints", "-1"}), {"--keep-checkpoints must be 0 (every one)", "got -1"});
  expect_error(train({"--friction-mu", "-1"}), {"--friction-mu must be 0 (off)", "got -1"});

  // A copo checkpoint (made outside the working directory) given as another algorithm's.
  const std::string copo_db = data / "copo.sqlite", copo_ck = data / "ck";
  ASSERT_EQ(run_starling(train_args("copo", 64, copo_db, copo_ck), data.path()).exit_code, 0);
  const std::string copo_file = copo_ck + "/run-1/latest-copo.ckpt";
  auto eval = [&](const std::string& algo, const std::string& checkpoint) {
    return std::vector<std::string>{"eval", "--scenario", scenario("intersection"), "--algo", algo, "--agents", "6",
                                    "--episodes", "1", "--checkpoint", checkpoint, "--db", db};
  };
  expect_error(eval("ippo", copo_file), {"--algo ippo does not match checkpoint " + copo_file, "holds a copo policy"});
  expect_error(eval("ippo", data / "missing.ckpt"), {"does not exist"});
  expect_error(eval("bogus", copo_file), {"unknown algorithm 'bogus'"});

  // A corrupt checkpoint: for eval, and under the resume name.
  write_text(data / "junk.ckpt", "this is not a checkpoint");
  expect_error(eval("ippo", data / "junk.ckpt"), {"is not a Starling checkpoint"});
  fs::create_directories(data / "ck2/run-1");
  write_text(data / "ck2/run-1/latest-copo.ckpt", "this is not a checkpoint");
  const std::string before = read_text(copo_db);
  expect_error(train_args("copo", 128, copo_db, data / "ck2", {"--resume", "--run", "1"}), {"is not a Starling checkpoint"});
  // A checkpoint resumed against a database without it, or whose run 1 is not that run.
  expect_error(train_args("copo", 128, db, copo_ck, {"--resume", "--run", "1"}), {"--resume: database", "does not exist"});
  const std::string sim_db = data / "sim.sqlite";
  ASSERT_EQ(run_starling({"simulate", "--scenario", scenario("intersection"), "--db", sim_db, "--episodes", "1",
                          "--horizon", "20", "--max-agent-steps", "20", "--agents", "6", "--quiet"},
                         data.path()).exit_code, 0);
  const std::string sim_before = read_text(sim_db);
  expect_error(train_args("copo", 128, sim_db, copo_ck, {"--resume", "--run", "1"}), {"belongs to run 1", "a 'simulate' run"});
  EXPECT_EQ(Db(sim_db).one("SELECT command || ' ' || status FROM runs"), "simulate completed");
  EXPECT_EQ(read_text(copo_db), before) << "a refused resume changed the run's database";
}

// Settings in range that still blow the networks up (the largest learning rate, no gradient clip,
// many epochs over tiny minibatches): the run is marked failed with the message, and the failed
// iteration records nothing.
TEST_F(Cli, TrainWithNonFiniteLossMarksTheRunFailed) {
  // A value loss weighted 1e300 overflows at the first minibatch. (The policy side no longer
  // overflows even at lr 1 with every bound off: the ratio's cap keeps it finite.)
  std::vector<std::string> args = with_option(train_args("ippo", 128, db, work / "ck", {"--lr", "1", "--max-grad-norm", "0", "--vf-coef", "1e300"}),
                                              "--minibatch", "8");
  const Result r = run_starling(args, work.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  const std::regex failed(R"(starling train: failed: non-finite [a-z ]+ in training iteration ([12]))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, failed)) << r;
  const std::string iteration = m[1];
  Db d(db);
  const std::string status = d.one("SELECT status || ': ' || message FROM runs");
  EXPECT_EQ(status.rfind("failed: non-finite ", 0), 0u) << status;
  EXPECT_NE(status.find("in training iteration " + iteration), std::string::npos) << status;
  EXPECT_EQ(d.one("SELECT count(*) FROM iterations WHERE iteration >= " + iteration), "0");
}

// A checkpoint with one flipped byte is refused by eval and by --resume (exit 2, the file named,
// nothing written); the intact copy still evaluates.
TEST_F(Cli, FlippedCheckpointIsRefusedByEvalAndResume) {
  const std::string ck = data / "ck", train_db = data / "t.sqlite";
  ASSERT_EQ(run_starling(train_args("ippo", 64, train_db, ck), data.path()).exit_code, 0);
  const std::string file = ck + "/run-1/latest-ippo.ckpt";
  const std::string bytes = read_text(file);
  ASSERT_GT(bytes.size(), 1000u);
  const std::string bad = data / "bad.ckpt";
  auto eval = [&](const std::string& checkpoint) {
    return std::vector<std::string>{"eval", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6",
                                    "--episodes", "1", "--horizon", "20", "--checkpoint", checkpoint, "--db", db};
  };
  for (const double at : {0.0, 0.001, 0.2, 0.5, 0.77, 0.999}) {
    const std::size_t off = std::min(bytes.size() - 1, static_cast<std::size_t>(at * static_cast<double>(bytes.size())));
    SCOPED_TRACE("offset " + std::to_string(off));
    std::string copy = bytes;
    copy[off] = static_cast<char>(copy[off] ^ 0x04);
    write_text(bad, copy);
    expect_error(eval(bad), {"checkpoint " + bad, "corrupt"});
  }
  std::string copy = bytes;
  copy[bytes.size() / 3] = static_cast<char>(copy[bytes.size() / 3] ^ 0x01);
  write_text(file, copy);
  const std::string before = read_text(train_db);
  expect_error(train_args("ippo", 128, train_db, ck, {"--resume", "--run", "1"}), {"checkpoint " + file, "corrupt"});
  EXPECT_EQ(read_text(train_db), before);
  write_text(file, bytes);
  const Result r = run_starling(eval(file), work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
}

}  // namespace
}  // namespace starling::cli_test
#endif

#ifdef STARLING_CLI_TRAIN
namespace starling::cli_test {
namespace {

// A closed pipe (`train ... 2>&1 | head -1`: the progress line's reader went away) stops the run
// at its next step like SIGTERM: its row ends 'interrupted' with the reason, exit 128 + SIGPIPE.
TEST(TrainPipe, AClosedPipeEndsTheRunInterruptedWithAMessage) {
  TempDir tmp;
  const std::string db = tmp / "pipe.sqlite";
  const std::string cmd = "cd '" + source_dir().string() + "' && SUMO_HOME=/usr/share/sumo '" + std::string(STARLING_BINARY) +
                          "' train --scenario sumo_scenarios/intersection --algo ippo --env-steps 4096 --steps-per-iteration 256"
                          " --db '" + db + "' --checkpoint-dir '" + tmp / "ck" + "' 2>&1 | head -1 > /dev/null;"
                          " exit \\${PIPESTATUS[0]}";
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGPIPE);
  Db rows(db);
  EXPECT_EQ(rows.one("SELECT status FROM runs"), "interrupted");
  EXPECT_NE(rows.one("SELECT message FROM runs").find("interrupted by SIGPIPE"), std::string::npos);
}

// A checkpoint that cannot be written (here its path is a directory) is a failure of the run,
// not bad input: exit 1, the run row 'failed' with the reason, no temporary file left.
TEST(TrainPipe, AnUnwritableCheckpointFailsTheRunWithItsReason) {
  TempDir tmp;
  fs::create_directories(fs::path(tmp / "ck") / "run-1" / "latest-ippo.ckpt");
  const Result r = run_starling({"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--env-steps", "512",
                                 "--steps-per-iteration", "256", "--db", tmp / "r.sqlite", "--checkpoint-dir", tmp / "ck"},
                                source_dir());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("cannot write checkpoint"), std::string::npos) << r;
  Db rows(tmp / "r.sqlite");
  EXPECT_EQ(rows.one("SELECT status FROM runs"), "failed");
  EXPECT_NE(rows.one("SELECT message FROM runs").find("it is a directory"), std::string::npos);
  for (const std::string& f : listing(tmp / "ck")) EXPECT_EQ(f.find(".tmp"), std::string::npos) << f;
  EXPECT_TRUE(fs::is_directory(fs::path(tmp / "ck") / "run-1" / "latest-ippo.ckpt")) << "left as it was";
}

}  // namespace
}  // namespace starling::cli_test
#endif
