// sweep: the local process pool. Each run is a `starling` child process of its own (libsumo holds
// one simulation per process), its stdout and stderr appended to the run's log file. Children get
// SIGTERM when the pool's process dies (PR_SET_PDEATHSIG), so a killed sweep leaves no orphans
// training on.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace starling::sweep {

struct Exit {
  pid_t pid = -1;
  int code = 0;    // exit status; 128 + signal for a child killed by a signal
};

// Starts `program args...` with stdout and stderr appended to log (created, with its folder).
// Throws SimulationError when it cannot.
pid_t start_process(const std::string& program, const std::vector<std::string>& args, const std::string& log);

// Waits up to timeout_ms for any child to end; an Exit with pid -1 when none did.
Exit wait_any(int timeout_ms);

// This program's own executable (/proc/self/exe resolved).
std::string self_executable();

// Whether another process holds the exclusive flock of lock_file (false when it does not exist).
bool lock_held(const std::string& lock_file);

}  // namespace starling::sweep
