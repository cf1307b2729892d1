#include "psph/app/restart_signals.hpp"

#include <unistd.h>

#include <csignal>
#include <initializer_list>

namespace psph {

namespace {

// The one piece of process-global mutable state in psph, and unavoidably so: a signal handler
// has no other way to reach the program, and may only store to a volatile std::sig_atomic_t
// (C++ [support.signal]). Everything else reads it through received_stop_signal().
volatile std::sig_atomic_t stop_signal = 0;
volatile std::sig_atomic_t terminate_requests = 0;  // 1 once a SIGTERM or SIGINT arrived

bool asks_to_terminate(int signal) { return signal == SIGTERM || signal == SIGINT; }

// Only async-signal-safe calls here (write, _exit): the process may be inside malloc or a lock.
[[noreturn]] void end_at_once(int signal) {
  static constexpr char term[] = "psph: second SIGTERM: ended at once, no restart set for this stop\n";
  static constexpr char intr[] = "psph: second SIGINT: ended at once, no restart set for this stop\n";
  const ssize_t written = signal == SIGTERM ? ::write(STDERR_FILENO, term, sizeof term - 1)
                                            : ::write(STDERR_FILENO, intr, sizeof intr - 1);
  static_cast<void>(written);
  ::_exit(exit_forced_stop);
}

extern "C" void record_stop_signal(int signal) {
  if (asks_to_terminate(signal)) {
    if (terminate_requests > 0) end_at_once(signal);
    terminate_requests = 1;
  }
  stop_signal = signal;
}

}  // namespace

void install_stop_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = record_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (const int signal : {SIGTERM, SIGINT, SIGUSR1}) sigaction(signal, &action, nullptr);
}

int received_stop_signal() { return stop_signal; }

const char* stop_signal_name(int signal) {
  return signal == SIGTERM   ? "SIGTERM"
         : signal == SIGINT  ? "SIGINT"
         : signal == SIGUSR1 ? "SIGUSR1"
                             : "a stop signal";
}

}  // namespace psph
