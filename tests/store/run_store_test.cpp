// Tests for the run store. Everything is read back with raw SQL on a second connection, and
// every expected value is written out by hand here, never computed by the code under test.
#include "store/run_store.hpp"

#include "core/errors.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace starling {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
using TempDir = testing::TempDir;

// A second, independent connection used to read what the store wrote.
class Db {
 public:
  explicit Db(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << path << ": " << sqlite3_errmsg(db_);
    }
    sqlite3_busy_timeout(db_, 10000);
  }
  ~Db() { sqlite3_close_v2(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  sqlite3* get() const { return db_; }

  // All rows of a query, every value as its SQLite value (type preserved via Value).
  struct Value {
    int type = SQLITE_NULL;
    std::int64_t i = 0;
    double d = 0.0;
    std::string s;
  };
  using Row = std::vector<Value>;

  std::vector<Row> rows(const std::string& sql) const {
    std::vector<Row> out;
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "prepare failed: " << sqlite3_errmsg(db_) << "\n" << sql;
      return out;
    }
    int rc = 0;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      Row row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        Value v;
        v.type = sqlite3_column_type(stmt, c);
        if (v.type == SQLITE_INTEGER) v.i = sqlite3_column_int64(stmt, c);
        if (v.type == SQLITE_FLOAT) v.d = sqlite3_column_double(stmt, c);
        if (v.type == SQLITE_TEXT) {
          const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt, c));
          v.s.assign(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt, c)));
        }
        row.push_back(v);
      }
      out.push_back(row);
    }
    if (rc != SQLITE_DONE) ADD_FAILURE() << "step failed: " << sqlite3_errmsg(db_) << "\n" << sql;
    sqlite3_finalize(stmt);
    return out;
  }

  Row one(const std::string& sql) const {
    auto all = rows(sql);
    if (all.size() != 1) {
      ADD_FAILURE() << "expected one row, got " << all.size() << ": " << sql;
      return {};
    }
    return all[0];
  }
  std::int64_t integer(const std::string& sql) const {
    Row r = one(sql);
    EXPECT_EQ(r.size(), 1u);
    EXPECT_EQ(r.at(0).type, SQLITE_INTEGER) << sql;
    return r.at(0).i;
  }
  double real(const std::string& sql) const {
    Row r = one(sql);
    EXPECT_EQ(r.at(0).type, SQLITE_FLOAT) << sql;
    return r.at(0).d;
  }
  std::string text(const std::string& sql) const {
    Row r = one(sql);
    EXPECT_EQ(r.at(0).type, SQLITE_TEXT) << sql;
    return r.at(0).s;
  }

 private:
  sqlite3* db_ = nullptr;
};

RunInfo info(const std::string& command = "simulate", std::uint64_t seed = 7) {
  RunInfo i;
  i.command = command;
  i.scenario = "roundabout";
  i.config_ini = "[sim]\nstep_s = 0.1\n";
  i.seed = seed;
  i.git_commit = "abc123";
  i.sumo_version = "1.15.0";
  i.torch_version = "";
  return i;
}

AgentEpisodeRecord episode(int env_episode, std::int64_t agent, EpisodeOutcome outcome,
                           bool target = false) {
  AgentEpisodeRecord r;
  r.iteration = -1;
  r.env_episode = env_episode;
  r.agent_id = agent;
  r.spawn_index = static_cast<int>(agent);
  r.is_target = target;
  r.outcome = outcome;
  r.episode_return = 1.5 * static_cast<double>(agent);
  r.length_steps = 100;
  r.distance_m = 50.25;
  r.route_progress_m = 48.5;
  r.attacked_steps = target ? 3 : 0;
  r.steps_near_attacker = 0;
  r.spawn_lane = "in_0";
  r.exit_edge = "out";
  r.spawn_step = 0;
  r.spawn_s_m = 4.0;
  r.end_place = "out_0";
  r.crash_with = outcome == EpisodeOutcome::Crash ? "agent" : "";
  return r;
}

AttackStepRecord attack(int env_episode, int step, std::int64_t target) {
  AttackStepRecord r;
  r.env_episode = env_episode;
  r.step = step;
  r.target_agent = target;
  r.neighbour_count = 2;
  r.mean_neighbour_action = {0.25, -0.5};
  r.clean_action = {0.125, 0.75};
  r.applied_action = {-0.25, 0.5};
  return r;
}

IterationRecord iteration_row(int it, double success_rate) {
  IterationRecord r;
  r.iteration = it;
  r.env_steps = 1000 * (it + 1);
  r.agent_steps = 5000 * (it + 1);
  r.agent_episodes = 10;
  r.success_rate = success_rate;
  r.crash_rate = 1.0 - success_rate;
  return r;
}

TrajectoryRecord trajectory_row(int env_episode, int step, std::int64_t agent, bool target, bool attacked) {
  TrajectoryRecord r;
  r.env_episode = env_episode;
  r.step = step;
  r.agent_id = agent;
  r.x_m = 100.0 + step;
  r.y_m = -2.5 * static_cast<double>(agent);
  r.heading_rad = 0.5;
  r.speed_mps = 7.25;
  r.action = {0.125, -0.375};
  r.is_target = target;
  r.attacked = attacked;
  r.neighbour_count = 3;
  return r;
}

// ---------------------------------------------------------------------------------------------

// Trajectory rows: every column written and read back bit for bit (through raw SQL and through
// RunStore::trajectory, ordered by step then agent), only for the run and episode asked, and a
// row that breaks a rule (attacked but no target, NaN) refused.
TEST(store, TrajectoriesRoundTripAndReadBackByEpisode) {
  TempDir tmp;
  const std::string path = tmp.file("t.sqlite");
  std::int64_t run = 0;
  {
    RunStore store(path);
    run = store.begin_run(info("eval"));
    store.add(trajectory_row(1, 5, 2, true, true));
    store.add(trajectory_row(1, 4, 3, false, false));
    store.add(trajectory_row(1, 4, 2, true, false));
    store.add(trajectory_row(0, 4, 2, false, false));
    TrajectoryRecord nan = trajectory_row(1, 6, 2, true, true);
    nan.speed_mps = std::nan("");
    EXPECT_THROW(store.add(nan), SimulationError);
    EXPECT_EQ(store.pending_rows(), 4u);
    store.end_run(RunStatus::Completed);
    const auto got = store.trajectory(run, 1);
    ASSERT_EQ(got.size(), 3u);
    // step 4 agent 2, step 4 agent 3, step 5 agent 2
    EXPECT_EQ(got[0].step, 4);
    EXPECT_EQ(got[0].agent_id, 2);
    EXPECT_EQ(got[1].agent_id, 3);
    EXPECT_EQ(got[2].step, 5);
    EXPECT_TRUE(got[2].attacked);
    EXPECT_TRUE(got[2].is_target);
    EXPECT_EQ(got[2].x_m, 105.0);
    EXPECT_EQ(got[2].y_m, -5.0);
    EXPECT_EQ(got[2].heading_rad, 0.5);
    EXPECT_EQ(got[2].speed_mps, 7.25);
    EXPECT_EQ(got[2].action, (Action{0.125, -0.375}));
    EXPECT_EQ(got[2].neighbour_count, 3);
    EXPECT_EQ(got[2].env_episode, 1);
    EXPECT_TRUE(store.trajectory(run, 7).empty());
    EXPECT_TRUE(store.trajectory(run + 1, 1).empty());
    // attacked without being a target violates the table's CHECK: the flush fails, nothing lands.
    store.begin_run(info("eval"));
    store.add(trajectory_row(0, 1, 0, false, true));
    EXPECT_THROW(store.flush(), SimulationError);
  }
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM trajectories"), 4);
  EXPECT_EQ(db.text("SELECT group_concat(step || ':' || agent_id || ':' || attacked, ' ') FROM"
                    " (SELECT * FROM trajectories WHERE env_episode = 1 ORDER BY step, agent_id)"),
            "4:2:0 4:3:0 5:2:1");
  EXPECT_EQ(db.real("SELECT steering + 2 * acceleration FROM trajectories WHERE step = 5"), 0.125 - 0.75);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM sqlite_master WHERE name = 'trajectories_by_agent'"), 1);
}

