// The sweep's pool (sweep/pool.hpp) without starting a process: a run's checkpoint path and the
// facts the pool reads off the disk, the measured env steps per second, and run_pool's decisions
// over a ledger whose runs are all done or all gave up. The pool with real `starling` children is
// tests/cli/sweep_test.cpp.
#include "sweep/pool.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace starling::sweep;

GridRun run_in(const std::string& dir, int task, const std::string& scenario, const std::string& algo) {
  GridRun r;
  r.task = task;
  r.name = "run" + std::to_string(task);
  r.scenario = scenario;
  r.algorithm = algo;
  r.checkpoint_dir = dir;
  r.log = dir + "/run.log";
  return r;
}

TaskRecord train(std::int64_t run, const std::string& status, std::int64_t env_steps = 0, double seconds = 0,
                 int failures = 0) {
  TaskRecord t;
  t.train_run = run;
  t.train_status = status;
  t.train_env_steps = env_steps;
  t.train_seconds = seconds;
  t.failures = failures;
  return t;
}

// A ledger over fixed records that counts what the pool asks of it.
class FixedLedger final : public RunLedger {
 public:
  explicit FixedLedger(std::vector<TaskRecord> records) : records_(std::move(records)) {}
  std::vector<TaskRecord> read() override {
    ++reads;
    return records_;
  }
  void mark_killed(std::int64_t, const std::string&) override { ++killed; }
  void count_attempt(int, bool) override { ++attempts; }
  int reads = 0, killed = 0, attempts = 0;

 private:
  std::vector<TaskRecord> records_;
};

TEST(Pool, CheckpointAndFactsFromTheDisk) {
  const starling::testing::TempDir tmp("starling_pool");
  const GridRun r = run_in(tmp.path().string(), 0, "intersection", "copo");
  EXPECT_EQ(checkpoint_of(r), (tmp.path() / "latest-copo.ckpt").string());
  TaskRecord rec;
  rec.train_status = "completed";  // ignored: no train run recorded (train_run -1)
  rec.failures = 2;
  RunFacts f = facts_of(r, rec);
  EXPECT_EQ(f.train_status, "");
  EXPECT_FALSE(f.checkpoint_exists);
  EXPECT_FALSE(f.lock_held);
  EXPECT_EQ(f.failures, 2);
  std::ofstream(checkpoint_of(r)) << "x";
  rec.train_run = 4;
  rec.eval_run = 5;
  rec.eval_status = "running";
  f = facts_of(r, rec);
  EXPECT_EQ(f.train_status, "completed");
  EXPECT_EQ(f.eval_status, "running");
  EXPECT_TRUE(f.checkpoint_exists);
}

TEST(Pool, MeasuredRatesPoolEveryCompletedRunOfAScenarioAndAlgorithm) {
  const std::vector<GridRun> runs = {run_in("a", 0, "intersection", "copo"), run_in("b", 1, "intersection", "copo"),
                                     run_in("c", 2, "intersection", "copo"), run_in("d", 3, "roundabout", "copo")};
  std::vector<TaskRecord> recs(4);
  recs[0] = train(1, "completed", 1000, 10);
  recs[1] = train(2, "completed", 3000, 20);
  recs[2] = train(3, "failed", 500, 1);  // not completed: not measured
  recs[3] = train(4, "completed", 600, 3);
  const auto rates = measured_rates(runs, recs);
  ASSERT_EQ(rates.size(), 2u);
  EXPECT_DOUBLE_EQ(rates.at({"intersection", "copo"}), 4000.0 / 30.0);  // (1000 + 3000) / (10 + 20)
  EXPECT_DOUBLE_EQ(rates.at({"roundabout", "copo"}), 200.0);
}

