// SPDX-License-Identifier: MIT
#pragma once
// Verlet neighbour list over a linked-cell grid: a half list in CSR form
// (row i holds the j > i whose centres are closer than r_i + r_j + range + skin,
// sorted ascending). Each entry records its pair's history slot in the pool
// (-1: none; PairContacts hands slots out as pairs enter the batch). On a
// rebuild the slots of pairs present in both lists are carried over by merging
// the sorted rows, so the step loop never searches for a pair's history, and no
// history moves.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/history_pool.hpp"
#include "granula/vec3.hpp"

namespace granula::kernel {

struct StateAccess;  // checkpoints: sim/simulation_state.cpp saves and restores every member that lasts between steps

class NeighborList {
  friend struct StateAccess;

 public:
  // The grid covers [lo, hi]; particles outside are clamped into edge cells
  // (the kernel removes particles that leave the domain). inner_skin: the
  // inner list's skin (see below), at most `skin`.
  void configure(const Vec3& lo, const Vec3& hi, double skin, double inner_skin = -1.0);

  // One pass over the positions. `list`: a particle moved more than half the
  // skin left since the last build (the skin minus the growth of `list_range`
  // since then). `inner`: the same for the inner list, its skin and
  // `batch_range`; the list is then also rebuilt if it has moved too far to
  // give a complete inner list.
  struct RebuildNeed { bool list = false, inner = false; };
  RebuildNeed check(const Vec3* x, std::size_t n, double list_range, double batch_range, int threads) const;
  bool needs_rebuild(const Vec3* x, std::size_t n, double range, int threads) const {
    return check(x, n, range, range, threads).list;
  }

  // Rebuilds the list (history of surviving pairs is carried over), then the
  // inner list for `batch_range` (< 0: range).
  void build(const Vec3* x, const double* r, std::size_t n, double range, int threads, double batch_range = -1.0);

  // The inner list: the entries of the list that can enter the batch before
  // the next inner rebuild, rebuilt from the list (no cell search) whenever a
  // particle moved half the inner skin. An entry is in it when its gap is below
  // batch_range + inner skin, or when it holds a history slot (a pair in the
  // batch or held there). The batch scans it instead of the whole list: in a
  // rotor's loose bed it is a tenth of the list, and it is rebuilt every ten
  // steps or so instead of the list's hundreds. Row i: inner_offsets()[i] to
  // [i + 1]; each item names j and the list entry (for the slot).
  void build_inner(const Vec3* x, const double* r, double batch_range, int threads);
  const std::vector<std::int32_t>& inner_offsets() const { return inner_offsets_; }
  const std::vector<std::int32_t>& inner_neighbors() const { return inner_j_; }
  const std::vector<std::int32_t>& inner_entries() const { return inner_k_; }
  std::uint64_t inner_rebuild_count() const { return inner_rebuilds_; }
  double inner_skin() const { return inner_skin_; }

  // The store was re-ordered or particles were deleted (old_to_new[i] = new
  // index or -1). Must be followed by build(); history follows the particles,
  // and the pool is renumbered in the new pair order.
  void remap_particles(const std::vector<std::int32_t>& old_to_new);

  // Entry k's history slot, or -1.
  std::int32_t* slots() { return slot_of_.data(); }
  const std::int32_t* slots() const { return slot_of_.data(); }
  // Gives entry k a (zeroed) slot if it has none; returns it. Serial only.
  std::int32_t ensure_slot(std::size_t k);
  // Returns entry k's slot to the pool (zeroed). Serial only.
  void release_slot(std::size_t k);

  // Particle order by grid cell (new_to_old), from the last build's binning:
  // re-sorting the store in this order puts neighbours close in memory.
  const std::vector<std::int32_t>& cell_order() const { return cell_items_; }

  // Calls f(j) for every particle binned at the last build() into a cell that
  // overlaps the box [lo, hi]. Between builds the particles have moved less
  // than half the skin from where they were binned, so a caller widens its box
  // by skin / 2. Indices stay valid until the store changes, which always
  // forces a build before the next force stage.
  template <class F>
  void for_each_in_box(const Vec3& lo, const Vec3& hi, F&& f) const {
    if (cell_start_.empty()) return;
    auto cell_range = [](double a, double b, double origin, double inv, int n, int& c0, int& c1) {
      c0 = std::clamp(static_cast<int>(std::floor((a - origin) * inv)), 0, n - 1);
      c1 = std::clamp(static_cast<int>(std::floor((b - origin) * inv)), 0, n - 1);
    };
    int x0, x1, y0, y1, z0, z1;
    cell_range(lo.x, hi.x, lo_.x, inv_cell_.x, nx_, x0, x1);
    cell_range(lo.y, hi.y, lo_.y, inv_cell_.y, ny_, y0, y1);
    cell_range(lo.z, hi.z, lo_.z, inv_cell_.z, nz_, z0, z1);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const int c = (z * ny_ + y) * nx_ + x;
          for (int k = cell_start_[static_cast<std::size_t>(c)]; k < cell_start_[static_cast<std::size_t>(c) + 1]; ++k)
            f(cell_items_[static_cast<std::size_t>(k)]);
        }
  }
  // Particles binned at the last build.
  std::size_t binned_count() const { return cell_of_.size(); }

  std::size_t rows() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  const std::vector<std::int32_t>& offsets() const { return offsets_; }
  const std::vector<std::int32_t>& neighbors() const { return neighbors_; }
  std::size_t size() const { return neighbors_.size(); }
  HistoryPool& history() { return history_; }
  double built_range() const { return built_range_; }
  double skin() const { return skin_; }
  std::uint64_t rebuild_count() const { return rebuilds_; }
  double cell_size() const { return cell_; }

 private:
  void bin(const Vec3* x, std::size_t n, double cell);
  void carry_history(int threads);

  Vec3 lo_, hi_;
  double skin_ = 0.0;
  double cell_ = 0.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  Vec3 inv_cell_;  // cells per metre along x, y, z
  std::vector<std::int32_t> cell_of_, cell_start_, cell_items_;

  std::vector<std::int32_t> offsets_, neighbors_;
  std::vector<Vec3> reference_;
  double built_range_ = -1.0;
  std::uint64_t rebuilds_ = 0;

  double inner_skin_ = 0.0;
  std::vector<std::int32_t> inner_offsets_, inner_j_, inner_k_;
  std::vector<std::vector<std::int32_t>> inner_thread_j_, inner_thread_k_;
  std::vector<Vec3> inner_reference_;
  double inner_built_range_ = -1.0;
  std::uint64_t inner_rebuilds_ = 0;

  std::vector<std::int32_t> slot_of_;  // per entry

  // The previous list and its slots in the current index space, for carrying
  // history: the last build's arrays, or what remap_particles() made of them.
  std::vector<std::int32_t> prev_offsets_, prev_neighbors_, prev_slot_of_;
  bool prev_is_current_ = true;  // no remap since the last build

  std::vector<std::vector<std::int32_t>> thread_rows_;
  std::vector<std::int32_t> row_count_;
  std::vector<std::int32_t> order_;  // scratch of carry_history
  HistoryPool history_;
};

}  // namespace granula::kernel
