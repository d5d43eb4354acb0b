// The researcher's daily loop (issue 21) through the real binary: each run's checkpoints in a
// folder of its own, never another run's replaced, the last K kept; eval on the seed of the
// checkpoint's run; one default store for every command; simulate's and eval's per-episode lines
// and closing lines; the iterations CSV of `train --log-csv` against the store; `runs --follow`;
// a grid's paths relative to the grid file. Tiny runs: 6 agents, 64 env steps per iteration.
#include "cli/cli_support.hpp"

#include <signal.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <regex>
#include <thread>

namespace starling::cli_test {
namespace {

// Every entry of a folder (names only).
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// Runs SQL on a store (the tests' Db is read-only).
void write_sql(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(h, sql.c_str(), nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(h);
  ASSERT_EQ(rc, SQLITE_OK) << msg;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

#ifdef STARLING_CLI_TRAIN
// `starling train` of env_steps / 64 iterations (seed 5, a checkpoint every iteration); extra's
// flags replace these when they are among them, else are added.
std::vector<std::string> tiny_train(const std::vector<std::string>& extra, int env_steps = 256) {
  std::vector<std::string> a{"train", "--scenario", scenario("intersection"), "--algo", "ippo", "--agents", "6",
                             "--horizon", "200", "--steps-per-iteration", "64", "--minibatch", "64", "--epochs", "1",
                             "--env-steps", std::to_string(env_steps), "--seed", "5", "--checkpoint-every", "1"};
  for (std::size_t i = 0; i < extra.size(); ++i) {
    const auto at = std::find(a.begin(), a.end(), extra[i]);
    if (at != a.end() && at + 1 != a.end() && i + 1 < extra.size()) {
      *(at + 1) = extra[++i];
    } else {
      a.push_back(extra[i]);
    }
  }
  return a;
}

// Two unnamed runs into one --checkpoint-dir get run-1/ and run-2/ (the first one's checkpoint
// left as it was); a named run gets its name; a fresh run whose folder already holds a checkpoint
// (the same name again, or run 1 of another store) is refused with nothing written; --resume
// finds a named run by its name.
TEST_F(Cli, EachRunCheckpointsIntoAFolderOfItsOwnAndNeverReplacesAnothers) {
  const std::string ck = work / "ck";
  Result r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck}, 128), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string first = read_text(ck + "/run-1/latest-ippo.ckpt");
  ASSERT_GT(first.size(), 1000u);
  EXPECT_NE(r.out.find("checkpoint " + ck + "/run-1/latest-ippo.ckpt"), std::string::npos) << r;
  r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--seed", "6"}, 128), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(read_text(ck + "/run-1/latest-ippo.ckpt"), first) << "the second run replaced the first one's checkpoint";
  EXPECT_TRUE(fs::is_regular_file(ck + "/run-2/latest-ippo.ckpt"));
  r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "mine"}, 128), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::is_regular_file(ck + "/mine/latest-ippo.ckpt"));
  EXPECT_EQ(names_in(ck), (std::set<std::string>{"run-1", "run-2", "mine"}));

  // The same name again, and run 1 of another store: refused, nothing written.
  const std::string store_before = read_text(db), mine_before = read_text(ck + "/mine/latest-ippo.ckpt");
  r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "mine"}, 128), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_NE(r.err.find("run 'mine' already has a checkpoint, " + ck + "/mine/latest-ippo.ckpt; continue that run with --resume"),
            std::string::npos) << r;
  r = run_starling(tiny_train({"--db", work / "other.sqlite", "--checkpoint-dir", ck}, 128), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find(ck + "/run-1/latest-ippo.ckpt already exists"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(work / "other.sqlite"));
  EXPECT_EQ(read_text(db), store_before);
  EXPECT_EQ(read_text(ck + "/mine/latest-ippo.ckpt"), mine_before);
  EXPECT_EQ(read_text(ck + "/run-1/latest-ippo.ckpt"), first);

  // A named run resumed by its name, an unnamed one by its id.
  r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "mine", "--resume"}, 192), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("resuming run 3 at iteration 2/3"), std::string::npos) << r;
  r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--seed", "6", "--resume", "--run", "2"}, 192), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.err.find("resuming run 2 at iteration 2/3"), std::string::npos) << r;
  r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--resume", "--run", "2"}, 256), work.path());
  EXPECT_EQ(r.exit_code, 2) << r;  // run 2's checkpoint, but run 1's seed
  EXPECT_NE(r.err.find("--seed: the run has '6', this invocation '5'"), std::string::npos) << r;
  Db d(db);
  EXPECT_EQ(d.one("SELECT group_concat(run_id || ':' || run_name || ':' || status, ' ') FROM runs"),
            "1::completed 2::completed 3:mine:completed");
  EXPECT_EQ(d.one("SELECT count(*) FROM iterations WHERE run_id = 3"), "3");
}

