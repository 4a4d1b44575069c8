// SPDX-License-Identifier: MIT
// WallSet: the particle-wall candidate list, its rebuild criterion and the
// history remapping across rebuilds and particle re-sorts.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "walls/wall_internal.hpp"

namespace granula::kernel {

void WallSet::ensure_scratch(int threads) {
  while (scratch_.size() < static_cast<std::size_t>(threads)) scratch_.push_back(std::make_unique<ThreadScratch>());
}

bool WallSet::update_candidates(const Vec3* x, const double* r, std::size_t n, double range, double skin,
                                bool force) {
  if (!(skin >= 0.0) || !(range >= 0.0))
    throw std::invalid_argument("update_candidates: range and skin must be >= 0, got range " +
                                std::to_string(range) + ", skin " + std::to_string(skin));
  const bool forced = force || force_rebuild_ || remap_pending_ || !built_ || n != ref_x_.size() ||
                      skin != built_skin_;
  bool rebuild = forced;
  if (!rebuild) {
    // A pair not in the list had gap >= built_range + skin; its gap has since
    // shrunk by at most (particle displacement + radius growth) + wall
    // displacement, and the pairs that matter now are those below `range`.
    const double drift = max_particle_displacement(x, r, n) + max_wall_displacement() +
                         std::max(0.0, range - built_range_);
    rebuild = drift > 0.5 * skin;
  }
  if (!rebuild) return false;
  if (forced) ++stats_.forced; else ++stats_.by_displacement;
  build(x, r, n, range, skin);
  return true;
}

// max_i (|x_i - x_ref_i| + radius growth_i), bounded above by the sum of the
// two maxima, which needs no square root per particle.
double WallSet::max_particle_displacement(const Vec3* x, const double* r, std::size_t n) const {
  double moved2 = 0.0, grown = 0.0;
  const Vec3* ref = ref_x_.data();
  const double* ref_r = ref_r_.data();
  const auto count = static_cast<std::ptrdiff_t>(n);
  const int team = team_size(threads_, n, kMinParticlesPerThread);
#pragma omp parallel for schedule(static) reduction(max : moved2, grown) num_threads(team) if (team > 1)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    moved2 = std::max(moved2, norm2(x[i] - ref[i]));
    grown = std::max(grown, r[i] - ref_r[i]);
  }
  return std::sqrt(moved2) + grown;
}

double WallSet::max_wall_displacement() const {
  double worst = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w)
    worst = std::max(worst, surface_displacement(static_cast<int>(w), ref_time_, time_));
  return worst;
}

void WallSet::collect_candidates(const Vec3& x, double r, double cutoff, ThreadScratch& s) const {
  for (const auto& wp : walls_) {
    const Wall& w = *wp;
    switch (w.kind) {
      case WallKind::kPlane:
        if (plane_point(x, w.point, w.dir).distance - r < cutoff) s.elements.push_back(w.first_element);
        break;
      case WallKind::kDisc:
        if (disc_point(x, w.point, w.dir, w.radius).distance - r < cutoff) s.elements.push_back(w.first_element);
        break;
      case WallKind::kCylinder: {
        // The open ends: a centre within `cutoff` of [0, length] may enter it.
        const WallPoint p = cylinder_point(x, w.point, w.dir, w.radius, w.length, w.inside, cutoff);
        if (p.valid && p.distance - r < cutoff) s.elements.push_back(w.first_element);
        break;
      }
      case WallKind::kMesh: {
        const Vec3 xb = w.pose.to_body(x);
        const double reach = r + cutoff;
        w.mesh->query(xb, reach, s.query, s.query_scratch);
        for (const std::int32_t k : s.query) s.elements.push_back(w.first_element + k);
        break;
      }
    }
  }
}

