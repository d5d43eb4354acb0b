// Results that travel (issue 19): the smoke grid run in two parts (`sweep --tasks`, each part its
// own --out and store), merged with `starling merge`, reports exactly as the grid run in one
// part; merging again changes nothing; `starling export` keeps the report's tables; a store of
// another grid or a second completed run under one name is refused with the output unchanged;
// `sweep --deadline` starts no run that cannot finish in time.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#ifdef STARLING_CLI_TRAIN
namespace starling::cli_test {
namespace {

// Every CSV table of a report, concatenated in name order (the Markdown and HTML name the store).
std::string report_tables(const TempDir& tmp, const std::string& db, const std::string& name) {
  const Result r = run_starling({"report", "--db", db, "--out", tmp / name, "--no-plots"}, source_dir());
  EXPECT_EQ(r.exit_code, 0) << r;
  std::string all;
  for (const std::string& f : listing(tmp / name)) {
    if (f.size() > 4 && f.substr(f.size() - 4) == ".csv") all += "== " + f + "\n" + read_text(fs::path(tmp / name) / f);
  }
  return all;
}

// Every row of every table but the timing columns' tables, for "nothing changed".
std::uint64_t store_hash(const std::string& db_path) {
  Db db(db_path);
  return fnv1a(db.rows("SELECT * FROM runs ORDER BY run_id")) ^ fnv1a(db.rows("SELECT * FROM iterations ORDER BY run_id, iteration")) ^
         fnv1a(db.rows("SELECT * FROM agent_episodes ORDER BY run_id, env_episode, agent_id")) ^
         fnv1a(db.rows("SELECT * FROM run_origins ORDER BY run_id")) ^ fnv1a(db.rows("SELECT * FROM sweep_runs ORDER BY task"));
}

TEST(Parts, TwoPartsMergedReportAsOnePartAndExportKeepsTheTables) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  // One part, one run at a time (run ids in task order).
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "one"}, source_dir()).exit_code, 0);
  // Two parts, each its own store.
  const Result p1 = run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "p1", "--tasks", "0-3"}, source_dir());
  ASSERT_EQ(p1.exit_code, 0) << p1;
  EXPECT_NE(p1.err.find("4 of 8 runs (--tasks 0-3)"), std::string::npos) << p1;
  // Its closing hint names the part's own folder, so following it lists this part, not "not started".
  EXPECT_NE(p1.err.find(" --out '" + (tmp / "p1") + "' --status` lists them"), std::string::npos) << p1;
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "p2", "--tasks", "4-7"}, source_dir()).exit_code, 0);
  {
    Db a(tmp / "p1/sweep.sqlite"), b(tmp / "p2/sweep.sqlite");
    EXPECT_EQ(a.one("SELECT COUNT(*) FROM runs"), "8");  // 4 tasks, trained and evaluated
    EXPECT_EQ(b.one("SELECT COUNT(*) FROM runs"), "8");
  }
  const std::string all = tmp / "all.sqlite";
  const Result m = run_starling({"merge", all, tmp / "p1/sweep.sqlite", tmp / "p2/sweep.sqlite"}, source_dir());
  ASSERT_EQ(m.exit_code, 0) << m;
  EXPECT_NE(m.out.find("16 runs added, 0 updated (further along than the copy there), 0 already there"), std::string::npos) << m;
  {
    Db db(all);
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE status = 'completed'"), "16");
    EXPECT_EQ(db.one("SELECT name FROM sweeps"), "smoke");
    // Provenance: each run's store of origin and its id there; the commit stays in runs.
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM run_origins WHERE origin_store = 'sweep.sqlite'"), "16");
    EXPECT_EQ(db.one("SELECT COUNT(DISTINCT origin_run_id) FROM run_origins"), "8");
    EXPECT_EQ(db.one("SELECT SUM(attempts) FROM sweep_runs"), "16");
  }
  EXPECT_EQ(report_tables(tmp, all, "rep_all"), report_tables(tmp, tmp / "one/sweep.sqlite", "rep_one"));
  // Idempotent.
  const std::uint64_t before = store_hash(all);
  const Result again = run_starling({"merge", all, tmp / "p2/sweep.sqlite", tmp / "p1/sweep.sqlite"}, source_dir());
  ASSERT_EQ(again.exit_code, 0) << again;
  EXPECT_NE(again.out.find("0 runs added, 0 updated (further along than the copy there), 16 already there"), std::string::npos) << again;
  EXPECT_EQ(store_hash(all), before);
  // A compact export: fewer agent-episodes, the same tables, one file.
  const std::string compact = tmp / "compact.sqlite";
  const Result e = run_starling({"export", "--db", all, "--out", compact}, source_dir());
  ASSERT_EQ(e.exit_code, 0) << e;
  EXPECT_FALSE(fs::exists(compact + "-wal"));
  {
    Db full(all), small(compact);
    EXPECT_LT(std::stoi(small.one("SELECT COUNT(*) FROM agent_episodes")), std::stoi(full.one("SELECT COUNT(*) FROM agent_episodes")));
    EXPECT_EQ(small.one("SELECT COUNT(*) FROM iterations"), full.one("SELECT COUNT(*) FROM iterations"));
    EXPECT_EQ(small.one("SELECT COUNT(*) FROM compacted_runs"), "8");  // the train runs
  }
  EXPECT_EQ(report_tables(tmp, compact, "rep_compact"), report_tables(tmp, all, "rep_all2"));
  // One code version per study: a store whose runs come from two commits is refused unless asked.
  fs::copy_file(compact, tmp / "mixed.sqlite");
  ASSERT_EQ(std::system(("sqlite3 '" + tmp / "mixed.sqlite" + "' \"UPDATE runs SET git_commit = 'feedbeef' WHERE run_id = 1\"").c_str()), 0);
  const Result mixed = run_starling({"report", "--db", tmp / "mixed.sqlite", "--out", tmp / "rep_mixed", "--no-plots"}, source_dir());
  EXPECT_EQ(mixed.exit_code, 2) << mixed;
  EXPECT_TRUE(single_error_message(mixed.err)) << mixed;
  EXPECT_NE(mixed.err.find("mixes runs of 2 commits"), std::string::npos) << mixed;
  EXPECT_NE(mixed.err.find("feedbeef (1 runs)"), std::string::npos) << mixed;
  EXPECT_FALSE(fs::exists(tmp / "rep_mixed"));
  const Result allowed = run_starling({"report", "--db", tmp / "mixed.sqlite", "--out", tmp / "rep_mixed", "--no-plots",
                                       "--allow-mixed-commits"},
                                      source_dir());
  EXPECT_EQ(allowed.exit_code, 0) << allowed;
  EXPECT_NE(read_text(fs::path(tmp / "rep_mixed") / "report.md").find("Warning: runs of several commits"), std::string::npos);
  EXPECT_NE(read_text(fs::path(tmp / "rep_one") / "report.md").find("Code: the runs' commit: "), std::string::npos);
  // Export never overwrites.
  const Result e2 = run_starling({"export", "--db", all, "--out", compact}, source_dir());
  EXPECT_EQ(e2.exit_code, 2) << e2;
  EXPECT_TRUE(single_error_message(e2.err)) << e2;
}

