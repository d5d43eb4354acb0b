// sweep: the local process pool (pool.hpp): child processes, the run pool's loop and its estimates.
#include "sweep/pool.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

namespace starling::sweep {


pid_t start_process(const std::string& program, const std::vector<std::string>& args, const std::string& log) {
  const auto dir = std::filesystem::path(log).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw SimulationError("sweep: cannot open the log " + log + ": " + std::strerror(errno));
  std::vector<std::string> argv_text = {program};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd);
    throw SimulationError(std::string("sweep: cannot fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    // Signals the sweep handles are reset by exec; ignored ones are not: restore the defaults.
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGHUP, SIG_DFL);
    ::execv(program.c_str(), argv.data());
    const char msg[] = "sweep: cannot execute the starling binary\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(fd);
  return pid;
}

Exit wait_any(int timeout_ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      Exit e;
      e.pid = pid;
      e.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return e;
    }
    if (pid < 0 && errno != EINTR) return {};  // no children
    if (std::chrono::steady_clock::now() >= until) return {};
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string self_executable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

bool lock_held(const std::string& lock_file) {
  const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // drops the probe's shared lock if it got one
  return held;
}

std::string clock_text() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buf[16];
  std::strftime(buf, sizeof buf, "%H:%M:%S", &local);
  return buf;
}

std::string duration_text(double secs) {
  const long s = static_cast<long>(secs + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lds", s);
  }
  return buf;
}

RunFacts facts_of(const GridRun& r, const TaskRecord& s) {
  RunFacts f;
  f.train_status = s.train_run >= 0 ? s.train_status : "";
  f.eval_status = s.eval_run >= 0 ? s.eval_status : "";
  f.checkpoint_exists = std::filesystem::exists(checkpoint_of(r));
  f.lock_held = lock_held(checkpoint_of(r) + ".lock");
  f.eval_lock_held = lock_held(checkpoint_of(r) + ".eval.lock");
  f.failures = s.failures;
  return f;
}

// Env steps per second of each (scenario, algorithm), measured over the store's completed train
// runs: their env steps over their wall time.
std::map<std::pair<std::string, std::string>, double> measured_rates(const std::vector<GridRun>& runs,
                                                                    const std::vector<TaskRecord>& states) {
  std::map<std::pair<std::string, std::string>, std::pair<double, double>> sums;
  for (const GridRun& r : runs) {
    const TaskRecord& s = states.at(static_cast<std::size_t>(r.task));
    if (s.train_status != "completed" || s.train_seconds <= 0 || s.train_env_steps <= 0) continue;
    auto& [steps, secs] = sums[{r.scenario, r.algorithm}];
    steps += static_cast<double>(s.train_env_steps);
    secs += s.train_seconds;
  }
  std::map<std::pair<std::string, std::string>, double> out;
  for (const auto& [key, v] : sums) out[key] = v.first / v.second;
  return out;
}

namespace {

// The seconds a running train still needs, from the last progress line in its log ("... N s left").
double seconds_left(const std::string& log) {
  std::ifstream in(log, std::ios::binary);
  if (!in) return -1;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 600);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const auto p = tail.rfind(" s left");
  if (p == std::string::npos) return -1;
  const auto start = tail.find_last_of(' ', p - 1);
  try {
    return std::stod(tail.substr(start + 1, p - start - 1));
  } catch (const std::exception&) {
    return -1;
  }
}

struct Running {
  int task;
  Action action;
  std::chrono::steady_clock::time_point started;
};

// A grid setting's integer value (checked by train --dry-run before the sweep starts), or fallback.
long long setting_integer(const GridRun& r, const std::string& key, long long fallback) {
  for (const auto& [k, v] : r.settings) {
    if (k == key) return std::stoll(v);
  }
  return fallback;
}

