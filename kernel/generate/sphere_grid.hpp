// SPDX-License-Identifier: MIT
#pragma once
// A uniform cell grid over a box for "does this sphere overlap any sphere
// placed so far?" during region fills. A sphere of radius <= cell/2 (the usual
// case: the cell edge is twice the largest new radius) is entered once, in the
// cell of its centre; a query visits the cells within r + cell/2 of its centre
// (27 for a query of radius cell/2). A larger sphere is entered in every cell
// its bounding box touches, which the query's range covers too; one spanning
// too many cells (a huge pre-existing particle) is kept in a short list that
// every query checks. Sphere data sit in the entries themselves, so walking a
// cell costs one cache line per sphere.
// Spheres that touch (distance == r_i + r_j) do not overlap.
#include <cstdint>
#include <vector>

#include "granula/vec3.hpp"

namespace granula::kernel {

class SphereGrid {
 public:
  // Covers [lo, hi]; spheres wholly outside are not stored (they cannot
  // overlap a sphere inside). The cell edge is enlarged if needed to keep the
  // grid below max_cells.
  SphereGrid(const Vec3& lo, const Vec3& hi, double cell, std::size_t max_cells = std::size_t{1} << 23);

  void insert(const Vec3& centre, double r);
  bool overlaps(const Vec3& centre, double r) const;
  std::size_t size() const { return stored_; }

 private:
  struct Entry {
    Vec3 centre;
    double r;
    std::int32_t next;  // next entry in the same cell, -1: none
  };

  // Cell index range of [centre - reach, centre + reach] per coordinate,
  // clamped; false if that box misses the grid.
  bool cell_range(const Vec3& centre, double reach, int lo[3], int hi[3]) const;
  std::size_t cell_index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n_[0]) +
           static_cast<std::size_t>(i);
  }
  static bool overlap(const Entry& e, const Vec3& centre, double r) {
    const double reach = r + e.r;
    return norm2(e.centre - centre) < reach * reach;
  }

  Vec3 lo_;
  double half_cell_ = 0.5;
  double inv_cell_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::int32_t> head_;  // first entry of each cell, -1: empty
  std::vector<Entry> entries_;
  std::vector<Entry> large_;        // spheres checked by every query
  std::size_t stored_ = 0;
};

}  // namespace granula::kernel