TEST(Parts, MergeRefusesAnotherGridAndASecondRunUnderOneNameLeavingTheOutputUnchanged) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "a", "--tasks", "0"}, source_dir()).exit_code, 0);
  // The same task run again elsewhere: a different completed run of the same name.
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "b", "--tasks", "0"}, source_dir()).exit_code, 0);
  // Another grid (another seed axis): another hash.
  write_text(tmp / "other.ini", read_text(grid));
  replace_in(tmp / "other.ini", "seed = 1-2", "seed = 1-3");
  // Its scenario relative to the copy's folder would be another path: the repository's, absolute.
  replace_in(tmp / "other.ini", "scenario = ../sumo_scenarios/intersection", "scenario = " + scenario("intersection"));
  ASSERT_EQ(run_starling({"sweep", tmp / "other.ini", "--jobs", "1", "--out", tmp / "c", "--tasks", "0"}, source_dir()).exit_code, 0);
  const std::string out = tmp / "out.sqlite";
  ASSERT_EQ(run_starling({"merge", out, tmp / "a/sweep.sqlite"}, source_dir()).exit_code, 0);
  const std::uint64_t before = store_hash(out);
  const Result twice = run_starling({"merge", out, tmp / "b/sweep.sqlite"}, source_dir());
  EXPECT_EQ(twice.exit_code, 2) << twice;
  EXPECT_TRUE(single_error_message(twice.err)) << twice;
  EXPECT_NE(twice.err.find("already holds a different completed one of that name"), std::string::npos) << twice;
  const Result grid_c = run_starling({"merge", out, tmp / "c/sweep.sqlite"}, source_dir());
  EXPECT_EQ(grid_c.exit_code, 2) << grid_c;
  EXPECT_NE(grid_c.err.find("merge only the parts of one sweep of one grid"), std::string::npos) << grid_c;
  EXPECT_EQ(store_hash(out), before);
  for (const std::string& f : listing(tmp.path())) EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
  // Bad input: no inputs, an option, a file that is not a store.
  write_text(tmp / "notes.txt", "not a database");
  for (const std::vector<std::string>& args : {std::vector<std::string>{"merge", out}, {"merge", out, "--force"},
                                               {"merge", out, tmp / "notes.txt"}, {"merge", out, tmp / "missing.sqlite"}}) {
    const Result r = run_starling(args, source_dir());
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_TRUE(single_error_message(r.err)) << r;
  }
  EXPECT_EQ(store_hash(out), before);
}