// --keep-checkpoints K keeps the last K checkpoints as iter-<N>-<algo>.ckpt beside latest (the
// newest is latest itself); 0 keeps every one; the default (1) keeps latest only.
TEST_F(Cli, KeepCheckpointsKeepsTheLastK) {
  const std::string ck = work / "ck";
  ASSERT_EQ(run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "k2", "--keep-checkpoints", "2"}),
                         work.path()).exit_code, 0);
  // Checkpoints of iterations 0 (before the first), 1, 2, 3, 4: the last two kept.
  EXPECT_EQ(names_in(ck + "/k2"), (std::set<std::string>{"latest-ippo.ckpt", "latest-ippo.ckpt.lock", "iter-000003-ippo.ckpt",
                                                         "iter-000004-ippo.ckpt"}));
  EXPECT_EQ(read_text(ck + "/k2/iter-000004-ippo.ckpt"), read_text(ck + "/k2/latest-ippo.ckpt"));
  EXPECT_NE(read_text(ck + "/k2/iter-000003-ippo.ckpt"), read_text(ck + "/k2/latest-ippo.ckpt"));
  // Every second iteration, all kept: iterations 0, 2, 4.
  ASSERT_EQ(run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "all", "--keep-checkpoints", "0",
                                     "--checkpoint-every", "2"}),
                         work.path()).exit_code, 0);
  EXPECT_EQ(names_in(ck + "/all"), (std::set<std::string>{"latest-ippo.ckpt", "latest-ippo.ckpt.lock", "iter-000000-ippo.ckpt",
                                                          "iter-000002-ippo.ckpt", "iter-000004-ippo.ckpt"}));
  // --overlap: the checkpoint of iterations 1-3 lands during the next iteration (its update runs
  // then), the last one's at once; each is kept as it lands, the right bytes under each name.
  if (std::thread::hardware_concurrency() >= 2) {
    const Result o = run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "overlap", "--keep-checkpoints",
                                              "0", "--overlap", "true"}),
                                  work.path());
    ASSERT_EQ(o.exit_code, 0) << o;
    std::set<std::string> want{"latest-ippo.ckpt", "latest-ippo.ckpt.lock"};
    std::set<std::string> contents;
    for (int k = 0; k <= 4; ++k) {
      const std::string name = "iter-00000" + std::to_string(k) + "-ippo.ckpt";
      want.insert(name);
      contents.insert(read_text(ck + "/overlap/" + name));
    }
    EXPECT_EQ(names_in(ck + "/overlap"), want);
    EXPECT_EQ(contents.size(), 5u) << "two kept checkpoints hold the same bytes";
    EXPECT_EQ(read_text(ck + "/overlap/iter-000004-ippo.ckpt"), read_text(ck + "/overlap/latest-ippo.ckpt"));
  }
  ASSERT_EQ(run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "one"}), work.path()).exit_code, 0);
  EXPECT_EQ(names_in(ck + "/one"), (std::set<std::string>{"latest-ippo.ckpt", "latest-ippo.ckpt.lock"}));
  // A kept checkpoint evaluates like any other.
  const Result e = run_starling({"eval", "--checkpoint", ck + "/all/iter-000002-ippo.ckpt", "--scenario", scenario("intersection"),
                                 "--agents", "6", "--horizon", "20", "--max-agent-steps", "40", "--episodes", "1", "--db", db},
                                work.path());
  EXPECT_EQ(e.exit_code, 0) << e;
}

