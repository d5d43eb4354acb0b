// cli: `starling train` (victim training with the attacker in the loop) and `starling eval`
// (a trained checkpoint's outcomes, with or without an attacker). Built with the learning layer.
#ifdef STARLING_WITH_TORCH
#include "cli/attack_options.hpp"
#include "cli/commands.hpp"
#include "cli/summary.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "learn/checkpoint_info.hpp"
#include "learn/trainer.hpp"
#include "seam/attacked_env.hpp"
#include "store/run_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

namespace starling::cli {
namespace {

// One process at a time trains with a checkpoint (and so owns its run): an exclusive flock on
// `<checkpoint>.lock`, held for the life of the process. The kernel drops it when the process
// dies, SIGKILL included. The file holds the owner's pid, for the refusal message; it is never
// deleted (deleting a lock file others may have open would let two processes hold "the" lock).
class CheckpointLock {
 public:
  // suffix ".lock": training (one trainer per run); ".eval.lock": a sweep's eval of the checkpoint
  // (so `sweep --status` tells a running eval from a killed one).
  explicit CheckpointLock(const std::string& checkpoint, const std::string& suffix = ".lock",
                          const char* what = "starling train") : path_(checkpoint + suffix) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError("cannot open the lock file " + path_ + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char buf[32] = {};
      const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK) {
        const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
        throw InputError("checkpoint " + checkpoint + " is in use by another " + what + " process (pid " + pid +
                         ", lock " + path_ + "); one process at a time may " + (suffix == ".lock" ? "train" : "evaluate") +
                         " a run: wait for it to end, or stop it");
      }
      throw InputError("cannot lock " + path_ + ": " + std::strerror(err));
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      // The lock holds without the pid; only the refusal message of another process loses it.
    }
  }
  ~CheckpointLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  CheckpointLock(const CheckpointLock&) = delete;
  CheckpointLock& operator=(const CheckpointLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// What --resume refuses: a stored run whose settings differ from this invocation's in anything
// but the budget (which may only grow). Lists every difference with both values. Returns the
// configuration to store for the resumed run: this invocation's, followed by the stored one's
// comment lines and, when the budget grew, one saying so (a run whose budget grew at a
// non-checkpoint iteration, or with lr annealing, is not what a fresh run of the new budget
// records, and its config_ini must say so).
std::string check_resume_matches(const StoredRun& run, std::int64_t run_id, const RunInfo& info, int iteration) {
  std::vector<std::string> diffs = config_differences(run.config_ini, info.config_ini, {"env-steps"});
  // The run's columns, for a stored config_ini that does not say (named once: a setting the
  // configuration already reported is not repeated).
  auto column = [&](const char* name, const char* option, const std::string& stored, const std::string& given) {
    const std::string reported = std::string("--") + option + ":";
    for (const std::string& d : diffs) {
      if (d.rfind(reported, 0) == 0) return;
    }
    if (stored != given) {
      diffs.push_back(std::string("runs.") + name + ": the run has '" + stored + "', this invocation '" + given + "'");
    }
  };
  column("seed", "seed", std::to_string(run.seed), std::to_string(info.seed));
  column("attack", "attack", run.attack, info.attack);
  column("algorithm", "algo", run.algorithm, info.algorithm);
  column("scenario", "scenario", run.scenario, info.scenario);
  // The budget: stored and given as integers; a stored budget this build cannot read counts as 0.
  const long long had = config_integer(run.config_ini, "env-steps").value_or(0),
                  now = config_integer(info.config_ini, "env-steps").value_or(0);
  if (now < had) {
    diffs.push_back("--env-steps: the run has '" + std::to_string(had) + "', this invocation '" + std::to_string(now) +
                    "' (the budget may only grow)");
  }
  if (diffs.empty()) {
    std::string out = info.config_ini;
    std::istringstream in(run.config_ini);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# ", 0) == 0) out += line + "\n";
    }
    if (now != had) {
      out += "# resumed at iteration " + std::to_string(iteration) + " with env-steps grown from " + std::to_string(had) +
             " to " + std::to_string(now) + "\n";
    }
    return out;
  }
  std::string msg = "--resume: run " + std::to_string(run_id) +
                    " was started with other settings; resume it with the same ones (only --env-steps may grow):";
  for (const std::string& d : diffs) msg += "\n  - " + d;
  throw InputError(msg);
}

bool network_row(const SettingInfo& s) { return s.key == "hidden" || s.key == "layers"; }
bool not_network_row(const SettingInfo& s) { return !network_row(s); }

// The network's shape and precision: train sets them, eval must name the checkpoint's.
void add_network_options(po::options_description& desc, learn::PpoDef& ppo, std::string& precision) {
  desc.add_options()
      ("precision", po::value(&precision)->default_value(precision),
       "compute precision of the networks: fp32, bf16 (hidden layers in bfloat16 on the CPU's AMX / AVX512-BF16 units; "
       "weights, optimiser, heads, losses, GAE and statistics stay fp32) or auto (bf16 where the CPU has such a unit, "
       "else fp32); the choice and why go to runs.precision");
  add_settings(desc, ppo, network_row);
}
}  // namespace