TEST(store, RoundTripEveryColumn) {
  TempDir tmp;
  const std::string path = tmp.file("r.sqlite");
  RunInfo in;
  in.command = "train";
  in.scenario = "merge-2lane";
  in.config_ini = "[attack]\nkind = \"neighbour-mean\" ; it's quoted\nnote = héllo ∑\n";
  in.seed = std::numeric_limits<std::uint64_t>::max() - 4;  // does not fit int64: wraps
  in.git_commit = "0123456789abcdef";
  in.sumo_version = "1.15.0";
  in.torch_version = "2.1.0";
  in.run_name = "merge-2lane-copo-random-s7";

  AgentEpisodeRecord e;
  e.iteration = 3;
  e.env_episode = 12;
  e.agent_id = 9'000'000'001;  // beyond 32 bits
  e.spawn_index = 4;
  e.is_target = true;
  e.outcome = EpisodeOutcome::Out;
  e.episode_return = -12.375;
  e.length_steps = 321;
  e.distance_m = 0.1 + 0.2;  // not exactly representable: must survive bit for bit
  e.route_progress_m = 1e-300;
  e.attacked_steps = 17;
  e.steps_near_attacker = 42;
  e.spawn_lane = "E0_1";
  e.exit_edge = "E7";
  e.spawn_step = 250;
  e.spawn_s_m = 12.5 + 1e-9;
  e.end_x_m = -77.125;
  e.end_y_m = 1e-12;
  e.end_place = ":C_3_0";
  e.crash_with = "";

  AttackStepRecord a;
  a.env_episode = 12;
  a.step = 260;
  a.target_agent = 9'000'000'001;
  a.neighbour_count = 3;
  a.mean_neighbour_action = {0.1, -0.2};
  a.clean_action = {-0.3, 0.4};
  a.applied_action = {0.5, -0.6};

  IterationRecord it;
  it.iteration = 3;
  it.env_steps = 123456789012;
  it.agent_steps = 987654321098;
  it.agent_episodes = 77;
  it.success_rate = 0.5;
  it.crash_rate = 0.25;
  it.out_rate = 0.125;
  it.timeout_rate = 0.125;
  it.mean_return = -3.5;
  it.policy_loss = 0.011;
  it.value_loss = 2.22;
  it.entropy = 1.33;
  it.approx_kl = 0.0044;
  it.clip_fraction = 0.155;
  it.explained_variance = -0.66;
  it.lcf_mean = 0.77;
  it.lcf_std = 0.088;
  it.agent_steps_per_s = 9999.5;
  it.sim_s = 1.01;
  it.inference_s = 2.02;
  it.update_s = 3.03;
  it.mean_active_agents = 27.25;
  it.mean_wrecks = 3.5;

  std::int64_t id = 0;
  {
    RunStore store(path);
    id = store.begin_run(in);
    EXPECT_EQ(id, store.run_id());
    store.add(e);
    store.add(a);
    store.add(it);
    EXPECT_EQ(store.pending_rows(), 3u);
    store.end_run(RunStatus::Completed, "done");
    EXPECT_EQ(store.pending_rows(), 0u);
  }
  Db db(path);
  const std::string run = " WHERE run_id = " + std::to_string(id);

  auto r = db.one("SELECT command, scenario, seed, config_ini, git_commit, sumo_version,"
                  " torch_version, status, message FROM runs" + run);
  ASSERT_EQ(r.size(), 9u);
  EXPECT_EQ(r[0].s, "train");
  EXPECT_EQ(r[1].s, "merge-2lane");
  EXPECT_EQ(r[2].type, SQLITE_INTEGER);
  EXPECT_EQ(r[2].i, -5);  // 2^64 - 5 stored as two's complement
  EXPECT_EQ(static_cast<std::uint64_t>(r[2].i), in.seed);
  EXPECT_EQ(r[3].s, in.config_ini);
  EXPECT_EQ(r[4].s, "0123456789abcdef");
  EXPECT_EQ(r[5].s, "1.15.0");
  EXPECT_EQ(r[6].s, "2.1.0");
  EXPECT_EQ(r[7].s, "completed");
  EXPECT_EQ(r[8].s, "done");
  EXPECT_EQ(db.text("SELECT run_name FROM runs" + run), "merge-2lane-copo-random-s7");

  // Timestamps: ISO-8601 UTC, parseable by SQLite, ended not before started, near now.
  const std::regex iso(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}\.\d{3}Z)");
  EXPECT_TRUE(std::regex_match(db.text("SELECT started_at FROM runs" + run), iso));
  EXPECT_TRUE(std::regex_match(db.text("SELECT ended_at FROM runs" + run), iso));
  EXPECT_EQ(db.integer("SELECT ended_at >= started_at FROM runs" + run), 1);
  EXPECT_LT(db.real("SELECT abs(julianday('now') - julianday(started_at)) * 86400 FROM runs" + run),
            60.0);

  r = db.one("SELECT iteration, env_episode, agent_id, spawn_index, is_target, outcome,"
             " episode_return, length_steps, distance_m, route_progress_m, attacked_steps,"
             " steps_near_attacker, spawn_lane, exit_edge, spawn_step, spawn_s_m, end_x_m, end_y_m,"
             " end_place, crash_with FROM agent_episodes" + run);
  ASSERT_EQ(r.size(), 20u);
  EXPECT_EQ(r[0].i, 3);
  EXPECT_EQ(r[1].i, 12);
  EXPECT_EQ(r[2].i, 9'000'000'001);
  EXPECT_EQ(r[3].i, 4);
  EXPECT_EQ(r[4].i, 1);
  EXPECT_EQ(r[5].s, "out");
  EXPECT_EQ(r[6].d, -12.375);
  EXPECT_EQ(r[7].i, 321);
  EXPECT_EQ(r[8].d, 0.1 + 0.2);
  EXPECT_EQ(r[9].d, 1e-300);
  EXPECT_EQ(r[10].i, 17);
  EXPECT_EQ(r[11].i, 42);
  EXPECT_EQ(r[12].s, "E0_1");
  EXPECT_EQ(r[13].s, "E7");
  EXPECT_EQ(r[14].i, 250);
  EXPECT_EQ(r[15].d, 12.5 + 1e-9);
  EXPECT_EQ(r[16].d, -77.125);
  EXPECT_EQ(r[17].d, 1e-12);
  EXPECT_EQ(r[18].s, ":C_3_0");
  EXPECT_EQ(r[19].s, "");

  r = db.one("SELECT env_episode, step, target_agent, neighbour_count, mean_nb_steering,"
             " mean_nb_acceleration, clean_steering, clean_acceleration, applied_steering,"
             " applied_acceleration FROM attack_steps" + run);
  ASSERT_EQ(r.size(), 10u);
  EXPECT_EQ(r[0].i, 12);
  EXPECT_EQ(r[1].i, 260);
  EXPECT_EQ(r[2].i, 9'000'000'001);
  EXPECT_EQ(r[3].i, 3);
  EXPECT_EQ(r[4].d, 0.1);
  EXPECT_EQ(r[5].d, -0.2);
  EXPECT_EQ(r[6].d, -0.3);
  EXPECT_EQ(r[7].d, 0.4);
  EXPECT_EQ(r[8].d, 0.5);
  EXPECT_EQ(r[9].d, -0.6);

  r = db.one("SELECT iteration, env_steps, agent_steps, agent_episodes, success_rate, crash_rate,"
             " out_rate, timeout_rate, mean_return, policy_loss, value_loss, entropy, approx_kl,"
             " clip_fraction, explained_variance, lcf_mean, lcf_std, mean_active_agents, mean_wrecks,"
             " agent_steps_per_s, sim_s, inference_s, update_s FROM iterations" + run);
  ASSERT_EQ(r.size(), 23u);
  EXPECT_EQ(r[0].i, 3);
  EXPECT_EQ(r[1].i, 123456789012);
  EXPECT_EQ(r[2].i, 987654321098);
  EXPECT_EQ(r[3].i, 77);
  const double expected[] = {0.5,   0.25,  0.125, 0.125, -3.5, 0.011, 2.22,   1.33, 0.0044,
                             0.155, -0.66, 0.77,  0.088, 27.25, 3.5, 9999.5, 1.01, 2.02, 3.03};
  for (std::size_t k = 0; k < std::size(expected); ++k) {
    EXPECT_EQ(r[4 + k].type, SQLITE_FLOAT) << "column " << 4 + k;
    EXPECT_EQ(r[4 + k].d, expected[k]) << "column " << 4 + k;
  }

  // The file carries its schema version.
  EXPECT_EQ(db.integer("PRAGMA user_version"), RunStore::kSchemaVersion);
  EXPECT_EQ(db.text("PRAGMA journal_mode"), "wal");
}

// Seven agent-episodes in one env episode, agent 2 the target:
//   agent 0 success, 1 success, 2 crash (target), 3 out, 4 success, 5 timeout, 6 crash.
//   all 7:      success 3/7, crash 2/7, out 1/7, timeout 1/7
//   victims 6:  success 3/6, crash 1/6, out 1/6, timeout 1/6
// A second run with 2 victims (1 success, 1 timeout) and 1 target (success) checks grouping:
//   all 3:      success 2/3, crash 0, out 0, timeout 1/3;  victims 2: success 1/2, timeout 1/2
// A third run with no agent-episodes must still appear in run_summary, with NULL rates.
TEST(store, RateViewsTargetIncludedAndExcluded) {
  TempDir tmp;
  const std::string path = tmp.file("rates.sqlite");
  std::int64_t run1 = 0, run2 = 0, run3 = 0;
  {
    RunStore store(path);
    run1 = store.begin_run(info("eval"));
    const EpisodeOutcome outcomes[] = {EpisodeOutcome::Success, EpisodeOutcome::Success,
                                       EpisodeOutcome::Crash,   EpisodeOutcome::Out,
                                       EpisodeOutcome::Success, EpisodeOutcome::Timeout,
                                       EpisodeOutcome::Crash};
    for (int k = 0; k < 7; ++k) store.add(episode(0, k, outcomes[k], k == 2));
    store.add(attack(0, 10, 2));
    store.add(attack(0, 11, 2));
    store.end_run(RunStatus::Completed);

    run2 = store.begin_run(info("eval"));
    store.add(episode(0, 0, EpisodeOutcome::Success));
    store.add(episode(0, 1, EpisodeOutcome::Timeout));
    store.add(episode(1, 0, EpisodeOutcome::Success, true));
    store.end_run(RunStatus::Completed);

    run3 = store.begin_run(info("simulate"));
    store.end_run(RunStatus::Completed);
  }
  Db db(path);
  auto rates = [&](const std::string& view, std::int64_t run) {
    return db.one("SELECT agent_episodes, success_rate, crash_rate, out_rate, timeout_rate FROM " +
                  view + " WHERE run_id = " + std::to_string(run));
  };
  auto r = rates("outcome_rates", run1);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].i, 7);
  EXPECT_DOUBLE_EQ(r[1].d, 3.0 / 7.0);
  EXPECT_DOUBLE_EQ(r[2].d, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(r[3].d, 1.0 / 7.0);
  EXPECT_DOUBLE_EQ(r[4].d, 1.0 / 7.0);

  r = rates("victim_outcome_rates", run1);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].i, 6);
  EXPECT_DOUBLE_EQ(r[1].d, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(r[2].d, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(r[3].d, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(r[4].d, 1.0 / 6.0);

  r = rates("outcome_rates", run2);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].i, 3);
  EXPECT_DOUBLE_EQ(r[1].d, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r[2].d, 0.0);
  EXPECT_DOUBLE_EQ(r[3].d, 0.0);
  EXPECT_DOUBLE_EQ(r[4].d, 1.0 / 3.0);

  r = rates("victim_outcome_rates", run2);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].i, 2);
  EXPECT_DOUBLE_EQ(r[1].d, 0.5);
  EXPECT_DOUBLE_EQ(r[4].d, 0.5);

  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM outcome_rates"), 2);  // run3 has no episodes

  r = db.one("SELECT status, target_episodes, attack_steps, victim_episodes, success_rate,"
             " crash_rate, out_rate, timeout_rate FROM run_summary WHERE run_id = " +
             std::to_string(run1));
  ASSERT_EQ(r.size(), 8u);
  EXPECT_EQ(r[0].s, "completed");
  EXPECT_EQ(r[1].i, 1);
  EXPECT_EQ(r[2].i, 2);
  EXPECT_EQ(r[3].i, 6);
  EXPECT_DOUBLE_EQ(r[4].d, 0.5);
  EXPECT_DOUBLE_EQ(r[5].d, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(r[6].d, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(r[7].d, 1.0 / 6.0);

  r = db.one("SELECT target_episodes, attack_steps, victim_episodes, success_rate, duration_s"
             " FROM run_summary WHERE run_id = " + std::to_string(run3));
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].i, 0);
  EXPECT_EQ(r[1].i, 0);
  EXPECT_EQ(r[2].i, 0);
  EXPECT_EQ(r[3].type, SQLITE_NULL);
  EXPECT_EQ(r[4].type, SQLITE_FLOAT);
  EXPECT_GE(r[4].d, 0.0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM run_summary"), 3);
}

