// `starling scenario check DIR`: passes on every committed scenario and names the precise problem of
// a broken one.
#include "cli/cli_support.hpp"

#include <regex>

namespace starling::cli_test {
namespace {

struct Committed {
  const char* name;
  int agents, spawn_lanes, slots_per_lane;
};

// Independently of the binary: the counts written in each committed scenario.ini.
constexpr Committed kCommitted[] = {
    {"intersection", 30, 8, 6}, {"roundabout", 40, 8, 6}, {"bottleneck", 20, 8, 6}, {"grid", 320, 128, 6}};

TEST_F(Cli, ScenarioCheckPassesOnCommittedScenarios) {
  for (const Committed& c : kCommitted) {
    SCOPED_TRACE(c.name);
    const Result r = run_starling({"scenario", "check", scenario(c.name)}, work.path());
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
  const Result r = check_broken(*this, dir, true);
  EXPECT_NE(r.err.find("SUMO could not start on " + (dir / "intersection.sumocfg").string()), std::string::npos) << r;
}

TEST_F(Cli, CheckWrongArgumentCount) {
  const Result r = run_starling({"scenario", "check"}, work.path());
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(single_error_message(r.err)) << r;
  EXPECT_NE(r.err.find("exactly one scenario folder"), std::string::npos) << r;
}

}  // namespace
}  // namespace starling::cli_test