// The seconds a run still needs at `rate` env steps per second: a train its whole budget, a
// resume what is left of it, an eval its episodes at 1100 env steps each (an episode lasts the
// horizon, 1000 steps, and the last cars' time after it) at the training rate.
double estimate_seconds(const Grid& g, const GridRun& r, Action a, const TaskRecord& s, double rate, long long default_env_steps) {
  const double total = static_cast<double>(setting_integer(r, "env-steps", default_env_steps));
  double steps = total;
  if (a == Action::Resume) steps = std::max(0.0, total - static_cast<double>(s.train_env_steps));
  if (a == Action::Eval) steps = 1100.0 * g.eval_episodes;
  return steps / rate;
}

}  // namespace

Cost sweep_cost(const Grid& g, const std::vector<GridRun>& runs, const std::vector<int>& wanted,
                const std::vector<TaskRecord>& records, const Rates& rates, int jobs, long long default_env_steps) {
  Cost cost;
  std::vector<double> slots(static_cast<std::size_t>(std::max(1, jobs)), 0.0);
  for (int task : wanted) {
    const GridRun& r = runs.at(static_cast<std::size_t>(task));
    const TaskRecord& rec = records.at(static_cast<std::size_t>(task));
    Action a = next_action(g, facts_of(r, rec));
    if (a == Action::Done) {
      ++cost.done;
      continue;
    }
    if (a == Action::Busy || a == Action::GaveUp) continue;  // not this sweep's to run
    const Rate& rate = rates.at({r.scenario, r.algorithm});
    double seconds = estimate_seconds(g, r, a, rec, rate.env_steps_per_s, default_env_steps);
    double steps = seconds * rate.env_steps_per_s;
    if (a != Action::Eval && g.eval_episodes > 0) {  // its eval follows the train
      const double eval = estimate_seconds(g, r, Action::Eval, rec, rate.env_steps_per_s, default_env_steps);
      seconds += eval;
      steps += eval * rate.env_steps_per_s;
    }
    auto line = std::find_if(cost.lines.begin(), cost.lines.end(),
                             [&](const CostLine& l) { return l.scenario == r.scenario && l.algorithm == r.algorithm; });
    if (line == cost.lines.end()) {
      cost.lines.push_back({r.scenario, r.algorithm, 0, 0, rate, 0});
      line = cost.lines.end() - 1;
    }
    ++line->runs;
    line->env_steps += steps;
    line->run_seconds += seconds;
    cost.run_seconds += seconds;
    // The next run starts on the slot that frees first.
    *std::min_element(slots.begin(), slots.end()) += seconds;
  }
  cost.wall_seconds = *std::max_element(slots.begin(), slots.end());
  return cost;
}