// A part merged while its train run was still running, merged again after the run ended: the
// merged store takes the run's final state under the same run id (not the stale copy), and a
// third merge changes nothing.
TEST(Parts, MergingAgainAfterARunEndedTakesItsFinalState) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "a", "--tasks", "0"}, source_dir()).exit_code, 0);
  const std::string final_store = tmp / "a/sweep.sqlite";
  // The part as it was mid-run: the train run running after its first iteration, no eval yet.
  const std::string early = tmp / "early.sqlite";
  ASSERT_EQ(std::system(("sqlite3 '" + final_store + "' \"VACUUM INTO '" + early + "'\"").c_str()), 0);
  ASSERT_EQ(std::system(("sqlite3 '" + early + "' \"UPDATE runs SET status = 'running', ended_at = NULL WHERE command = 'train';"
                         " DELETE FROM iterations WHERE iteration > 1; DELETE FROM agent_episodes WHERE iteration > 1;"
                         " DELETE FROM agent_episodes WHERE run_id IN (SELECT run_id FROM runs WHERE command = 'eval');"
                         " DELETE FROM attack_steps WHERE run_id IN (SELECT run_id FROM runs WHERE command = 'eval');"
                         " DELETE FROM runs WHERE command = 'eval'\"")
                            .c_str()),
            0);
  const std::string out = tmp / "out.sqlite";
  const Result first = run_starling({"merge", out, early}, source_dir());
  ASSERT_EQ(first.exit_code, 0) << first;
  EXPECT_NE(first.out.find("1 runs added, 0 updated"), std::string::npos) << first;
  const std::string train_id = Db(out).one("SELECT run_id FROM runs WHERE command = 'train'");
  const Result second = run_starling({"merge", out, final_store}, source_dir());
  ASSERT_EQ(second.exit_code, 0) << second;
  EXPECT_NE(second.out.find("1 runs added, 1 updated (further along than the copy there), 0 already there"), std::string::npos)
      << second;
  {
    Db merged(out), part(final_store);
    EXPECT_EQ(merged.one("SELECT run_id FROM runs WHERE command = 'train'"), train_id);
    EXPECT_EQ(merged.one("SELECT status FROM runs WHERE command = 'train'"), "completed");
    for (const char* q : {"SELECT COUNT(*) FROM iterations", "SELECT COUNT(*) FROM agent_episodes",
                          "SELECT COUNT(*) FROM runs WHERE status = 'completed'", "SELECT SUM(success_rate) FROM iterations"}) {
      EXPECT_EQ(merged.one(q), part.one(q)) << q;
    }
    EXPECT_EQ(merged.one("SELECT COUNT(*) FROM run_origins"), "2");
  }
  const std::uint64_t before = store_hash(out);
  const Result third = run_starling({"merge", out, final_store, early}, source_dir());
  ASSERT_EQ(third.exit_code, 0) << third;
  EXPECT_NE(third.out.find("0 runs added, 0 updated (further along than the copy there), 3 already there"), std::string::npos)
      << third;
  EXPECT_EQ(store_hash(out), before);
}

