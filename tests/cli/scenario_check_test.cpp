// `starling scenario check DIR`: passes on every committed scenario and names the precise problem of
// a broken one.
#include "cli/cli_support.hpp"

#include <cstdlib>
#include <regex>

namespace starling::cli_test {
namespace {

struct Committed {
  const char* name;
  int agents, spawn_lanes, slots_per_lane;
  int routes;  // spawn-to-exit routes (sumo_scenarios/README.md); 0 = not driven here (too long a test)
};

// Independently of the binary: the counts written in each committed scenario.ini and README
// (intersection, roundabout: 8 lanes x 4 exits; bottleneck: 8 lanes x 1 exit; the grid's 1992
// routes take ~2 minutes, so it is checked with --no-drive here).
constexpr Committed kCommitted[] = {{"intersection", 30, 8, 6, 32},
                                    {"roundabout", 40, 8, 6, 32},
                                    {"bottleneck", 20, 8, 6, 8},
                                    {"grid", 320, 128, 6, 0}};

void PrintTo(const Committed& c, std::ostream* os) { *os << c.name; }

// One test per scenario, so each stays well under 30 s.
class ScenarioCheckCommitted : public Cli, public ::testing::WithParamInterface<Committed> {};

TEST_P(ScenarioCheckCommitted, PassesEveryRoute) {
  {
    const Committed& c = GetParam();
    std::vector<std::string> args{"scenario", "check", scenario(c.name)};
    if (c.routes == 0) args.push_back("--no-drive");
    const Result r = run_starling(args, work.path());
    // Every route was driven to its exit by a lone lane-keeper.
    if (c.routes > 0) {
      EXPECT_NE(r.out.find("driven     all " + std::to_string(c.routes) + " routes completed by a lone lane-keeper"), std::string::npos) << r;
    } else {
      EXPECT_NE(r.out.find("driven     skipped (--no-drive)"), std::string::npos) << r;
    }
    EXPECT_EQ(r.exit_code, 0) << r;
    EXPECT_NE(r.out.find(std::string("scenario ") + c.name + ": OK"), std::string::npos) << r;
    std::ostringstream agents;
    agents << "agents     " << c.agents << " of " << c.spawn_lanes * c.slots_per_lane << " spawn slots (" << c.spawn_lanes
           << " lanes x " << c.slots_per_lane << ")";
    EXPECT_NE(r.out.find(agents.str()), std::string::npos) << "expected '" << agents.str() << "'\n" << r;
    // One route line per spawn lane, each reaching at least one exit.
    const std::regex route_line(R"(^    \S+ -> \S+ \(\d+ m\))");
    int routes = 0;
    for (const auto& line : lines_of(r.out)) routes += std::regex_search(line, route_line);
    EXPECT_EQ(routes, c.spawn_lanes) << r;
    EXPECT_EQ(r.err.find("error"), std::string::npos) << r;
  }
  EXPECT_TRUE(listing(work.path()).empty()) << "scenario check writes nothing";
}

INSTANTIATE_TEST_SUITE_P(Builtin, ScenarioCheckCommitted, ::testing::ValuesIn(kCommitted),
                         [](const ::testing::TestParamInfo<Committed>& i) { return std::string(i.param.name); });

TEST_F(Cli, ScenarioCheckHelp) {
  const Result r = run_starling({"scenario", "--help"}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("usage: starling scenario check DIR"), std::string::npos) << r;
}

// Runs `starling scenario check DIR` on a broken scenario and checks the one-message, exit-2 contract.
Result check_broken(Cli& t, const fs::path& dir, bool allow_foreign_prefix = false) {
  Result r = run_starling({"scenario", "check", dir.string()}, t.work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_EQ(r.out.find("OK"), std::string::npos) << r;
  EXPECT_TRUE(single_error_message(r.err, allow_foreign_prefix)) << r;
  EXPECT_NE(r.err.find("starling scenario: error: "), std::string::npos) << r;
  return r;
}

// The manifest is the scenario's one source of truth: each violation is one message from
// `scenario check` and from every command, naming the manifest, the key and the fix.
TEST_F(Cli, CheckNameMustEqualTheFolder) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "name = intersection", "name = crossing");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find((dir / "scenario.ini").string()), std::string::npos) << r;
  EXPECT_NE(r.err.find("name = crossing but the scenario folder is 'intersection'"), std::string::npos) << r;
  expect_error(simulate(dir.string()), {"name = crossing", "set name = intersection"});
}