TEST(store, FlushIsOneTransactionAndUnflushedRowsAreInvisible) {
  TempDir tmp;
  const std::string path = tmp.file("tx.sqlite");
  RunStore store(path);
  const std::int64_t id = store.begin_run(info());
  Db reader(path);
  // The run row is committed by begin_run itself.
  EXPECT_EQ(reader.text("SELECT status FROM runs WHERE run_id = " + std::to_string(id)), "running");
  EXPECT_EQ(reader.integer("SELECT ended_at IS NULL FROM runs"), 1);

  for (int k = 0; k < 5; ++k) store.add(episode(0, k, EpisodeOutcome::Success));
  for (int k = 0; k < 4; ++k) store.add(attack(0, k, 1));
  store.add(iteration_row(0, 1.0));
  EXPECT_EQ(store.pending_rows(), 10u);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 0);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM attack_steps"), 0);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM iterations"), 0);

  store.flush();
  EXPECT_EQ(store.pending_rows(), 0u);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 5);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM attack_steps"), 4);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM iterations"), 1);

  // A reader holding a snapshot sees none of the next flush until it finishes its transaction.
  ASSERT_EQ(sqlite3_exec(reader.get(), "BEGIN", nullptr, nullptr, nullptr), SQLITE_OK);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 5);
  store.add(episode(1, 0, EpisodeOutcome::Crash));
  store.flush();  // WAL: the writer is not blocked by the open reader
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 5);
  ASSERT_EQ(sqlite3_exec(reader.get(), "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 6);

  store.flush();  // nothing buffered: a no-op
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 6);
}

