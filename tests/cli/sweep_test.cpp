// `starling sweep`: the smoke grid end to end, resume after SIGTERM with the records of an
// uninterrupted sweep, retries then giving up, one message for every bad grid with nothing
// started, the database of another grid refused, and the Slurm script with a task run by hand.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <chrono>
#include <thread>

#ifdef STARLING_CLI_TRAIN
namespace starling::cli_test {
namespace {

// A small grid of ippo-local runs on the intersection, its out folder in `out`.
std::string tiny_grid(const std::string& out, const std::string& seeds, const std::string& extra = "",
                      int env_steps = 64) {
  return "[sweep]\nname = tiny\nout = " + out + "\nretries = 1\n\n[axes]\nscenario = " + scenario("intersection") +
         "\nalgo = ippo-local\nattack = benign\nseed = " + seeds + "\n\n[train]\nenv-steps = " + std::to_string(env_steps) +
         "\nsteps-per-iteration = 32\nminibatch = 32\nepochs = 1\nhorizon = 40\nhard-stop = 60\ncheckpoint-every = 1\n" + extra;
}

// Every recorded row of the train runs, timing columns left out, by run name (run_ids differ
// between two sweeps).
std::uint64_t records_hash(const std::string& db_path) {
  Db db(db_path);
  return fnv1a(db.rows(
      "SELECT r.run_name, i.iteration, i.env_steps, i.agent_steps, i.agent_episodes, i.success_rate, i.crash_rate,"
      " i.mean_return, i.policy_loss, i.value_loss, i.entropy FROM iterations i JOIN runs r USING (run_id)"
      " WHERE r.command = 'train' ORDER BY r.run_name, i.iteration")) ^
         fnv1a(db.rows("SELECT r.run_name, a.env_episode, a.agent_id, a.outcome, a.episode_return, a.distance_m"
                       " FROM agent_episodes a JOIN runs r USING (run_id) WHERE r.command = 'train'"
                       " ORDER BY r.run_name, a.env_episode, a.agent_id"));
}

TEST(Sweep, SmokeGridRunsEveryRunOnceAndASecondSweepSkipsThem) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  const Result r = run_starling({"sweep", grid, "--jobs", "2", "--out", tmp / "out"}, source_dir());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string db_path = tmp / "out/sweep.sqlite";
  {
    Db db(db_path);
    // 1 scenario x 2 algorithms x 2 attacks x 2 seeds, each trained and then evaluated.
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM sweep_runs"), "8");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE command = 'train' AND status = 'completed'"), "8");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE command = 'eval' AND status = 'completed'"), "8");
    EXPECT_EQ(db.one("SELECT COUNT(DISTINCT run_name) FROM runs"), "8");
    // Each run carries its axis values and its name, and its stored configuration says so.
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs r JOIN sweep_runs t USING (run_name)"
                     " WHERE r.algorithm = t.algorithm AND r.attack = t.attack AND r.seed = t.seed"),
              "16");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE command = 'train' AND instr(config_ini, 'run-name = ' || run_name) > 0"
                     " AND instr(config_ini, 'env-steps = 64') > 0"),
              "8");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM iterations"), "16");  // 2 iterations each
    EXPECT_EQ(db.one("SELECT SUM(attempts) FROM sweep_runs"), "16");
    EXPECT_EQ(db.one("SELECT SUM(failures) FROM sweep_runs"), "0");
    EXPECT_EQ(db.one("SELECT name FROM sweeps"), "smoke");
  }
  EXPECT_NE(r.err.find("sweep smoke: 8 done"), std::string::npos) << r.err;
  for (const char* name : {"intersection-copo-anti-correlated-s2", "intersection-ippo-local-benign-s1"}) {
    EXPECT_TRUE(fs::exists(tmp / ("out/logs/" + std::string(name) + ".log"))) << name;
  }
  EXPECT_TRUE(fs::exists(tmp / "out/runs/intersection-copo-benign-s1/latest-copo.ckpt"));

  const Result again = run_starling({"sweep", grid, "--out", tmp / "out"}, source_dir());
  ASSERT_EQ(again.exit_code, 0) << again;
  EXPECT_EQ(count_of(again.err, "start "), 0u) << again.err;
  EXPECT_EQ(Db(db_path).one("SELECT COUNT(*) FROM runs"), "16");

  const Result status = run_starling({"sweep", grid, "--out", tmp / "out", "--status"}, source_dir());
  ASSERT_EQ(status.exit_code, 0) << status;
  EXPECT_EQ(count_of(status.out, " done "), 8u + 1u) << status.out;  // each run's line and the summary
  EXPECT_NE(status.out.find("states: done 8\n"), std::string::npos) << status.out;
  const Result cost = run_starling({"sweep", grid, "--out", tmp / "out", "--estimate"}, source_dir());
  ASSERT_EQ(cost.exit_code, 0) << cost;
  EXPECT_NE(cost.out.find("8 runs wanted, 8 done"), std::string::npos) << cost.out;

  // The sweep's database through the report: one cell per algorithm and attack, over both seeds.
  const Result report = run_starling({"report", "--db", db_path, "--out", tmp / "report", "--resamples", "200"}, source_dir());
  ASSERT_EQ(report.exit_code, 0) << report;
  const auto cells = lines_of(read_text(tmp / "report/cells_train_victims.csv"));
  ASSERT_EQ(cells.size(), 1u + 4u * 3u) << read_text(tmp / "report/cells_train_victims.csv");  // success, crash, out
  for (const char* cell : {"copo,benign", "copo,anti-correlated", "ippo-local,benign", "ippo-local,anti-correlated"}) {
    EXPECT_EQ(count_of(read_text(tmp / "report/cells_train_victims.csv"), std::string(",") + cell + ","), 3u) << cell;
  }
  EXPECT_EQ(lines_of(read_text(tmp / "report/runs_train.csv")).size(), 1u + 8u);
  EXPECT_EQ(lines_of(read_text(tmp / "report/runs_eval.csv")).size(), 1u + 8u);
  EXPECT_TRUE(fs::exists(tmp / "report/report.html"));
}