namespace {

// The mean duration of a run: of the train runs this process finished, else of the running
// trains' own estimates (elapsed + the "N s left" of their logs); 0 when nothing is known.
double mean_duration(const std::vector<double>& durations, const std::map<pid_t, Running>& running,
                     const std::vector<GridRun>& runs, std::chrono::steady_clock::time_point now) {
  if (!durations.empty()) {
    double sum = 0;
    for (double d : durations) sum += d;
    return sum / static_cast<double>(durations.size());
  }
  double estimate = 0;
  int estimates = 0;
  for (const auto& [pid, r] : running) {
    const double left = seconds_left(runs[static_cast<std::size_t>(r.task)].log);
    if (left >= 0) {
      estimate += std::chrono::duration<double>(now - r.started).count() + left;
      ++estimates;
    }
  }
  return estimates ? estimate / estimates : 0;
}

// Time left: the running trains' own estimates, plus the pending runs at the mean duration, over
// the jobs.
double time_left(const std::map<pid_t, Running>& running, const std::vector<GridRun>& runs, double mean, int pending,
                 int jobs) {
  double left_running = 0;
  for (const auto& [pid, r] : running) {
    const double left = seconds_left(runs[static_cast<std::size_t>(r.task)].log);
    if (left >= 0) left_running += left;
  }
  return (left_running + mean * pending) / std::max(1, std::min<int>(jobs, static_cast<int>(running.size()) + pending));
}

// Starts run r for action a: marks a row it supersedes killed, writes the command line into the
// run's log, starts the child, counts the attempt and says so. Returns the child's pid.
pid_t start_run(const Grid& g, const GridRun& r, Action a, const TaskRecord& st, const PoolDef& def, const std::string& self,
                RunLedger& store, std::ostream& progress) {
  // A row left 'running' by a killed process (nobody holds its lock, or the sweep would
  // have seen Busy) that this start supersedes: a new eval, or a train begun afresh (no
  // checkpoint to resume). A resume continues the same row.
  if (a == Action::Eval && st.eval_run >= 0 && st.eval_status == "running") {
    store.mark_killed(st.eval_run, "killed: no process was evaluating it when the sweep started its eval again");
  }
  if (a == Action::Train && st.train_run >= 0 && st.train_status == "running") {
    store.mark_killed(st.train_run, "killed: no process was training it and it had no checkpoint to resume; the "
                                    "sweep trains it again as a new run");
  }
  std::vector<std::string> args;
  if (a == Action::Eval) {
    args = def.eval_args(r);
    args.insert(args.begin(), "eval");
  } else {
    args = train_args(g, r);
    args.insert(args.begin(), "train");
    if (a == Action::Resume) args.push_back("--resume");
  }
  std::filesystem::create_directories(std::filesystem::path(r.log).parent_path());
  {
    std::ofstream log(r.log, std::ios::app);
    log << "== " << clock_text() << " sweep " << g.name << " task " << r.task << ": starling";
    for (const std::string& a2 : args) log << " " << a2;
    log << "\n";
  }
  const pid_t pid = start_process(self, args, r.log);
  // A terminal's Ctrl-C then reaches the sweep only, which forwards SIGTERM once (a second
  // signal would end a run at once, unflushed). Under Slurm the scheduler signals every
  // process of the task itself, and the sweep forwards nothing.
  if (def.forward_signals) ::setpgid(pid, pid);
  store.count_attempt(r.task, false);
  const char* what = a == Action::Eval ? "eval" : a == Action::Resume ? "resume" : "train";
  progress << "[" << clock_text() << "] start  " << r.name << " (task " << r.task << ", " << what << "), log " << r.log << "\n";
  return pid;
}

}  // namespace