TEST(Parts, DeadlineStartsNoRunThatCannotFinishInTime) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  // 64 env steps at an assumed 10 per second need 7 s; 0.001 minutes leave none of them room.
  const Result r = run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "d", "--tasks", "0-1", "--deadline", "0.001",
                                 "--throughput", "10"},
                                source_dir());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("0 done, 2 left for a later part (they would not finish before the --deadline)"), std::string::npos) << r;
  {
    Db db(tmp / "d/sweep.sqlite");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs"), "0");
  }
  // With room, the part runs them.
  const Result ok = run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "d", "--tasks", "0-1", "--deadline", "10",
                                  "--throughput", "10"},
                                 source_dir());
  EXPECT_EQ(ok.exit_code, 0) << ok;
  EXPECT_NE(ok.err.find("2 done"), std::string::npos) << ok;
  // Two trained runs whose evals are still to do (as when a training ends after the deadline): the
  // evals start even when no train run could, so the part still ends with evaluated runs.
  const std::string store = tmp / "d/sweep.sqlite";
  ASSERT_EQ(std::system(("sqlite3 '" + store + "' \"DELETE FROM agent_episodes WHERE run_id IN (SELECT run_id FROM runs WHERE command = 'eval');"
                         " DELETE FROM attack_steps WHERE run_id IN (SELECT run_id FROM runs WHERE command = 'eval');"
                         " DELETE FROM runs WHERE command = 'eval'\"")
                            .c_str()),
            0);
  const Result evals = run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "d", "--tasks", "0-1", "--deadline", "0.001",
                                     "--throughput", "10"},
                                    source_dir());
  EXPECT_EQ(evals.exit_code, 0) << evals;
  EXPECT_NE(evals.err.find("2 done"), std::string::npos) << evals;
  EXPECT_EQ(evals.err.find("left for a later part"), std::string::npos) << evals;
  EXPECT_EQ(Db(store).one("SELECT COUNT(*) FROM runs WHERE command = 'eval' AND status = 'completed'"), "2");
  // A deadline with nothing to measure and no --throughput: refused before anything is made.
  const Result none = run_starling({"sweep", grid, "--out", tmp / "e", "--deadline", "10"}, source_dir());
  EXPECT_EQ(none.exit_code, 2) << none;
  EXPECT_TRUE(single_error_message(none.err)) << none;
  EXPECT_FALSE(fs::exists(tmp / "e"));
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--tasks", "3-1"}, {"--tasks", "0,0"}, {"--tasks", "8"},
                                              {"--tasks", "x"}, {"--deadline", "0"}, {"--deadline", "10", "--throughput", "-1"},
                                              {"--throughput", "5"}, {"--task", "1", "--tasks", "2"}}) {
    std::vector<std::string> args{"sweep", grid, "--out", tmp / "f"};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result b = run_starling(args, source_dir());
    EXPECT_EQ(b.exit_code, 2) << b;
    EXPECT_TRUE(single_error_message(b.err)) << b;
  }
  EXPECT_FALSE(fs::exists(tmp / "f"));
}

