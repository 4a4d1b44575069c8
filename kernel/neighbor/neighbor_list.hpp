// SPDX-License-Identifier: MIT
#pragma once
// Verlet neighbour list over a linked-cell grid: a half list in CSR form
// (row i holds the j > i whose centres are closer than r_i + r_j + range + skin,
// sorted ascending). Each entry records its pair's history slot in the pool
// (-1: none; PairContacts hands slots out as pairs enter the batch). On a
// rebuild the slots of pairs present in both lists are carried over by merging
// the sorted rows, so the step loop never searches for a pair's history, and no
// history moves.
#include <cstdint>
#include <vector>

#include "core/history_pool.hpp"
#include "granula/vec3.hpp"

namespace granula::kernel {

class NeighborList {
 public:
  // The grid covers [lo, hi]; particles outside are clamped into edge cells
  // (the kernel removes particles that leave the domain).
  void configure(const Vec3& lo, const Vec3& hi, double skin);

  // True when a particle moved more than half the skin left since the last
  // build: the skin minus the growth of the interaction range since then.
  bool needs_rebuild(const Vec3* x, std::size_t n, double range, int threads) const;

  // Rebuilds the list; history of surviving pairs is carried over.
  void build(const Vec3* x, const double* r, std::size_t n, double range, int threads);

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
  std::vector<std::int32_t> cell_of_, cell_start_, cell_items_;

  std::vector<std::int32_t> offsets_, neighbors_;
  std::vector<Vec3> reference_;
  double built_range_ = -1.0;
  std::uint64_t rebuilds_ = 0;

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
