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
