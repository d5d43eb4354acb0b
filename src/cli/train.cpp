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
#include "store/report_queries.hpp"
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
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

namespace starling::cli {
namespace {

namespace fs = std::filesystem;

// A --run-name is the folder of the run's checkpoints (--checkpoint-dir/NAME/): one plain folder
// name, and not one of the run-<id> folders of unnamed runs.
void check_run_name(const std::string& name) {
  if (name.empty()) return;
  if (name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw InputError("--run-name '" + name + "' must be one folder name (the run's checkpoints go to --checkpoint-dir/" +
                     "NAME/): no '/', not '.' or '..'");
  }
  if (name.size() > 4 && name.rfind("run-", 0) == 0 && name.find_first_not_of("0123456789", 4) == std::string::npos) {
    throw InputError("--run-name '" + name + "' is the checkpoint folder of unnamed run " + name.substr(4) +
                     " (run-<id>); pick another name");
  }
}

// The folder of a run's checkpoints: --checkpoint-dir/<run name>, or --checkpoint-dir/run-<id>
// for a run without a name.
fs::path run_folder(const std::string& checkpoint_dir, const std::string& run_name, std::int64_t run_id) {
  return fs::path(checkpoint_dir) / (run_name.empty() ? "run-" + std::to_string(run_id) : run_name);
}

// A fresh run never replaces another run's checkpoint: InputError when its folder already holds
// a latest-<algo>.ckpt (of any algorithm).
void check_folder_free(const fs::path& folder, const std::string& run_name) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("latest-", 0) != 0 || f.size() < 13 || f.compare(f.size() - 5, 5, ".ckpt") != 0) continue;
    if (!e.is_regular_file(ec)) continue;  // no checkpoint (a folder there makes the first write fail)
    if (!run_name.empty()) {
      throw InputError("run '" + run_name + "' already has a checkpoint, " + e.path().string() +
                       "; continue that run with --resume, or give this one another --run-name (a new run never "
                       "replaces another run's checkpoint)");
    }
    throw InputError(e.path().string() + " already exists (a checkpoint of a run of that id in another store, or in one "
                     "since deleted); pass --run-name NAME or another --checkpoint-dir, or remove " + folder.string() +
                     " (a new run never replaces another run's checkpoint)");
  }
}

// --keep-checkpoints K: the checkpoint just written to `latest` (of iteration `iteration`) is kept
// as iter-<N>-<algo>.ckpt too (a hard link, no second copy on disk) and all but the newest K of
// those are deleted; K = 0 keeps every one; K = 1 keeps none besides latest-<algo>.ckpt.
void keep_checkpoint(const fs::path& latest, const std::string& algo, int iteration, int keep) {
  if (keep == 1) return;
  const fs::path folder = latest.parent_path();
  std::string digits = std::to_string(iteration);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  const std::string tail = "-" + algo + ".ckpt";
  const fs::path kept = folder / ("iter-" + digits + tail);
  fs::remove(kept);
  std::error_code ec;
  fs::create_hard_link(latest, kept, ec);
  if (ec) fs::copy_file(latest, kept);  // a file system without hard links: a copy, the same bytes
  if (keep == 0) return;
  std::vector<std::pair<long long, fs::path>> all;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("iter-", 0) != 0 || f.size() <= 5 + tail.size() || f.compare(f.size() - tail.size(), tail.size(), tail) != 0) continue;
    const std::string n = f.substr(5, f.size() - 5 - tail.size());
    if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos) continue;
    all.emplace_back(std::stoll(n), e.path());
  }
  std::sort(all.begin(), all.end());
  for (std::size_t i = 0; i + static_cast<std::size_t>(keep) < all.size(); ++i) fs::remove(all[i].second);
}

// --log-csv FILE: the run's iterations table as it grows, one row per iteration, written and
// flushed as each iteration ends, under the column names CleanRL and RLlib users read
// (docs/learning.md, "Following a run").
constexpr const char* kCsvHeader =
    "iteration,global_step,env_steps,agent_steps,agent_episodes,episode_return_mean,success_rate,crash_rate,out_rate,"
    "timeout_rate,policy_loss,value_loss,entropy,approx_kl,clip_fraction,explained_variance,kl_coeff,lr,lcf_mean,"
    "lcf_std,agent_steps_per_s,time_elapsed_s";

