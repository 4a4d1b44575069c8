// SPDX-License-Identifier: MIT
#include "neighbor/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "granula/parallel.hpp"

namespace granula::kernel {

namespace {
// Enough cells to keep the grid's memory bounded for a huge, sparse domain.
constexpr double kMaxCellsPerParticle = 8.0;
constexpr double kMinCells = 1024.0;
}  // namespace

void NeighborList::configure(const Vec3& lo, const Vec3& hi, double skin, double inner_skin) {
  lo_ = lo;
  hi_ = hi;
  skin_ = skin;
  inner_skin_ = inner_skin < 0.0 ? skin : std::min(inner_skin, skin);
}

NeighborList::RebuildNeed NeighborList::check(const Vec3* x, std::size_t n, double list_range, double batch_range,
                                              int threads) const {
  RebuildNeed need;
  if (built_range_ < 0.0 || reference_.size() != n || inner_reference_.size() != n) {
    need.list = need.inner = true;
    return need;
  }
  // A pair missing from the list had gap >= built_range + skin; two particles
  // that moved at most d each have since closed it by at most 2 d. The list
  // holds every pair within `list_range` while 2 d + (list_range -
  // built_range) < skin: a growing range uses up the skin instead of forcing a
  // rebuild on every step it grows. The inner list likewise, with its own skin
  // and the batch range.
  double d_list = 0.0, d_inner = 0.0;  // squared
  // One pass, two distances per particle: cheap, so threads only for large stores.
  const int team = team_size(threads, n, 8 * kMinItemsPerThread);
#pragma omp parallel for schedule(static) reduction(max : d_list, d_inner) num_threads(team) if (team > 1)
  for (std::size_t i = 0; i < n; ++i) {
    d_list = std::max(d_list, norm2(x[i] - reference_[i]));
    d_inner = std::max(d_inner, norm2(x[i] - inner_reference_[i]));
  }
  const double moved_list = 2.0 * std::sqrt(d_list), moved_inner = 2.0 * std::sqrt(d_inner);
  need.list = moved_list + std::max(0.0, list_range - built_range_) >= skin_;
  need.inner = moved_inner + std::max(0.0, batch_range - inner_built_range_) >= inner_skin_;
  // A new inner list is complete only if the pairs missing from the list
  // (gap >= built_range + skin - moved_list now) are beyond its reach.
  if (need.inner && moved_list + std::max(0.0, batch_range - built_range_) >= skin_ - inner_skin_) need.list = true;
  need.inner = need.inner || need.list;
  return need;
}

void NeighborList::bin(const Vec3* x, std::size_t n, double cell) {
  const Vec3 extent = hi_ - lo_;
  const double volume = std::max(extent.x * extent.y * extent.z, 1e-300);
  const double max_cells = std::max(kMinCells, kMaxCellsPerParticle * static_cast<double>(n));
  // Grow the cell until the grid is small enough.
  while (volume / (cell * cell * cell) > max_cells) cell *= 1.25;
  cell_ = cell;
  nx_ = std::max(1, static_cast<int>(std::floor(extent.x / cell)));
  ny_ = std::max(1, static_cast<int>(std::floor(extent.y / cell)));
  nz_ = std::max(1, static_cast<int>(std::floor(extent.z / cell)));
  const double sx = nx_ / extent.x, sy = ny_ / extent.y, sz = nz_ / extent.z;
  inv_cell_ = {sx, sy, sz};
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_ * nz_;
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = std::clamp(static_cast<int>((x[i].x - lo_.x) * sx), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((x[i].y - lo_.y) * sy), 0, ny_ - 1);
    const int cz = std::clamp(static_cast<int>((x[i].z - lo_.z) * sz), 0, nz_ - 1);
    cell_of_[i] = (cz * ny_ + cy) * nx_ + cx;
  }
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  cell_items_.resize(n);
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cell_items_[static_cast<std::size_t>(fill[cell_of_[i]]++)] = static_cast<std::int32_t>(i);
}

