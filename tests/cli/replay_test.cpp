// `starling replay`: a short recorded episode replayed headless in sumo-gui under Xvfb; the frames
// exist, differ from one another, show the target's colour, and the attacked steps' red disc.
#include "cli/cli_support.hpp"

#include <array>
#include <cstdlib>
#include <sstream>

namespace starling::cli_test {
namespace {

// The frame's pixels as RGB triples, decoded by ffmpeg (Debian's; the replay's own dependency).
std::vector<std::array<unsigned char, 3>> pixels(const fs::path& png, const fs::path& scratch) {
  const fs::path raw = scratch / (png.stem().string() + ".rgb");
  const std::string cmd = "ffmpeg -loglevel error -y -i '" + png.string() + "' -f rawvideo -pix_fmt rgb24 '" + raw.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string bytes = read_text(raw);
  std::vector<std::array<unsigned char, 3>> out(bytes.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (int c = 0; c < 3; ++c) out[i][static_cast<std::size_t>(c)] = static_cast<unsigned char>(bytes[3 * i + static_cast<std::size_t>(c)]);
  }
  return out;
}

std::size_t count_if_rgb(const std::vector<std::array<unsigned char, 3>>& px, auto&& pred) {
  std::size_t n = 0;
  for (const auto& p : px) n += pred(p[0], p[1], p[2]) ? 1 : 0;
  return n;
}

TEST_F(Cli, ReplayWritesFramesThatDifferAndShowTheTargetAndItsAttackedSteps) {
  const std::string rec = data / "rec.sqlite";
  Result r = run_starling({"simulate", "--scenario", scenario("intersection"), "--agents", "10", "--horizon", "60",
                           "--hard-stop", "100", "--attack", "anti-correlated", "--attack-threshold", "0", "--seed", "1",
                           "--db", rec, "--record-trajectories", "--quiet"},
                          work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  const fs::path frames = work.path() / "frames";
  r = run_starling({"replay", "--db", rec, "--run", "1", "--episode", "0", "--snapshots", frames.string(), "--steps", "24",
                    "--every", "3", "--width", "480", "--height", "320", "--video", work / "replay.mp4"},
                   work.path());
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("env episode 0: 8 frames"), std::string::npos) << r;
  EXPECT_GT(fs::file_size(work / "replay.mp4"), 1000u);
  // Another scenario than the run's is refused, naming both.
  expect_error({"replay", "--db", rec, "--run", "1", "--snapshots", work / "g", "--scenario", scenario("roundabout")},
               {"is 'roundabout'", "drove 'intersection'"});

  // Which of the shown steps (1, 4, ..., 22) had the target attacked, from the database.
  Db d(rec);
  std::set<int> attacked_steps;
  for (const auto& row : d.rows("SELECT step FROM trajectories WHERE attacked = 1 AND step <= 24 AND (step - 1) % 3 = 0")) {
    attacked_steps.insert(std::stoi(row[0]));
  }
  ASSERT_FALSE(attacked_steps.empty()) << "threshold 0, seed 1: the target is attacked in its first 13 steps";
  ASSERT_LT(attacked_steps.size(), 8u) << "and not on every shown step (else the disc cannot be told apart)";
  const TempDir scratch;
  std::vector<std::vector<std::array<unsigned char, 3>>> all;
  for (int f = 0; f < 8; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", f);
    ASSERT_TRUE(fs::exists(frames / name)) << name;
    all.push_back(pixels(frames / name, scratch.path()));
    ASSERT_EQ(all.back().size(), 480u * 320u) << name << " has the asked size";
    const int step = 1 + 3 * f;
    // The target (magenta, exactly the replay's colour) is on every frame: it drives all 24 steps.
    const std::size_t magenta = count_if_rgb(all.back(), [](int R, int G, int B) { return R == 255 && G == 0 && B == 255; });
    EXPECT_GT(magenta, 40u) << name << ": the target's colour";
    // The red disc (translucent red over the road or grass) exactly on the attacked steps.
    const std::size_t red = count_if_rgb(all.back(), [](int R, int G, int B) { return R > 100 && G < 90 && B < 60 && R > G + 60; });
    if (attacked_steps.count(step)) {
      EXPECT_GT(red, 2000u) << name << " (step " << step << ", attacked)";
    } else {
      EXPECT_LT(red, 200u) << name << " (step " << step << ", not attacked)";
    }
  }
  for (std::size_t f = 1; f < all.size(); ++f) EXPECT_NE(all[f], all[f - 1]) << "frames " << f - 1 << " and " << f << " are identical";
}

TEST_F(Cli, ReplayRejectsBadInputWritingNothing) {
  const std::string rec = data / "rec.sqlite";
  ASSERT_EQ(run_starling({"simulate", "--scenario", scenario("intersection"), "--agents", "4", "--horizon", "5",
                          "--hard-stop", "10", "--seed", "1", "--db", rec, "--quiet"},
                         data.path())
                .exit_code,
            0);
  auto replay = [&](const std::string& run, std::vector<std::string> extra) {
    std::vector<std::string> a{"replay", "--db", rec, "--run", run, "--snapshots", work / "f"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expect_error(replay("1", {}), {"run 1 (simulate) recorded no trajectories", "--record-trajectories"});
  expect_error(replay("7", {}), {"--run 7", "holds no such run"});
  expect_error({"replay", "--db", work / "none.sqlite", "--run", "1"}, {"--db", "does not exist"});
  expect_error(replay("1", {"--video", work / "x.avi"}), {"--video must name an .mp4 file"});
  expect_error(replay("1", {"--every", "0"}), {"--every must be at least 1"});
  expect_error(replay("1", {"--episode", "-1"}), {"--episode must be >= 0"});
  expect_error({"replay", "--run", "1"}, {"--db"});
}

// `starling runs` lists the store's runs and a run's env episodes with the numbers SQL gives;
// replay without --episode takes the first recorded one, and an episode the run did not record is
// refused naming the ones it did.
TEST_F(Cli, RunsListsRunsAndEpisodesAndReplayNamesTheRecordedEpisodes) {
  const std::string rec = data / "rec.sqlite";
  ASSERT_EQ(run_starling({"simulate", "--scenario", scenario("intersection"), "--agents", "6", "--horizon", "20",
                          "--hard-stop", "30", "--episodes", "2", "--attack", "anti-correlated", "--attack-threshold", "0",
                          "--seed", "3", "--db", rec, "--quiet", "--record-trajectories"},
                         data.path())
                .exit_code,
            0);
  ASSERT_EQ(run_starling({"simulate", "--scenario", scenario("intersection"), "--agents", "4", "--horizon", "5",
                          "--hard-stop", "10", "--seed", "1", "--db", rec, "--quiet"},
                         data.path())
                .exit_code,
            0);
  const Db d(rec);
  const Result list = run_starling({"runs", "--db", rec}, data.path());
  ASSERT_EQ(list.exit_code, 0) << list;
  const auto lines = lines_of(list.out);
  ASSERT_GE(lines.size(), 3u) << list;
  // Run 1's row: name, command, attack, seed, status, episodes, victims' success, triggered, replayable.
  std::istringstream row1(lines[1]);
  std::vector<std::string> w;
  for (std::string x; row1 >> x;) w.push_back(x);
  ASSERT_EQ(w.size(), 14u) << lines[1];
  EXPECT_EQ(w[0], "1");
  EXPECT_EQ(w[1], "-");  // simulate runs have no name
  EXPECT_EQ(w[2], "simulate");
  EXPECT_EQ(w[5], "anti-correlated");
  EXPECT_EQ(w[6], "3");
  EXPECT_EQ(w[7], "completed");
  EXPECT_EQ(w[10], d.one("SELECT COUNT(DISTINCT env_episode) FROM agent_episodes WHERE run_id = 1"));
  EXPECT_EQ(w[11], d.one("SELECT printf('%.3f', AVG(outcome = 'success')) FROM agent_episodes WHERE run_id = 1 AND is_target = 0"));
  EXPECT_EQ(w[12], d.one("SELECT COUNT(*) FROM attack_steps WHERE run_id = 1"));
  EXPECT_NE(w[12], "0") << "threshold 0: the attack fires";
  EXPECT_EQ(w[13], "2");  // both env episodes recorded
  EXPECT_NE(list.out.find("2 runs;"), std::string::npos) << list;

  const Result eps = run_starling({"runs", "--db", rec, "--run", "1"}, data.path());
  ASSERT_EQ(eps.exit_code, 0) << eps;
  const auto el = lines_of(eps.out);
  ASSERT_GE(el.size(), 3u) << eps;
  for (int e = 0; e < 2; ++e) {
    std::istringstream in(el[static_cast<std::size_t>(1 + e)]);
    std::vector<std::string> c;
    for (std::string x; in >> x;) c.push_back(x);
    ASSERT_EQ(c.size(), 10u) << el[static_cast<std::size_t>(1 + e)];
    const std::string where = " FROM agent_episodes WHERE run_id = 1 AND env_episode = " + std::to_string(e);
    EXPECT_EQ(c[0], std::to_string(e));
    EXPECT_EQ(c[2], d.one("SELECT COUNT(*)" + where + " AND is_target = 0"));
    EXPECT_EQ(c[3], d.one("SELECT COUNT(*)" + where + " AND is_target = 0 AND outcome = 'success'"));
    EXPECT_EQ(c[4], d.one("SELECT COUNT(*)" + where + " AND is_target = 0 AND outcome = 'crash'"));
    EXPECT_EQ(c[8], d.one("SELECT COUNT(*) FROM attack_steps WHERE run_id = 1 AND env_episode = " + std::to_string(e)));
    EXPECT_EQ(c[9], "yes");
  }
  EXPECT_NE(eps.out.find("2 env episodes of run 1, 2 replayable"), std::string::npos) << eps;
  expect_error({"runs", "--db", rec, "--run", "9"}, {"no run 9", "1..2"});
  expect_error({"runs"}, {"run store 'results/starling.sqlite' does not exist"});  // the default store
  expect_error({"replay", "--db", rec, "--run", "1", "--episode", "7", "--snapshots", work / "f"},
               {"no trajectories for env episode 7", "recorded env episodes 0, 1"});
}

// A recording drawn on another net would put its cars in the wrong places: replay checks the net's
// hash recorded with the run (runs.net_hash) and refuses a changed net, naming both hashes.
TEST_F(Cli, ReplayRefusesANetThatIsNotTheOneTheRunDrove) {
  const fs::path scn = copy_scenario(data, "intersection");
  const std::string rec = data / "rec.sqlite";
  ASSERT_EQ(run_starling({"simulate", "--scenario", scn.string(), "--agents", "4", "--horizon", "5", "--hard-stop", "10",
                          "--seed", "1", "--db", rec, "--quiet", "--record-trajectories"},
                         data.path())
                .exit_code,
            0);
  EXPECT_EQ(Db(rec).one("SELECT length(net_hash) FROM runs"), "16");
  // The same net with one more comment: other bytes, another hash.
  std::ofstream(scn / "intersection.net.xml", std::ios::app) << "<!-- edited after recording -->\n";
  expect_error({"replay", "--db", rec, "--run", "1", "--episode", "0", "--scenario", scn.string(), "--snapshots", work / "f"},
               {"is not the one run 1 drove", "net hash"});
}

TEST_F(Cli, ReplayHelpExplainsEveryFlag) {
  const Result r = run_starling({"replay", "--help"}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  for (const char* opt : {"usage: starling replay", "--db", "--run", "--episode", "--scenario", "--snapshots", "--video",
                          "--fps", "--every", "--start-step", "--steps", "--zoom", "--width", "--height", "--delay",
                          "--no-follow", "--sumo-gui", "magenta", "xvfb-run", "ffmpeg"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << "replay --help lacks " << opt << "\n" << r;
  }
  const Result top = run_starling({"--help"}, work.path());
  EXPECT_NE(top.out.find("replay "), std::string::npos) << top;
  EXPECT_TRUE(listing(work.path()).empty()) << "--help runs nothing";
}

// An archived store on a read-only mount is read as `report` and `runs` read it (issue 18 item
// 6's deliverable names replay too): replay opened it for writing and called it "not a Starling
// results database". Asked for an episode the run did not record, it answers from the store.
TEST_F(Cli, ReplayReadsAStoreOnAReadOnlyFilesystem) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a read-only tmpfs";
  const std::string rec = data / "rec.sqlite";
  ASSERT_EQ(run_starling({"simulate", "--scenario", scenario("intersection"), "--agents", "4", "--horizon", "5", "--hard-stop",
                          "10", "--seed", "1", "--db", rec, "--record-trajectories", "--quiet"},
                         data.path())
                .exit_code,
            0);
  ASSERT_EQ(Db(rec).one("PRAGMA journal_mode"), "wal");
  const fs::path mnt = data.path() / "ro";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=20m tmpfs '" + mnt.string() + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "mount -t tmpfs is not allowed here";
  }
  fs::copy_file(rec, mnt / "rec.sqlite");
  ASSERT_EQ(std::system(("mount -o remount,ro '" + mnt.string() + "'").c_str()), 0);
  const Result r = run_starling({"replay", "--db", (mnt / "rec.sqlite").string(), "--run", "1", "--episode", "3", "--snapshots",
                                 work / "f"},
                                work.path());
  std::system(("umount '" + mnt.string() + "'").c_str());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_NE(r.err.find("run 1 recorded no trajectories for env episode 3; it recorded env episodes 0"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(work / "f"));
}

}  // namespace
}  // namespace starling::cli_test
