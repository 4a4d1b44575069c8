// SPDX-License-Identifier: MIT
#include "generate/sphere_grid.hpp"

#include <algorithm>
#include <cmath>

namespace granula::kernel {

namespace {
constexpr long kMaxCellsPerSphere = 64;  // beyond this a sphere goes to the short list
}

SphereGrid::SphereGrid(const Vec3& lo, const Vec3& hi, double cell, std::size_t max_cells) : lo_(lo) {
  const Vec3 extent = hi - lo;
  double h = cell > 0.0 ? cell : std::max({extent.x, extent.y, extent.z, 1e-300});
  for (;;) {
    std::size_t total = 1;
    for (int k = 0; k < 3; ++k) {
      n_[k] = static_cast<int>(std::min(std::floor(extent[k] / h) + 1.0, 1e6));
      total *= static_cast<std::size_t>(n_[k]);
    }
    if (total <= max_cells) break;
    h *= 1.25;
  }
  half_cell_ = h / 2;
  inv_cell_ = 1.0 / h;
  head_.assign(static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]),
               -1);
}

bool SphereGrid::cell_range(const Vec3& centre, double reach, int lo[3], int hi[3]) const {
  for (int k = 0; k < 3; ++k) {
    const double a = std::floor((centre[k] - reach - lo_[k]) * inv_cell_);
    const double b = std::floor((centre[k] + reach - lo_[k]) * inv_cell_);
    if (b < 0.0 || a > n_[k] - 1.0) return false;
    lo[k] = static_cast<int>(std::max(a, 0.0));
    hi[k] = static_cast<int>(std::min(b, n_[k] - 1.0));
  }
  return true;
}

void SphereGrid::insert(const Vec3& centre, double r) {
  int lo[3], hi[3];
  if (!cell_range(centre, r, lo, hi)) return;  // wholly outside the grid
  ++stored_;
  if (r <= half_cell_) {
    // Its centre's cell (clamped: a centre just outside still sits in the
    // border cell, which every query near it visits).
    for (int k = 0; k < 3; ++k) {
      const double c = std::floor((centre[k] - lo_[k]) * inv_cell_);
      lo[k] = static_cast<int>(std::clamp(c, 0.0, n_[k] - 1.0));
      hi[k] = lo[k];
    }
  } else if (long{hi[0] - lo[0] + 1} * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1) > kMaxCellsPerSphere) {
    large_.push_back({centre, r, -1});
    return;
  }
  for (int k = lo[2]; k <= hi[2]; ++k) {
    for (int j = lo[1]; j <= hi[1]; ++j) {
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const std::size_t c = cell_index(i, j, k);
        entries_.push_back({centre, r, head_[c]});
        head_[c] = static_cast<std::int32_t>(entries_.size() - 1);
      }
    }
  }
}

bool SphereGrid::overlaps(const Vec3& centre, double r) const {
  for (const Entry& e : large_) {
    if (overlap(e, centre, r)) return true;
  }
  // A small sphere that overlaps has its centre within r + cell/2; a large
  // one has a bounding-box cell within r. Both lie in this range.
  int lo[3], hi[3];
  if (!cell_range(centre, r + half_cell_, lo, hi)) return false;
  const auto cell_overlaps = [&](std::size_t c) {
    for (std::int32_t e = head_[c]; e >= 0; e = entries_[static_cast<std::size_t>(e)].next) {
      if (overlap(entries_[static_cast<std::size_t>(e)], centre, r)) return true;
    }
    return false;
  };
  // The centre's own cell first: most failed tries of a dense fill end there.
  int own[3];
  for (int k = 0; k < 3; ++k) {
    own[k] = static_cast<int>(std::clamp(std::floor((centre[k] - lo_[k]) * inv_cell_), double(lo[k]), double(hi[k])));
  }
  const std::size_t own_cell = cell_index(own[0], own[1], own[2]);
  if (cell_overlaps(own_cell)) return true;
  for (int k = lo[2]; k <= hi[2]; ++k) {
    for (int j = lo[1]; j <= hi[1]; ++j) {
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const std::size_t c = cell_index(i, j, k);
        if (c != own_cell && cell_overlaps(c)) return true;
      }
    }
  }
  return false;
}

}  // namespace granula::kernel