void NeighborList::build(const Vec3* x, const double* r, std::size_t n, double range, int threads,
                         double batch_range) {
  // Keep the old list (in the current index space) to carry the slots over;
  // after a remap, remap_particles() has already put it there.
  if (prev_is_current_) {
    prev_offsets_.swap(offsets_);
    prev_neighbors_.swap(neighbors_);
    prev_slot_of_.swap(slot_of_);
  }
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, r[i]);
  const double pad = range + skin_;
  bin(x, n, std::max(2.0 * rmax + pad, 1e-12));

  // Searching a particle's 27 cells costs ~1 us: a few hundred rows per thread.
  threads = team_size(threads, n, kMinItemsPerThread / 2);
  thread_rows_.resize(static_cast<std::size_t>(threads));
  row_count_.assign(n, 0);
  neighbors_.clear();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // Thread 0's rows come first: it writes straight into the list (no copy,
    // and no second buffer of the list's size on one thread).
    auto& out = t == 0 ? neighbors_ : thread_rows_[static_cast<std::size_t>(t)];
    out.clear();
    const std::size_t i0 = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
    const std::size_t i1 = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
    for (std::size_t i = i0; i < i1; ++i) {
      const int c = cell_of_[i];
      const int cx = c % nx_, cy = (c / nx_) % ny_, cz = c / (nx_ * ny_);
      const std::size_t row_begin = out.size();
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= nz_) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= ny_) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = cx + dx;
            if (xx < 0 || xx >= nx_) continue;
            const int cc = (z * ny_ + y) * nx_ + xx;
            for (int k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) {
              const std::int32_t j = cell_items_[static_cast<std::size_t>(k)];
              if (static_cast<std::size_t>(j) <= i) continue;
              const double cut = r[i] + r[j] + pad;
              if (norm2(x[j] - x[i]) < cut * cut) out.push_back(j);
            }
          }
        }
      }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(row_begin), out.end());
      row_count_[i] = static_cast<std::int32_t>(out.size() - row_begin);
    }
  }
  offsets_.resize(n + 1);
  offsets_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] = offsets_[i] + row_count_[i];
  std::size_t pos = neighbors_.size();
  neighbors_.resize(static_cast<std::size_t>(offsets_[n]));
  for (std::size_t t = 1; t < thread_rows_.size(); ++t) {
    const auto& rows = thread_rows_[t];
    std::copy(rows.begin(), rows.end(), neighbors_.begin() + static_cast<std::ptrdiff_t>(pos));
    pos += rows.size();
  }
  reference_.assign(x, x + n);
  built_range_ = range;
  ++rebuilds_;
  carry_history(threads);
  build_inner(x, r, batch_range < 0.0 ? range : std::min(batch_range, range), threads);
}

void NeighborList::build_inner(const Vec3* x, const double* r, double batch_range, int threads) {
  const std::size_t n = rows();
  const double pad = batch_range + inner_skin_;
  threads = team_size(threads, n, kMinItemsPerThread);
  inner_thread_j_.resize(static_cast<std::size_t>(threads));
  inner_thread_k_.resize(static_cast<std::size_t>(threads));
  inner_offsets_.assign(n + 1, 0);
  inner_j_.clear();
  inner_k_.clear();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // As in build(): thread 0 writes straight into the inner list.
    auto& out_j = t == 0 ? inner_j_ : inner_thread_j_[static_cast<std::size_t>(t)];
    auto& out_k = t == 0 ? inner_k_ : inner_thread_k_[static_cast<std::size_t>(t)];
    out_j.clear();
    out_k.clear();
    const std::size_t i0 = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
    const std::size_t i1 = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
    for (std::size_t i = i0; i < i1; ++i) {
      const Vec3 xi = x[i];
      for (std::int32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
        const std::int32_t j = neighbors_[static_cast<std::size_t>(k)];
        const double cut = r[i] + r[j] + pad;
        if (slot_of_[static_cast<std::size_t>(k)] < 0 && norm2(x[j] - xi) >= cut * cut) continue;
        out_j.push_back(j);
        out_k.push_back(k);
      }
      inner_offsets_[i + 1] = static_cast<std::int32_t>(out_j.size());  // within the thread's block
    }
  }
  // Thread blocks to global offsets, then the other threads' items appended.
  std::int32_t base = 0;
  for (int t = 0; t < threads; ++t) {
    const std::size_t i0 = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
    const std::size_t i1 = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
    for (std::size_t i = i0; i < i1; ++i) inner_offsets_[i + 1] += base;
    base = i1 > i0 ? inner_offsets_[i1] : base;
    if (t > 0) {
      inner_j_.insert(inner_j_.end(), inner_thread_j_[static_cast<std::size_t>(t)].begin(),
                      inner_thread_j_[static_cast<std::size_t>(t)].end());
      inner_k_.insert(inner_k_.end(), inner_thread_k_[static_cast<std::size_t>(t)].begin(),
                      inner_thread_k_[static_cast<std::size_t>(t)].end());
    }
  }
  inner_reference_.assign(x, x + n);
  inner_built_range_ = batch_range;
  ++inner_rebuilds_;
}