int train_command(const std::vector<std::string>& args) {
  return guarded("train", [&]() -> int {
    EnvDef env_def;
    TrainDef train;
    std::string scenario_dir, algo(to_string(train.algorithm)), db_path = "results/train.sqlite",
                checkpoint_dir = "results/checkpoints", run_name;
    std::string precision(to_string(train.precision));
    std::vector<std::string> sumo_options;
    bool resume = false, dry_run = false;
    AttackFlags attack;
    FlagSections flags;
    flags.section("Run").add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("algo", po::value(&algo)->default_value(algo), ("victim algorithm: " + learn::algorithm_names()).c_str())
        ("resume", po::bool_switch(&resume),
         "continue the run of --checkpoint-dir/latest-<algo>.ckpt in --db (same run_id; a killed, interrupted, failed or "
         "completed run); every other setting must equal the run's, --env-steps may grow")
        ("dry-run", po::bool_switch(&dry_run), "check the settings and the scenario's manifest, start and write nothing, exit 0 when they hold");
    add_settings(flags.section("Training loop"), train);
    add_environment_options(flags.section("Scenario and environment"), env_def, scenario_dir, sumo_options);
    add_attack_options(flags.section("Attacker"), attack);
    add_settings(flags.section("PPO (every algorithm)"), train.ppo, not_network_row);
    add_settings(flags.section("CoPO (--algo copo only)"), train.lcf);
    add_network_options(flags.section("Network and precision"), train.ppo, precision);
    flags.section("Output").add_options()
        ("db", from_def(&db_path), "SQLite run store")
        ("checkpoint-dir", from_def(&checkpoint_dir), "folder of the latest-<algo>.ckpt checkpoint")
        ("run-name", from_def(&run_name), "a name recorded with the run (runs.run_name); `starling sweep` names its runs");
    po::options_description& desc = flags.all();
    po::variables_map vm;
    const std::string usage =
        "usage: starling train --scenario DIR [--algo ippo|ippo-local|mfpo|copo] [--attack ...]\n"
        "                      [--env-steps N] [--seed K] [--db FILE] [--checkpoint-dir DIR] [--resume]\n\n"
        "Trains one policy shared by all agents while the attacker (if any) poisons the targets' actions.\n"
        "One process at a time trains with a checkpoint (lock file <checkpoint>.lock). SIGTERM, SIGINT or\n"
        "SIGHUP stop at the next env step: the finished iterations stay recorded, the run is marked\n"
        "'interrupted' and the process exits 128 + signal; --resume continues it from its last checkpoint\n"
        "(iteration 0 at the latest). Each default is the setting's own (its row in src/learn/settings.hpp,\n"
        "src/learn/trainer.hpp, src/env, src/attack); 0 for --agents and --horizon means the scenario\n"
        "manifest's value.";
    if (!parse_with_config("train", usage, args, flags, nullptr, vm)) return 0;
    const std::string config_ini = resolved_config_ini(desc, vm);
    train.algorithm = learn::parse_algorithm(algo);
    train.seed = env_def.seed;
    const learn::ResolvedPrecision chosen = learn::resolve_precision(precision);
    train.precision = chosen.precision;
    // Every setting against its range before anything starts (a learning rate of inf or 1e300
    // would otherwise start a run that fails at its first update).
    train.validate(setting_flag);
    env_def.validate_settings(setting_flag);
    if (dry_run) {  // what can be checked without starting SUMO
      check_attack_flags(attack);
      read_manifest(scenario_dir);
      return 0;
    }
    check_db_path(db_path);
    const std::string latest = (std::filesystem::path(checkpoint_dir) / ("latest-" + algo + ".ckpt")).string();
    train.checkpoint_path = latest;
    std::unique_ptr<CheckpointLock> lock;
    if (resume) {
      if (!std::filesystem::exists(latest)) throw InputError("--resume: no checkpoint " + latest + " to continue from");
      if (!std::filesystem::exists(db_path)) {
        throw InputError("--resume: database " + db_path + " does not exist; pass the --db the run was started with");
      }
      train.resume_path = latest;
      // Taken before the checkpoint is read, so no other process rewrites it under this one.
      lock = std::make_unique<CheckpointLock>(latest);
    }
    World world = open_world(scenario_dir, env_def, sumo_options);
    auto attacker = make_attacker(attack, world.env->agents(), world.env->max_spawns(), env_def.seed);
    AttackedEnv seam(*world.env, attacker.get());
    Trainer trainer(seam, train, nullptr);  // loads the checkpoint first: a bad one writes nothing
    const TrainProgress start = trainer.progress();
    if (resume) {
      if (start.run_id < 0) throw InputError("--resume: checkpoint " + latest + " names no run (written by an older build)");
      if (trainer.done()) {
        throw InputError("--resume: run " + std::to_string(start.run_id) + " already completed its " +
                         std::to_string(trainer.total_iterations()) + " iterations; raise --env-steps to train on");
      }
    }
    RunInfo info = make_run_info("train", world, config_ini, env_def.seed, attack.action);
    info.algorithm = algo;
    info.run_name = run_name;
    info.precision = chosen.record;
    if (!resume) {
      std::filesystem::create_directories(checkpoint_dir);
      lock = std::make_unique<CheckpointLock>(latest);
    }
    RunStore store(db_path);
    if (resume) {
      // Nothing is written unless the stored run is this invocation's in every setting but the budget.
      const std::optional<StoredRun> stored = store.find_run(start.run_id);
      if (stored && stored->command == "train") info.config_ini = check_resume_matches(*stored, start.run_id, info, start.iteration);
    }
    install_interrupt_handlers();  // from here a signal ends the run 'interrupted'
    std::int64_t run_id = -1;
    if (resume) {
      // The resumed process continues the same run: the run row is set running again (its
      // config_ini now holds this invocation's budget) and the rows recorded after the
      // checkpoint (by a process killed or interrupted before its next one) are dropped.
      store.resume_run(start.run_id, algo, start.iteration, start.env_episode, info.config_ini);
      run_id = start.run_id;
      std::cerr << "resuming run " << run_id << " at iteration " << start.iteration << "/" << trainer.total_iterations()
                << " (" << start.env_steps << " env steps)\n";
    } else {
      run_id = store.begin_run(info);
    }
    trainer.set_store(&store);
    const bool tty = isatty(STDERR_FILENO);
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t total_steps = static_cast<std::int64_t>(trainer.total_iterations()) * train.env_steps_per_iteration;
    try {
      // A fresh run's checkpoint of iteration 0, so that a run stopped before its first scheduled
      // checkpoint can be resumed too (and records what an uninterrupted run does). Inside the
      // try: a checkpoint that cannot be written ends the run 'failed' with the reason.
      if (!resume) trainer.save_checkpoint(latest);
      trainer.run([&](const IterationRecord& it) {
        // Time left from this process's own pace (a resumed run's earlier iterations took no
        // time here), over the iterations still to run (the last one is a whole iteration too).
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const int done_here = it.iteration - start.iteration;
        const double left = secs / std::max(done_here, 1) * (trainer.total_iterations() - it.iteration);
        char line[256];
        std::snprintf(line, sizeof line,
                      "iter %d/%d  env steps %lld/%lld  success %.3f crash %.3f out %.3f  %.0f agent-steps/s  %.0f s left",
                      it.iteration, trainer.total_iterations(), static_cast<long long>(it.env_steps),
                      static_cast<long long>(total_steps), it.success_rate, it.crash_rate, it.out_rate,
                      it.agent_steps_per_s, std::max(left, 0.0));
        // A terminal gets one line rewritten in place (\r, then erase to its end); a pipe or file
        // one line per iteration.
        std::cerr << (tty ? "\r" : "") << line << (tty ? "\033[K" : "\n") << std::flush;
      });
      if (tty) std::cerr << "\n";
      store.end_run(RunStatus::Completed);
    } catch (const Interrupted& e) {
      if (tty) std::cerr << "\n";
      const std::string msg = std::string(e.what()) + "; resume with `starling train --resume` from the checkpoint " + latest;
      store.end_run(RunStatus::Interrupted, msg);
      std::cerr << "starling train: " << msg << " (run " << run_id << " recorded as interrupted in " << db_path << ")\n";
      return 128 + e.signal();
    } catch (const std::exception& e) {
      if (tty) std::cerr << "\n";
      store.end_run(RunStatus::Failed, exception_text(e));
      throw;
    }
    std::cout << "run " << run_id << " trained " << algo << " on " << info.scenario << " (attack " << attack.action
              << "); checkpoint " << latest << "; records in " << db_path << "\n";
    if (attacker) print_exposure(std::cout, db_path, run_id, attack.def.threshold, attack.def.radius_m, attack.action == "benign");
    return 0;
  });
}

