// cli: `starling simulate`, scripted drivers (optionally attacked) through a scenario, every
// agent-episode recorded in the run store, and a success/crash/out/timeout summary at the end.
#include "cli/attack_options.hpp"
#include "cli/commands.hpp"
#include "cli/summary.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "drivers/drivers.hpp"
#include "seam/attacked_env.hpp"
#include "store/run_store.hpp"

#include <chrono>
#include <iostream>

namespace starling::cli {

int simulate_command(const std::vector<std::string>& args) {
  return guarded("simulate", [&]() -> int {
    EnvDef env_def;
    std::string scenario_dir, driver_name = "lane-keeper", db_path = kDefaultDb, run_name;
    std::vector<std::string> sumo_options;
    int episodes = 1;
    bool quiet = false, record_trajectories = false;
    AttackFlags attack;
    FlagSections flags;
    flags.section("Run").add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("driver", from_def(&driver_name), "scripted driver of every agent: random, idle, lane-keeper (follows its lane, keeps its gap, yields at junction and ring entries)")
        ("episodes", from_def(&episodes), "env episodes to run (>= 1)")
        ("quiet,q", po::bool_switch(&quiet), "no per-episode progress lines");
    add_environment_options(flags.section("Scenario and environment"), env_def, scenario_dir, sumo_options);
    add_attack_options(flags.section("Attacker"), attack);
    flags.section("Output").add_options()
        ("db", from_def(&db_path), "SQLite run store the run is recorded in (created if missing; the same default for every command)")
        ("run-name", from_def(&run_name), "a name recorded with the run (runs.run_name; `starling runs` lists it)")
        ("record-trajectories", po::bool_switch(&record_trajectories),
         "store every car's pose, speed, executed action and attack flags per step in the trajectories table "
         "(for `starling replay`; about 100 bytes per car and step)");
    po::options_description& desc = flags.all();
    po::variables_map vm;
    const std::string usage =
        "usage: starling simulate --scenario DIR [--driver random|idle|lane-keeper] [--episodes N]\n"
        "                         [--seed K] [--db FILE] [--run-name NAME] [--sumo-option=--fcd-output=x.xml]\n"
        "                         [--attack random|anti-correlated|human-like ...]\n\n"
        "Drives every agent of the scenario with a scripted driver for N env episodes, optionally with an\n"
        "attacker controlling target cars, records every agent-episode in the run store and prints the\n"
        "outcome rates. SIGTERM, SIGINT or SIGHUP stop it at the next env step: the agent-episodes that\n"
        "ended are recorded, the run is marked 'interrupted' and the process exits 128 + signal.";
    if (!parse_with_config("simulate", usage, args, flags, nullptr, vm)) return 0;
    if (episodes < 1) throw InputError("--episodes must be at least 1, got " + std::to_string(episodes));
    env_def.validate_settings(setting_flag);
    const std::string config_ini = resolved_config_ini(desc, vm);
    auto driver = make_driver(driver_name, env_def.seed);
    World world = open_world(scenario_dir, env_def, sumo_options);
    Environment& env = *world.env;
    auto attacker = make_attacker(attack, env.agents(), env.max_spawns(), env_def.seed);
    check_db_path(db_path);

    RunStore store(db_path);
    RunInfo info = make_run_info("simulate", world, config_ini, env_def.seed, attack.action);
    info.run_name = run_name;
    // From here a SIGTERM, SIGINT or SIGHUP stops the loop at the next env step: what was
    // computed is flushed and the run ends 'interrupted'.
    install_interrupt_handlers();
    const std::int64_t run_id = store.begin_run(info);
    OutcomeTally victims, targets;
    try {
      AttackedEnv seam(env, attacker.get());
      if (record_trajectories) {
        seam.set_trajectory_sink([&](std::span<const TrajectoryRecord> rows) {
          for (const TrajectoryRecord& r : rows) store.add(r);
        });
      }
      StepBatch batch;
      std::vector<Action> proposed(static_cast<std::size_t>(env.capacity())), recorded(proposed.size());
      const auto t0 = std::chrono::steady_clock::now();
      std::int64_t agent_steps = 0;
      for (int ep = 0; ep < episodes; ++ep) {
        OutcomeTally this_episode;
        seam.reset(ep, batch);
        while (!env.episode_done()) {
          if (const int sig = interrupt_signal()) {
            throw Interrupted(sig, "in env episode " + std::to_string(ep) + " at step " + std::to_string(env.step_count()));
          }
          for (int r = 0; r < env.capacity(); ++r) agent_steps += batch.alive[r];
          driver->act(env, batch, proposed);
          seam.step(proposed, batch, recorded);
          for (const AgentEpisodeRecord& rec : seam.finished()) {
            store.add(rec);
            (rec.is_target ? targets : victims).add(rec.outcome);
            if (!rec.is_target) this_episode.add(rec.outcome);
          }
          for (const AttackStepRecord& rec : seam.attack_log()) store.add(rec);
        }
        store.flush();
        if (!quiet) {
          const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::cerr << episode_line(ep + 1, episodes, ep, env.step_count(), this_episode, attacker != nullptr) << "  "
                    << static_cast<long long>(static_cast<double>(agent_steps) / std::max(secs, 1e-9)) << " agent-steps/s\n";
        }
      }
      store.end_run(RunStatus::Completed);
    } catch (const Interrupted& e) {
      store.end_run(RunStatus::Interrupted, e.what());
      std::cerr << "starling simulate: " << e.what() << "; run " << run_id << " recorded as interrupted in " << db_path
                << "\n";
      return 128 + e.signal();
    } catch (const std::exception& e) {
      store.end_run(RunStatus::Failed, exception_text(e));
      throw;
    }
    std::cout << "run " << run_id << " (" << info.scenario << ", driver " << driver_name << ", attack " << attack.action
              << ", " << episodes << " episode" << (episodes > 1 ? "s" : "") << ", seed " << env_def.seed << ")\n";
    print_summary(std::cout, victims, targets, attacker != nullptr);
    if (attacker) print_exposure(std::cout, db_path, run_id, attack.def.threshold, attack.def.radius_m, attack.action == "benign");
    std::cout << "recorded in " << db_path << " as run " << run_id << "; `starling runs --db " << db_path << " --run " << run_id
              << "` lists its env episodes (SQL: docs/results-schema.md)\n";
    return 0;
  });
}

}  // namespace starling::cli