TEST(store, FailedFlushRollsBackTheWholeBatch) {
  TempDir tmp;
  const std::string path = tmp.file("rollback.sqlite");
  RunStore store(path);
  const std::int64_t id = store.begin_run(info());
  store.add(episode(0, 0, EpisodeOutcome::Success));
  store.add(episode(0, 1, EpisodeOutcome::Success));
  store.add(episode(0, 1, EpisodeOutcome::Crash));  // same primary key as the row before
  store.add(attack(0, 5, 1));
  try {
    store.flush();
    FAIL() << "flush of a duplicate key must throw";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("UNIQUE constraint failed"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("agent_id 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(store.pending_rows(), 4u);  // kept for a retry
  {
    Db reader(path);
    EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 0);
    EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM attack_steps"), 0);
  }
  // Ending the run as failed records the flush error instead of throwing it again.
  store.end_run(RunStatus::Failed, "training diverged");
  EXPECT_EQ(store.pending_rows(), 0u);
  Db reader(path);
  auto r = reader.one("SELECT status, message, ended_at IS NOT NULL FROM runs WHERE run_id = " +
                      std::to_string(id));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].s, "failed");
  EXPECT_EQ(r[1].s.rfind("training diverged; final flush failed, 4 rows lost", 0), 0u) << r[1].s;
  EXPECT_EQ(r[2].i, 1);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 0);
  // The store is usable again afterwards.
  store.begin_run(info());
  store.add(episode(0, 0, EpisodeOutcome::Success));
  store.end_run(RunStatus::Completed);
  EXPECT_EQ(reader.integer("SELECT COUNT(*) FROM agent_episodes"), 1);
}

TEST(store, CompletedRunWhoseFinalFlushFailsIsRecordedFailedAndThrows) {
  TempDir tmp;
  const std::string path = tmp.file("final.sqlite");
  RunStore store(path);
  const std::int64_t id = store.begin_run(info());
  store.add(episode(0, 3, EpisodeOutcome::Success));
  store.add(episode(0, 3, EpisodeOutcome::Success));
  EXPECT_THROW(store.end_run(RunStatus::Completed, ""), SimulationError);
  Db reader(path);
  EXPECT_EQ(reader.text("SELECT status FROM runs WHERE run_id = " + std::to_string(id)), "failed");
  EXPECT_EQ(reader.text("SELECT message FROM runs").rfind("final flush failed, 2 rows lost", 0),
            0u);
}

TEST(store, FailedStatusAndMessageRecorded) {
  TempDir tmp;
  const std::string path = tmp.file("failed.sqlite");
  std::int64_t id = 0;
  {
    RunStore store(path);
    id = store.begin_run(info("train"));
    store.add(iteration_row(0, 0.5));
    store.end_run(RunStatus::Failed, "SUMO: connection closed by 'sumo' (step 1234)\nsecond line");
    EXPECT_THROW(store.add(iteration_row(1, 0.5)), SimulationError);  // the run is over
    EXPECT_THROW(store.end_run(RunStatus::Completed), SimulationError);
  }
  Db db(path);
  auto r = db.one("SELECT status, message, ended_at IS NOT NULL FROM runs WHERE run_id = " +
                  std::to_string(id));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].s, "failed");
  EXPECT_EQ(r[1].s, "SUMO: connection closed by 'sumo' (step 1234)\nsecond line");
  EXPECT_EQ(r[2].i, 1);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations"), 1);  // flushed by end_run
}

TEST(store, DestructorFlushesButLeavesTheRunRunning) {
  TempDir tmp;
  const std::string path = tmp.file("dtor.sqlite");
  {
    RunStore store(path);
    store.begin_run(info());
    store.add(episode(0, 0, EpisodeOutcome::Success));
    store.add(attack(0, 1, 0));
  }
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), 1);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM attack_steps"), 1);
  EXPECT_EQ(db.text("SELECT status FROM runs"), "running");
  EXPECT_EQ(db.integer("SELECT ended_at IS NULL FROM runs"), 1);
}

TEST(store, ReopenKeepsRunsAndBeginRunFlushesThePreviousRun) {
  TempDir tmp;
  const std::string path = tmp.file("reopen.sqlite");
  std::int64_t a = 0, b = 0, c = 0;
  {
    RunStore store(path);
    a = store.begin_run(info());
    store.add(episode(0, 0, EpisodeOutcome::Success));
    b = store.begin_run(info());  // a's row is flushed under a's run_id
    store.add(episode(0, 0, EpisodeOutcome::Crash));
    store.end_run(RunStatus::Completed);
  }
  {
    RunStore store(path);
    c = store.begin_run(info());
    store.end_run(RunStatus::Completed);
  }
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM runs"), 3);
  EXPECT_EQ(db.text("SELECT outcome FROM agent_episodes WHERE run_id = " + std::to_string(a)),
            "success");
  EXPECT_EQ(db.text("SELECT outcome FROM agent_episodes WHERE run_id = " + std::to_string(b)),
            "crash");
  EXPECT_EQ(db.text("SELECT status FROM runs WHERE run_id = " + std::to_string(a)), "running");
}

TEST(store, DeletingARunCascadesToItsRows) {
  TempDir tmp;
  const std::string path = tmp.file("cascade.sqlite");
  std::int64_t keep = 0, drop = 0;
  {
    RunStore store(path);
    drop = store.begin_run(info());
    store.add(episode(0, 0, EpisodeOutcome::Success));
    store.add(attack(0, 1, 0));
    store.add(iteration_row(0, 1.0));
    store.add(trajectory_row(0, 1, 0, false, false));
    store.end_run(RunStatus::Completed);
    keep = store.begin_run(info());
    store.add(episode(0, 0, EpisodeOutcome::Crash));
    store.end_run(RunStatus::Completed);
  }
  Db db(path);
  ASSERT_EQ(sqlite3_exec(db.get(),
                         ("PRAGMA foreign_keys=ON; DELETE FROM runs WHERE run_id = " +
                          std::to_string(drop)).c_str(),
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM runs"), 1);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes WHERE run_id = " + std::to_string(keep)),
            1);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), 1);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM attack_steps"), 0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations"), 0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM trajectories"), 0);
}