TEST_F(Cli, CheckNetAndSumocfgMustLieInsideTheFolder) {
  const fs::path dir = copy_scenario(data, "intersection");
  fs::copy_file(dir / "intersection.net.xml", data.path() / "outside.net.xml");
  fs::copy_file(dir / "intersection.sumocfg", data.path() / "outside.sumocfg");
  replace_in(dir / "scenario.ini", "net = intersection.net.xml", "net = ../outside.net.xml");
  Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("net = ../outside.net.xml lies outside the scenario folder"), std::string::npos) << r;
  replace_in(dir / "scenario.ini", "net = ../outside.net.xml", "net = intersection.net.xml");
  replace_in(dir / "scenario.ini", "sumocfg = intersection.sumocfg", "sumocfg = " + (data.path() / "outside.sumocfg").string());
  r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("sumocfg = " + (data.path() / "outside.sumocfg").string() + " lies outside"), std::string::npos) << r;
  expect_error(simulate(dir.string()), {"lies outside the scenario folder"});
}

TEST_F(Cli, CheckNetMustBeASumoNet) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "net = intersection.net.xml", "net = intersection.sumocfg");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("net = intersection.sumocfg is not a SUMO net file: its root element is <configuration>"), std::string::npos) << r;
}

TEST_F(Cli, CheckSumocfgMayNotNameAnotherNet) {
  const fs::path dir = copy_scenario(data, "intersection");
  fs::copy_file(dir / "intersection.net.xml", dir / "other.net.xml");
  replace_in(dir / "intersection.sumocfg", "value=\"intersection.net.xml\"", "value=\"other.net.xml\"");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("names the net-file 'other.net.xml' but net = intersection.net.xml"), std::string::npos) << r;
}

TEST_F(Cli, CheckManifestNetIsLoadedWithoutTheSumocfgNamingIt) {
  // The bridge hands SUMO the manifest's net itself: a sumocfg with no net-file still runs (SUMO
  // alone would refuse to start without a net).
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "intersection.sumocfg", "<net-file value=\"intersection.net.xml\"/>", "");
  const Result r = run_starling({"scenario", "check", dir.string()}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("scenario intersection: OK"), std::string::npos) << r;
}

TEST_F(Cli, CheckSlotGeometryMustBePhysical) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "slot_spacing_m = 8", "slot_spacing_m = 4.9");
  Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("[spawn] slot_spacing_m = 4.9 m: neighbouring slots would overlap"), std::string::npos) << r;
  EXPECT_NE(r.err.find("at least 5 m (a car is 4.51 m long"), std::string::npos) << r;
  replace_in(dir / "scenario.ini", "slot_spacing_m = 4.9", "slot_spacing_m = 5");
  r = run_starling({"scenario", "check", dir.string()}, work.path());
  EXPECT_EQ(r.exit_code, 0) << "5 m is enough\n" << r;
  replace_in(dir / "scenario.ini", "slot_spacing_m = 5", "slot_spacing_m = 8");
  replace_in(dir / "scenario.ini", "slots_per_lane = 6", "slots_per_lane = 1001");
  r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("[spawn] slots_per_lane must be at most 1000, got 1001"), std::string::npos) << r;
  replace_in(dir / "scenario.ini", "slots_per_lane = 1001", "slots_per_lane = 6");
  replace_in(dir / "scenario.ini", "agents = 30", "agents = 1001");
  r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("agents must be at most 1000, got 1001"), std::string::npos) << r;
}