// Two sweeps of one grid on one store (different --out): the second is refused while the first
// runs (the lock lives beside the store), so no run is trained twice.
TEST(Parts, OneSweepProcessPerStore) {
  TempDir tmp;
  write_text(tmp / "g.ini", read_text(source_dir() / "configs" / "smoke.ini"));
  replace_in(tmp / "g.ini", "out = ../results/sweeps/smoke", "out = " + tmp / "a" + "\ndb = " + tmp / "shared.sqlite");
  replace_in(tmp / "g.ini", "scenario = ../sumo_scenarios/intersection", "scenario = " + scenario("intersection"));
  const Child first = start_starling({"sweep", tmp / "g.ini", "--jobs", "1"}, source_dir(), tmp / "first.out", tmp / "first.err");
  for (int i = 0; i < 200 && !fs::exists(tmp / "shared.sqlite.sweep.lock"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const Result second = run_starling({"sweep", tmp / "g.ini", "--out", tmp / "b", "--jobs", "1"}, source_dir());
  EXPECT_EQ(second.exit_code, 2) << second;
  EXPECT_NE(second.err.find("another `starling sweep` writes to the store"), std::string::npos) << second;
  EXPECT_FALSE(fs::exists(tmp / "b")) << "the refused sweep left its out folder";
  const Result done = wait_starling(first);
  EXPECT_EQ(done.exit_code, 0) << done;
  Db db(tmp / "shared.sqlite");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE command = 'train'"), "8");
}

// A SIGKILLed eval leaves its row 'running' with no process: --status says eval-killed (not
// eval-running), and the next sweep ends that row 'failed' (killed) when it evaluates again.
TEST(Parts, AKilledEvalIsNamedSoAndItsRowEndedWhenTheSweepEvaluatesAgain) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "o", "--tasks", "0"}, source_dir()).exit_code, 0);
  const std::string db = tmp / "o/sweep.sqlite";
  // What SIGKILL of the eval leaves: its row running, no end, nobody holding its lock.
  ASSERT_EQ(std::system(("sqlite3 '" + db + "' \"UPDATE runs SET status = 'running', ended_at = NULL WHERE command = 'eval'\"").c_str()), 0);
  const Result st = run_starling({"sweep", grid, "--out", tmp / "o", "--status"}, source_dir());
  EXPECT_NE(st.out.find("eval-killed"), std::string::npos) << st;
  EXPECT_EQ(st.out.find("eval-running"), std::string::npos) << st;
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "o", "--tasks", "0"}, source_dir()).exit_code, 0);
  Db d(db);
  EXPECT_EQ(d.one("SELECT COUNT(*) FROM runs WHERE status = 'running'"), "0");
  EXPECT_EQ(d.one("SELECT group_concat(status, ',') FROM (SELECT status FROM runs WHERE command = 'eval' ORDER BY run_id)"),
            "failed,completed");
  EXPECT_NE(d.one("SELECT message FROM runs WHERE command = 'eval' AND status = 'failed'").find("killed"), std::string::npos);
}

// A sweep the store refuses (another sweep's database) leaves no out folder behind; an out it
// cannot create is bad input with the reason (exit 2), not a raw filesystem error.
TEST(Parts, ARefusedSweepLeavesNothingAndAnUncreatableOutSaysWhy) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "a", "--tasks", "0"}, source_dir()).exit_code, 0);
  write_text(tmp / "other.ini", "[sweep]\nname = other\nout = " + tmp / "new/out" + "\ndb = " + tmp / "a/sweep.sqlite" +
                                    "\n[axes]\nscenario = " + scenario("intersection") +
                                    "\nalgo = ippo\nattack = benign\nseed = 1\n[train]\nenv-steps = 64\n");
  const Result r = run_starling({"sweep", tmp / "other.ini"}, source_dir());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_FALSE(fs::exists(tmp / "new")) << "a refused sweep left its out folder";
  write_text(tmp / "file", "x");
  const Result f = run_starling({"sweep", grid, "--out", tmp / "file/sub"}, source_dir());
  EXPECT_EQ(f.exit_code, 2) << f;
  EXPECT_TRUE(single_error_message(f.err)) << f;
  EXPECT_NE(f.err.find("cannot create the sweep's folder"), std::string::npos) << f;
}