// `starling train --resume`: the run is reopened, its rows after the checkpoint (iteration 2,
// next env episode 2) dropped, the others kept, and new rows appended to the same run_id.
TEST(store, ResumeRunDropsRowsAfterTheCheckpointAndReopensTheRun) {
  TempDir tmp;
  const std::string path = tmp.file("resume.sqlite");
  RunInfo train = info("train");
  train.algorithm = "ippo";
  std::int64_t run = 0, other = 0;
  {
    RunStore store(path);
    other = store.begin_run(info());
    store.add(episode(0, 0, EpisodeOutcome::Success));
    store.end_run(RunStatus::Completed);
    run = store.begin_run(train);
    for (int it = 1; it <= 3; ++it) {
      AgentEpisodeRecord e = episode(it - 1, 0, EpisodeOutcome::Timeout);
      e.iteration = it;
      store.add(e);
      store.add(attack(it - 1, 5, 0));
      store.add(iteration_row(it, 0.5));
      store.flush();
    }
    // killed here: the run stays running
  }
  {
    RunStore store(path);
    EXPECT_THROW(store.resume_run(run + 5, "ippo", 2, 2), InputError);
    EXPECT_THROW(store.resume_run(other, "ippo", 2, 2), InputError) << "a simulate run";
    EXPECT_THROW(store.resume_run(run, "copo", 2, 2), InputError) << "another algorithm";
    EXPECT_EQ(store.run_id(), -1);
    store.resume_run(run, "ippo", 2, 2);
    EXPECT_EQ(store.run_id(), run);
    {
      Db db(path);
      EXPECT_EQ(db.text("SELECT status FROM runs WHERE run_id = " + std::to_string(run)), "running");
      EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations"), 2);
      EXPECT_EQ(db.integer("SELECT MAX(iteration) FROM iterations"), 2);
      EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes WHERE run_id = " + std::to_string(run)), 2);
      EXPECT_EQ(db.integer("SELECT COUNT(*) FROM attack_steps WHERE run_id = " + std::to_string(run)), 2);
      EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes WHERE run_id = " + std::to_string(other)), 1);
    }
    AgentEpisodeRecord e = episode(2, 0, EpisodeOutcome::Success);
    e.iteration = 3;
    store.add(e);
    store.add(iteration_row(3, 1.0));
    store.end_run(RunStatus::Completed);
  }
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM runs"), 2);
  EXPECT_EQ(db.text("SELECT status FROM runs WHERE run_id = " + std::to_string(run)), "completed");
  EXPECT_EQ(db.text("SELECT outcome FROM agent_episodes WHERE iteration = 3"), "success");
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations WHERE run_id = " + std::to_string(run)), 3);
}

// Holds the write lock of path on its own connection (BEGIN EXCLUSIVE) from construction until
// hold_ms later, on a thread; the constructor returns once the lock is held.
class WriteLockHolder {
 public:
  WriteLockHolder(const std::string& path, int hold_ms) {
    std::promise<bool> locked;
    auto held = locked.get_future();
    thread_ = std::thread([path, hold_ms, &locked] {
      sqlite3* db = nullptr;
      bool ok = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK &&
                sqlite3_exec(db, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr) == SQLITE_OK;
      locked.set_value(ok);
      if (ok) {
        std::this_thread::sleep_for(std::chrono::milliseconds(hold_ms));
        sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
      }
      sqlite3_close_v2(db);
    });
    ok_ = held.get();
  }
  ~WriteLockHolder() { thread_.join(); }
  bool ok() const { return ok_; }

 private:
  std::thread thread_;
  bool ok_ = false;
};

// A flush that finds another connection holding the write lock for 11 s (longer than any single
// statement's busy wait, and than the 10 s busy timeout the store once had) is retried until the
// lock is released, and commits every row.
TEST(store, FlushRetriesABusyDatabaseUntilTheLockIsReleased) {
  TempDir tmp;
  const std::string path = tmp.file("busy.sqlite");
  RunStore store(path);
  const std::int64_t run = store.begin_run(info());
  for (int a = 0; a < 50; ++a) store.add(episode(0, a, EpisodeOutcome::Success));
  const auto t0 = std::chrono::steady_clock::now();
  {
    WriteLockHolder holder(path, 11000);
    ASSERT_TRUE(holder.ok());
    store.flush();  // waits for the holder
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GE(waited, 10.5) << "the flush committed while another connection held the write lock";
    EXPECT_EQ(store.pending_rows(), 0u);
    for (int a = 50; a < 60; ++a) store.add(episode(1, a, EpisodeOutcome::Crash));
  }
  store.end_run(RunStatus::Completed);
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes WHERE run_id = " + std::to_string(run)), 60);
  EXPECT_EQ(db.text("SELECT status || '|' || message FROM runs"), "completed|");
}

// With a retry budget shorter than the lock is held, the flush fails saying the database was
// busy, keeps every row buffered, and a later flush writes them all.
TEST(store, BusyBeyondTheRetryBudgetFailsKeepingTheRowsBuffered) {
  TempDir tmp;
  const std::string path = tmp.file("busy2.sqlite");
  RunStore store(path);
  store.begin_run(info());
  store.set_busy_retry_ms(1500);
  for (int a = 0; a < 7; ++a) store.add(episode(0, a, EpisodeOutcome::Timeout));
  {
    WriteLockHolder holder(path, 5000);
    ASSERT_TRUE(holder.ok());
    const auto t0 = std::chrono::steady_clock::now();
    try {
      store.flush();
      ADD_FAILURE() << "flush succeeded while the database was locked";
    } catch (const SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find("database busy: gave up after"), std::string::npos) << e.what();
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GE(waited, 1.0);
    EXPECT_LT(waited, 4.5);
    EXPECT_EQ(store.pending_rows(), 7u);
  }
  store.flush();
  EXPECT_EQ(store.pending_rows(), 0u);
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), 7);
}

// 'interrupted' is a status of its own: ended, with its message; find_run reads the row back
// and resume_run replaces config_ini when given one.
TEST(store, InterruptedStatusFindRunAndResumeWithANewConfig) {
  TempDir tmp;
  const std::string path = tmp.file("int.sqlite");
  RunStore store(path);
  EXPECT_FALSE(store.find_run(1).has_value());
  RunInfo train = info("train", 42);
  train.algorithm = "copo";
  train.attack = "random";
  train.config_ini = "[train]\nenv-steps = 128\n";
  const std::int64_t run = store.begin_run(train);
  store.add(episode(0, 0, EpisodeOutcome::Success));
  store.end_run(RunStatus::Interrupted, "interrupted by SIGTERM");
  {
    Db db(path);
    EXPECT_EQ(db.text("SELECT status || '|' || message || '|' || (ended_at IS NOT NULL) FROM runs"),
              "interrupted|interrupted by SIGTERM|1");
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), 1);
  }
  const auto found = store.find_run(run);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->command, "train");
  EXPECT_EQ(found->scenario, "roundabout");
  EXPECT_EQ(found->config_ini, "[train]\nenv-steps = 128\n");
  EXPECT_EQ(found->attack, "random");
  EXPECT_EQ(found->algorithm, "copo");
  EXPECT_EQ(found->status, "interrupted");
  EXPECT_EQ(found->seed, 42u);
  store.resume_run(run, "copo", 0, 1, "[train]\nenv-steps = 256\n");
  store.end_run(RunStatus::Completed);
  Db db(path);
  EXPECT_EQ(db.text("SELECT status || '|' || config_ini FROM runs"), "completed|[train]\nenv-steps = 256\n");
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), 1);
  // The CHECK constraint knows the statuses and no other.
  char* err = nullptr;
  EXPECT_NE(sqlite3_exec(db.get(), "UPDATE runs SET status = 'paused'", nullptr, nullptr, &err), SQLITE_OK);
  sqlite3_free(err);
}