// eval without --seed evaluates on the seed of the run that trained the checkpoint, and says so;
// --seed overrides it. Each env episode gets a line with that episode's own outcomes (the
// victims', targets left out), and the run ends with where it is recorded.
TEST_F(Cli, EvalTakesTheCheckpointsSeedAndPrintsEachEpisode) {
  const std::string ck = work / "ck";
  ASSERT_EQ(run_starling(tiny_train({"--db", db, "--checkpoint-dir", ck, "--run-name", "s7", "--seed", "7"}, 128), work.path())
                .exit_code, 0);
  const std::vector<std::string> eval{"eval", "--checkpoint", ck + "/s7/latest-ippo.ckpt", "--scenario", scenario("intersection"),
                                      "--agents", "6", "--horizon", "40", "--max-agent-steps", "60", "--episodes", "2",
                                      "--attack", "random", "--attack-threshold", "0", "--db", db};
  Result r = run_starling(eval, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("(attack random, seed 7: the checkpoint's run's; --seed overrides)"), std::string::npos) << r;
  EXPECT_NE(r.out.find("recorded in " + db + " as run 2; `starling runs --db " + db + " --run 2`"), std::string::npos) << r;
  Db d(db);
  EXPECT_EQ(d.one("SELECT seed FROM runs WHERE run_id = 2"), "7");
  EXPECT_NE(d.one("SELECT config_ini FROM runs WHERE run_id = 2").find("\nseed = 7\n"), std::string::npos);
  // One line per env episode, its counts those of that episode's victims.
  const std::regex line(R"(^episode (\d)/2 \(env episode (\d+), (\d+) steps\)  victims in this episode: success ([0-9.]+) crash ([0-9.]+) out ([0-9.]+) timeout ([0-9.]+) \(n=(\d+)\)$)");
  int seen = 0;
  for (const std::string& l : lines_of(r.err)) {
    std::smatch m;
    if (!std::regex_match(l, m, line)) continue;
    ++seen;
    EXPECT_EQ(m[1], std::to_string(seen));
    const std::string where = " FROM agent_episodes WHERE run_id = 2 AND is_target = 0 AND env_episode = " + std::string(m[2]);
    EXPECT_EQ(m[8], d.one("SELECT count(*)" + where)) << l;
    EXPECT_NEAR(std::stod(m[4]), d.number("SELECT avg(outcome = 'success')" + where), 5e-4) << l;
    EXPECT_NEAR(std::stod(m[5]), d.number("SELECT avg(outcome = 'crash')" + where), 5e-4) << l;
    EXPECT_NEAR(std::stod(m[7]), d.number("SELECT avg(outcome = 'timeout')" + where), 5e-4) << l;
    EXPECT_LE(std::stoi(m[3]), 60);
  }
  EXPECT_EQ(seen, 2) << r;
  // --seed wins.
  std::vector<std::string> given = eval;
  given.insert(given.end(), {"--seed", "3", "--quiet"});
  r = run_starling(given, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("seed 3: --seed)"), std::string::npos) << r;
  EXPECT_EQ(r.err.find("episode 1/2"), std::string::npos) << r;
  EXPECT_EQ(Db(db).one("SELECT seed FROM runs WHERE run_id = 3"), "3");
}