void WallSet::build(const Vec3* x, const double* r, std::size_t n, double range, double skin) {
  flush_ended();  // their slots are about to be renumbered
  const int team = team_size(threads_, n, kMinParticlesPerThread);
  ensure_scratch(team);
  new_offsets_.assign(n + 1, 0);
  int used_threads = 1;
  const double cutoff = range + skin;
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
    used_threads = nt;
    ThreadScratch& s = *scratch_[static_cast<std::size_t>(t)];
    s.elements.clear();
    const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
    const std::size_t end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t before = s.elements.size();
      collect_candidates(x[i], r[i], cutoff, s);
      new_offsets_[i + 1] = static_cast<std::int32_t>(s.elements.size() - before);
    }
  }
  for (std::size_t i = 0; i < n; ++i) new_offsets_[i + 1] += new_offsets_[i];
  // Thread t's rows are the contiguous block it processed: concatenate in order.
  new_elements_.resize(static_cast<std::size_t>(new_offsets_[n]));
  for (int t = 0; t < used_threads; ++t) {
    const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(used_threads);
    const auto& e = scratch_[static_cast<std::size_t>(t)]->elements;
    std::copy(e.begin(), e.end(), new_elements_.begin() + new_offsets_[begin]);
  }
  remap_history(n);
  std::swap(offsets_, new_offsets_);
  std::swap(elements_, new_elements_);
  ref_x_.assign(x, x + n);
  ref_r_.assign(r, r + n);
  ref_time_ = time_;
  built_range_ = range;
  built_skin_ = skin;
  built_ = true;
  force_rebuild_ = false;
  remap_pending_ = false;
  pending_old_of_new_.clear();
  ++stats_.builds;
  stats_.entries = elements_.size();
  rows_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (offsets_[i] != offsets_[i + 1]) rows_.push_back(static_cast<std::int32_t>(i));
}

// new_to_old for each new slot: the old slot of the same (particle, element),
// found by merging the particle's old and new rows (both ascending).
void WallSet::remap_history(std::size_t n) {
  const std::size_t old_rows = offsets_.size() - 1;
  new_to_old_.assign(static_cast<std::size_t>(new_offsets_[n]), -1);
  const auto count = static_cast<std::ptrdiff_t>(n);
  const int team = team_size(threads_, n, kMinParticlesPerThread);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
  for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    std::int32_t old_i = -1;
    if (remap_pending_)
      old_i = pending_old_of_new_[i];
    else if (i < old_rows)
      old_i = static_cast<std::int32_t>(i);
    if (old_i < 0) continue;
    std::int32_t o = offsets_[static_cast<std::size_t>(old_i)];
    const std::int32_t o_end = offsets_[static_cast<std::size_t>(old_i) + 1];
    for (std::int32_t s = new_offsets_[i]; s < new_offsets_[i + 1]; ++s) {
      const std::int32_t e = new_elements_[static_cast<std::size_t>(s)];
      while (o < o_end && elements_[static_cast<std::size_t>(o)] < e) ++o;
      if (o < o_end && elements_[static_cast<std::size_t>(o)] == e) new_to_old_[static_cast<std::size_t>(s)] = o;
    }
  }
  history_.remap(new_to_old_, {});
}

void WallSet::remap_particles(const std::vector<std::int32_t>& old_to_new, std::size_t new_count) {
  // Compose with a remap still pending: rows are those of the last build.
  const std::size_t rows = offsets_.size() - 1;
  const std::size_t expected = remap_pending_ ? pending_old_of_new_.size() : rows;
  if (built_ && old_to_new.size() != expected)
    throw std::invalid_argument("remap_particles: old_to_new has " + std::to_string(old_to_new.size()) +
                                " entries, expected " + std::to_string(expected) + " (the current particle count)");
  std::vector<std::int32_t> old_of_new(new_count, -1);
  for (std::size_t i = 0; i < old_to_new.size(); ++i) {
    const std::int32_t j = old_to_new[i];
    if (j < 0) continue;
    if (static_cast<std::size_t>(j) >= new_count)
      throw std::invalid_argument("remap_particles: old particle " + std::to_string(i) + " maps to " +
                                  std::to_string(j) + ", beyond the new count " + std::to_string(new_count));
    const std::int32_t root = remap_pending_ ? pending_old_of_new_[i] : static_cast<std::int32_t>(i);
    old_of_new[static_cast<std::size_t>(j)] = (built_ && root >= 0 && static_cast<std::size_t>(root) < rows) ? root : -1;
  }
  pending_old_of_new_ = std::move(old_of_new);
  remap_pending_ = true;
  force_rebuild_ = true;
}

}  // namespace granula::kernel
