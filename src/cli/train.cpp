// cli: `starling train` (victim training with the attacker in the loop) and `starling eval`
// (a trained checkpoint's outcomes, with or without an attacker). Built with the learning layer.
#ifdef STARLING_WITH_TORCH
#include "cli/attack_options.hpp"
#include "cli/commands.hpp"
#include "cli/summary.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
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
  explicit CheckpointLock(const std::string& checkpoint) : path_(checkpoint + ".lock") {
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
        throw InputError("checkpoint " + checkpoint + " is in use by another starling train process (pid " + pid +
                         ", lock " + path_ + "); one process at a time may train a run: wait for it to end, or stop it");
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
  auto budget = [](const std::string& ini) -> long long {
    const std::string key = "\nenv-steps = ";
    const std::string text = "\n" + ini;
    const auto p = text.find(key);
    if (p == std::string::npos) return 0;
    try {
      return std::stoll(text.substr(p + key.size()));
    } catch (const std::exception&) {
      return 0;
    }
  };
  const long long had = budget(run.config_ini), now = budget(info.config_ini);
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

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Every numeric training flag against its range, before anything starts (a learning rate of inf
// or 1e300 would otherwise start a run that fails at its first update).
void check_train_flags(const TrainDef& t) {
  const auto bad = [](const std::string& flag, const std::string& want, const std::string& got) {
    throw InputError(flag + " must be " + want + ", got " + got);
  };
  if (t.total_env_steps < 1) bad("--env-steps", "at least 1", std::to_string(t.total_env_steps));
  if (t.env_steps_per_iteration < 1) bad("--steps-per-iteration", "at least 1", std::to_string(t.env_steps_per_iteration));
  if (t.env_steps_per_iteration > 1'000'000) bad("--steps-per-iteration", "at most 1000000", std::to_string(t.env_steps_per_iteration));
  if (!(t.ppo.lr > 0 && t.ppo.lr <= 1)) bad("--lr", "a learning rate in (0, 1]", number_text(t.ppo.lr));
  if (t.ppo.minibatch < 2) bad("--minibatch", "at least 2", std::to_string(t.ppo.minibatch));
  if (t.ppo.epochs < 1 || t.ppo.epochs > 1000) bad("--epochs", "in 1..1000", std::to_string(t.ppo.epochs));
  if (!(t.ppo.clip > 0 && t.ppo.clip <= 10)) bad("--clip", "a ratio clip in (0, 10]", number_text(t.ppo.clip));
  if (!(t.ppo.max_grad_norm >= 0) || !std::isfinite(t.ppo.max_grad_norm)) {
    bad("--max-grad-norm", "a finite norm >= 0 (0 = off)", number_text(t.ppo.max_grad_norm));
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (t.torch_threads < 0 || t.torch_threads > cores) {
    bad("--torch-threads", "in 0..the machine's " + std::to_string(cores) + " hardware threads (0 = LibTorch's default)",
        std::to_string(t.torch_threads));
  }
  if (t.checkpoint_every < 0) bad("--checkpoint-every", "at least 0", std::to_string(t.checkpoint_every));
}
}  // namespace

int train_command(const std::vector<std::string>& args) {
  return guarded("train", [&]() -> int {
    EnvDef env_def;
    TrainDef train;
    std::string scenario_dir, algo = "ippo", db_path, checkpoint_dir, run_name;
    std::vector<std::string> sumo_options;
    bool resume = false, dry_run = false;
    AttackFlags attack;
    po::options_description desc("Options (each can also be set as `name = value` in the --config INI file)");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("algo", po::value(&algo)->default_value("ippo"), "victim algorithm: ippo, ippo-local, mfpo, copo")
        ("env-steps", po::value(&train.total_env_steps)->default_value(1'000'000), "training budget in env steps (each carries every live agent's sample)")
        ("steps-per-iteration", po::value(&train.env_steps_per_iteration)->default_value(1024), "env steps collected per PPO update")
        ("lr", po::value(&train.ppo.lr)->default_value(3e-4), "Adam learning rate, in (0, 1]")
        ("lr-anneal", po::bool_switch(&train.ppo.lr_anneal), "decay the learning rate linearly to 0")
        ("minibatch", po::value(&train.ppo.minibatch)->default_value(512), "agent transitions per minibatch")
        ("epochs", po::value(&train.ppo.epochs)->default_value(5), "passes over each rollout")
        ("clip", po::value(&train.ppo.clip)->default_value(0.2), "PPO surrogate ratio clip (RLlib's TF default, which CoPO used: 0.3)")
        ("max-grad-norm", po::value(&train.ppo.max_grad_norm)->default_value(0.5), "global gradient-norm clip; 0 = off (RLlib's default)")
        ("obs-norm", po::value(&train.ppo.normalize_obs)->default_value(false), "running mean/variance observation normaliser: true or false (RLlib's default, NoFilter, is false)")
        ("torch-threads", po::value(&train.torch_threads)->default_value(1), "LibTorch threads, 0..the machine's hardware threads (1 = reproducible, 0 = LibTorch's default)")
        ("db", po::value(&db_path)->default_value("results/train.sqlite"), "SQLite run store")
        ("checkpoint-dir", po::value(&checkpoint_dir)->default_value("results/checkpoints"), "folder of the latest-<algo>.ckpt checkpoint")
        ("checkpoint-every", po::value(&train.checkpoint_every)->default_value(10), "iterations between checkpoints (0 = only at the end); each checkpoint ends the env episode in progress")
        ("resume", po::bool_switch(&resume),
         "continue the run of --checkpoint-dir/latest-<algo>.ckpt in --db (same run_id; a killed, interrupted, failed or "
         "completed run); every other setting must equal the run's, --env-steps may grow")
        ("run-name", po::value(&run_name)->default_value(""), "a name recorded with the run (runs.run_name); `starling sweep` names its runs")
        ("dry-run", po::bool_switch(&dry_run), "check the settings and the scenario's manifest, start and write nothing, exit 0 when they hold");
    add_environment_options(desc, env_def, scenario_dir, sumo_options);
    add_attack_options(desc, attack);
    po::variables_map vm;
    const std::string usage =
        "usage: starling train --scenario DIR --algo ippo|ippo-local|mfpo|copo [--attack ...] --env-steps N --seed K\n"
        "                      --db FILE --checkpoint-dir DIR [--resume]\n\n"
        "Trains one policy shared by all agents while the attacker (if any) poisons the targets' actions.\n"
        "One process at a time trains with a checkpoint (lock file <checkpoint>.lock). SIGTERM, SIGINT or SIGHUP stop\n"
        "at the next env step: the finished iterations stay recorded, the run is marked 'interrupted' and the process\n"
        "exits 128 + signal; --resume continues it from its last checkpoint (iteration 0 at the latest).";
    if (!parse_with_config("train", usage, args, desc, nullptr, vm)) return 0;
    const std::string config_ini = resolved_config_ini(desc, vm);
    train.algorithm = learn::parse_algorithm(algo);
    train.seed = env_def.seed;
    train.neighbour_radius_m = env_def.neighbour_radius_m;
    check_train_flags(train);
    if (dry_run) {  // what can be checked without starting SUMO
      train.validate();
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
    train.validate();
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
    // A fresh run's checkpoint of iteration 0, so that a run stopped before its first scheduled
    // checkpoint can be resumed too (and records what an uninterrupted run does).
    if (!resume) trainer.save_checkpoint(latest);
    const bool tty = isatty(STDERR_FILENO);
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t total_steps = static_cast<std::int64_t>(trainer.total_iterations()) * train.env_steps_per_iteration;
    try {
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
      store.end_run(RunStatus::Failed, e.what());
      throw;
    }
    std::cout << "run " << run_id << " trained " << algo << " on " << info.scenario << " (attack " << attack.action
              << "); checkpoint " << latest << "; records in " << db_path << "\n";
    return 0;
  });
}

int eval_command(const std::vector<std::string>& args) {
  return guarded("eval", [&]() -> int {
    EnvDef env_def;
    TrainDef train;
    std::string scenario_dir, algo = "ippo", db_path, checkpoint, run_name;
    std::vector<std::string> sumo_options;
    int episodes = 5;
    bool sample = false;
    AttackFlags attack;
    po::options_description desc("Options (each can also be set as `name = value` in the --config INI file)");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("checkpoint", po::value(&checkpoint)->required(), "checkpoint written by `starling train`")
        ("algo", po::value(&algo)->default_value("ippo"), "the checkpoint's algorithm: ippo, ippo-local, mfpo, copo")
        ("episodes", po::value(&episodes)->default_value(5), "env episodes to evaluate (>= 1)")
        ("sample", po::bool_switch(&sample), "sample actions instead of the policy's mean action")
        ("db", po::value(&db_path)->default_value("results/eval.sqlite"), "SQLite run store")
        ("run-name", po::value(&run_name)->default_value(""), "a name recorded with the run (runs.run_name); `starling sweep` names its evals after their train runs");
    add_environment_options(desc, env_def, scenario_dir, sumo_options);
    add_attack_options(desc, attack);
    po::variables_map vm;
    const std::string usage = "usage: starling eval --checkpoint FILE --algo A --scenario DIR [--episodes N] [--attack ...]\n\n"
                              "Plays whole env episodes with a trained policy (its mean action) and records the outcomes.\n"
                              "SIGTERM, SIGINT or SIGHUP stop it at the next env step: the agent-episodes that ended are\n"
                              "recorded, the run is marked 'interrupted' and the process exits 128 + signal.";
    if (!parse_with_config("eval", usage, args, desc, nullptr, vm)) return 0;
    const std::string config_ini = resolved_config_ini(desc, vm);
    if (episodes < 1) throw InputError("--episodes must be at least 1, got " + std::to_string(episodes));
    if (!std::filesystem::exists(checkpoint)) throw InputError("--checkpoint '" + checkpoint + "' does not exist");
    train.algorithm = learn::parse_algorithm(algo);
    train.seed = env_def.seed;
    train.neighbour_radius_m = env_def.neighbour_radius_m;
    train.resume_path = checkpoint;
    check_db_path(db_path);
    World world = open_world(scenario_dir, env_def, sumo_options);
    auto attacker = make_attacker(attack, world.env->agents(), world.env->max_spawns(), env_def.seed);
    AttackedEnv seam(*world.env, attacker.get());
    Trainer trainer(seam, train, nullptr);
    RunStore store(db_path);
    RunInfo info = make_run_info("eval", world, config_ini, env_def.seed, attack.action);
    info.algorithm = algo;
    info.run_name = run_name;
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
      store.end_run(RunStatus::Failed, e.what());
      throw;
    }
    std::cout << "run " << run_id << " evaluated " << checkpoint << " on " << info.scenario << " (attack " << attack.action << ")\n";
    print_summary(std::cout, victims, targets, attacker != nullptr);
    return 0;
  });
}

}  // namespace starling::cli
#endif