// A sweep and another process (a `--task` of the same run, another sweep) race for one run: the
// sweep decided to train it, then the other took its checkpoint lock first. The sweep's train is
// refused; the sweep reports the run busy in another process (exit 1), never a failure: no
// failure counted, no FAILED line, so the run is not given up (issue 18 item 3). Here the other
// process is this test, taking the lock as soon as the sweep has started its train.
TEST(Parts, ASweepThatLosesItsRunToAnotherProcessReportsItBusyNotFailed) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  const Child sweep = start_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "o", "--tasks", "0"}, source_dir(),
                                     tmp / "out", tmp / "err");
  const fs::path dir = tmp / "o/runs/intersection-ippo-local-benign-s1";
  int fd = -1;
  for (int i = 0; i < 6000 && fd < 0; ++i) {
    if (read_text(tmp / "err").find("start  intersection-ippo-local-benign-s1 (task 0, train)") != std::string::npos) {
      fs::create_directories(dir);
      fd = ::open((dir / "latest-ippo-local.ckpt.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      ASSERT_GE(fd, 0);
      ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0) << "the sweep's train took the lock before the test could";
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  ASSERT_GE(fd, 0) << read_text(tmp / "err");
  const Result r = wait_starling(sweep);
  ::close(fd);
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.err.find("busy   intersection-ippo-local-benign-s1 (another process trains it now)"), std::string::npos) << r;
  EXPECT_NE(r.err.find("0 done, 1 running in another process"), std::string::npos) << r;
  EXPECT_EQ(r.err.find("FAILED"), std::string::npos) << r;
  EXPECT_EQ(r.err.find("gave up"), std::string::npos) << r;
  EXPECT_NE(read_text(tmp / "o/logs/intersection-ippo-local-benign-s1.log").find("is in use by another starling train process"),
            std::string::npos);
  Db db(tmp / "o/sweep.sqlite");
  EXPECT_EQ(db.one("SELECT failures FROM sweep_runs WHERE task = 0"), "0");
  EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs"), "0");
}

// What SIGKILL of a writer leaves: a WAL store whose -wal holds committed transactions not yet
// folded into the file. Merging into it (issue 18 round 2) renamed the merged copy over the file
// and left the old -wal beside it, which SQLite then applied to the new file: "database disk
// image is malformed". The output is now folded and held first: whole, with the killed writer's
// transaction in it. And a store another process has open is refused, unchanged.
TEST(Parts, MergingIntoAStoreAKilledWriterLeftKeepsItWholeAndAnOpenOneIsRefused) {
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "a", "--tasks", "0-1"}, source_dir()).exit_code, 0);
  const std::string part = tmp / "a/sweep.sqlite", out = tmp / "out.sqlite";
  ASSERT_EQ(run_starling({"merge", out, part}, source_dir()).exit_code, 0);
  ASSERT_EQ(std::system(("sqlite3 '" + out + "' 'PRAGMA journal_mode=WAL' > /dev/null").c_str()), 0);
  // A writer that commits with automatic checkpoints off and dies without closing.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    sqlite3* h = nullptr;
    if (sqlite3_open(out.c_str(), &h) != SQLITE_OK) ::_exit(3);
    const int rc = sqlite3_exec(h, "PRAGMA wal_autocheckpoint=0; UPDATE runs SET message = 'written before the kill';"
                                   " UPDATE iterations SET success_rate = 0.25",
                                nullptr, nullptr, nullptr);
    ::_exit(rc == SQLITE_OK ? 0 : 4);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_TRUE(fs::exists(out + "-wal") && fs::file_size(out + "-wal") > 0);
  // Another grid task's store merged in.
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "b", "--tasks", "2"}, source_dir()).exit_code, 0);
  const Result m = run_starling({"merge", out, tmp / "b/sweep.sqlite"}, source_dir());
  ASSERT_EQ(m.exit_code, 0) << m;
  EXPECT_NE(m.out.find("2 runs added"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(out + "-wal"));
  {
    Db db(out);
    EXPECT_EQ(db.one("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs"), "6");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM runs WHERE message = 'written before the kill'"), "4");
    EXPECT_EQ(db.one("SELECT COUNT(*) FROM iterations WHERE success_rate <> 0.25"),
              Db(tmp / "b/sweep.sqlite").one("SELECT COUNT(*) FROM iterations"));
  }
  // A process holding the output open in WAL mode (a sweep writing to it): refused, unchanged.
  ASSERT_EQ(std::system(("sqlite3 '" + out + "' 'PRAGMA journal_mode=WAL' > /dev/null").c_str()), 0);
  const std::uint64_t before = store_hash(out);
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(out.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "SELECT COUNT(*) FROM runs", nullptr, nullptr, nullptr), SQLITE_OK);
  const Result busy = run_starling({"merge", out, tmp / "b/sweep.sqlite"}, source_dir());
  sqlite3_close(holder);
  EXPECT_EQ(busy.exit_code, 2) << busy;
  EXPECT_TRUE(single_error_message(busy.err)) << busy;
  EXPECT_NE(busy.err.find("is open in another process"), std::string::npos) << busy;
  EXPECT_EQ(store_hash(out), before);
  // An orphan -wal beside an output that does not exist would be applied to the new file: refused.
  write_text(tmp / "new.sqlite-wal", "left over");
  for (const std::vector<std::string>& args : {std::vector<std::string>{"merge", tmp / "new.sqlite", part},
                                               {"export", "--db", part, "--out", tmp / "new.sqlite"}}) {
    const Result orphan = run_starling(args, source_dir());
    EXPECT_EQ(orphan.exit_code, 2) << orphan;
    EXPECT_NE(orphan.err.find("new.sqlite-wal' exists but"), std::string::npos) << orphan;
    EXPECT_FALSE(fs::exists(tmp / "new.sqlite"));
  }
}

