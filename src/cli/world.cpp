#include "cli/world.hpp"

#include "core/errors.hpp"
#include "core/hash.hpp"
#include "git_commit.hpp"

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <sstream>
#ifdef STARLING_WITH_TORCH
#include "learn/trainer.hpp"
#endif

namespace starling::cli {

void add_environment_options(po::options_description& desc, EnvDef& def, std::string& scenario_dir,
                             std::vector<std::string>& sumo_options) {
  desc.add_options()
      ("scenario", po::value(&scenario_dir)->required(), "scenario folder holding scenario.ini and its SUMO files, e.g. sumo_scenarios/intersection")
      ("seed", from_def(&def.seed), "run seed; env episode e is seeded with seed + e")
      ("agents", from_def(&def.agents), "agents at reset and the population kept until the horizon (0 = the manifest's)")
      ("horizon", from_def(&def.horizon_steps), "env steps during which agents respawn (0 = the manifest's, 1000)")
      ("max-agent-steps", from_def(&def.max_agent_steps), "an agent-episode times out after this many steps")
      ("hard-stop", from_def(&def.hard_stop_steps), "an env episode is cut after this many steps")
      ("wreck-steps", from_def(&def.wreck_steps), "steps a crashed, out or timed-out car stays as an obstacle")
      ("neighbour-radius", from_def(&def.neighbour_radius_m), "neighbourhood radius in metres (strictly within, centre to centre)")
      ("friction-mu", from_def(&def.vehicle.friction_mu)->notifier([](double mu) {
         if (!(mu >= 0 && mu <= 2)) {  // also refuses nan; inf is > 2
           std::ostringstream got;
           got << mu;
           throw InputError("--friction-mu must be 0 (off) or a tyre friction coefficient in (0, 2], got " + got.str());
         }
       }), "tyre friction coefficient: caps braking, throttle and cornering at mu x 9.81 m/s^2, so a car steering harder than its tyres hold follows a wider arc (0 = off, the pure kinematic model; 0.9 = MetaDrive's wheel_friction)")
      ("max-brake", from_def(&def.vehicle.max_brake_mps2)->notifier([](double b) {
         if (!(b > 0 && b <= 100)) throw InputError("--max-brake must be a deceleration in (0, 100] m/s^2, got " + number_text(b));
       }), "deceleration at full brake, m/s^2 (reached at |acceleration| >= --brake-knee); MetaDrive's car brakes at ~17.7")
      ("brake-knee", from_def(&def.vehicle.brake_knee)->notifier([](double k) {
         if (!(k > 0 && k <= 1)) throw InputError("--brake-knee must be in (0, 1] (1 = a brake linear in |acceleration|), got " + number_text(k));
       }), "|acceleration| action from which the brake is saturated: deceleration = max-brake x min(1, |a| / knee); 1 = linear, MetaDrive ~0.65")
      ("coast-decel", from_def(&def.vehicle.coast_decel_mps2)->notifier([](double c) {
         if (!(c >= 0 && c <= 10)) throw InputError("--coast-decel must be a deceleration in [0, 10] m/s^2 (0 = the car holds its speed), got " + number_text(c));
       }), "deceleration at acceleration = 0 exactly (no engine force), m/s^2: MetaDrive's rolling friction is 0.36; 0 = the car holds its speed")
      ("background-vph", from_def(&def.background_vph), "SUMO-driven background traffic in vehicles per hour per spawn lane (0 = off)")
      ("sumo-option", po::value(&sumo_options)->composing(), "an option passed to SUMO verbatim, repeatable, e.g. --sumo-option=--fcd-output=fcd.xml; options the testbed owns are refused: "
       "--remote-port, --num-clients, --step-length, --begin, --end, --seed, --random, --save-configuration, --save-template, "
       "--save-schema, --configuration-file, --net-file");
}

void check_db_path(const std::string& db_path) {
  if (db_path.empty()) throw InputError("--db must name a file");
  if (std::filesystem::is_directory(db_path)) {
    throw InputError("--db '" + db_path + "' is a directory; name the SQLite file inside it, e.g. " +
                     (std::filesystem::path(db_path) / "runs.sqlite").string());
  }
  const auto dir = std::filesystem::path(db_path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir)) {
    throw InputError("--db directory '" + dir.string() + "' does not exist; create it or pick another path");
  }
}

RunInfo make_run_info(const std::string& command, const World& world, const std::string& config_ini, std::uint64_t seed,
                      const std::string& attack) {
  RunInfo info;
  info.command = command;
  info.scenario = world.scenario->manifest().name;
  info.config_ini = "[" + command + "]\n" + config_ini;
  info.seed = seed;
  info.git_commit = git_commit();
  info.sumo_version = world.bridge->sumo_version();
  info.attack = attack;
  info.net_hash = net_file_hash(world.scenario->manifest().net_file);
#ifdef STARLING_WITH_TORCH
  info.torch_version = torch_version();  // the build's LibTorch, recorded for every command
#endif
  return info;
}

std::string git_commit() { return STARLING_GIT_COMMIT; }

std::string net_file_hash(const std::filesystem::path& net_file) {
  std::ifstream in(net_file, std::ios::binary);
  if (!in) throw InputError("cannot read the net " + net_file.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes.str())));
  return buf;
}

}  // namespace starling::cli
