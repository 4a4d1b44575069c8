// SPDX-License-Identifier: MIT
#pragma once
// How many threads a loop is worth. Opening an OpenMP team costs microseconds
// and every barrier inside it waits for the slowest thread; when the machine is
// shared (tests run side by side, a busy CI box) a waiting thread can lose a
// whole scheduler slice. A loop with little work per thread therefore runs
// faster, and far more predictably, on fewer threads: a one-particle impact
// test must not fork a team every step.
//
// Use it as
//   const int team = granula::team_size(ctx.threads, n);
//   #pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
// The result depends only on the arguments, so a run stays bitwise repeatable
// for a given thread setting.
#include <algorithm>
#include <cstddef>

namespace granula {

// Items below which one more thread is not worth its fork: about 10 us of work
// at the ~20-50 ns a contact evaluation costs.
inline constexpr std::size_t kMinItemsPerThread = 512;

inline int team_size(int threads, std::size_t items, std::size_t min_items_per_thread = kMinItemsPerThread) {
  if (threads <= 1) return 1;
  const std::size_t worth = items / std::max<std::size_t>(1, min_items_per_thread);
  return static_cast<int>(std::clamp<std::size_t>(worth, 1, static_cast<std::size_t>(threads)));
}

}  // namespace granula