TEST_F(Cli, CheckSpawnLaneMissing) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "lanes = in_n_0 in_n_1 ", "lanes = in_n_0 in_n_9 ");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("scenario 'intersection' (" + (dir / "scenario.ini").string() + ") is invalid:"), std::string::npos) << r;
  EXPECT_NE(r.err.find("\n  - spawn lane 'in_n_9' is not in the net"), std::string::npos) << r;
  EXPECT_EQ(count_of(r.err, "\n  - "), 1u) << "exactly one problem\n" << r;
}

TEST_F(Cli, CheckSpawnLaneTooShortForSlots) {
  const fs::path dir = copy_scenario(data, "intersection");
  // 10 slots: first_slot_m + 9 * slot_spacing_m + 3 = 4 + 72 + 3 = 79 m needed; the lanes are 60 m.
  replace_in(dir / "scenario.ini", "slots_per_lane = 6", "slots_per_lane = 10");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("spawn lane 'in_n_0' is 60 m long but its 10 slots need 79 m"), std::string::npos) << r;
  EXPECT_EQ(count_of(r.err, "\n  - "), 8u) << "all eight spawn lanes are named\n" << r;
}

TEST_F(Cli, CheckExitEdgeMissing) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "edges = out_n out_e out_s out_w", "edges = out_n out_e out_s out_x");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("exit edge 'out_x' is not in the net intersection.net.xml"), std::string::npos) << r;
}

TEST_F(Cli, CheckSpawnLaneListedTwice) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "lanes = in_n_0 in_n_1 ", "lanes = in_n_0 in_n_0 ");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("spawn lane 'in_n_0' is listed twice"), std::string::npos) << r;
}

TEST_F(Cli, CheckMoreAgentsThanSlots) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "agents = 30", "agents = 49");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("agents = 49 but the spawn lanes hold only 48 slots"), std::string::npos) << r;
}

TEST_F(Cli, CheckInternalSpawnLane) {
  const fs::path dir = copy_scenario(data, "intersection");
  // Junction-internal lanes are ":<junction>_<k>_<i>"; take one straight from the net file.
  const std::string net = read_text(dir / "intersection.net.xml");
  const std::regex internal_lane(R"re(<lane id="(:[^"]+)")re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(net, m, internal_lane));
  const std::string lane = m[1];
  replace_in(dir / "scenario.ini", "lanes = in_n_0 ", "lanes = " + lane + " ");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("spawn lane '" + lane + "' is a junction-internal lane"), std::string::npos) << r;
}

TEST_F(Cli, CheckGarbageNet) {
  const fs::path dir = copy_scenario(data, "intersection");
  write_text(dir / "intersection.net.xml", "this is not a net at all <<<\n");
  // Refused by the manifest's own check (no <net> root element) before SUMO sees it; a file with a
  // <net> root that is not valid XML gets SUMO's message (input_errors_test ErrorGarbageNet).
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("net = intersection.net.xml is not a SUMO net file: its root element is missing"), std::string::npos) << r;
}