TEST(store, NonFiniteValuesAreRejectedNamingTheField) {
  TempDir tmp;
  const std::string path = tmp.file("nan.sqlite");
  RunStore store(path);
  store.begin_run(info());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  auto expect_rejected = [](auto&& fn, const std::string& field) {
    try {
      fn();
      ADD_FAILURE() << field << " accepted";
    } catch (const SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  AgentEpisodeRecord e = episode(0, 0, EpisodeOutcome::Success);
  e.distance_m = nan;
  expect_rejected([&] { store.add(e); }, "agent_episodes.distance_m");
  e = episode(0, 0, EpisodeOutcome::Success);
  e.episode_return = -inf;
  expect_rejected([&] { store.add(e); }, "agent_episodes.episode_return");
  e = episode(0, 0, EpisodeOutcome::Success);
  e.route_progress_m = inf;
  expect_rejected([&] { store.add(e); }, "agent_episodes.route_progress_m");

  AttackStepRecord a = attack(0, 1, 0);
  a.applied_action.acceleration = inf;
  expect_rejected([&] { store.add(a); }, "attack_steps.applied_acceleration");
  a = attack(0, 1, 0);
  a.mean_neighbour_action.steering = nan;
  expect_rejected([&] { store.add(a); }, "attack_steps.mean_nb_steering");

  IterationRecord it = iteration_row(0, 0.5);
  it.explained_variance = nan;
  expect_rejected([&] { store.add(it); }, "iterations.explained_variance");
  it = iteration_row(0, 0.5);
  it.update_s = inf;
  expect_rejected([&] { store.add(it); }, "iterations.update_s");

  EXPECT_EQ(store.pending_rows(), 0u);  // nothing rejected was buffered
  store.end_run(RunStatus::Completed);
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), 0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM attack_steps"), 0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations"), 0);
}

TEST(store, AddWithoutARunThrows) {
  TempDir tmp;
  RunStore store(tmp.file("norun.sqlite"));
  EXPECT_EQ(store.run_id(), -1);
  EXPECT_THROW(store.add(episode(0, 0, EpisodeOutcome::Success)), SimulationError);
  EXPECT_THROW(store.end_run(RunStatus::Completed), SimulationError);
}

void expect_input_error_naming(const std::string& path, const std::string& also = "") {
  try {
    RunStore store(path);
    ADD_FAILURE() << "opening " << path << " succeeded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    if (!also.empty()) {
      EXPECT_NE(std::string(e.what()).find(also), std::string::npos) << e.what();
    }
  }
}

TEST(store, MissingDirectoryIsAnInputErrorNamingThePath) {
  TempDir tmp;
  const std::string path = tmp.file("no/such/dir/x.sqlite");
  expect_input_error_naming(path, "directory exists");
  EXPECT_FALSE(fs::exists(path));
}

TEST(store, NonDatabaseFileIsAnInputErrorNamingThePath) {
  TempDir tmp;
  const std::string path = tmp.file("notes.sqlite");
  {
    std::ofstream out(path);
    for (int k = 0; k < 100; ++k) out << "this is a text file, not an SQLite database\n";
  }
  const auto size = fs::file_size(path);
  expect_input_error_naming(path, "not a Starling results database");
  EXPECT_EQ(fs::file_size(path), size);  // left untouched
  EXPECT_FALSE(fs::exists(path + "-wal"));
}

TEST(store, OtherSchemaVersionOrForeignDatabaseIsRefused) {
  TempDir tmp;
  const std::string newer = tmp.file("newer.sqlite");
  {
    RunStore store(newer);
  }
  {
    Db db(newer);
    ASSERT_EQ(sqlite3_exec(db.get(), "PRAGMA user_version = 99", nullptr, nullptr, nullptr),
              SQLITE_OK);
  }
  expect_input_error_naming(newer, "schema version 99");

  const std::string foreign = tmp.file("foreign.sqlite");
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(foreign.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  expect_input_error_naming(foreign, "new results file");
}

// Child: writes batches of kBatch rows and flushes kFlushed of them, then buffers more and kills
// itself. Exactly the flushed rows must survive, in a valid database, with the run 'running'.
TEST(store, SigkilledWriterLeavesValidDatabaseWithExactlyTheFlushedRows) {
  TempDir tmp;
  const std::string path = tmp.file("killed.sqlite");
  constexpr int kBatch = 50;
  constexpr int kFlushed = 3;
  const pid_t pid = fork();
  ASSERT_NE(pid, -1);
  if (pid == 0) {
    try {
      RunStore store(path);
      store.begin_run(info("train"));
      for (int b = 0; b < kFlushed; ++b) {
        for (int k = 0; k < kBatch; ++k) {
          store.add(episode(b, k, EpisodeOutcome::Success));
          store.add(attack(b, k, 0));
        }
        store.add(iteration_row(b, 0.5));
        store.flush();
      }
      for (int k = 0; k < kBatch; ++k) store.add(episode(kFlushed, k, EpisodeOutcome::Crash));
      raise(SIGKILL);
    } catch (...) {
    }
    _exit(3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  {
    Db db(path);
    EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), kFlushed * kBatch);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM attack_steps"), kFlushed * kBatch);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations"), kFlushed);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes WHERE outcome = 'crash'"), 0);
    EXPECT_EQ(db.text("SELECT status FROM runs"), "running");
    EXPECT_EQ(db.integer("SELECT ended_at IS NULL FROM runs"), 1);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM pragma_foreign_key_check"), 0);
  }
  // The store opens it again and carries on.
  RunStore store(path);
  EXPECT_EQ(store.begin_run(info()), 2);
}

// Parent kills the child at an arbitrary moment while it flushes as fast as it can: every flush
// is all-or-nothing, so the surviving row count is always a whole number of batches.
TEST(store, SigkillDuringFlushesNeverLeavesAPartialBatch) {
  TempDir tmp;
  const std::string path = tmp.file("killed2.sqlite");
  constexpr int kBatch = 200;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_NE(pid, -1);
  if (pid == 0) {
    close(fds[0]);
    try {
      RunStore store(path);
      store.begin_run(info("train"));
      for (int b = 0;; ++b) {
        for (int k = 0; k < kBatch; ++k) store.add(attack(b, k, 0));
        store.flush();
        if (b == 2) {
          const char c = 'x';
          if (write(fds[1], &c, 1) != 1) _exit(4);
        }
      }
    } catch (...) {
    }
    _exit(3);
  }
  close(fds[1]);
  char c = 0;
  ASSERT_EQ(read(fds[0], &c, 1), 1);
  close(fds[0]);
  usleep(20'000);
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));

  Db db(path);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  const std::int64_t n = db.integer("SELECT COUNT(*) FROM attack_steps");
  EXPECT_GE(n, 3 * kBatch);
  EXPECT_EQ(n % kBatch, 0) << n << " rows";
  // Batches are complete and consecutive: 0..B-1 each with kBatch rows.
  EXPECT_EQ(db.integer("SELECT COUNT(DISTINCT env_episode) FROM attack_steps"), n / kBatch);
  EXPECT_EQ(db.integer("SELECT MAX(env_episode) FROM attack_steps"), n / kBatch - 1);
  EXPECT_EQ(db.text("SELECT status FROM runs"), "running");
}

// ---------------------------------------------------------------------------------------------
// docs/results-schema.md: every ```sql block runs as written against a populated database and
// returns rows, and every column of every table and view is documented.