// One default store (results/starling.sqlite) for simulate, train, eval, runs, report and replay;
// simulate names its run with --run-name and prints each episode's own outcomes.
TEST_F(Cli, EveryCommandSharesOneDefaultStore) {
  fs::create_directory(work.path() / "results");
  const std::string store = "results/starling.sqlite";
  Result r = run_starling({"simulate", "--scenario", scenario("intersection"), "--agents", "4", "--horizon", "30",
                           "--max-agent-steps", "50", "--episodes", "2", "--run-name", "fleet"},
                          work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("recorded in " + store + " as run 1"), std::string::npos) << r;
  {
    Db d(work / store);
    const std::regex line(R"(^episode (\d)/2 \(env episode (\d), (\d+) steps\)  agents in this episode: success ([0-9.]+) crash ([0-9.]+) out ([0-9.]+) timeout ([0-9.]+) \(n=(\d+)\)  \d+ agent-steps/s$)");
    int seen = 0;
    for (const std::string& l : lines_of(r.err)) {
      std::smatch m;
      ASSERT_TRUE(std::regex_match(l, m, line)) << l;
      EXPECT_EQ(m[2], std::to_string(seen));
      ++seen;
      const std::string where = " FROM agent_episodes WHERE run_id = 1 AND env_episode = " + std::string(m[2]);
      EXPECT_EQ(m[8], d.one("SELECT count(*)" + where)) << "the episode's own agent-episodes, not the run's so far: " << l;
      EXPECT_NEAR(std::stod(m[7]), d.number("SELECT avg(outcome = 'timeout')" + where), 5e-4) << l;
    }
    EXPECT_EQ(seen, 2);
    EXPECT_EQ(d.one("SELECT run_name FROM runs"), "fleet");
  }
  r = run_starling(tiny_train({}, 64), work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("recorded in " + store + " as run 2"), std::string::npos) << r;
  r = run_starling({"eval", "--checkpoint", "results/checkpoints/run-2/latest-ippo.ckpt", "--scenario", scenario("intersection"),
                    "--agents", "4", "--horizon", "20", "--max-agent-steps", "40", "--episodes", "1"},
                   work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("recorded in " + store + " as run 3"), std::string::npos) << r;
  r = run_starling({"runs"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("1    fleet  simulate"), std::string::npos) << r;
  EXPECT_NE(r.out.find("\n3 runs; "), std::string::npos) << r;
  r = run_starling({"report", "--no-plots", "--resamples", "100"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::is_regular_file(work.path() / "results/report/report.md")) << r;
  r = run_starling({"replay", "--run", "9"}, work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find(store + " holds no such run"), std::string::npos) << r;
}

// The iterations table as `--log-csv` writes it: CleanRL / RLlib column names, one row per
// iteration, each value the store's iterations row exactly (and lr the schedule's, by hand); a
// resumed run keeps the rows up to its checkpoint and appends. A bad path is refused up front.
TEST_F(Cli, LogCsvIsTheStoresIterationsTable) {
  // Refused before anything starts: a folder that does not exist, a folder for a file.
  expect_error(tiny_train({"--db", db, "--checkpoint-dir", work / "ck", "--log-csv", work / "nowhere/it.csv"}),
               {"--log-csv folder '" + work / "nowhere" + "' does not exist"});
  expect_error(tiny_train({"--db", db, "--checkpoint-dir", work / "ck", "--log-csv", work.path().string()}), {"is a folder"});
  const std::string csv = work / "it.csv";
  ASSERT_EQ(run_starling(tiny_train({"--db", db, "--checkpoint-dir", work / "ck", "--log-csv", csv}, 128), work.path()).exit_code, 0);
  // A killed process may have written rows past the checkpoint: --resume drops them, like the store.
  write_text(csv, read_text(csv) + "3,192,192,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  const Result r = run_starling(tiny_train({"--db", db, "--checkpoint-dir", work / "ck", "--log-csv", csv, "--resume", "--run", "1"}),
                                work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::vector<std::string> lines = lines_of(read_text(csv));
  ASSERT_EQ(lines.size(), 1u + 4u) << read_text(csv);
  const std::vector<std::string> header = split_csv(lines[0]);
  EXPECT_EQ(header, (std::vector<std::string>{
                        "iteration", "global_step", "env_steps", "agent_steps", "agent_episodes", "episode_return_mean",
                        "success_rate", "crash_rate", "out_rate", "timeout_rate", "policy_loss", "value_loss", "entropy",
                        "approx_kl", "clip_fraction", "explained_variance", "kl_coeff", "lr", "lcf_mean", "lcf_std",
                        "agent_steps_per_s", "time_elapsed_s"}));
  // The store's column of each CSV column (global_step is the env steps).
  const std::map<std::string, std::string> column{
      {"iteration", "iteration"}, {"global_step", "env_steps"}, {"env_steps", "env_steps"}, {"agent_steps", "agent_steps"},
      {"agent_episodes", "agent_episodes"}, {"episode_return_mean", "mean_return"}, {"success_rate", "success_rate"},
      {"crash_rate", "crash_rate"}, {"out_rate", "out_rate"}, {"timeout_rate", "timeout_rate"}, {"policy_loss", "policy_loss"},
      {"value_loss", "value_loss"}, {"entropy", "entropy"}, {"approx_kl", "approx_kl"}, {"clip_fraction", "clip_fraction"},
      {"explained_variance", "explained_variance"}, {"kl_coeff", "kl_coeff"}, {"lcf_mean", "lcf_mean"}, {"lcf_std", "lcf_std"},
      {"agent_steps_per_s", "agent_steps_per_s"}};
  Db d(db);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> row = split_csv(lines[i]);
    ASSERT_EQ(row.size(), header.size()) << lines[i];
    EXPECT_EQ(row[0], std::to_string(i));
    for (std::size_t c = 0; c < header.size(); ++c) {
      const auto it = column.find(header[c]);
      if (it == column.end()) continue;
      const double stored = d.number("SELECT " + it->second + " FROM iterations WHERE iteration = " + std::to_string(i));
      EXPECT_EQ(std::strtod(row[c].c_str(), nullptr), stored) << header[c] << " of iteration " << i;
    }
    // The default schedule: 3e-4 decayed linearly over the run's iterations from iteration 1's
    // rate: over 2 for the first process (a budget of 128 env steps), over 4 once resumed with 256.
    const double over = i <= 2 ? 2.0 : 4.0;
    EXPECT_DOUBLE_EQ(std::strtod(row[17].c_str(), nullptr), 3e-4 * (1.0 - (static_cast<double>(i) - 1.0) / over)) << lines[i];
    EXPECT_GE(std::strtod(row[21].c_str(), nullptr), 0.0);
  }
}

// `runs --follow` on a completed run draws its curve once and exits 0: every iteration a '*' at
// the column and row its env steps and success give. On a run still 'running' it redraws until
// the run ends; Ctrl-C ends the watch with exit 0.
TEST_F(Cli, FollowDrawsTheRunsCurveFromTheStore) {
  ASSERT_EQ(run_starling(tiny_train({"--db", db, "--checkpoint-dir", work / "ck"}, 384), work.path()).exit_code, 0);
  Result r = run_starling({"runs", "--db", db, "--run", "1", "--follow"}, work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(count_of(r.out, "run 1: train ippo on intersection, attack none, seed 5; completed, iteration 6/6\n"), 1u) << r;
  // The drawing: 11 rows of 64 columns after the heading, y from 0 to the best success rounded up
  // to 0.05 (at least 0.05), x from 0 to the budget, 384 env steps.
  const std::vector<std::string> out = lines_of(r.out);
  std::size_t top = 0;
  while (top < out.size() && out[top].rfind("success per iteration", 0) != 0) ++top;
  ASSERT_LT(top + 14, out.size()) << r;
  ++top;
  Db d(db);
  ASSERT_EQ(d.one("SELECT count(*) FROM iterations"), "6");
  const double best = d.number("SELECT max(success_rate) FROM iterations");
  const double y_max = std::max(0.05, std::ceil(best * 20 - 1e-9) / 20);
  std::set<std::pair<int, int>> cells;
  for (int k = 1; k <= 6; ++k) {
    const std::string where = " FROM iterations WHERE iteration = " + std::to_string(k);
    const double steps = d.number("SELECT env_steps" + where), success = d.number("SELECT success_rate" + where);
    const int col = static_cast<int>(std::lround(steps / 384.0 * 63)), row = 10 - static_cast<int>(std::lround(success / y_max * 10));
    cells.insert({row, col});
    ASSERT_EQ(out[top + static_cast<std::size_t>(row)].substr(0, 7).back(), '|');
    EXPECT_EQ(out[top + static_cast<std::size_t>(row)].at(7 + static_cast<std::size_t>(col)), '*')
        << "iteration at " << steps << " env steps, success " << success << "\n" << r.out;
  }
  std::size_t stars = 0;
  for (int row = 0; row < 11; ++row) stars += count_of(out[top + static_cast<std::size_t>(row)], "*");
  EXPECT_EQ(stars, cells.size()) << r.out;
  EXPECT_NE(out[top + 11].find("+----"), std::string::npos);
  EXPECT_NE(out[top + 12].find("384 env steps"), std::string::npos);
  char last[32];
  std::snprintf(last, sizeof last, "%.3f", d.number("SELECT success_rate FROM iterations WHERE iteration = 6"));
  EXPECT_NE(r.out.find("last: iteration 6 at 384 env steps, success " + std::string(last)), std::string::npos) << r;

  // Still 'running': redrawn once it ends (polled every 5 s), then exit 0.
  write_sql(db, "UPDATE runs SET status = 'running', ended_at = NULL");
  const Child watch = start_starling({"runs", "--db", db, "--run", "1", "--follow"}, work.path(), work / "w.out", work / "w.err");
  for (int i = 0; i < 600 && read_text(work / "w.out").find("; running, iteration") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  int status = 0;
  EXPECT_EQ(::waitpid(watch.pid, &status, WNOHANG), 0) << "--follow ended while the run was running";
  write_sql(db, "UPDATE runs SET status = 'completed', ended_at = '2024-01-01T00:00:00Z'");
  const Result watched = wait_starling(watch);
  EXPECT_EQ(watched.exit_code, 0) << watched;
  EXPECT_NE(watched.out.find("seed 5; running, iteration 6/6\n"), std::string::npos) << watched;
  EXPECT_NE(watched.out.find("seed 5; completed, iteration 6/6\n"), std::string::npos) << watched;
  // Ctrl-C: the watch ends, exit 0.
  write_sql(db, "UPDATE runs SET status = 'running', ended_at = NULL");
  const Child stopped = start_starling({"runs", "--db", db, "--follow"}, work.path(), work / "s.out", work / "s.err");
  for (int i = 0; i < 600 && read_text(work / "s.out").find("success per iteration") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // drawn once: its handlers are in place
  }
  ASSERT_EQ(::kill(stopped.pid, SIGINT), 0);
  const Result interrupted = wait_starling(stopped);
  EXPECT_EQ(interrupted.exit_code, 0) << interrupted;
  EXPECT_NE(interrupted.out.find("following run 1, the store's newest train run"), std::string::npos) << interrupted;
  // Not a train run, or no such run: bad input.
  r = run_starling({"runs", "--db", db, "--run", "7", "--follow"}, work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("has no run 7"), std::string::npos) << r;
}

// A grid's paths are relative to the grid file: configs/smoke.ini checks out from another working
// directory, and a grid with relative scenario and out paths runs from a third one, its run's
// checkpoints in <out>/runs/<run>/ as before.
TEST(WorkflowGrid, GridPathsAreRelativeToTheGridFile) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "elsewhere");
  const std::string smoke = (source_dir() / "configs" / "smoke.ini").string();
  Result r = run_starling({"sweep", smoke, "--out", tmp / "s", "--status"}, tmp.path() / "elsewhere");
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("sweep smoke: not started (no " + tmp / "s/sweep.sqlite" + "); 8 runs to do"), std::string::npos) << r;

  fs::create_directories(tmp.path() / "grids");
  const std::string rel = fs::relative(scenario("intersection"), tmp.path() / "grids").string();
  write_text(tmp / "grids/g.ini", "[sweep]\nname = rel\nout = ../out\n[axes]\nscenario = " + rel +
                                      "\nalgo = ippo-local\nattack = benign\nseed = 1\n[train]\nenv-steps = 64\n"
                                      "steps-per-iteration = 32\nminibatch = 32\nepochs = 1\nhorizon = 40\nhard-stop = 60\n");
  r = run_starling({"sweep", "../grids/g.ini", "--jobs", "1"}, tmp.path() / "elsewhere");
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::is_regular_file(tmp / "out/runs/intersection-ippo-local-benign-s1/latest-ippo-local.ckpt"));
  Db d(tmp / "out/sweep.sqlite");
  EXPECT_EQ(d.one("SELECT status FROM runs"), "completed");
  // The run was given the scenario as a path from its working directory.
  const std::string ini = d.one("SELECT config_ini FROM runs");
  const std::string given = (fs::path("../grids") / rel).lexically_normal().string();
  EXPECT_NE(ini.find("\nscenario = " + given + "\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("\ncheckpoint-dir = ../out/runs\n"), std::string::npos) << ini;
}
#endif

}  // namespace
}  // namespace starling::cli_test
