#include "core/interrupt.hpp"

#include <signal.h>

#include <atomic>
#include <cstring>

namespace starling {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free atomic");

// The first signal is recorded; a second one (Ctrl-C again, say, while a flush waits for a busy
// database) ends the process at once with the default action, as before the handlers.
// SIGPIPE (the reader of stdout went away, e.g. `train ... | head -1`) is recorded like the others
// and never ends the process by itself: every later write fails with EPIPE until the loop stops
// the run, recorded 'interrupted'.
extern "C" void on_signal(int sig) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, sig) && sig != SIGPIPE) {
    ::signal(sig, SIG_DFL);  // both async-signal-safe
    ::raise(sig);
  }
}

}  // namespace

Interrupted::Interrupted(int signal, const std::string& where)
    : std::runtime_error("interrupted by " + signal_name(signal) + (where.empty() ? "" : " " + where)), signal_(signal) {}

void install_interrupt_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a blocking write or read goes on; the loop notices at its next step
  for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGPIPE}) sigaction(sig, &sa, nullptr);
}

int interrupt_signal() { return g_signal.load(std::memory_order_relaxed); }

void throw_if_interrupted(const std::string& where) {
  if (const int sig = interrupt_signal()) throw Interrupted(sig, where);
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    case SIGPIPE: return "SIGPIPE (the output's reader went away)";
  }
  return "signal " + std::to_string(signal);
}

}  // namespace starling