// InputError unless path can be written: not a folder, its folder exists, and it (or, when it does
// not exist yet, its folder) is writable. Creates nothing.
void check_csv_path(const std::string& path) {
  if (path.empty()) throw InputError("--log-csv must name a file");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("--log-csv '" + path + "' is a folder; name a CSV file in it");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec)) {
    throw InputError("--log-csv folder '" + dir.string() + "' does not exist; create it or pick another path");
  }
  const bool exists = fs::exists(path, ec);
  const std::string probe = exists ? path : (dir.empty() ? std::string(".") : dir.string());
  if (::access(probe.c_str(), W_OK) != 0) {
    throw InputError("--log-csv '" + path + "' cannot be written (" + (exists ? path : probe) + ": " + std::strerror(errno) + ")");
  }
}

// For --resume: InputError when the file exists and is not such a CSV (another header).
void check_csv_header(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (in && std::getline(in, line) && line != kCsvHeader) {
    throw InputError("--log-csv '" + path + "' is not the CSV of a `starling train` run (its header differs); pass another file");
  }
}

class IterationCsv {
 public:
  // A fresh run replaces the file; a resumed one keeps its rows up to the checkpoint's iteration
  // (`keep_through`, the rows a killed process wrote after it are dropped, as in the store) and
  // appends (check_csv_header first). SimulationError when it cannot be written.
  IterationCsv(const std::string& path, int keep_through) : path_(path) {
    std::string kept = std::string(kCsvHeader) + "\n";
    if (keep_through >= 0 && fs::exists(path)) {
      std::ifstream in(path);
      std::string line;
      std::getline(in, line);  // the header
      while (std::getline(in, line)) {
        if (line.empty()) continue;
        const long long it = std::atoll(line.c_str());
        if (it >= 1 && it <= keep_through) kept += line + "\n";
      }
    }
    out_.open(path, std::ios::trunc);
    out_ << kept;
    out_.flush();
    if (!out_) throw SimulationError("cannot write --log-csv '" + path + "'");
  }
  void add(const IterationRecord& it, double lr, double elapsed_s) {
    const auto d = [](double v) { return double_text(v); };
    out_ << it.iteration << ',' << it.env_steps << ',' << it.env_steps << ',' << it.agent_steps << ',' << it.agent_episodes
         << ',' << d(it.mean_return) << ',' << d(it.success_rate) << ',' << d(it.crash_rate) << ',' << d(it.out_rate) << ','
         << d(it.timeout_rate) << ',' << d(it.policy_loss) << ',' << d(it.value_loss) << ',' << d(it.entropy) << ','
         << d(it.approx_kl) << ',' << d(it.clip_fraction) << ',' << d(it.explained_variance) << ',' << d(it.kl_coeff) << ','
         << d(lr) << ',' << d(it.lcf_mean) << ',' << d(it.lcf_std) << ',' << d(it.agent_steps_per_s) << ','
         << d(elapsed_s) << '\n';
    out_.flush();
    if (!out_) throw SimulationError("cannot append iteration " + std::to_string(it.iteration) + " to --log-csv " + path_);
  }

 private:
  std::string path_;
  std::ofstream out_;
};

// ".123" for a share, "1.000" at one: three decimals without the leading zero.
std::string share_text(double v, const char* fmt = "%.3f") {
  char b[32];
  std::snprintf(b, sizeof b, fmt, v);
  std::string s = b;
  if (s.rfind("0.", 0) == 0) s.erase(0, 1);
  if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
  return s;
}

// One iteration as the progress line shows it; the legend is kProgressLegend. At most 100
// columns up to 9999 iterations, returns in [-999.9, 9999.9], 99999 agent steps/s and 99999 s left.
std::string progress_line(const IterationRecord& it, int total_iterations, double seconds_left) {
  char line[256];
  std::snprintf(line, sizeof line, "iter %d/%d  s/c/o %s/%s/%s ret %.1f ent %.2f kl %s clip %s  %.0f sps %.0f s left",
                it.iteration, total_iterations, share_text(it.success_rate).c_str(), share_text(it.crash_rate).c_str(),
                share_text(it.out_rate).c_str(), it.mean_return, it.entropy, share_text(it.approx_kl, "%.4f").c_str(),
                share_text(it.clip_fraction).c_str(), it.agent_steps_per_s, std::max(seconds_left, 0.0));
  return line;
}