std::string read_doc() {
  std::ifstream in(std::string(STARLING_SOURCE_DIR) + "/docs/results-schema.md");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> sql_blocks(const std::string& doc) {
  std::vector<std::string> blocks;
  std::istringstream lines(doc);
  std::string line, block;
  bool inside = false;
  while (std::getline(lines, line)) {
    if (!inside && line.rfind("```sql", 0) == 0) {
      inside = true;
      block.clear();
    } else if (inside && line.rfind("```", 0) == 0) {
      inside = false;
      blocks.push_back(block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  EXPECT_FALSE(inside) << "unterminated ```sql block";
  return blocks;
}

// A benign run, an attacked evaluation run, a training run with an iteration curve, a failed
// run and an interrupted one: enough that every documented query has rows to return.
void populate(const std::string& path) {
  RunStore store(path);
  SweepDef sweep;
  sweep.name = "doc";
  sweep.grid_hash = "0123456789abcdef";
  sweep.grid_ini = "[sweep]\nname = doc\n";
  sweep.tasks.push_back({0, "x-ippo-benign-s12", "sumo_scenarios/x", "ippo", "benign", 12});
  sweep.tasks.push_back({1, "x-ippo-benign-s13", "sumo_scenarios/x", "ippo", "benign", 13});
  store.register_sweep(sweep);
  const EpisodeOutcome cycle[] = {EpisodeOutcome::Success, EpisodeOutcome::Success,
                                  EpisodeOutcome::Crash, EpisodeOutcome::Out,
                                  EpisodeOutcome::Timeout};
  for (int run = 0; run < 2; ++run) {
    const bool attacked = run == 1;
    store.begin_run(info("eval", 11));
    for (int ep = 0; ep < 4; ++ep) {
      for (int k = 0; k < 6; ++k) {
        const bool target = attacked && k == 0;
        AgentEpisodeRecord e = episode(ep, k, cycle[(ep + k + run) % 5], target);
        e.steps_near_attacker = attacked && k > 0 && k < 3 ? 4 : 0;
        store.add(e);
        if (target) {
          for (int s = 0; s < 3; ++s) store.add(attack(ep, 10 + s, k));
        }
        for (int s = 1; s <= 3; ++s) store.add(trajectory_row(ep, 9 + s, k, target, target && s > 1));
      }
      store.flush();
    }
    store.end_run(RunStatus::Completed);
    // `starling detect`'s scores of it: the steps with a next pose (10 and 11); the target's
    // attacked step 11 scores highest.
    for (const char* detector : {"neighbour", "action"}) {
      DetectorScores d;
      d.detector = detector;
      d.settings = "radius = 10\n";
      for (int ep = 0; ep < 4; ++ep) {
        for (int k = 0; k < 6; ++k) {
          const bool hit = attacked && k == 0;
          d.cars.push_back({ep, k, hit ? 1.5 : 0.25 * k, 2, hit, hit});
          d.steps.push_back({ep, 10, k, 0.25 * k});
          d.steps.push_back({ep, 11, k, hit ? 1.5 : 0.125 * k});
        }
      }
      store.write_detector_scores(store.run_id(), d);
    }
  }
  RunInfo train = info("train", 12);
  train.run_name = "x-ippo-benign-s12";
  store.begin_run(train);
  for (int it = 0; it < 5; ++it) {
    for (int k = 0; k < 4; ++k) {
      AgentEpisodeRecord e = episode(it, k, cycle[(it + k) % 5]);
      e.iteration = it;
      store.add(e);
    }
    store.add(iteration_row(it, 0.2 * it));
  }
  store.end_run(RunStatus::Completed);
  train = info("train", 13);
  train.run_name = "x-ippo-benign-s13";
  store.begin_run(train);
  store.add(iteration_row(0, 0.0));
  store.end_run(RunStatus::Failed, "SUMO exited");
  store.begin_run(info("simulate", 14));  // left running: interrupted
  store.add(episode(0, 0, EpisodeOutcome::Success));
}

TEST(store, DocEverySqlBlockRunsAgainstAPopulatedDatabase) {
  const std::string doc = read_doc();
  ASSERT_FALSE(doc.empty()) << "docs/results-schema.md missing";
  const auto blocks = sql_blocks(doc);
  ASSERT_GE(blocks.size(), 5u);

  TempDir tmp;
  const std::string path = tmp.file("x.sqlite");
  populate(path);
  Db db(path);
  for (const std::string& block : blocks) {
    const char* sql = block.c_str();
    int statements = 0;
    while (*sql != '\0') {
      sqlite3_stmt* stmt = nullptr;
      const char* tail = nullptr;
      ASSERT_EQ(sqlite3_prepare_v2(db.get(), sql, -1, &stmt, &tail), SQLITE_OK)
          << sqlite3_errmsg(db.get()) << "\nin block:\n" << block;
      sql = tail;
      if (stmt == nullptr) continue;  // trailing whitespace or comment
      ++statements;
      EXPECT_NE(sqlite3_stmt_readonly(stmt), 0) << "example must not modify the db:\n" << block;
      int rows = 0, rc = 0;
      while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) ++rows;
      EXPECT_EQ(rc, SQLITE_DONE) << sqlite3_errmsg(db.get()) << "\nin block:\n" << block;
      EXPECT_GT(rows, 0) << "example returned no rows on the populated db:\n" << block;
      sqlite3_finalize(stmt);
    }
    EXPECT_GT(statements, 0) << "empty sql block";
  }
}

// Runs the blocks through the sqlite3 command-line shell too, exactly as a user would.
TEST(store, DocEverySqlBlockRunsInTheSqlite3Shell) {
  if (std::system("sqlite3 -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no sqlite3 shell";
  TempDir tmp;
  const std::string path = tmp.file("x.sqlite");
  populate(path);
  const auto blocks = sql_blocks(read_doc());
  ASSERT_GE(blocks.size(), 5u);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::string sql_file = tmp.file("q" + std::to_string(k) + ".sql");
    const std::string err_file = tmp.file("q" + std::to_string(k) + ".err");
    std::ofstream(sql_file) << blocks[k];
    const std::string cmd = "sqlite3 -bail '" + path + "' < '" + sql_file + "' > /dev/null 2> '" +
                            err_file + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "block " << k << " failed:\n" << blocks[k];
    EXPECT_EQ(fs::file_size(err_file), 0u) << "block " << k << " wrote to stderr:\n" << blocks[k];
  }
}

TEST(store, DocEveryTableViewAndColumnIsDocumented) {
  const std::string doc = read_doc();
  TempDir tmp;
  const std::string path = tmp.file("cols.sqlite");
  { RunStore store(path); }
  Db db(path);
  const auto objects =
      db.rows("SELECT name FROM sqlite_master WHERE type IN ('table', 'view', 'index')"
              " AND name NOT LIKE 'sqlite_%'");
  ASSERT_EQ(objects.size(), 19u);  // 12 tables, 3 views, 4 indexes
  for (const auto& object : objects) {
    const std::string& name = object.at(0).s;
    EXPECT_NE(doc.find("`" + name + "`"), std::string::npos) << name << " undocumented";
    for (const auto& col : db.rows("SELECT name FROM pragma_table_info('" + name + "')")) {
      EXPECT_NE(doc.find("`" + col.at(0).s + "`"), std::string::npos)
          << name << "." << col.at(0).s << " undocumented";
    }
  }
}


// Several processes write to one file at once, as a sweep's runs do: each of kWriters children
// records its own run in many small flushes while the others do the same. Every row of every
// writer arrives, each run ends completed, and the file is intact.
TEST(store, SeveralWritersAtOnceLoseNothing) {
  TempDir tmp;
  const std::string path = tmp.file("shared.sqlite");
  { RunStore create(path); }  // the schema exists before the writers race
  constexpr int kWriters = 4, kFlushes = 40, kRows = 25;
  std::vector<pid_t> pids;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t pid = fork();
    ASSERT_NE(pid, -1);
    if (pid == 0) {
      int code = 0;
      try {
        RunStore store(path);
        store.begin_run(info("train", static_cast<std::uint64_t>(100 + w)));
        for (int f = 0; f < kFlushes; ++f) {
          for (int k = 0; k < kRows; ++k) store.add(episode(f, k, EpisodeOutcome::Success));
          store.add(iteration_row(f, 0.5));
          store.flush();
        }
        store.end_run(RunStatus::Completed);
      } catch (...) {
        code = 3;
      }
      _exit(code);
    }
    pids.push_back(pid);
  }
  for (pid_t pid : pids) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
  Db db(path);
  EXPECT_EQ(db.text("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM runs WHERE status = 'completed'"), kWriters);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM agent_episodes"), kWriters * kFlushes * kRows);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM iterations"), kWriters * kFlushes);
  // Each run holds exactly its own rows.
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM (SELECT run_id, COUNT(*) AS n FROM agent_episodes GROUP BY run_id"
                       " HAVING n = " + std::to_string(kFlushes * kRows) + ")"),
            kWriters);
}