TEST(Sweep, EstimatePrintsTheGridsWallTimeFromARateAndFromACalibration) {
  TempDir tmp;
  // Three runs of 6000 env steps at --throughput 100: 60 s each, 3m00s in all, on two jobs 2m00s
  // (two at once, then the third). Nothing runs and no store is made.
  write_text(tmp / "g.ini", tiny_grid(tmp / "g", "1-3", "", 6000));
  const Result r = run_starling({"sweep", tmp / "g.ini", "--estimate", "--throughput", "100", "--jobs", "2"}, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("3 runs wanted, 0 done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1m00s"), std::string::npos) << r.out;  // per run
  EXPECT_NE(r.out.find("--throughput"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total: 3m00s of runs; about 2m00s of wall time with --jobs 2"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(tmp / "g"));
  // Without a rate: each (scenario, algorithm) is calibrated by its first run's settings for 1 and
  // 4 iterations; its rate is positive and its temporary folders are gone.
  const Result c = run_starling({"sweep", tmp / "g.ini", "--estimate", "--tasks", "0-1"}, tmp.path());
  ASSERT_EQ(c.exit_code, 0) << c;
  EXPECT_NE(c.err.find("calibrating"), std::string::npos) << c.err;
  EXPECT_NE(c.out.find("2 runs wanted, 0 done"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("calibrated: 3 iterations in"), std::string::npos) << c.out;
  EXPECT_FALSE(fs::exists(tmp / "g"));
  // Refused where it means nothing.
  const Result bad = run_starling({"sweep", tmp / "g.ini", "--estimate", "--status"}, tmp.path());
  EXPECT_EQ(bad.exit_code, 2) << bad;
  EXPECT_NE(bad.err.find("--estimate prints the cost and exits"), std::string::npos) << bad.err;
}

TEST(Sweep, InterruptedSweepResumesToTheRecordsOfAnUninterruptedOne) {
  TempDir tmp;
  // Two runs of 32 iterations (seconds each: long enough that the SIGTERM below, sent once both
  // have recorded their first iteration, always finds them running), checkpointed every iteration.
  write_text(tmp / "a.ini", tiny_grid(tmp / "a", "1-2", "", 1024));
  write_text(tmp / "b.ini", tiny_grid(tmp / "b", "1-2", "", 1024));
  const Result whole = run_starling({"sweep", tmp / "b.ini", "--jobs", "2"}, tmp.path());
  ASSERT_EQ(whole.exit_code, 0) << whole;

  const Child c = start_starling({"sweep", tmp / "a.ini", "--jobs", "2"}, tmp.path(), tmp / "out", tmp / "err");
  // Stop it once both runs have recorded an iteration (and so have checkpoints beyond 0).
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (std::chrono::steady_clock::now() > until) break;
    if (!fs::exists(tmp / "a/sweep.sqlite")) continue;
    try {
      if (Db(tmp / "a/sweep.sqlite").one("SELECT COUNT(DISTINCT run_id) FROM iterations") == "2") break;
    } catch (const std::exception&) {
    }
  }
  ::kill(c.pid, SIGTERM);
  const Result stopped = wait_starling(c);
  ASSERT_EQ(stopped.exit_code, 128 + SIGTERM) << stopped;
  {
    Db db(tmp / "a/sweep.sqlite");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE status = 'interrupted'"), "2");
    EXPECT_EQ(db.one("SELECT SUM(failures) FROM sweep_runs"), "0");  // being stopped is no failure
  }
  const Result status = run_starling({"sweep", tmp / "a.ini", "--status"}, tmp.path());
  EXPECT_NE(status.out.find("states: interrupted 2\n"), std::string::npos) << status.out;

  const Result resumed = run_starling({"sweep", tmp / "a.ini", "--jobs", "2"}, tmp.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed;
  EXPECT_EQ(count_of(resumed.err, "(task 0, resume)"), 1u) << resumed.err;
  Db db(tmp / "a/sweep.sqlite");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs"), "2");  // the same runs continued, none new
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE status = 'completed'"), "2");
  EXPECT_EQ(records_hash(tmp / "a/sweep.sqlite"), records_hash(tmp / "b/sweep.sqlite"));
}

TEST(Sweep, FailingRunIsRetriedThenGivenUpAndAnotherGridsDatabaseIsRefused) {
  TempDir tmp;
  // SUMO refuses the option when the run starts (the dry run does not start SUMO).
  write_text(tmp / "g.ini", tiny_grid(tmp / "o", "1", "sumo-option = --no-such-sumo-option\n"));
  const Result r = run_starling({"sweep", tmp / "g.ini"}, tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_EQ(count_of(r.err, "FAILED tiny-"), 0u);
  EXPECT_EQ(count_of(r.err, "FAILED intersection-ippo-local-benign-s1"), 2u) << r.err;  // retries = 1
  EXPECT_NE(r.err.find("1 gave up after 2 failed attempts"), std::string::npos) << r.err;
  EXPECT_EQ(Db(tmp / "o/sweep.sqlite").one("SELECT failures || '/' || attempts FROM sweep_runs"), "2/2");
  const Result status = run_starling({"sweep", tmp / "g.ini", "--status"}, tmp.path());
  EXPECT_NE(status.out.find("gave-up"), std::string::npos) << status.out;
  // It says why, from the run's log (SUMO refused to start, before the run had a row).
  EXPECT_NE(status.out.find("intersection-ippo-local-benign-s1: starling train: error: SUMO could not start"), std::string::npos)
      << status.out;
  // Running it again starts nothing: it stays given up.
  const Result again = run_starling({"sweep", tmp / "g.ini"}, tmp.path());
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(count_of(again.err, "start "), 0u) << again.err;

  // The grid changed (another seed): its database belongs to the old grid.
  write_text(tmp / "g.ini", tiny_grid(tmp / "o", "1-2", "sumo-option = --no-such-sumo-option\n"));
  const Result other = run_starling({"sweep", tmp / "g.ini"}, tmp.path());
  EXPECT_EQ(other.exit_code, 2) << other;
  EXPECT_TRUE(single_error_message(other.err)) << other.err;
  EXPECT_NE(other.err.find("another grid"), std::string::npos) << other.err;
  EXPECT_EQ(Db(tmp / "o/sweep.sqlite").one("SELECT COUNT(*) FROM sweep_runs"), "1");
}

TEST(Sweep, BadGridsGetOneMessageAndStartNothing) {
  TempDir tmp;
  const std::string good = tiny_grid(tmp / "o", "1");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string g = good;
    const auto p = g.find(from);
    if (p == std::string::npos) throw std::runtime_error("no '" + from + "' in the grid");
    return g.replace(p, from.size(), to);
  };
  struct Case {
    std::string grid, expect;
  } cases[] = {
      {with("attack = benign", "attack = benign, nasty"), "nasty"},
      {with("algo = ippo-local", "algo = ippo-local, dqn"), "dqn"},
      {with("epochs = 1", "epochs = 1\nlearning-rate = 0.1"), "learning-rate"},
      {with("epochs = 1", "epochs = 0"), "--epochs"},
      {with("seed = 1", "seed ="), "axis 'seed' has an empty value"},
      {with(scenario("intersection"), "sumo_scenarios/nowhere"), "nowhere"},
  };
  for (const Case& c : cases) {
    write_text(tmp / "g.ini", c.grid);
    const Result r = run_starling({"sweep", tmp / "g.ini"}, tmp.path());
    EXPECT_EQ(r.exit_code, 2) << c.grid << r;
    EXPECT_TRUE(single_error_message(r.err)) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("g.ini"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp / "o")) << "a refused grid created its out folder:\n" << c.grid;
  }
  const Result flag = run_starling({"sweep", tmp / "g.ini", "--jobs", "0"}, tmp.path());
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_TRUE(single_error_message(flag.err)) << flag.err;
  const Result missing = run_starling({"sweep", tmp / "none.ini"}, tmp.path());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot be read"), std::string::npos) << missing.err;
}

TEST(Sweep, EmitsASlurmArrayAndATaskRunsAloneAsAnArrayTaskWould) {
  TempDir tmp;
  write_text(tmp / "g.ini", tiny_grid(tmp / "o", "1-3"));
  const Result r = run_starling({"sweep", tmp / "g.ini", "--emit-slurm", tmp / "slurm", "--slurm-parallel", "2",
                                 "--slurm-option=--partition=cpu"},
                                tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string script = read_text(tmp / "slurm/sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-2%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=cpu\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=\"" + (tmp / "slurm/logs/%A_%a.out") + "\"\n"), std::string::npos) << script;
  // Per-task stores by default: each array task its own --out under <out>/tasks/.
  EXPECT_NE(script.find(" sweep '" + (tmp / "g.ini") + "' --out '" + (tmp / "o/tasks") +
                        "'/\"$SLURM_ARRAY_TASK_ID\" --task \"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos)
      << script;
  const std::string merge = read_text(tmp / "slurm/merge.sbatch"), submit = read_text(tmp / "slurm/submit.sh");
  EXPECT_NE(merge.find("#SBATCH --partition=cpu\n"), std::string::npos) << merge;
  EXPECT_NE(submit.find("--dependency=afterany:"), std::string::npos) << submit;
  for (const char* f : {"slurm/merge.sbatch", "slurm/submit.sh"}) {
    EXPECT_EQ(std::system(("bash -n '" + tmp / f + "'").c_str()), 0) << f;
  }
  EXPECT_EQ(lines_of(read_text(tmp / "slurm/tasks.tsv")).size(), 4u);
  EXPECT_EQ(lines_of(read_text(tmp / "slurm/tasks.tsv"))[2], "1\tintersection-ippo-local-benign-s2\t" +
                                                                 scenario("intersection") + "\tippo-local\tbenign\t2");
  EXPECT_FALSE(fs::exists(tmp / "o"));  // emitting starts nothing
  // The merge step with no task run yet: a clear failure, nothing written.
  EXPECT_NE(std::system(("bash '" + tmp / "slurm/merge.sbatch" + "' 2> '" + tmp / "merge0.err" + "'").c_str()), 0);
  EXPECT_NE(read_text(tmp / "merge0.err").find("no task stores"), std::string::npos);

  // Two array tasks as Slurm runs them, then the merge step (a plain bash script once #SBATCH lines
  // are comments): one store of both runs.
  for (const char* t : {"1", "2"}) {
    const Result task = run_starling({"sweep", tmp / "g.ini", "--out", tmp / "o/tasks/" + t, "--task", t}, tmp.path());
    ASSERT_EQ(task.exit_code, 0) << task;
  }
  {
    Db own(tmp / "o/tasks/1/sweep.sqlite");
    EXPECT_EQ(own.one("SELECT group_concat(run_name) FROM runs WHERE status = 'completed'"), "intersection-ippo-local-benign-s2");
  }
  ASSERT_EQ(std::system(("bash '" + tmp / "slurm/merge.sbatch" + "' > '" + tmp / "merge.out" + "' 2>&1").c_str()), 0)
      << read_text(tmp / "merge.out");
  {
    Db db(tmp / "o/sweep.sqlite");
    EXPECT_EQ(db.one("SELECT group_concat(run_name) FROM (SELECT run_name FROM runs WHERE status = 'completed' ORDER BY run_name)"),
              "intersection-ippo-local-benign-s2,intersection-ippo-local-benign-s3");
  }
  const Result st = run_starling({"sweep", tmp / "g.ini", "--status"}, tmp.path());
  EXPECT_NE(st.out.find("done 2"), std::string::npos) << st;
  // Merging again (a resubmission's merge step) changes nothing.
  ASSERT_EQ(std::system(("bash '" + tmp / "slurm/merge.sbatch" + "' > '" + tmp / "merge2.out" + "' 2>&1").c_str()), 0);
  EXPECT_NE(read_text(tmp / "merge2.out").find("0 runs added, 0 updated (further along than the copy there), 2 already there"),
            std::string::npos)
      << read_text(tmp / "merge2.out");

  // --slurm-shared-store: every task writes the grid's one store, no merge step.
  const Result shared = run_starling({"sweep", tmp / "g.ini", "--emit-slurm", tmp / "shared", "--slurm-shared-store"}, tmp.path());
  ASSERT_EQ(shared.exit_code, 0) << shared;
  EXPECT_NE(read_text(tmp / "shared/sweep.sbatch").find(" sweep '" + (tmp / "g.ini") + "' --task \"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(tmp / "shared/merge.sbatch"));
  const Result stray = run_starling({"sweep", tmp / "g.ini", "--slurm-shared-store"}, tmp.path());
  EXPECT_EQ(stray.exit_code, 2) << stray;
  EXPECT_TRUE(single_error_message(stray.err)) << stray;
  // A grid that names its own store cannot have per-task stores: refused, nothing written.
  write_text(tmp / "db.ini", tiny_grid(tmp / "o2", "1-2"));
  replace_in(tmp / "db.ini", "[axes]", "db = " + tmp / "one.sqlite" + "\n[axes]");
  const Result own_db = run_starling({"sweep", tmp / "db.ini", "--emit-slurm", tmp / "s2"}, tmp.path());
  EXPECT_EQ(own_db.exit_code, 2) << own_db;
  EXPECT_TRUE(single_error_message(own_db.err)) << own_db;
  EXPECT_NE(own_db.err.find("--slurm-shared-store"), std::string::npos) << own_db;
  EXPECT_FALSE(fs::exists(tmp / "s2"));

  const Result beyond = run_starling({"sweep", tmp / "g.ini", "--task", "3"}, tmp.path());
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.err.find("tasks 0..2"), std::string::npos) << beyond.err;
}

// Paths with spaces are quoted in the script (bash checks its syntax and the words it would run);
// option text with a line break or without a leading -- is refused with nothing written.
TEST(Sweep, SlurmScriptQuotesPathsAndRefusesBadOptionText) {
  TempDir tmp;
  const std::string dir = tmp / "my grids";
  fs::create_directories(dir);
  write_text(dir + "/g.ini", tiny_grid(tmp / "o", "1-2"));
  const Result r = run_starling({"sweep", dir + "/g.ini", "--emit-slurm", dir + "/slurm job"}, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string script = dir + "/slurm job/sweep.sbatch";
  EXPECT_EQ(std::system(("bash -n '" + script + "'").c_str()), 0) << read_text(script);
  // The exec line's words, as bash splits them.
  const std::string words = tmp / "words.txt";
  const std::string exec_line = lines_of(read_text(script)).back();
  write_text(tmp / "show.sh", "printf '%s\\n' " + exec_line.substr(exec_line.find(' ') + 1) + "\n");
  ASSERT_EQ(std::system(("SLURM_ARRAY_TASK_ID=1 bash '" + tmp / "show.sh" + "' > '" + words + "'").c_str()), 0);
  const auto w = lines_of(read_text(words));
  ASSERT_EQ(w.size(), 7u) << read_text(words);
  EXPECT_EQ(w[1], "sweep");
  EXPECT_EQ(w[2], dir + "/g.ini");
  EXPECT_EQ(w[3], "--out");
  EXPECT_EQ(w[4], tmp / "o/tasks/1");
  EXPECT_EQ(w[6], "1");
  for (const char* f : {"/slurm job/merge.sbatch", "/slurm job/submit.sh"}) {
    EXPECT_EQ(std::system(("bash -n '" + dir + f + "'").c_str()), 0) << read_text(dir + f);
  }
  for (const std::string bad : {"partition=cpu", "--time=1\n#SBATCH --mem=1"}) {
    const Result b = run_starling({"sweep", dir + "/g.ini", "--emit-slurm", tmp / "bad", "--slurm-option=" + bad}, tmp.path());
    EXPECT_EQ(b.exit_code, 2) << b;
    EXPECT_TRUE(single_error_message(b.err)) << b;
    EXPECT_FALSE(fs::exists(tmp / "bad"));
  }
}


// A grid past 10,000 tasks (issue 18 item 13): --status keeps the task and run columns apart
// (a fixed 5-character task column ran "10000" into the name).
TEST(Sweep, StatusColumnsStayApartFromTask10000On) {
  TempDir tmp;
  write_text(tmp / "g.ini", tiny_grid(tmp / "o", "1-10001"));
  fs::create_directories(tmp / "o");
  write_text(tmp / "o/sweep.sqlite", "");  // an empty store: --status registers the grid and lists it
  const Result r = run_starling({"sweep", tmp / "g.ini", "--status"}, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_GE(lines.size(), 10003u);
  EXPECT_EQ(lines[1].rfind("task  run ", 0), 0u) << lines[1];
  EXPECT_EQ(lines[10001].rfind("9999  intersection-ippo-local-benign-s10000 ", 0), 0u) << lines[10001];
  EXPECT_EQ(lines[10002].rfind("10000 intersection-ippo-local-benign-s10001 ", 0), 0u) << lines[10002];
  // --tasks lists those tasks only.
  const Result some = run_starling({"sweep", tmp / "g.ini", "--status", "--tasks", "3,10000"}, tmp.path());
  ASSERT_EQ(some.exit_code, 0) << some.err;
  const auto few = lines_of(some.out);
  ASSERT_EQ(few.size(), 5u) << some.out;
  EXPECT_NE(few[0].find("10001 runs, 2 of them listed (--tasks)"), std::string::npos) << few[0];
  EXPECT_EQ(few[2].rfind("3 ", 0), 0u) << few[2];
  EXPECT_EQ(few[3].rfind("10000 ", 0), 0u) << few[3];
}

// Past stock Slurm's MaxArraySize (1001 tasks) the script is written with a warning naming the
// limit and the fix (issue 18 item 7); at 1001 tasks it is not.
TEST(Sweep, SlurmArrayPastStockMaxArraySizeWarnsWithTheFix) {
  TempDir tmp;
  write_text(tmp / "big.ini", tiny_grid(tmp / "o", "1-1002"));
  const Result big = run_starling({"sweep", tmp / "big.ini", "--emit-slurm", tmp / "s1"}, tmp.path());
  ASSERT_EQ(big.exit_code, 0) << big;
  EXPECT_NE(big.err.find("warning: 1002 array tasks, but stock Slurm caps job arrays at 1001 (MaxArraySize)"), std::string::npos)
      << big;
  EXPECT_NE(big.err.find("split the grid into grid files of at most 1001 runs each"), std::string::npos) << big;
  EXPECT_NE(read_text(tmp / "s1/sweep.sbatch").find("#SBATCH --array=0-1001%32\n"), std::string::npos);
  write_text(tmp / "fits.ini", tiny_grid(tmp / "o", "1-1001"));
  const Result fits = run_starling({"sweep", tmp / "fits.ini", "--emit-slurm", tmp / "s2"}, tmp.path());
  ASSERT_EQ(fits.exit_code, 0) << fits;
  EXPECT_EQ(fits.err.find("warning"), std::string::npos) << fits;
}

// Options that do not apply to what the sweep is asked to do are refused, never ignored: an
// empty --emit-slurm (which ran the whole grid locally), --tasks or --deadline with --emit-slurm
// (which emitted every task), --deadline with --status, Slurm options without --emit-slurm; a task
// list with a sign, a blank or a trailing comma. --emit-slurm never replaces a file it did not
// write, and a folder it cannot make is bad input with the reason (not a raw filesystem error).
TEST(Sweep, OptionsThatDoNotApplyAreRefusedNotIgnored) {
  TempDir tmp;
  write_text(tmp / "g.ini", tiny_grid(tmp / "o", "1-3"));
  write_text(tmp / "file", "x");
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--emit-slurm", ""}, {"--emit-slurm", tmp / "s", "--tasks", "0-1"},
        {"--emit-slurm", tmp / "s", "--deadline", "10", "--throughput", "5"}, {"--status", "--deadline", "10", "--throughput", "5"},
        {"--slurm-option=--time=1:00:00"}, {"--slurm-parallel", "4"}, {"--status", "--slurm-option=--time=1"},
        {"--emit-slurm", tmp / "s", "--slurm-option=--"}, {"--tasks", "1,"}, {"--tasks", " 1"}, {"--tasks", "+1"},
        {"--emit-slurm", tmp / "file"}, {"--emit-slurm", tmp / "file/sub"}}) {
    std::vector<std::string> args{"sweep", tmp / "g.ini"};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result r = run_starling(args, tmp.path());
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_TRUE(single_error_message(r.err)) << r;
    EXPECT_FALSE(fs::exists(tmp / "o")) << "a refused sweep started: " << r;
    EXPECT_FALSE(fs::exists(tmp / "s")) << r;
  }
  // A folder holding a submit.sh of the user's own: refused, the file kept; an earlier emit's
  // scripts are replaced.
  fs::create_directories(tmp / "mine");
  write_text(tmp / "mine/submit.sh", "#!/bin/bash\necho my own\n");
  const Result foreign = run_starling({"sweep", tmp / "g.ini", "--emit-slurm", tmp / "mine"}, tmp.path());
  EXPECT_EQ(foreign.exit_code, 2) << foreign;
  EXPECT_TRUE(single_error_message(foreign.err)) << foreign;
  EXPECT_NE(foreign.err.find("submit.sh was not written by `starling sweep --emit-slurm`"), std::string::npos) << foreign;
  EXPECT_EQ(read_text(tmp / "mine/submit.sh"), "#!/bin/bash\necho my own\n");
  EXPECT_FALSE(fs::exists(tmp / "mine/sweep.sbatch"));
  ASSERT_EQ(run_starling({"sweep", tmp / "g.ini", "--emit-slurm", tmp / "ours"}, tmp.path()).exit_code, 0);
  const Result again = run_starling({"sweep", tmp / "g.ini", "--emit-slurm", tmp / "ours", "--slurm-parallel", "2"}, tmp.path());
  EXPECT_EQ(again.exit_code, 0) << again;
  EXPECT_NE(read_text(tmp / "ours/sweep.sbatch").find("#SBATCH --array=0-2%2\n"), std::string::npos);
}

}  // namespace
}  // namespace starling::cli_test
#endif