constexpr const char* kProgressLegend =
    "per iteration: s/c/o = success/crash/out shares of the agent-episodes that ended in it, ret = their mean return,\n"
    "ent = policy entropy, kl = approximate KL of the update, clip = its clip fraction, sps = agent steps per second";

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
  // Where the checkpoints and the CSV go and how many checkpoints are kept change no result (the
  // checkpoint names its run; a run's folder may be moved, e.g. from before runs had folders).
  std::vector<std::string> diffs =
      config_differences(run.config_ini, info.config_ini, {"env-steps", "checkpoint-dir", "log-csv", "keep-checkpoints"});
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

// The network's shape and precision: train sets them; eval reads the shape from the checkpoint
// (the flags, when given, must agree with it) and may evaluate in another precision.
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
    std::string scenario_dir, algo(to_string(train.algorithm)), db_path = kDefaultDb,
                checkpoint_dir = "results/checkpoints", run_name, log_csv;
    std::string precision(to_string(train.precision));
    std::vector<std::string> sumo_options;
    bool resume = false, dry_run = false;
    int keep_checkpoints = 1;
    std::int64_t resume_run = -1;
    AttackFlags attack;
    FlagSections flags;
    flags.section("Run").add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("algo", po::value(&algo)->default_value(algo), ("victim algorithm: " + learn::algorithm_names()).c_str())
        ("resume", po::bool_switch(&resume),
         "continue a run from its folder's latest-<algo>.ckpt, in --db (same run_id; a killed, interrupted, failed or "
         "completed run): a named run by its --run-name, an unnamed one by --run; every other setting must equal the "
         "run's, --env-steps may grow")
        ("run", po::value(&resume_run), "with --resume: the id of the run to continue when it has no name (its checkpoints "
         "are in <checkpoint-dir>/run-<id>/)")
        ("dry-run", po::bool_switch(&dry_run), "check the settings and the scenario's manifest, start and write nothing, exit 0 when they hold");
    add_settings(flags.section("Training loop"), train);
    add_environment_options(flags.section("Scenario and environment"), env_def, scenario_dir, sumo_options);
    add_attack_options(flags.section("Attacker"), attack);
    std::string defence = "none";
    po::options_description& defence_section = flags.section("Defence (docs/defence.md)");
    defence_section.add_options()
        ("defence", po::value(&defence)->default_value(defence),
         "none, or drop-flagged: the trainer checks every car's step (its sampled action against the actions its "
         "motion admits, from its poses before and after) and leaves a flagged step out of the update and its "
         "reward out of its neighbours' mixed rewards; iterations.flagged_transitions counts them");
    add_settings(defence_section, train.defence);
    add_settings(flags.section("PPO (every algorithm)"), train.ppo, not_network_row);
    add_settings(flags.section("CoPO (--algo copo only)"), train.lcf);
    add_network_options(flags.section("Network and precision"), train.ppo, precision);
    flags.section("Output").add_options()
        ("db", from_def(&db_path), "SQLite run store (the same default for every command)")
        ("checkpoint-dir", from_def(&checkpoint_dir), "folder of the runs' checkpoint folders: each run writes "
         "latest-<algo>.ckpt into <checkpoint-dir>/<run name>/, or <checkpoint-dir>/run-<run id>/ without --run-name; "
         "a new run never replaces another run's checkpoint")
        ("keep-checkpoints", from_def(&keep_checkpoints), "checkpoints kept in the run's folder: 1 = latest-<algo>.ckpt only; "
         "K >= 2 also keeps the last K as iter-<N>-<algo>.ckpt (hard links: the newest is latest itself); 0 = every one")
        ("run-name", from_def(&run_name), "a name recorded with the run (runs.run_name) and the folder of its checkpoints "
         "(one folder name); `starling sweep` names its runs")
        ("log-csv", from_def(&log_csv), "write the iterations table to this CSV file as it grows, one row per iteration, "
         "flushed each iteration (columns global_step, episode_return_mean, success_rate, policy_loss, entropy, approx_kl, "
         "clip_fraction, lr, ...; docs/learning.md); replaced by a new run, continued by --resume");
    po::options_description& desc = flags.all();
    po::variables_map vm;
    const std::string usage =
        "usage: starling train --scenario DIR [--algo ippo|ippo-local|mfpo|copo] [--attack ...]\n"
        "                      [--env-steps N] [--seed K] [--db FILE] [--checkpoint-dir DIR]\n"
        "                      [--run-name NAME] [--resume] [--log-csv FILE]\n\n"
        "Trains one policy shared by all agents while the attacker (if any) poisons the targets' actions.\n"
        "One process at a time trains with a checkpoint (lock file <checkpoint>.lock). SIGTERM, SIGINT or\n"
        "SIGHUP stop at the next env step: the finished iterations stay recorded, the run is marked\n"
        "'interrupted' and the process exits 128 + signal; --resume continues it from its last checkpoint\n"
        "(iteration 0 at the latest). Each default is the setting's own (its row in src/learn/settings.hpp,\n"
        "src/learn/trainer.hpp, src/env, src/attack); 0 for --agents and --horizon means the scenario\n"
        "manifest's value.";
    if (!parse_with_config("train", usage, args, flags, nullptr, vm)) return 0;
    // --run only says which run --resume continues: not a setting of the run.
    po::variables_map settings = vm;
    settings.erase("run");
    const std::string config_ini = resolved_config_ini(desc, settings);
    train.algorithm = learn::parse_algorithm(algo);
    train.seed = env_def.seed;
    if (defence != "none" && defence != "drop-flagged") {
      throw InputError("--defence '" + defence + "' is not a defence: pass none or drop-flagged");
    }
    train.defence.drop_flagged = defence == "drop-flagged";
    const learn::ResolvedPrecision chosen = learn::resolve_precision(precision);
    train.precision = chosen.precision;
    // Every setting against its range before anything starts (a learning rate of inf or 1e300
    // would otherwise start a run that fails at its first update).
    train.validate(setting_flag);
    env_def.validate_settings(setting_flag);
    check_run_name(run_name);
    if (keep_checkpoints < 0) {
      throw InputError("--keep-checkpoints must be 0 (every one) or the number of checkpoints to keep, got " +
                       std::to_string(keep_checkpoints));
    }
    if (vm.count("run") && !resume) throw InputError("--run only says which run --resume continues; add --resume or drop --run");
    if (resume && run_name.empty() && !vm.count("run")) {
      throw InputError("--resume needs the run to continue: --run-name NAME for a named run, --run ID for an unnamed one "
                       "(`starling runs --db " + db_path + "` lists them)");
    }
    if (resume && !run_name.empty() && vm.count("run")) {
      throw InputError("--resume: give the run by --run-name or by --run, not both (a named run's folder is its name)");
    }
    if (vm.count("run") && resume_run < 1) throw InputError("--run must be a run id >= 1, got " + std::to_string(resume_run));
    if (!log_csv.empty()) {
      check_csv_path(log_csv);
      if (resume) check_csv_header(log_csv);
    }
    if (dry_run) {  // what can be checked without starting SUMO
      check_attack_flags(attack);
      read_manifest(scenario_dir);
      return 0;
    }
    check_db_path(db_path);
    // The run's folder: its name, or run-<id> with the id the store will give it (checked again
    // once the run row exists, should another process have begun a run in between).
    std::int64_t expected_id = resume_run;
    if (!resume && run_name.empty()) expected_id = fs::exists(db_path) ? ReportReader(db_path).next_run_id() : 1;
    const fs::path folder = run_folder(checkpoint_dir, run_name, expected_id);
    if (!resume) check_folder_free(folder, run_name);
    const std::string latest = (folder / ("latest-" + algo + ".ckpt")).string();
    train.checkpoint_path = latest;
    std::unique_ptr<CheckpointLock> lock;
    if (resume) {
      if (!fs::exists(latest)) {
        throw InputError("--resume: no checkpoint " + latest + " to continue from" +
                         (run_name.empty() ? " (a named run is resumed by its --run-name)" : ""));
      }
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
      if (resume_run >= 1 && start.run_id != resume_run) {
        throw InputError("--resume --run " + std::to_string(resume_run) + ": checkpoint " + latest + " is of run " +
                         std::to_string(start.run_id));
      }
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
      fs::create_directories(folder);
      lock = std::make_unique<CheckpointLock>(latest);
      check_folder_free(folder, run_name);  // another process may have written one since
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
      if (run_id != expected_id && run_name.empty()) {
        // Another process began a run in between: this run's folder is run-<its id>.
        const std::string msg = "another process began run " + std::to_string(expected_id) + " in " + db_path +
                                " while this one started; train again (or give the run a --run-name)";
        store.end_run(RunStatus::Failed, msg);
        throw std::runtime_error(msg);
      }
    }
    trainer.set_store(&store);
    std::optional<IterationCsv> csv;
    const bool tty = isatty(STDERR_FILENO);
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t total_steps = static_cast<std::int64_t>(trainer.total_iterations()) * train.env_steps_per_iteration;
    try {
      // A fresh run's checkpoint of iteration 0, so that a run stopped before its first scheduled
      // checkpoint can be resumed too (and records what an uninterrupted run does). Inside the
      // try: a checkpoint that cannot be written ends the run 'failed' with the reason.
      if (!resume) {
        trainer.save_checkpoint(latest);
        keep_checkpoint(latest, algo, 0, keep_checkpoints);
      }
      // Each checkpoint as it lands (with --overlap, an iteration's checkpoint lands during the next one).
      trainer.on_checkpoint([&](int iteration) { keep_checkpoint(latest, algo, iteration, keep_checkpoints); });
      if (!log_csv.empty()) csv.emplace(log_csv, resume ? start.iteration : -1);
      std::cerr << "run " << run_id << (run_name.empty() ? "" : " (" + run_name + ")") << ": " << trainer.total_iterations()
                << " iterations of " << train.env_steps_per_iteration << " env steps (" << total_steps
                << "), checkpoints in " << folder.string() << "\n"
                << kProgressLegend << "\n";
      trainer.run([&](const IterationRecord& it) {
        // Time left from this process's own pace (a resumed run's earlier iterations took no
        // time here), over the iterations still to run (the last one is a whole iteration too).
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const int done_here = it.iteration - start.iteration;
        const double left = secs / std::max(done_here, 1) * (trainer.total_iterations() - it.iteration);
        if (csv) csv->add(it, trainer.record_learning_rate(), secs);
        // A terminal gets one line rewritten in place (\r, then erase to its end); a pipe or file
        // one line per iteration.
        std::cerr << (tty ? "\r" : "") << progress_line(it, trainer.total_iterations(), left) << (tty ? "\033[K" : "\n")
                  << std::flush;
      });
      if (tty) std::cerr << "\n";
      store.end_run(RunStatus::Completed);
    } catch (const Interrupted& e) {
      if (tty) std::cerr << "\n";
      const std::string msg = std::string(e.what()) + "; resume with `starling train --resume " +
                              (run_name.empty() ? "--run " + std::to_string(run_id) : "--run-name " + run_name) +
                              "` and the same settings, from the checkpoint " + latest;
      store.end_run(RunStatus::Interrupted, msg);
      std::cerr << "starling train: " << msg << " (run " << run_id << " recorded as interrupted in " << db_path << ")\n";
      return 128 + e.signal();
    } catch (const std::exception& e) {
      if (tty) std::cerr << "\n";
      store.end_run(RunStatus::Failed, exception_text(e));
      throw;
    }
    std::cout << "run " << run_id << " trained " << algo << " on " << info.scenario << " (attack " << attack.action
              << ", seed " << env_def.seed << "); checkpoint " << latest << "\n";
    if (attacker) print_exposure(std::cout, db_path, run_id, attack.def.threshold, attack.def.radius_m, attack.action == "benign");
    std::cout << "recorded in " << db_path << " as run " << run_id << "; `starling runs --db " << db_path << " --run "
              << run_id << " --follow` draws its success curve\n";
    return 0;
  });
}