TEST(Pool, CostListSchedulesTheRunsLeftInTaskOrderOnTheJobs) {
  // Five runs on two slots, in task order on the first free slot: budgets 10k, 10k, 30k, 10k env
  // steps (the first done already) and one halfway through a 20k budget, at 1000 (intersection)
  // and 500 (roundabout) env steps per second; each with an eval of 2 episodes (1100 env steps each).
  const starling::testing::TempDir tmp("starling_pool");
  const auto dir = [&](int i) { return (tmp.path() / std::to_string(i)).string(); };
  std::vector<GridRun> runs = {run_in(dir(0), 0, "intersection", "ippo"), run_in(dir(1), 1, "intersection", "ippo"),
                               run_in(dir(2), 2, "intersection", "ippo"), run_in(dir(3), 3, "roundabout", "ippo"),
                               run_in(dir(4), 4, "roundabout", "ippo")};
  const long long budgets[] = {10000, 10000, 30000, 10000, 20000};
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].settings = {{"env-steps", std::to_string(budgets[i])}};
  Grid g;
  g.eval_episodes = 2;
  std::vector<TaskRecord> recs(5);
  recs[0] = train(1, "completed", 10000, 10);
  recs[0].eval_run = 2;
  recs[0].eval_status = "completed";
  recs[4] = train(3, "interrupted", 10000, 0);
  std::filesystem::create_directories(dir(4));
  std::ofstream(checkpoint_of(runs[4])) << "x";  // a checkpoint to resume from
  const Rates rates = {{{"intersection", "ippo"}, {1000, "a"}}, {{"roundabout", "ippo"}, {500, "b"}}};
  const Cost c = sweep_cost(g, runs, {0, 1, 2, 3, 4}, recs, rates, 2, 1'000'000);
  EXPECT_EQ(c.done, 1);
  // Seconds: task 1 10 + 2.2 (eval), task 2 30 + 2.2, task 3 20 + 4.4, task 4 (10k left) 20 + 4.4.
  const double t1 = 12.2, t2 = 32.2, t3 = 24.4, t4 = 24.4;
  EXPECT_NEAR(c.run_seconds, t1 + t2 + t3 + t4, 1e-9);
  // Slots: 1 -> A (12.2), 2 -> B (32.2), 3 -> A (36.6), 4 -> B (56.6): the wall is B's.
  EXPECT_NEAR(c.wall_seconds, t2 + t4, 1e-9);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[0].scenario, "intersection");
  EXPECT_EQ(c.lines[0].runs, 2);
  EXPECT_NEAR(c.lines[0].env_steps, 10000 + 30000 + 2 * 2200, 1e-6);
  EXPECT_EQ(c.lines[1].rate.source, "b");
  EXPECT_NEAR(c.lines[1].run_seconds, t3 + t4, 1e-9);
  // A (scenario, algorithm) with work left and no rate is the caller's to catch.
  EXPECT_THROW(sweep_cost(g, runs, {1}, recs, {{{"roundabout", "ippo"}, {500, "b"}}}, 2, 1'000'000), std::out_of_range);
}

TEST(Pool, DoneRunsStartNothingAndGivenUpOnesEndWithStatusOne) {
  const starling::testing::TempDir tmp("starling_pool");
  Grid g;
  g.name = "demo";
  g.retries = 1;
  const std::vector<GridRun> runs = {run_in(tmp.file("r0"), 0, "intersection", "ippo"),
                                     run_in(tmp.file("r1"), 1, "intersection", "ippo")};
  PoolDef def;
  def.jobs = 2;
  def.eval_args = [](const GridRun&) { return std::vector<std::string>{}; };
  std::ostringstream progress;

  FixedLedger done({train(1, "completed"), train(2, "completed")});
  const PoolResult all_done = run_pool(g, runs, {0, 1}, def, done, progress);
  EXPECT_EQ(all_done.exit_code, 0);
  EXPECT_EQ(all_done.done, 2);
  EXPECT_TRUE(all_done.gave_up.empty());
  EXPECT_EQ(done.attempts, 0);  // nothing started
  EXPECT_EQ(progress.str(), "");

  // failures > retries: given up, one of two wanted.
  FixedLedger failed({train(1, "failed", 0, 0, 2), train(2, "completed")});
  const PoolResult one_gave_up = run_pool(g, runs, {0, 1}, def, failed, progress);
  EXPECT_EQ(one_gave_up.exit_code, 1);
  EXPECT_EQ(one_gave_up.done, 1);
  EXPECT_EQ(one_gave_up.gave_up, std::vector<int>{0});
  EXPECT_EQ(failed.attempts, 0);
}

}  // namespace
