// SPDX-License-Identifier: MIT
#pragma once
// SIGINT and SIGTERM during a run (docs/checkpoints.md, "Signals"): the first
// one sets a flag the time loop reads after each step, so the run stops
// between steps, writes a checkpoint and its outputs and exits with
// kExitInterrupted; a second one ends the process at once.
namespace granula::kernel {

inline constexpr int kExitInterrupted = 4;

// Installs the handlers for the scope's lifetime, restoring the previous ones.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // The signal number received (SIGINT, SIGTERM), or 0.
  static int received();
};

}  // namespace granula::kernel