TEST_F(Cli, CheckWrongArgumentCount) {
  const Result r = run_starling({"scenario", "check"}, work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_NE(r.err.find("exactly one scenario folder"), std::string::npos) << r;
}

// The rest of a small test scenario in dir, whose t.nod.xml and t.edg.xml (and the given netconvert
// inputs) are written: the net built by netconvert, its .sumocfg, and a manifest with one agent
// spawning on in_0 and exiting on out.
fs::path finish_test_scenario(const fs::path& dir, const std::string& netconvert_inputs) {
  const std::string cmd = "cd '" + dir.string() + "' && netconvert --node-files t.nod.xml --edge-files t.edg.xml" +
                          netconvert_inputs +
                          " --output-file t.net.xml --offset.disable-normalization true --tls.guess false >netconvert.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "netconvert.log");
  write_text(dir / "t.sumocfg",
             "<configuration><input><net-file value=\"t.net.xml\"/></input><time><step-length value=\"0.1\"/></time></configuration>\n");
  write_text(dir / "scenario.ini",
             "name = " + dir.filename().string() +
                 "\nnet = t.net.xml\nsumocfg = t.sumocfg\nagents = 1\nhorizon = 1000\n[spawn]\nlanes = in_0\nslots_per_lane = 6\n"
                 "slot_spacing_m = 8\nfirst_slot_m = 4\n[exits]\nedges = out\n");
  return dir;
}

// A three-node net built here with netconvert: in (A -> B, 100 m) and out (B -> C). With C far
// east the road runs straight through B; with C back beside A, the only connection at B is a
// hairpin of radius ~1.75 m, tighter than the car's minimum turning radius (2.47 m wheelbase /
// tan 40 deg = 2.9 m), so a lane-keeper cannot follow it.
fs::path build_three_node_net(const fs::path& dir, double c_x, double c_y, const std::string& b_type,
                              const std::string& b_attrs = "") {
  fs::create_directories(dir);
  write_text(dir / "t.nod.xml", "<nodes>\n  <node id=\"A\" x=\"0\" y=\"0\" type=\"dead_end\"/>\n  <node id=\"B\" x=\"100\" y=\"0\" type=\"" +
                                    b_type + "\"" + b_attrs + "/>\n  <node id=\"C\" x=\"" + std::to_string(c_x) + "\" y=\"" + std::to_string(c_y) +
                                    "\" type=\"dead_end\"/>\n</nodes>\n");
  write_text(dir / "t.edg.xml",
             "<edges>\n  <edge id=\"in\" from=\"A\" to=\"B\" numLanes=\"1\" speed=\"22.22\" width=\"3.5\" allow=\"passenger\"/>\n"
             "  <edge id=\"out\" from=\"B\" to=\"C\" numLanes=\"1\" speed=\"22.22\" width=\"3.5\" allow=\"passenger\"/>\n</edges>\n");
  write_text(dir / "t.con.xml", "<connections>\n  <connection from=\"in\" to=\"out\" fromLane=\"0\" toLane=\"0\"/>\n</connections>\n");
  return finish_test_scenario(dir, " --connection-files t.con.xml");
}

TEST_F(Cli, CheckDrivesStraightThreeNodeNet) {
  // The control for the hairpin below: same harness, a drivable route, so the check passes.
  const fs::path dir = build_three_node_net(data.path() / "straight", 200, 0, "unregulated");
  const Result r = run_starling({"scenario", "check", dir.string()}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("driven     all 1 routes completed by a lone lane-keeper"), std::string::npos) << r;
}

TEST_F(Cli, CheckNamesRouteALaneKeeperCannotDrive) {
  const fs::path dir = build_three_node_net(data.path() / "hairpin", 0, 1, "unregulated");
  const Result r = check_broken(*this, dir);
  EXPECT_NE(r.err.find("a lone lane-keeper cannot complete 1 of 1 routes:"), std::string::npos) << r;
  // The route, what happened and where: off the road in the hairpin at B (x ~ 100..102 m).
  const std::regex failure(R"(\n  - in_0 -> out: (out|crash|stuck|too slow)[^\n]* at x=(\d+\.\d), y=-?\d+\.\d[^\n]*(junction B|off every lane))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, failure)) << r;
  EXPECT_NEAR(std::stod(m[2]), 100.0, 5.0) << r;
  EXPECT_NE(r.err.find("\n  fix: "), std::string::npos) << r;
}

// An exit no spawn lane can reach (here an entry leg: no connection leads onto it) is found by the
// manifest check itself, with --no-drive too.
TEST_F(Cli, CheckFindsAnExitNoSpawnLaneReachesWithoutDriving) {
  const fs::path dir = copy_scenario(data, "intersection");
  replace_in(dir / "scenario.ini", "edges = out_n out_e out_s out_w", "edges = out_n out_e out_s out_w in_e");
  const Result r = run_starling({"scenario", "check", dir.string(), "--no-drive"}, work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_NE(r.err.find("exit edge 'in_e' is reached by no spawn lane"), std::string::npos) << r;
}

// A T-junction built here: in (A -> B) continues straight on to D or turns left at B onto out (B
// -> C, due north); the route in -> out is a right-angle left turn through B. Node B's turning
// radius is the given one.
fs::path build_t_net(const fs::path& dir, double b_radius) {
  fs::create_directories(dir);
  write_text(dir / "t.nod.xml", "<nodes>\n  <node id=\"A\" x=\"0\" y=\"0\" type=\"dead_end\"/>\n"
                                "  <node id=\"B\" x=\"100\" y=\"0\" type=\"unregulated\" radius=\"" + std::to_string(b_radius) + "\"/>\n"
                                "  <node id=\"C\" x=\"100\" y=\"100\" type=\"dead_end\"/>\n"
                                "  <node id=\"D\" x=\"200\" y=\"0\" type=\"dead_end\"/>\n</nodes>\n");
  write_text(dir / "t.edg.xml",
             "<edges>\n  <edge id=\"in\" from=\"A\" to=\"B\" numLanes=\"1\" speed=\"22.22\" width=\"3.5\" allow=\"passenger\"/>\n"
             "  <edge id=\"out\" from=\"B\" to=\"C\" numLanes=\"1\" speed=\"22.22\" width=\"3.5\" allow=\"passenger\"/>\n"
             "  <edge id=\"on\" from=\"B\" to=\"D\" numLanes=\"1\" speed=\"22.22\" width=\"3.5\" allow=\"passenger\"/>\n</edges>\n");
  return finish_test_scenario(dir, " --no-turnarounds true");
}

// With B's turning radius at 1.5 m the lane-keeper leaves the road in the turn, and the fix names
// the node's radius attribute; with radius 10 the same net passes.
TEST_F(Cli, CheckNamesTheNodeRadiusForATurnTooTightForTheCar) {
  const Result r = check_broken(*this, build_t_net(data.path() / "tight", 1.5));
  EXPECT_NE(r.err.find("its turn through junction B"), std::string::npos) << r;
  EXPECT_NE(r.err.find("give node 'B' a larger turning radius"), std::string::npos) << r;
  EXPECT_NE(r.err.find("radius=\"10\""), std::string::npos) << r;
  const Result ok = run_starling({"scenario", "check", build_t_net(data.path() / "wide", 10).string()}, work.path());
  EXPECT_EQ(ok.exit_code, 0) << ok;
}

TEST_F(Cli, CheckRejectsPriorityJunctionAndToolFixesIt) {
  const fs::path dir = build_three_node_net(data.path() / "priority", 200, 0, "priority");
  {
    const Result r = check_broken(*this, dir);
    EXPECT_NE(r.err.find("junction 'B' is type=\"priority\""), std::string::npos) << r;
    EXPECT_EQ(r.err.find("junction 'A'"), std::string::npos) << "dead ends are fine\n" << r;
    EXPECT_NE(r.err.find("tools/unregulate_net.sh"), std::string::npos) << r;
  }
  const std::string net = (dir / "t.net.xml").string();
  const std::string cmd = (source_dir() / "tools" / "unregulate_net.sh").string() + " '" + net + "' '" + net + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_NE(read_text(net).find("<junction id=\"B\" type=\"unregulated\""), std::string::npos);
  const Result r = run_starling({"scenario", "check", dir.string()}, work.path());
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_NE(r.out.find("driven     all 1 routes completed by a lone lane-keeper"), std::string::npos) << r;
}

}  // namespace
}  // namespace starling::cli_test
