#pragma once
// SIGTERM, SIGINT and SIGUSR1, the warnings batch systems (and Ctrl-C) send before they end a job,
// ask psph to write a restart set and stop. The handler only records the signal; the step loop
// polls it at each step boundary, agrees on it across ranks, writes the set and ends the run
// (exit status 4). A second SIGTERM or SIGINT cannot wait for a step boundary (the run may be
// stuck inside a file system call): it ends the process at once, printing one line, with
// exit_forced_stop and no restart set for this stop (the last one written stays valid).

namespace psph {

// Exit status of a process ended at once by a second SIGTERM or SIGINT.
inline constexpr int exit_forced_stop = 5;

// Installs the handlers (SA_RESTART: interrupted system calls, e.g. inside a write, resume).
void install_stop_signal_handlers();

// The last stop signal received since the handlers were installed, 0 if none.
int received_stop_signal();

// The name of a stop signal ("SIGTERM", "SIGINT", "SIGUSR1").
const char* stop_signal_name(int signal);

}  // namespace psph