SweepDef two_task_sweep(const std::string& hash = "00000000000000aa") {
  SweepDef d;
  d.name = "g";
  d.grid_hash = hash;
  d.grid_ini = "[sweep]\nname = g\n";
  d.tasks.push_back({0, "x-ippo-benign-s1", "sumo_scenarios/x", "ippo", "benign", 1});
  d.tasks.push_back({1, "x-ippo-benign-s2", "sumo_scenarios/x", "ippo", "benign", 2});
  return d;
}

TEST(store, SweepIsRegisteredOnceAndItsStateFollowsTheLatestRunOfEachName) {
  TempDir tmp;
  const std::string path = tmp.file("sweep.sqlite");
  RunStore store(path);
  store.register_sweep(two_task_sweep());
  store.register_sweep(two_task_sweep());  // the same sweep again: nothing changes
  auto state = store.sweep_state("g");
  ASSERT_EQ(state.size(), 2u);
  EXPECT_EQ(state[0].task.run_name, "x-ippo-benign-s1");
  EXPECT_EQ(state[1].task.seed, 2u);
  EXPECT_EQ(state[0].train_run, -1);
  EXPECT_EQ(state[0].eval_run, -1);

  // Task 0: a train run that failed, then a second one (new row, same name) still running with
  // two iterations; an eval of it completed. Task 1: nothing.
  RunInfo train = info("train");
  train.run_name = "x-ippo-benign-s1";
  store.begin_run(train);
  store.end_run(RunStatus::Failed, "boom");
  const std::int64_t second = store.begin_run(train);
  store.add(iteration_row(1, 0.25));
  store.add(iteration_row(2, 0.75));
  store.flush();
  RunStore other(path);
  RunInfo eval = info("eval");
  eval.run_name = "x-ippo-benign-s1";
  const std::int64_t ev = other.begin_run(eval);
  other.end_run(RunStatus::Completed);
  store.count_attempt("g", 0, false);
  store.count_attempt("g", 0, true);
  store.count_attempt("g", 0, false);

  state = store.sweep_state("g");
  EXPECT_EQ(state[0].train_run, second);
  EXPECT_EQ(state[0].train_status, "running");
  EXPECT_EQ(state[0].last_iteration, 2);
  EXPECT_EQ(state[0].last_success, 0.75);
  EXPECT_EQ(state[0].eval_run, ev);
  EXPECT_EQ(state[0].eval_status, "completed");
  EXPECT_EQ(state[0].attempts, 2);
  EXPECT_EQ(state[0].failures, 1);
  EXPECT_EQ(state[1].train_run, -1);
  EXPECT_EQ(state[1].attempts, 0);
}

TEST(store, SweepStateTimesACompletedTrainByItsIterationsNotItsDowntime) {
  // A run stopped and resumed an hour later: its wall clock spans the hour, its iterations do not.
  TempDir tmp;
  const std::string path = tmp.file("sweep.sqlite");
  RunStore store(path);
  store.register_sweep(two_task_sweep());
  RunInfo train = info("train");
  train.run_name = "x-ippo-benign-s1";
  const std::int64_t run = store.begin_run(train);
  // Iterations 1-3: 5000 agent steps each (iteration_row: 5000 x (it + 1) cumulative, so the first
  // is 10000) at 2000, 1000 and 500 agent steps/s: 10000 / 2000 + 5000 / 1000 + 5000 / 500 = 20 s.
  const double rates[] = {2000.0, 1000.0, 500.0};
  for (int it = 1; it <= 3; ++it) {
    IterationRecord r = iteration_row(it, 0.5);
    r.agent_steps_per_s = rates[it - 1];
    store.add(r);
  }
  store.flush();
  store.end_run(RunStatus::Completed);
  {
    Db db(path);
    db.rows("UPDATE runs SET started_at = '2026-01-01T10:00:00Z', ended_at = '2026-01-01T11:00:20Z' WHERE run_id = " +
            std::to_string(run));
  }
  auto state = store.sweep_state("g");
  EXPECT_NEAR(state[0].train_seconds, 20.0, 1e-9);
  EXPECT_EQ(state[0].train_env_steps, 4000);
  // Without any iteration rate (rows of an old store) the wall clock is all there is.
  {
    Db db(path);
    db.rows("UPDATE iterations SET agent_steps_per_s = 0 WHERE run_id = " + std::to_string(run));
  }
  state = store.sweep_state("g");
  EXPECT_NEAR(state[0].train_seconds, 3620.0, 1e-3);
  EXPECT_EQ(state[1].train_seconds, 0.0);  // no run yet
}

TEST(store, SweepRefusesAnotherGridAnotherSweepAndForeignRunsChangingNothing) {
  TempDir tmp;
  const std::string path = tmp.file("sweep.sqlite");
  {
    RunStore store(path);
    store.register_sweep(two_task_sweep());
    try {
      store.register_sweep(two_task_sweep("00000000000000bb"));
      ADD_FAILURE() << "another grid's hash was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("another grid"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("00000000000000bb"), std::string::npos) << e.what();
    }
    SweepDef renamed = two_task_sweep();
    renamed.name = "h";
    EXPECT_THROW(store.register_sweep(renamed), InputError);
    // The store is still usable: the refusals left no transaction open.
    store.begin_run(info());
    store.end_run(RunStatus::Completed);
  }
  Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM sweeps"), 1);
  EXPECT_EQ(db.text("SELECT grid_hash FROM sweeps"), "00000000000000aa");
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM sweep_runs"), 2);

  // A database with runs that no sweep made is refused too.
  const std::string loose = tmp.file("loose.sqlite");
  RunStore store(loose);
  store.begin_run(info());
  store.end_run(RunStatus::Completed);
  try {
    store.register_sweep(two_task_sweep());
    ADD_FAILURE() << "a database of loose runs was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no sweep made"), std::string::npos) << e.what();
  }
  Db db2(loose);
  EXPECT_EQ(db2.integer("SELECT COUNT(*) FROM sweeps"), 0);
}
}  // namespace
}  // namespace starling