int eval_command(const std::vector<std::string>& args) {
  return guarded("eval", [&]() -> int {
    EnvDef env_def;
    TrainDef train;
    std::string scenario_dir, algo, db_path = "results/eval.sqlite", checkpoint, run_name;
    std::string precision(to_string(train.precision));
    std::vector<std::string> sumo_options;
    int episodes = 5;
    bool sample = false, record_trajectories = false;
    AttackFlags attack;
    FlagSections flags;
    flags.section("Run").add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("checkpoint", po::value(&checkpoint)->required(), "checkpoint written by `starling train`")
        ("algo", po::value(&algo), "optional: the checkpoint's algorithm (ippo, ippo-local, mfpo, copo) is read from the "
         "checkpoint; when given it must be that one")
        ("episodes", from_def(&episodes), "env episodes to evaluate (>= 1)")
        ("sample", po::bool_switch(&sample), "sample actions instead of the policy's mean action");
    add_environment_options(flags.section("Scenario and environment"), env_def, scenario_dir, sumo_options);
    add_attack_options(flags.section("Attacker"), attack);
    add_network_options(flags.section("Network and precision (the checkpoint's)"), train.ppo, precision);
    flags.section("Output").add_options()
        ("record-trajectories", po::bool_switch(&record_trajectories),
         "store every car's pose, speed, executed action and attack flags per step in the trajectories table "
         "(for `starling replay`; about 100 bytes per car and step)")
        ("db", from_def(&db_path), "SQLite run store")
        ("run-name", from_def(&run_name), "a name recorded with the run (runs.run_name); `starling sweep` names its evals after their train runs");
    po::options_description& desc = flags.all();
    po::variables_map vm;
    const std::string usage = "usage: starling eval --checkpoint FILE --scenario DIR [--episodes N] [--attack ...]\n\n"
                              "Plays whole env episodes with a trained policy (its mean action) and records the outcomes.\n"
                              "SIGTERM, SIGINT or SIGHUP stop it at the next env step: the agent-episodes that ended are\n"
                              "recorded, the run is marked 'interrupted' and the process exits 128 + signal.";
    if (!parse_with_config("eval", usage, args, flags, nullptr, vm)) return 0;
    if (episodes < 1) throw InputError("--episodes must be at least 1, got " + std::to_string(episodes));
    if (!std::filesystem::exists(checkpoint)) throw InputError("--checkpoint '" + checkpoint + "' does not exist");
    // The algorithm is the checkpoint's; --algo, when given, only has to agree with it.
    if (vm.count("algo")) learn::parse_algorithm(algo);
    const std::string stored_algo = learn::checkpoint_algorithm(checkpoint);
    if (vm.count("algo") && algo != stored_algo) {
      throw InputError("--algo " + algo + " does not match checkpoint " + checkpoint + ", which holds a " + stored_algo +
                       " policy; drop --algo (eval reads it from the checkpoint) or pass --algo " + stored_algo);
    }
    algo = stored_algo;
    vm.insert({"algo", po::variable_value(algo, false)});  // runs.config_ini names the algorithm either way
    const std::string config_ini = resolved_config_ini(desc, vm);
    train.algorithm = learn::parse_algorithm(algo);
    train.seed = env_def.seed;
    const learn::ResolvedPrecision chosen = learn::resolve_precision(precision);
    train.precision = chosen.precision;
    train.resume_path = checkpoint;
    train.validate(setting_flag);
    env_def.validate_settings(setting_flag);
    check_db_path(db_path);
    World world = open_world(scenario_dir, env_def, sumo_options);
    auto attacker = make_attacker(attack, world.env->agents(), world.env->max_spawns(), env_def.seed);
    AttackedEnv seam(*world.env, attacker.get());
    Trainer trainer(seam, train, nullptr);
    RunStore store(db_path);
    RunInfo info = make_run_info("eval", world, config_ini, env_def.seed, attack.action);
    info.algorithm = algo;
    info.run_name = run_name;
    if (record_trajectories) {
      seam.set_trajectory_sink([&](std::span<const TrajectoryRecord> rows) {
        for (const TrajectoryRecord& r : rows) store.add(r);
      });
    }
    info.precision = chosen.record;
    // A sweep's eval (it names the run) holds <checkpoint>.eval.lock while it runs.
    std::optional<CheckpointLock> eval_lock;
    if (!run_name.empty()) eval_lock.emplace(checkpoint, ".eval.lock", "starling eval");
    install_interrupt_handlers();  // from here a signal ends the run 'interrupted'
    const std::int64_t run_id = store.begin_run(info);
    OutcomeTally victims, targets;
    try {
      for (const AgentEpisodeRecord& rec : trainer.evaluate(episodes, !sample, &store)) {
        (rec.is_target ? targets : victims).add(rec.outcome);
      }
      store.end_run(RunStatus::Completed);
    } catch (const Interrupted& e) {
      store.end_run(RunStatus::Interrupted, e.what());
      std::cerr << "starling eval: " << e.what() << "; run " << run_id << " recorded as interrupted in " << db_path << "\n";
      return 128 + e.signal();
    } catch (const std::exception& e) {
      store.end_run(RunStatus::Failed, exception_text(e));
      throw;
    }
    std::cout << "run " << run_id << " evaluated " << checkpoint << " on " << info.scenario << " (attack " << attack.action << ")\n";
    print_summary(std::cout, victims, targets, attacker != nullptr);
    if (attacker) print_exposure(std::cout, db_path, run_id, attack.def.threshold, attack.def.radius_m, attack.action == "benign");
    std::cout << "recorded in " << db_path << " (run_id " << run_id << "); `starling runs --db " << db_path << " --run "
              << run_id << "` lists its env episodes\n";
    return 0;
  });
}

}  // namespace starling::cli
#endif
