// SPDX-License-Identifier: MIT
#include "sim/run_signals.hpp"

#include <unistd.h>

#include <csignal>

namespace granula::kernel {

namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old_int, g_old_term;

// Async-signal-safe: sets a flag; the second signal writes a line and exits
// with the shell's code for death by that signal.
extern "C" void on_interrupt(int sig) {
  if (g_signal != 0) {
    static const char msg[] = "\nerror: second signal: stopping at once, without a checkpoint\n";
    [[maybe_unused]] const ssize_t w = ::write(2, msg, sizeof(msg) - 1);
    ::_exit(128 + sig);
  }
  g_signal = sig;
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file writes in progress go on
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int InterruptGuard::received() { return static_cast<int>(g_signal); }

}  // namespace granula::kernel