void NeighborList::carry_history(int threads) {
  const std::size_t n = rows();
  slot_of_.assign(neighbors_.size(), -1);
  const std::size_t prev_rows = prev_offsets_.empty() ? 0 : prev_offsets_.size() - 1;
  const std::size_t common = std::min(n, prev_rows);
  // Merge each row with its old self; a carried slot is taken out of the old
  // list so that what is left there afterwards is exactly the dropped pairs.
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::size_t i = 0; i < common; ++i) {
    std::int32_t a = offsets_[i], ae = offsets_[i + 1];
    std::int32_t b = prev_offsets_[i], be = prev_offsets_[i + 1];
    while (a < ae && b < be) {
      const std::int32_t ja = neighbors_[static_cast<std::size_t>(a)], jb = prev_neighbors_[static_cast<std::size_t>(b)];
      if (ja < jb) {
        ++a;
      } else if (jb < ja) {
        ++b;
      } else {
        slot_of_[static_cast<std::size_t>(a)] = prev_slot_of_[static_cast<std::size_t>(b)];
        prev_slot_of_[static_cast<std::size_t>(b)] = -1;
        ++a;
        ++b;
      }
    }
  }
  // Pairs that left the list give their slots back, in entry order (repeatable).
  for (const std::int32_t s : prev_slot_of_)
    if (s >= 0) history_.release(s);
  // Renumber the live slots in list order, which is batch order: the force
  // plugins then read history nearly sequentially until the next rebuild
  // (slots handed out in between come from the free list, anywhere). Copies
  // only live history, a few bytes per contact.
  order_.clear();
  for (std::int32_t& s : slot_of_)
    if (s >= 0) {
      order_.push_back(s);
      s = static_cast<std::int32_t>(order_.size() - 1);
    }
  history_.compact(order_, {});
  prev_is_current_ = true;
}

std::int32_t NeighborList::ensure_slot(std::size_t k) {
  std::int32_t& s = slot_of_[k];
  if (s < 0) s = history_.acquire();
  return s;
}

void NeighborList::release_slot(std::size_t k) {
  std::int32_t& s = slot_of_[k];
  if (s < 0) return;
  history_.release(s);
  s = -1;
}

void NeighborList::remap_particles(const std::vector<std::int32_t>& old_to_new) {
  // The pairs with a slot, in the new index space, sorted into rows for the
  // merge in the next build. A second remap before that build (particles
  // removed, then the store re-sorted) starts from what the first one made.
  const bool from_list = prev_is_current_;
  const std::vector<std::int32_t>& off = from_list ? offsets_ : prev_offsets_;
  const std::vector<std::int32_t>& nb = from_list ? neighbors_ : prev_neighbors_;
  const std::vector<std::int32_t>& slot_of = from_list ? slot_of_ : prev_slot_of_;
  struct Entry { std::int32_t i, j, slot; std::uint8_t swapped; };
  std::vector<Entry> entries;
  entries.reserve(history_.live());
  const std::size_t n_old = off.empty() ? 0 : off.size() - 1;
  std::int32_t new_n = 0;
  for (std::int32_t m : old_to_new) new_n = std::max(new_n, m + 1);
  for (std::size_t i = 0; i < n_old && i < old_to_new.size(); ++i) {
    const std::int32_t ni = old_to_new[i];
    if (ni < 0) continue;
    for (std::int32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::int32_t s = slot_of[static_cast<std::size_t>(k)];
      if (s < 0) continue;
      const auto oj = static_cast<std::size_t>(nb[static_cast<std::size_t>(k)]);
      const std::int32_t nj = oj < old_to_new.size() ? old_to_new[oj] : -1;
      if (nj < 0) continue;
      if (ni < nj) entries.push_back({ni, nj, s, 0});
      else entries.push_back({nj, ni, s, 1});
    }
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); });
  std::vector<std::int32_t> order(entries.size());
  std::vector<std::uint8_t> swapped(entries.size());
  std::vector<std::int32_t> new_offsets(static_cast<std::size_t>(new_n) + 1, 0);
  std::vector<std::int32_t> new_neighbors(entries.size()), new_slots(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    ++new_offsets[static_cast<std::size_t>(entries[k].i) + 1];
    new_neighbors[k] = entries[k].j;
    order[k] = entries[k].slot;
    swapped[k] = entries[k].swapped;
    new_slots[k] = static_cast<std::int32_t>(k);  // compact() numbers them in this order
  }
  std::partial_sum(new_offsets.begin(), new_offsets.end(), new_offsets.begin());
  // Slots of pairs that lost a partner are dropped by the renumbering.
  history_.compact(order, swapped);
  prev_offsets_.swap(new_offsets);
  prev_neighbors_.swap(new_neighbors);
  prev_slot_of_.swap(new_slots);
  prev_is_current_ = false;
  built_range_ = -1.0;  // forces the rebuild
}

}  // namespace granula::kernel
