// SPDX-License-Identifier: MIT
#pragma once
// An (r, z) grid about an axis (origin o, unit direction a) and the solid
// volume a particle puts into its cells.
//
// Coordinates of a point p: z = (p - o) . a, r = |(p - o) - z a|.
// Cells: nr equal rings on [0, r_max) and nz equal layers on [z_min, z_max),
// half-open; cell (i, k) is r in [r_i, r_i+1), z in [z_k, z_k+1), of volume
//   V_ik = pi (r_i+1^2 - r_i^2) (z_k+1 - z_k).                             (1)
// Solid fraction of a cell at one output time: the solid volume in it over
// V_ik; time-averaged: the mean over the sampled output times,
//   phi_ik = (1 / (S V_ik)) sum_samples sum_particles v_p,ik              (2)
// with v_p,ik the share of particle p's volume 4/3 pi r_p^3 given to cell ik:
//   centre:    all of it to the cell of its centre;                       (3a)
//   subsample: the sphere replaced by the K points of an m x m x m lattice
//              of cell centres in its bounding cube that lie inside it, each
//              carrying v_p / K, and each point given to its cell.        (3b)
// (3a) is exact in the mean over cells much larger than a particle, but puts
// a whole sphere into one cell: with cells of about a diameter, a ring or
// layer boundary sees fractions alternate between too high and too low
// (up to phi_max in a cell that should be half full), and the innermost
// rings, of small volume, are noisy. (3b) spreads the sphere over the cells it
// overlaps, to within the lattice's resolution (2 r / m).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "granula/vec3.hpp"

namespace granula::sensor {

struct RzGrid {
  Vec3 origin;
  Vec3 axis{0.0, 0.0, 1.0};  // unit
  double r_max = 1.0, z_min = 0.0, z_max = 1.0;
  std::int32_t nr = 1, nz = 1;

  std::size_t cells() const { return static_cast<std::size_t>(nr) * static_cast<std::size_t>(nz); }
  double dr() const { return r_max / nr; }
  double dz() const { return (z_max - z_min) / nz; }
  double r_edge(std::int32_t i) const { return i == nr ? r_max : r_max * i / nr; }
  double z_edge(std::int32_t k) const { return k == nz ? z_max : z_min + (z_max - z_min) * k / nz; }
  // Eq. (1), from the printed edges.
  double cell_volume(std::int32_t i, std::int32_t k) const {
    const double r0 = r_edge(i), r1 = r_edge(i + 1);
    return std::numbers::pi * (r1 * r1 - r0 * r0) * (z_edge(k + 1) - z_edge(k));
  }
  // Cell index i * nz + k of a point, or -1 outside the grid.
  std::int64_t cell_of(const Vec3& p) const {
    const Vec3 d = p - origin;
    const double z = dot(d, axis);
    const double r = norm(d - z * axis);
    const double fr = r / r_max * nr, fz = (z - z_min) / (z_max - z_min) * nz;
    if (!(fr >= 0.0 && fr < nr && fz >= 0.0 && fz < nz)) return -1;  // NaN too
    const auto i = static_cast<std::int64_t>(fr), k = static_cast<std::int64_t>(fz);
    return i * nz + k;
  }
};

// The points of Eq. (3b) for a unit sphere: cell centres of an m^3 lattice on
// [-1, 1]^3 with |q| <= 1. Symmetric under every reflection of the axes, so
// their centroid is the sphere's centre. m = 6 gives 136 points.
inline std::vector<Vec3> sphere_points(int m) {
  std::vector<Vec3> q;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      for (int c = 0; c < m; ++c) {
        const Vec3 p{(2.0 * a + 1.0) / m - 1.0, (2.0 * b + 1.0) / m - 1.0, (2.0 * c + 1.0) / m - 1.0};
        if (norm2(p) <= 1.0) q.push_back(p);
      }
  return q;
}

// Adds the particles' volumes to `volume` (one entry per cell) by Eq. (3a),
// or (3b) when `points` is not empty. Returns the volume that fell outside.
inline double add_particle_volumes(const RzGrid& g, const Vec3* x, const double* radius, std::size_t n,
                                   const std::vector<Vec3>& points, double* volume) {
  double outside = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const double r = radius[p];
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    if (points.empty()) {
      const std::int64_t c = g.cell_of(x[p]);
      if (c >= 0)
        volume[c] += v;
      else
        outside += v;
      continue;
    }
    const double share = v / static_cast<double>(points.size());
    for (const Vec3& q : points) {
      const std::int64_t c = g.cell_of(x[p] + r * q);
      if (c >= 0)
        volume[c] += share;
      else
        outside += share;
    }
  }
  return outside;
}

}  // namespace granula::sensor