PoolResult run_pool(const Grid& g, const std::vector<GridRun>& runs, const std::vector<int>& wanted, const PoolDef& def,
                    RunLedger& store, std::ostream& progress) {
  const std::string self = self_executable();
  const int jobs = def.jobs;
  const bool forward_signals = def.forward_signals;
  const std::optional<std::chrono::steady_clock::time_point> deadline = def.deadline;
  std::map<pid_t, Running> running;
  std::vector<double> durations;  // of the train runs finished by this process
  auto last_report = std::chrono::steady_clock::now();
  const auto t0 = last_report;
  int failed_now = 0, done = 0, pending = 0;
  std::set<int> gave_up, busy, deferred;
  bool decided = false, slot_freed = false;
  auto last_decision = t0;
  for (;;) {
    if (const int sig = interrupt_signal()) {
      progress << "[" << clock_text() << "] " << signal_name(sig) << ": stopping " << running.size()
                << " runs (they end 'interrupted' and resume when the sweep runs again)\n";
      for (const auto& [pid, r] : running) {
        if (forward_signals) ::kill(pid, SIGTERM);
      }
      while (!running.empty()) {
        const Exit e = wait_any(1000);
        if (e.pid > 0) running.erase(e.pid);
      }
      PoolResult out;
      out.exit_code = 128 + sig;
      return out;
    }
    // The store and the locks are read again only when a run of this process ended (its slot is
    // free, its row changed) or every 10 s (runs of other processes), not on every poll.
    if (!decided || slot_freed || std::chrono::steady_clock::now() - last_decision >= std::chrono::seconds(10)) {
      decided = true;
      slot_freed = false;
      last_decision = std::chrono::steady_clock::now();
      const std::vector<TaskRecord> states = store.read();
      gave_up.clear();
      busy.clear();
      deferred.clear();
      const auto rates = deadline ? measured_rates(runs, states) : std::map<std::pair<std::string, std::string>, double>{};
      done = 0;
      pending = 0;
      for (int task : wanted) {
        const GridRun& r = runs.at(static_cast<std::size_t>(task));
        const bool mine = std::any_of(running.begin(), running.end(), [&](const auto& p) { return p.second.task == task; });
        if (mine) continue;
        const Action a = next_action(g, facts_of(r, states.at(static_cast<std::size_t>(task))));
        if (a == Action::Done) {
          ++done;
          continue;
        }
        if (a == Action::GaveUp) {
          gave_up.insert(task);
          continue;
        }
        if (a == Action::Busy) {
          busy.insert(task);
          continue;
        }
        if (static_cast<int>(running.size()) >= jobs) {
          ++pending;
          continue;
        }
        // An eval finishes a run whose training is done (a few env episodes): it always starts,
        // so a part never ends with a trained run it cannot export for want of its eval.
        if (deadline && a != Action::Eval) {
          const auto it = rates.find({r.scenario, r.algorithm});
          const double rate = it != rates.end() ? it->second : def.throughput;
          // 10% margin; with several jobs at once each run's measured rate already includes sharing the cores.
          const double need =
              1.1 * estimate_seconds(g, r, a, states.at(static_cast<std::size_t>(task)), rate, def.default_env_steps);
          if (std::chrono::steady_clock::now() + std::chrono::duration<double>(need) > *deadline) {
            deferred.insert(task);
            continue;
          }
        }
        const pid_t pid = start_run(g, r, a, states.at(static_cast<std::size_t>(task)), def, self, store, progress);
        running[pid] = Running{task, a, std::chrono::steady_clock::now()};
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (running.empty()) {
      PoolResult out;
      out.done = done;
      out.gave_up.assign(gave_up.begin(), gave_up.end());
      out.busy = static_cast<int>(busy.size());
      out.deferred = static_cast<int>(deferred.size());
      out.seconds = std::chrono::duration<double>(now - t0).count();
      out.exit_code = gave_up.empty() && busy.empty() ? 0 : 1;
      return out;
    }
    if (now - last_report > std::chrono::seconds(60)) {
      const double mean = mean_duration(durations, running, runs, now);
      const double left = time_left(running, runs, mean, pending, jobs);
      progress << "[" << clock_text() << "] sweep " << g.name << ": " << done << "/" << wanted.size() << " done, "
                << running.size() << " running, " << pending << " pending, " << failed_now << " failed so far"
                << (mean > 0 ? ", about " + duration_text(left) + " left" : std::string()) << "\n";
      last_report = now;
    }
    const Exit e = wait_any(1000);
    if (e.pid <= 0) continue;
    const auto it = running.find(e.pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    slot_freed = true;
    const GridRun& run = runs[static_cast<std::size_t>(r.task)];
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
    if (e.code == 0) {
      if (r.action != Action::Eval) durations.push_back(secs);
      progress << "[" << clock_text() << "] done   " << run.name << " (" << duration_text(secs) << ")\n";
    } else if (interrupt_signal() == 0 && lock_held(checkpoint_of(run) + ".lock")) {
      // Another process (a `--task` of the same run, another sweep) trains it now: it lost the race
      // for the checkpoint, which is no failure of the run.
      progress << "[" << clock_text() << "] busy   " << run.name << " (another process trains it now)\n";
    } else if (interrupt_signal() == 0) {
      ++failed_now;
      store.count_attempt(r.task, true);
      progress << "[" << clock_text() << "] FAILED " << run.name << " (exit " << e.code << " after " << duration_text(secs)
                << "; log " << run.log << ")\n";
    }
  }
}

}  // namespace starling::sweep
