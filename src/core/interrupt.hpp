// core: stopping on a signal. `starling` installs handlers for SIGTERM, SIGINT, SIGHUP and SIGPIPE once a
// run is about to begin; a handler only records the signal number. The loops that produce
// records (the simulate loop, Trainer collection and evaluation) poll interrupt_signal() at step
// boundaries and throw Interrupted; the command then flushes what was computed, ends the run
// 'interrupted' and exits 128 + signal (docs/results-schema.md). A second handled signal ends
// the process at once (default action: the run is left 'running', as after SIGKILL).
#pragma once

#include <stdexcept>
#include <string>

namespace starling {

// Thrown at a step boundary once a handled signal has arrived.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal, const std::string& where);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the SIGTERM, SIGINT and SIGHUP handlers (idempotent).
void install_interrupt_handlers();
// The first handled signal received, 0 if none.
int interrupt_signal();
// Throws Interrupted(interrupt_signal(), where) if a handled signal has arrived.
void throw_if_interrupted(const std::string& where);
// "SIGTERM", "SIGINT", "SIGHUP", else "signal N".
std::string signal_name(int signal);

}  // namespace starling
