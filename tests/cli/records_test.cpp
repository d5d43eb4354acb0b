// Records that never lie, through the real binary: runs.config_ini repeats a run bit for bit
// (simulate, train, eval), SIGTERM ends a run 'interrupted' with what it computed (and a train
// run resumes from it to the uninterrupted records), a busy database is waited for, and
// --resume refuses other settings and a second process.
#include "cli/cli_support.hpp"

#include <signal.h>

#include <chrono>
#include <functional>
#include <future>
#include <thread>

namespace starling::cli_test {
namespace {

using Clock = std::chrono::steady_clock;

// Every column of agent_episodes and attack_steps but run_id, of one run.
std::string episodes_of(std::int64_t run) {
  return "SELECT iteration, env_episode, agent_id, spawn_index, is_target, outcome, episode_return, length_steps,"
         " distance_m, route_progress_m, attacked_steps, steps_near_attacker, spawn_lane, exit_edge, spawn_step,"
         " spawn_s_m, end_x_m, end_y_m, end_place, crash_with FROM agent_episodes WHERE run_id = " +
         std::to_string(run) + " ORDER BY env_episode, agent_id";
}
std::string attacks_of(std::int64_t run) {
  return "SELECT env_episode, step, target_agent, neighbour_count, mean_nb_steering, mean_nb_acceleration,"
         " clean_steering, clean_acceleration, applied_steering, applied_acceleration FROM attack_steps WHERE run_id = " +
         std::to_string(run) + " ORDER BY env_episode, step, target_agent";
}
// Every column of iterations but run_id and the wall-time ones.
std::string iterations_of(std::int64_t run) {
  return "SELECT iteration, env_steps, agent_steps, agent_episodes, success_rate, crash_rate, out_rate, timeout_rate,"
         " mean_return, policy_loss, value_loss, entropy, approx_kl, clip_fraction, explained_variance, lcf_mean, lcf_std,"
         " mean_active_agents, mean_wrecks FROM iterations WHERE run_id = " +
         std::to_string(run) + " ORDER BY iteration";
}

// The value of a one-value query, or -1 while the database (or its schema) is not there yet.
long long poll_count(const std::string& db, const std::string& sql) {
  if (!fs::exists(db)) return -1;
  try {
    return std::stoll(Db(db).one(sql));
  } catch (const std::exception&) {
    return -1;
  }
}

// Waits (up to 60 s) until ready() or the child exits; true when ready() held first.
bool wait_until(const Child& child, const std::function<bool()>& ready) {
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < std::chrono::seconds(60)) {
    if (ready()) return true;
    int status = 0;
    if (::waitpid(child.pid, &status, WNOHANG) == child.pid) {
      ADD_FAILURE() << "the run ended before the test could act:\n" << read_text(child.err_file);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ADD_FAILURE() << "timed out waiting for the run";
  return false;
}

// A config file holding run `run`'s stored config_ini.
std::string stored_config(Cli& t, const std::string& db, std::int64_t run, const std::string& name) {
  const std::string ini = Db(db).one("SELECT config_ini FROM runs WHERE run_id = " + std::to_string(run));
  const std::string file = t.data / name;
  write_text(file, ini);
  return file;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `starling simulate` on the intersection into the fixture's database.
std::vector<std::string> sim_args(Cli& t, const std::vector<std::string>& extra) {
  return concat({"simulate", "--scenario", scenario("intersection"), "--db", t.db, "--quiet"}, extra);
}

// ---- runs.config_ini -----------------------------------------------------------------------

// Decimals are stored exactly, repeated options once per value; feeding the stored text back
// with --config records the same rows and the same configuration.
TEST_F(Cli, StoredConfigRepeatsASimulateRunBitForBit) {
  const Result r = run_starling(sim_args(*this,
                                         {"--agents", "6", "--horizon", "80", "--max-agent-steps", "120", "--episodes", "2",
                                          "--seed", "3", "--attack", "anti-correlated", "--attack-threshold", "0",
                                          "--attack-radius", "7.77777777", "--neighbour-radius", "10.000000000000002",
                                          "--sumo-option=--fcd-output=fcd.xml", "--sumo-option=--summary-output=summary.xml"}),
                                work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string ini = Db(db).one("SELECT config_ini FROM runs");
  for (const char* line : {"\nattack-radius = 7.77777777\n", "\nneighbour-radius = 10.000000000000002\n",
                           "\nsumo-option = --fcd-output=fcd.xml\nsumo-option = --summary-output=summary.xml\n",
                           "\nepisodes = 2\n", "\nseed = 3\n"}) {
    EXPECT_NE(ini.find(line), std::string::npos) << "config_ini lacks '" << line << "':\n" << ini;
  }
  EXPECT_EQ(ini.find('?'), std::string::npos) << ini;
  const Result again = run_starling({"simulate", "--config", stored_config(*this, db, 1, "sim.ini")}, work.path());
  ASSERT_EQ(again.exit_code, 0) << again;
  Db d(db);
  EXPECT_EQ(d.one("SELECT group_concat(run_id || ' ' || status, ', ') FROM runs"), "1 completed, 2 completed");
  EXPECT_EQ(d.one("SELECT config_ini FROM runs WHERE run_id = 2"), ini);
  const auto episodes = d.rows(episodes_of(1)), attacks = d.rows(attacks_of(1));
  ASSERT_GT(episodes.size(), 6u);
  ASSERT_GT(attacks.size(), 0u);
  EXPECT_EQ(fnv1a(d.rows(episodes_of(2))), fnv1a(episodes));
  EXPECT_EQ(fnv1a(d.rows(attacks_of(2))), fnv1a(attacks));
  // Another attack radius does change the rows: the comparison can fail.
  const Result other = run_starling(sim_args(*this,
                                             {"--agents", "6", "--horizon", "80", "--max-agent-steps", "120", "--episodes", "2",
                                              "--seed", "3", "--attack", "anti-correlated", "--attack-threshold", "0",
                                              "--attack-radius", "2.5"}),
                                    work.path());
  ASSERT_EQ(other.exit_code, 0) << other;
  EXPECT_NE(fnv1a(Db(db).rows(attacks_of(3))), fnv1a(attacks));
}

// ---- signals ------------------------------------------------------------------------------

// SIGTERM mid-run: exit 143, the run 'interrupted' with the signal named, every agent-episode
// that ended before it recorded and equal to the same agent-episode of an uninterrupted run.
TEST_F(Cli, SigtermInterruptsASimulateRunKeepingWhatItComputed) {
  const std::vector<std::string> args{"--agents", "6", "--horizon", "100", "--max-agent-steps", "150", "--seed", "4"};
  const Child child = start_starling(sim_args(*this, concat(args, {"--episodes", "500"})), work.path(),
                                     work / "s.out", work / "s.err");
  long long seen = 0;
  ASSERT_TRUE(wait_until(child, [&] { return (seen = poll_count(db, "SELECT count(*) FROM agent_episodes")) > 0; }));
  ASSERT_EQ(::kill(child.pid, SIGTERM), 0);
  const Result r = wait_starling(child);
  EXPECT_EQ(r.exit_code, 143) << r;
  EXPECT_NE(r.err.find("starling simulate: interrupted by SIGTERM in env episode "), std::string::npos) << r;
  int last_episode = 0;
  std::vector<std::vector<std::string>> rows;
  {
    Db d(db);
    EXPECT_EQ(d.one("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(d.one("SELECT status || ' ' || (ended_at IS NOT NULL) FROM runs"), "interrupted 1");
    EXPECT_EQ(d.one("SELECT message FROM runs").rfind("interrupted by SIGTERM in env episode ", 0), 0u);
    rows = d.rows(episodes_of(1));
    EXPECT_GE(static_cast<long long>(rows.size()), seen);
    last_episode = std::stoi(d.one("SELECT max(env_episode) FROM agent_episodes"));
    EXPECT_LT(last_episode, 499) << "the run went on to the end";
  }
  // An uninterrupted run of as many env episodes holds every one of those rows.
  const std::string ref = work / "ref.sqlite";
  const Result full = run_starling(concat({"simulate", "--scenario", scenario("intersection"), "--db", ref, "--quiet",
                                           "--episodes", std::to_string(last_episode + 1)},
                                          args),
                                   work.path());
  ASSERT_EQ(full.exit_code, 0) << full;
  const auto ref_rows = Db(ref).rows(episodes_of(1));
  const std::set<std::vector<std::string>> ref_set(ref_rows.begin(), ref_rows.end());
  for (const auto& row : rows) EXPECT_TRUE(ref_set.count(row)) << "a recorded row the uninterrupted run lacks: " << row[1] << "/" << row[2];

  // SIGINT and SIGHUP too: 128 + 2 and 128 + 1.
  for (const auto& [sig, name] : {std::pair{SIGINT, "SIGINT"}, std::pair{SIGHUP, "SIGHUP"}}) {
    const std::string other = work / (std::string(name) + ".sqlite");
    const Child c = start_starling(concat({"simulate", "--scenario", scenario("intersection"), "--db", other, "--quiet",
                                           "--episodes", "500"},
                                          args),
                                   work.path(), work / "o.out", work / "o.err");
    ASSERT_TRUE(wait_until(c, [&] { return poll_count(other, "SELECT count(*) FROM runs") == 1; }));
    ASSERT_EQ(::kill(c.pid, sig), 0);
    const Result rr = wait_starling(c);
    EXPECT_EQ(rr.exit_code, 128 + sig) << rr;
    EXPECT_EQ(Db(other).one("SELECT status || ' ' || substr(message, 1, 22 + length('" + std::string(name) + "')) FROM runs"),
              std::string("interrupted interrupted by ") + name + " in env");
  }
}

// ---- contention ---------------------------------------------------------------------------

// Another connection holds the results file's write lock for 12 s while a run flushes (longer
// than any one statement's busy wait): the run waits, completes, and records every row.
TEST_F(Cli, ARunWaitsForABusyDatabaseAndRecordsEveryRow) {
  const std::vector<std::string> args{"--agents", "6", "--horizon", "100", "--max-agent-steps", "150", "--seed", "8",
                                      "--episodes", "8"};
  const std::string ref = work / "ref.sqlite";
  ASSERT_EQ(run_starling(concat({"simulate", "--scenario", scenario("intersection"), "--db", ref, "--quiet"}, args),
                         work.path()).exit_code, 0);
  const Child child = start_starling(sim_args(*this, args), work.path(), work / "c.out", work / "c.err");
  ASSERT_TRUE(wait_until(child, [&] { return poll_count(db, "SELECT count(*) FROM runs") == 1; }));
  std::promise<std::string> held;
  auto status_while_held = held.get_future();
  const auto t0 = Clock::now();
  std::thread holder([&] {
    sqlite3* h = nullptr;
    sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READWRITE, nullptr);
    sqlite3_busy_timeout(h, 10000);
    if (sqlite3_exec(h, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr) != SQLITE_OK) {
      held.set_value(std::string("lock failed: ") + sqlite3_errmsg(h));
      sqlite3_close(h);
      return;
    }
    std::string status = "?";
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(h, "SELECT status FROM runs", -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) {
      status = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
    }
    sqlite3_finalize(st);
    held.set_value(status);
    std::this_thread::sleep_for(std::chrono::seconds(12));
    sqlite3_exec(h, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_close(h);
  });
  EXPECT_EQ(status_while_held.get(), "running") << "the run must still be writing while the lock is held";
  const Result r = wait_starling(child);
  holder.join();
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_GE(secs, 11.5) << "the run finished while the lock was held";
  Db d(db);
  EXPECT_EQ(d.one("SELECT status || '|' || message FROM runs"), "completed|");
  const auto expected = Db(ref).rows(episodes_of(1));
  ASSERT_GT(expected.size(), 8u);
  EXPECT_EQ(fnv1a(d.rows(episodes_of(1))), fnv1a(expected));
  EXPECT_EQ(d.rows(episodes_of(1)).size(), expected.size());
}

#ifdef STARLING_CLI_TRAIN
// Tiny attacked train runs (as in train_runs_test.cpp): 6 agents, 64 env steps per iteration.
std::vector<std::string> train_args(int env_steps, const std::string& db, const std::string& ckpt_dir,
                                    std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6",
                             "--horizon", "200", "--minibatch", "64", "--epochs", "2", "--env-steps",
                             std::to_string(env_steps), "--checkpoint-every", "2", "--db", db, "--checkpoint-dir",
                             ckpt_dir};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
const std::vector<std::string> kRunSettings{"--steps-per-iteration", "64", "--seed", "5", "--attack", "random",
                                            "--attack-threshold", "0"};

struct TrainRecords {
  std::vector<std::vector<std::string>> episodes, attacks, iterations;
};
TrainRecords train_records(const std::string& db, std::int64_t run = 1) {
  Db d(db);
  return {d.rows(episodes_of(run)), d.rows(attacks_of(run)), d.rows(iterations_of(run))};
}
void expect_same(const TrainRecords& a, const TrainRecords& b) {
  ASSERT_EQ(a.iterations.size(), b.iterations.size());
  for (std::size_t i = 0; i < a.iterations.size(); ++i) EXPECT_EQ(a.iterations[i], b.iterations[i]) << "iterations row " << i;
  EXPECT_EQ(a.episodes.size(), b.episodes.size());
  EXPECT_EQ(fnv1a(a.episodes), fnv1a(b.episodes)) << "agent_episodes differ";
  EXPECT_EQ(a.attacks.size(), b.attacks.size());
  EXPECT_EQ(fnv1a(a.attacks), fnv1a(b.attacks)) << "attack_steps differ";
}

// train and eval: the stored configuration (the budget included) repeats the run.
TEST_F(Cli, StoredConfigRepeatsTrainAndEvalRunsBitForBit) {
  const std::string ck = work / "ck";
  Result r = run_starling(train_args(128, db, ck, concat(kRunSettings, {"--lr", "0.000123456789", "--clip", "0.30000000000000004"})),
                          work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string ini = Db(db).one("SELECT config_ini FROM runs");
  for (const char* line : {"\nenv-steps = 128\n", "\nlr = 0.000123456789\n", "\nclip = 0.30000000000000004\n"}) {
    EXPECT_NE(ini.find(line), std::string::npos) << "config_ini lacks '" << line << "':\n" << ini;
  }
  EXPECT_EQ(ini.find("\nresume ="), std::string::npos) << ini;
  EXPECT_EQ(ini.find('?'), std::string::npos) << ini;
  r = run_starling({"train", "--config", stored_config(*this, db, 1, "train.ini")}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  {
    Db d(db);
    EXPECT_EQ(d.one("SELECT group_concat(run_id || ' ' || status, ', ') FROM runs"), "1 completed, 2 completed");
    EXPECT_EQ(d.one("SELECT config_ini FROM runs WHERE run_id = 2"), ini);
  }
  const TrainRecords first = train_records(db, 1);
  ASSERT_EQ(first.iterations.size(), 2u);
  ASSERT_GT(first.attacks.size(), 0u);
  expect_same(first, train_records(db, 2));

  const std::string edb = work / "eval.sqlite";
  r = run_starling({"eval", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6", "--horizon", "60",
                    "--max-agent-steps", "120", "--episodes", "1", "--seed", "5", "--checkpoint", ck + "/run-1/latest-ippo.ckpt",
                    "--attack", "human-like", "--attack-threshold", "0", "--attack-radius", "7.77777777", "--attack-weight",
                    "0.123456789012345", "--sample", "--db", edb},
                   work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string eini = Db(edb).one("SELECT config_ini FROM runs");
  EXPECT_NE(eini.find("\nattack-radius = 7.77777777\n"), std::string::npos) << eini;
  EXPECT_NE(eini.find("\nattack-weight = 0.123456789012345\n"), std::string::npos) << eini;
  r = run_starling({"eval", "--config", stored_config(*this, edb, 1, "eval.ini")}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  Db d(edb);
  EXPECT_EQ(d.one("SELECT config_ini FROM runs WHERE run_id = 2"), eini);
  const auto episodes = d.rows(episodes_of(1));
  ASSERT_GE(episodes.size(), 6u);
  EXPECT_EQ(fnv1a(d.rows(episodes_of(2))), fnv1a(episodes));
  EXPECT_EQ(fnv1a(d.rows(attacks_of(2))), fnv1a(d.rows(attacks_of(1))));
}

// SIGTERM to `starling eval`: exit 143, 'interrupted', the agent-episodes that ended recorded.
TEST_F(Cli, SigtermInterruptsAnEvalRun) {
  const std::string ck = work / "ck";
  ASSERT_EQ(run_starling(train_args(64, work / "t.sqlite", ck, kRunSettings), work.path()).exit_code, 0);
  const Child child = start_starling({"eval", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6",
                                      "--horizon", "100", "--max-agent-steps", "150", "--episodes", "500", "--seed", "5",
                                      "--checkpoint", ck + "/run-1/latest-ippo.ckpt", "--db", db},
                                     work.path(), work / "e.out", work / "e.err");
  ASSERT_TRUE(wait_until(child, [&] { return poll_count(db, "SELECT count(*) FROM agent_episodes") > 0; }));
  ASSERT_EQ(::kill(child.pid, SIGTERM), 0);
  const Result r = wait_starling(child);
  EXPECT_EQ(r.exit_code, 143) << r;
  Db d(db);
  EXPECT_EQ(d.one("SELECT status || ' ' || (ended_at IS NOT NULL) FROM runs"), "interrupted 1");
  EXPECT_EQ(d.one("SELECT message FROM runs").rfind("interrupted by SIGTERM in evaluation env episode ", 0), 0u);
  EXPECT_GT(d.number("SELECT count(*) FROM agent_episodes"), 0.0);
  EXPECT_LT(d.number("SELECT max(env_episode) FROM agent_episodes"), 499.0);
}

// SIGTERM to `starling train` after `after` holds: exit 143, 'interrupted', whole iterations
// only; `--resume` then completes the run with the uninterrupted run's records.
void sigterm_then_resume(Cli& t, const std::function<bool(const std::string& db, const fs::path& ckpt)>& after,
                         long long min_iterations) {
  constexpr int kSteps = 6 * 64;
  const std::string a = t.work / "a.sqlite", b = t.work / "b.sqlite";
  ASSERT_EQ(run_starling(train_args(kSteps, a, t.work / "ca", kRunSettings), t.work.path()).exit_code, 0);
  const TrainRecords ra = train_records(a);
  ASSERT_EQ(ra.iterations.size(), 6u);

  const fs::path ckpt = fs::path(t.work / "cb") / "run-1" / "latest-ippo.ckpt";
  const Child child = start_starling(train_args(kSteps, b, t.work / "cb", kRunSettings), t.work.path(), t.work / "b.out",
                                     t.work / "b.err");
  ASSERT_TRUE(wait_until(child, [&] { return after(b, ckpt); }));
  ASSERT_EQ(::kill(child.pid, SIGTERM), 0);
  const Result r = wait_starling(child);
  ASSERT_EQ(r.exit_code, 143) << r;
  EXPECT_NE(r.err.find("starling train: interrupted by SIGTERM in training iteration "), std::string::npos) << r;
  {
    Db d(b);
    EXPECT_EQ(d.one("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(d.one("SELECT status || ' ' || (ended_at IS NOT NULL) FROM runs"), "interrupted 1");
    const long long n = std::stoll(d.one("SELECT count(*) FROM iterations"));
    EXPECT_GE(n, min_iterations);
    EXPECT_LT(n, 6);
    EXPECT_EQ(d.one("SELECT message FROM runs").rfind("interrupted by SIGTERM in training iteration " + std::to_string(n + 1) +
                                                      " (" + std::to_string(n) + " whole iterations recorded)", 0),
              0u)
        << d.one("SELECT message FROM runs");
    // Whole iterations, equal to the uninterrupted run's.
    const TrainRecords part = train_records(b);
    for (std::size_t i = 0; i < part.iterations.size(); ++i) EXPECT_EQ(part.iterations[i], ra.iterations[i]);
    EXPECT_EQ(d.one("SELECT count(*) FROM agent_episodes"),
              Db(a).one("SELECT count(*) FROM agent_episodes WHERE iteration <= " + std::to_string(n)));
  }
  const Result resumed = run_starling(train_args(kSteps, b, t.work / "cb", concat(kRunSettings, {"--resume", "--run", "1"})), t.work.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed;
  EXPECT_EQ(Db(b).one("SELECT count(*) || ' ' || status || ' ' || message FROM runs"), "1 completed ");
  expect_same(ra, train_records(b));
}

// Interrupted before the first scheduled checkpoint (iteration 2): resumed from iteration 0.
TEST_F(Cli, SigtermBeforeTheFirstCheckpointInterruptsAndResumesFromIterationZero) {
  sigterm_then_resume(*this, [](const std::string&, const fs::path& ckpt) { return fs::exists(ckpt); }, 0);
}

// Interrupted after iteration 3 (checkpoint of iteration 2 on disk): resumed from it.
TEST_F(Cli, SigtermMidRunInterruptsAndResumesToTheUninterruptedRecords) {
  sigterm_then_resume(*this, [](const std::string& file, const fs::path&) {
    return poll_count(file, "SELECT count(*) FROM iterations") >= 3;
  }, 3);
}

// --resume with other settings is refused naming each with both values, writing nothing; a
// second process on a run being trained is refused while the first lives; the resumed run's
// config_ini holds its new budget.
TEST_F(Cli, ResumeRefusesOtherSettingsAndASecondProcess) {
  const std::string ck = work / "ck";
  ASSERT_EQ(run_starling(train_args(128, db, ck, kRunSettings), work.path()).exit_code, 0);
  const std::string db_before = read_text(db), ckpt_before = read_text(ck + "/run-1/latest-ippo.ckpt");
  // Another seed, no attacker, another iteration length.
  Result r = run_starling(train_args(6 * 64, db, ck, {"--steps-per-iteration", "32", "--seed", "6", "--resume", "--run", "1"}), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  for (const char* phrase : {"--resume: run 1 was started with other settings", "--seed: the run has '5', this invocation '6'",
                             "--attack: the run has 'random', this invocation 'none'",
                             "--attack-threshold: the run has '0', this invocation '4'",
                             "--steps-per-iteration: the run has '64', this invocation '32'"}) {
    EXPECT_NE(r.err.find(phrase), std::string::npos) << "stderr lacks '" << phrase << "'\n" << r;
  }
  EXPECT_EQ(r.err.find("- --env-steps"), std::string::npos) << "a larger budget is allowed\n" << r;
  EXPECT_EQ(read_text(db), db_before) << "a refused resume changed the database";
  EXPECT_EQ(read_text(ck + "/run-1/latest-ippo.ckpt"), ckpt_before) << "a refused resume changed the checkpoint";
  EXPECT_EQ(Db(db).one("SELECT status || ' ' || seed || ' ' || attack FROM runs"), "completed 5 random");

  // Two processes resuming the same run: the second is refused while the first lives.
  const Child first = start_starling(train_args(30 * 64, db, ck, concat(kRunSettings, {"--resume", "--run", "1"})), work.path(),
                                     work / "1.out", work / "1.err");
  ASSERT_TRUE(wait_until(first, [&] { return poll_count(db, "SELECT count(*) FROM runs WHERE status = 'running'") == 1; }));
  // Stopped (not killed) while the others try: it keeps its lock, and cannot finish meanwhile.
  ASSERT_EQ(::kill(first.pid, SIGSTOP), 0);
  r = run_starling(train_args(6 * 64, db, ck, concat(kRunSettings, {"--resume", "--run", "1"})), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_NE(r.err.find("is in use by another starling train process (pid " + std::to_string(first.pid) + ","),
            std::string::npos) << r;
  // A fresh run of another store whose run 1 would share the checkpoint folder: refused too.
  r = run_starling(train_args(6 * 64, work / "other.sqlite", ck, kRunSettings), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find(ck + "/run-1/latest-ippo.ckpt already exists"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(work / "other.sqlite")) << r;
  ASSERT_EQ(::kill(first.pid, SIGCONT), 0);
  const Result done = wait_starling(first);
  ASSERT_EQ(done.exit_code, 0) << done;
  Db d(db);
  EXPECT_EQ(d.one("SELECT count(*) || ' ' || status || ' ' || message FROM runs"), "1 completed ");
  EXPECT_EQ(d.one("SELECT count(*) FROM iterations"), "30");
  const std::string ini = d.one("SELECT config_ini FROM runs");
  EXPECT_NE(ini.find("\nenv-steps = 1920\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("\n# resumed at iteration 2 with env-steps grown from 128 to 1920\n"), std::string::npos) << ini;
  EXPECT_EQ(ini.find("\nresume ="), std::string::npos) << ini;
}
#endif

}  // namespace
}  // namespace starling::cli_test