// A store big enough that merging and exporting it take a while: one eval run's trajectories
// copied into ~400k rows.
std::string big_store(const TempDir& tmp) {
  const std::string db = tmp / "big.sqlite";
  const Result sim = run_starling({"simulate", "--scenario", scenario("intersection"), "--driver", "lane-keeper", "--episodes", "1",
                                   "--horizon", "20", "--hard-stop", "30", "--db", db, "--record-trajectories", "--quiet"},
                                  source_dir());
  EXPECT_EQ(sim.exit_code, 0) << sim;
  const std::string cols = "run_id, env_episode, step, agent_id, x_m, y_m, heading_rad, speed_mps, steering, acceleration,"
                           " is_target, attacked, neighbour_count";
  const std::string sql = "WITH RECURSIVE k(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM k WHERE i < 450) INSERT INTO trajectories (" +
                          cols + ") SELECT run_id, env_episode + k.i, step, agent_id, x_m, y_m, heading_rad, speed_mps, steering,"
                          " acceleration, is_target, attacked, neighbour_count FROM trajectories, k";
  EXPECT_EQ(std::system(("sqlite3 '" + db + "' 'PRAGMA journal_mode=DELETE' '" + sql + "' > /dev/null").c_str()), 0);
  return db;
}

// Waits until a file whose name starts with `prefix` appears in dir (the merge's temporary copy).
// True once a file named prefix... is in dir while the child still runs; false when the child
// ended first (it is left to be reaped) or after about 24 s.
bool wait_for_prefix(const fs::path& dir, const std::string& prefix, pid_t child) {
  for (int i = 0; i < 12000; ++i) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
    }
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == child) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// Starts `starling args...` until one run is caught with its temporary file in dir (on a loaded
// machine a run can finish between two looks): the child to signal, or pid -1 after 10 tries.
// A run that finished is reaped and its output removed (remove, if not empty); a merge of a store
// already merged changes nothing.
Child start_caught(const std::vector<std::string>& args, const TempDir& tmp, const fs::path& dir,
                   const std::string& prefix, const fs::path& remove) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    const Child c = start_starling(args, source_dir(), tmp / "out", tmp / "err");
    if (wait_for_prefix(dir, prefix, c.pid)) return c;
    wait_starling(c);
    std::error_code ec;
    if (!remove.empty()) fs::remove(remove, ec);
  }
  ADD_FAILURE() << "no run of starling " << args.front() << " was caught with its temporary file " << prefix
                << "* in " << dir << " (10 tries)";
  return Child{};
}