int eval_command(const std::vector<std::string>& args) {
  return guarded("eval", [&]() -> int {
    EnvDef env_def;
    TrainDef train;
    std::string scenario_dir, algo, db_path = kDefaultDb, checkpoint, run_name;
    std::string precision(to_string(train.precision));
    std::vector<std::string> sumo_options;
    int episodes = 5;
    bool sample = false, record_trajectories = false, quiet = false;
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
    add_network_options(flags.section("Network and precision (the shape is read from the checkpoint; given, it must match)"),
                        train.ppo, precision);
    flags.section("Output").add_options()
        ("record-trajectories", po::bool_switch(&record_trajectories),
         "store every car's pose, speed, executed action and attack flags per step in the trajectories table "
         "(for `starling replay`; about 100 bytes per car and step)")
        ("db", from_def(&db_path), "SQLite run store (the same default for every command)")
        ("quiet,q", po::bool_switch(&quiet), "no per-episode progress lines")
        ("run-name", from_def(&run_name), "a name recorded with the run (runs.run_name); `starling sweep` names its evals after their train runs");
    po::options_description& desc = flags.all();
    po::variables_map vm;
    const std::string usage = "usage: starling eval --checkpoint FILE --scenario DIR [--episodes N] [--attack ...] [--seed K]\n\n"
                              "Plays whole env episodes with a trained policy (its mean action) and records the outcomes.\n"
                              "The seed is the checkpoint's run's unless --seed (or a --config) gives one.\n"
                              "SIGTERM, SIGINT or SIGHUP stop it at the next env step: the agent-episodes that ended are\n"
                              "recorded, the run is marked 'interrupted' and the process exits 128 + signal.";
    if (!parse_with_config("eval", usage, args, flags, nullptr, vm)) return 0;
    if (episodes < 1) throw InputError("--episodes must be at least 1, got " + std::to_string(episodes));
    if (!std::filesystem::exists(checkpoint)) throw InputError("--checkpoint '" + checkpoint + "' does not exist");
    // The algorithm is the checkpoint's; --algo, when given, only has to agree with it.
    if (vm.count("algo")) learn::parse_algorithm(algo);
    const learn::CheckpointShape stored = learn::checkpoint_shape(checkpoint);  // one read of the file
    const std::string& stored_algo = stored.algorithm;
    if (vm.count("algo") && algo != stored_algo) {
      throw InputError("--algo " + algo + " does not match checkpoint " + checkpoint + ", which holds a " + stored_algo +
                       " policy; drop --algo (eval reads it from the checkpoint) or pass --algo " + stored_algo);
    }
    algo = stored_algo;
    vm.insert({"algo", po::variable_value(algo, false)});  // runs.config_ini names the algorithm either way
    // The networks' shape is the checkpoint's too; --hidden and --layers, when given, must agree.
    for (const auto& [key, stored_value, target] : {std::tuple<const char*, int, int*>{"hidden", stored.hidden, &train.ppo.hidden},
                                                    {"layers", stored.layers, &train.ppo.layers}}) {
      if (!vm.at(key).defaulted() && *target != stored_value) {
        throw InputError(std::string("--") + key + " " + std::to_string(*target) + " does not match checkpoint " + checkpoint +
                         ", whose networks have " + key + " " + std::to_string(stored_value) + "; drop --" + key +
                         " (eval reads the shape from the checkpoint) or pass --" + key + " " + std::to_string(stored_value));
      }
      *target = stored_value;
      vm.erase(key);
      vm.insert({key, po::variable_value(stored_value, false)});
    }
    // The seed: the checkpoint's run's, unless given (on the command line or in --config).
    std::string seed_source = "--seed";
    if (vm.at("seed").defaulted()) {
      const std::optional<std::uint64_t>& trained = stored.seed;
      if (!trained) {
        throw InputError("checkpoint " + checkpoint + " was written by an older build and does not record its run's seed; "
                         "pass --seed (the seed of the run that trained it)");
      }
      env_def.seed = *trained;
      vm.erase("seed");
      vm.insert({"seed", po::variable_value(env_def.seed, false)});
      seed_source = "the checkpoint's run's; --seed overrides";
    }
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
    std::cerr << "run " << run_id << ": " << episodes << " env episode" << (episodes > 1 ? "s" : "") << " of " << checkpoint
              << ", seed " << env_def.seed << " (" << seed_source << ")\n";
    try {
      // One env episode at a time (the same episodes and records as evaluate(episodes)), for its line.
      for (int ep = 0; ep < episodes; ++ep) {
        OutcomeTally this_episode;
        for (const AgentEpisodeRecord& rec : trainer.evaluate(1, !sample, &store)) {
          (rec.is_target ? targets : victims).add(rec.outcome);
          if (!rec.is_target) this_episode.add(rec.outcome);
        }
        if (!quiet) {
          std::cerr << episode_line(ep + 1, episodes, trainer.progress().env_episode - 1, world.env->step_count(), this_episode,
                                    attacker != nullptr)
                    << "\n";
        }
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
    std::cout << "run " << run_id << " evaluated " << checkpoint << " on " << info.scenario << " (attack " << attack.action
              << ", seed " << env_def.seed << ": " << seed_source << ")\n";
    print_summary(std::cout, victims, targets, attacker != nullptr);
    if (attacker) print_exposure(std::cout, db_path, run_id, attack.def.threshold, attack.def.radius_m, attack.action == "benign");
    std::cout << "recorded in " << db_path << " as run " << run_id << "; `starling runs --db " << db_path << " --run "
              << run_id << "` lists its env episodes\n";
    return 0;
  });
}

}  // namespace starling::cli
#endif
