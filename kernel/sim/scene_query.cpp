// SPDX-License-Identifier: MIT
#include "sim/scene_query.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace granula::kernel {

void KernelSceneQuery::touching_particles(const Vec3* x, const double* r, std::size_t n, std::int32_t* particle) const {
  const std::size_t np = store_.size();
  if (n == 0) return;
  if (neighbors_.binned_count() != np)
    throw std::logic_error("SceneQuery: the particle grid is stale (" + std::to_string(neighbors_.binned_count()) +
                           " binned, " + std::to_string(np) + " stored)");
  // One pass for the largest radius: radii may grow between builds (coating).
  double r_max = 0.0;
  for (std::size_t i = 0; i < np; ++i) r_max = std::max(r_max, store_.radius[i]);
  // Particles moved less than half the skin since they were binned.
  const double drift = 0.5 * neighbors_.skin();
  const Vec3* xp = store_.position.data();
  const double* rp = store_.radius.data();
  for (std::size_t k = 0; k < n; ++k) {
    const double reach = r[k] + r_max + drift;
    const Vec3 d{reach, reach, reach};
    std::int32_t best = -1;
    double best_gap = 0.0;
    neighbors_.for_each_in_box(x[k] - d, x[k] + d, [&](std::int32_t j) {
      const double touch = rp[j] + r[k];
      const double d2 = norm2(xp[j] - x[k]);
      if (d2 > touch * touch) return;  // no contact: skip the square root
      const double gap = std::sqrt(d2) - touch;
      if (best < 0 || gap < best_gap || (gap == best_gap && j < best)) {
        best = j;
        best_gap = gap;
      }
    });
    particle[k] = best;
  }
}

}  // namespace granula::kernel