// SIGTERM, SIGINT or SIGHUP during a merge or an export: exit 128 + signal, a message, no
// temporary file and the output as it was. SIGKILL leaves the temporary copy (nothing can run),
// never a half-written output; the next merge into the same output removes it.
TEST(Parts, ASignalDuringAMergeOrExportLeavesNothingHalfWritten) {
  TempDir tmp;
  const std::string big = big_store(tmp);
  const std::string out = tmp / "out.sqlite";
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "a", "--tasks", "0"}, source_dir()).exit_code, 0);
  fs::create_directories(tmp / "m");
  const std::string existing = tmp / "m/existing.sqlite";
  ASSERT_EQ(run_starling({"merge", existing, big}, source_dir()).exit_code, 0);
  const std::uint64_t before = store_hash(existing);
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    for (const bool merge : {true, false}) {
      std::error_code ec;
      fs::remove(tmp / "m/new.sqlite", ec);
      const std::vector<std::string> args = merge ? std::vector<std::string>{"merge", existing, big}
                                                  : std::vector<std::string>{"export", "--db", big, "--out", tmp / "m/new.sqlite"};
      const Child c = start_caught(args, tmp, tmp / "m", merge ? "existing.sqlite.tmp-" : "new.sqlite.tmp-",
                                   merge ? fs::path() : fs::path(tmp / "m/new.sqlite"));
      ASSERT_GT(c.pid, 0);
      ::kill(c.pid, sig);
      const Result r = wait_starling(c);
      EXPECT_EQ(r.exit_code, 128 + sig) << r;
      EXPECT_NE(r.err.find("interrupted by SIG"), std::string::npos) << r;
      EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r;
      EXPECT_EQ(listing(tmp / "m"), std::set<std::string>{"existing.sqlite"}) << r;
      EXPECT_EQ(store_hash(existing), before);
    }
  }
  const Child killed = start_caught({"merge", existing, big}, tmp, tmp / "m", "existing.sqlite.tmp-", fs::path());
  ASSERT_GT(killed.pid, 0);
  ::kill(killed.pid, SIGKILL);
  wait_starling(killed);
  EXPECT_GT(listing(tmp / "m").size(), 1u);
  EXPECT_EQ(store_hash(existing), before);
  const Result next = run_starling({"merge", existing, tmp / "a/sweep.sqlite"}, source_dir());
  EXPECT_EQ(next.exit_code, 2) << next;  // runs no sweep made and a sweep's: refused, but the leftover is gone
  EXPECT_EQ(listing(tmp / "m"), std::set<std::string>{"existing.sqlite"});
}

// An output in a folder that cannot be written (a read-only mount) is bad input naming the folder,
// not the merge's temporary file or a raw "unable to open database"; an existing output there too.
// A WAL store on the read-only mount merges as an input ("not a Starling run store" before).
TEST(Parts, AReadOnlyOutputFolderIsBadInputNamingIt) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a read-only tmpfs";
  TempDir tmp;
  const std::string grid = (source_dir() / "configs" / "smoke.ini").string();
  ASSERT_EQ(run_starling({"sweep", grid, "--jobs", "1", "--out", tmp / "a", "--tasks", "0"}, source_dir()).exit_code, 0);
  const std::string part = tmp / "a/sweep.sqlite";
  const fs::path mnt = tmp.path() / "ro";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=20m tmpfs '" + mnt.string() + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "mount -t tmpfs is not allowed here";
  }
  fs::copy_file(part, mnt / "old.sqlite");
  ASSERT_EQ(std::system(("mount -o remount,ro '" + mnt.string() + "'").c_str()), 0);
  std::vector<Result> results;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"export", "--db", part, "--out", (mnt / "x.sqlite").string()},
        {"merge", (mnt / "new.sqlite").string(), part}, {"merge", (mnt / "old.sqlite").string(), part}}) {
    results.push_back(run_starling(args, source_dir()));
  }
  const std::set<std::string> after = listing(mnt);
  // A WAL store there is an input like any other (ATTACHed immutable: SQLite cannot make its -shm).
  const Result from = run_starling({"merge", tmp / "from_ro.sqlite", (mnt / "old.sqlite").string()}, source_dir());
  std::system(("umount '" + mnt.string() + "'").c_str());
  EXPECT_EQ(from.exit_code, 0) << from;
  for (const Result& r : results) {
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_TRUE(single_error_message(r.err)) << r;
    EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r;
    EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r;
  }
  EXPECT_EQ(after, std::set<std::string>{"old.sqlite"});
}

}  // namespace
}  // namespace starling::cli_test
#endif
