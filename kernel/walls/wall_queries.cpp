// SPDX-License-Identifier: MIT
// WallSet: which element a free sphere (a droplet, a particle about to be
// inserted) touches, for the SDK's SceneQuery.
#include "walls/wall_internal.hpp"

namespace granula::kernel {

void WallSet::touching_elements(const Vec3* x, const double* r, std::size_t n, std::int32_t* element) const {
  if (!query_scratch_) query_scratch_ = std::make_unique<ThreadScratch>();
  ThreadScratch& s = *query_scratch_;
  for (std::size_t k = 0; k < n; ++k) {
    // The candidates with gap < 0 (meshes: the triangles whose bounds reach
    // the sphere), then the exact gap of each.
    s.elements.clear();
    collect_candidates(x[k], r[k], 0.0, s);
    std::int32_t best = -1;
    double best_gap = 0.0;
    for (const std::int32_t e : s.elements) {
      const WallPoint p = closest_point(e, x[k]);
      if (!p.valid) continue;
      const double gap = p.distance - r[k];
      if (gap <= 0.0 && (best < 0 || gap < best_gap || (gap == best_gap && e < best))) {
        best = e;
        best_gap = gap;
      }
    }
    element[k] = best;
  }
}

}  // namespace granula::kernel
