// SPDX-License-Identifier: MIT
#pragma once
// One step of the liquid-bridge lifecycle over the kernel's batches: count the
// bridges every partner holds, then form and rupture bridges in batch order,
// moving liquid with the conserving rules of liquid_common/volume_rules.hpp.
//
// The pass is serial on purpose: a formation's share depends on how many
// bridges its partners already hold and on their liquid left after earlier
// formations in the same step, so events that touch the same particle must be
// applied one after the other. Batch order is row order whatever the thread
// count, so the result is the same for any thread setting. Only pairs within
// the interaction range are visited, and only a few arithmetic operations
// each, without branches; a film thickness (a cube root) is computed only for
// a pair that could form a bridge.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "granula/views.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_common/film.hpp"
#include "liquid_common/volume_rules.hpp"

namespace granula::liquid {

// Where the lifecycle reads and writes liquid.
struct LiquidArrays {
  double* particle_liquid = nullptr;  // by particle index, m^3
  const double* radius = nullptr;     // dry (mechanical) radius, m
  double* cell_liquid = nullptr;      // by wall element, m^3 (nullptr: no elements)
  const double* cell_area = nullptr;  // m^2 (0: unbounded, no film)
  std::size_t n_particles = 0;
  std::size_t n_cells = 0;
};

struct LifecycleResult {
  std::size_t bridges = 0;          // bridges existing after the pass
  double bridge_volume = 0.0;       // their total volume, m^3
  double max_rupture_distance = 0.0;
  std::size_t formed = 0, ruptured = 0;
  std::size_t bridges_seen = 0;     // existing before the pass (to detect bridges the kernel dropped)
  double volume_seen = 0.0;
};

// An upper bound of Eq. 13 without the cube root: a shell of thickness h holds
// V = 4/3 pi ((r + h)^3 - r^3) >= 4 pi r^2 h, so h0 <= V / (4 pi r^2). Pairs whose
// gap exceeds the bounds' sum cannot form a bridge, and most pairs in range
// are such pairs: they skip the exact films.
inline double film_bound(double liquid, double r) { return liquid / (4.0 * std::numbers::pi * r * r); }

// The bound a pair scan compares with: film_bound for a particle with liquid,
// kept > 0 even where the division underflows, and exactly 0 without liquid,
// so that "bound_i + bound_j > 0" says "some partner has liquid".
inline double reach_bound(double liquid, double r) {
  return liquid > 0.0 ? std::max(film_bound(liquid, r), std::numeric_limits<double>::denorm_min()) : 0.0;
}

// Film thickness of a wall cell (Eq. 14); an unbounded wall carries no film.
inline double cell_film(const LiquidArrays& a, std::int32_t e) {
  const double area = a.cell_area[e];
  return area > 0.0 ? wall_film_thickness(a.cell_liquid[e], area) : 0.0;
}

// Whether a pair's gap can need an event this step: an existing bridge past
// its rupture distance, or a pair without one within the bounds' reach of its
// partners' films (the exact test of Eqs. 13 and 14 then decides). Evaluated
// for every pair without branches: bridged and free pairs are mixed at random
// in the batch, and events are rare (a few per step among thousands of pairs).
inline bool may_change(bool bridged, double gap, double rupture_at, double reach) {
  return (bridged & (gap > rupture_at)) | (!bridged & (gap < reach) & (reach > 0.0));
}

// x where `keep`, else +0.0, without a branch: GCC compiles "keep ? x : 0.0"
// to a jump, which the random mix of bridged and free entries mispredicts.
inline double kept_or_zero(bool keep, double x) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & (std::uint64_t{0} - keep));
}

// The bridges a pass keeps, summed in batch order: locals of the scan so that
// they stay in registers.
struct KeptBridges {
  std::size_t count = 0;
  double volume = 0.0;
  double max_rupture_distance = 0.0;
  // An entry without a bridge (volume 0, rupture distance 0) adds nothing:
  // + 0.0 and max(., 0.0) leave the sums unchanged, so every entry is added.
  void add(const double* bridge) {
    const bool bridged = bridge[BridgeLayout::kVolume] > 0.0;
    count += bridged;
    volume += kept_or_zero(bridged, bridge[BridgeLayout::kVolume]);
    max_rupture_distance = std::max(max_rupture_distance, kept_or_zero(bridged, bridge[BridgeLayout::kRuptureDistance]));
  }
};

class BridgeLifecycle {
 public:
  explicit BridgeLifecycle(double contact_angle_rad) : theta_(contact_angle_rad) {}

  // Two scans of the batches: the bridge count of every partner, then the
  // events in batch order. The second scan's common case (no event) reads the
  // entry's bridge and gap and the partners' film bounds, and nothing else.
  LifecycleResult step(const PairBatch& pairs, PairHistoryId pair_bridge, const WallBatch& walls,
                       PairHistoryId wall_bridge, const LiquidArrays& a) {
    LifecycleResult res;
    count_bridges(pairs, pair_bridge, walls, wall_bridge, a, res);
    refresh_bounds(a);
    formed_ = ruptured_ = 0;
    KeptBridges kept;
    for (std::size_t k = 0; k < pairs.size; ++k) {
      double* bridge = pairs.history.slot(pair_bridge, pairs.slot[k]);
      const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
      if (may_change(bridge[BridgeLayout::kVolume] > 0.0, pairs.gap[k], bridge[BridgeLayout::kRuptureDistance],
                     bound_[i] + bound_[j])) [[unlikely]]
        pair_event(bridge, pairs.gap[k], i, j, a);
      kept.add(bridge);
    }
    for (std::size_t k = 0; k < walls.size; ++k) {
      double* bridge = walls.history.slot(wall_bridge, walls.slot[k]);
      const auto i = static_cast<std::size_t>(walls.particle[k]), e = static_cast<std::size_t>(walls.element[k]);
      if (may_change(bridge[BridgeLayout::kVolume] > 0.0, walls.gap[k], bridge[BridgeLayout::kRuptureDistance],
                     bound_[i] + cell_bound_[e])) [[unlikely]]
        wall_event(bridge, walls.gap[k], i, e, a);
      kept.add(bridge);
    }
    res.bridges = kept.count;
    res.bridge_volume = kept.volume;
    res.max_rupture_distance = kept.max_rupture_distance;
    res.formed = formed_;
    res.ruptured = ruptured_;
    return res;
  }

 private:
  // Branch-free as well: whether an entry holds a bridge is a coin toss in
  // batch order. A free entry adds 0 to the counts and 0.0 to the volume.
  void count_bridges(const PairBatch& pairs, PairHistoryId pair_bridge, const WallBatch& walls,
                     PairHistoryId wall_bridge, const LiquidArrays& a, LifecycleResult& res) {
    count_.assign(a.n_particles, 0);
    cell_count_.assign(a.n_cells, 0);
    int* count = count_.data();
    int* cell_count = cell_count_.data();
    std::size_t seen = 0;
    double volume_seen = 0.0;
    for (std::size_t k = 0; k < pairs.size; ++k) {
      const double vb = pairs.history.slot(pair_bridge, pairs.slot[k])[BridgeLayout::kVolume];
      const bool bridged = vb > 0.0;
      count[pairs.i[k]] += bridged;
      count[pairs.j[k]] += bridged;
      seen += bridged;
      volume_seen += kept_or_zero(bridged, vb);
    }
    for (std::size_t k = 0; k < walls.size; ++k) {
      const double vb = walls.history.slot(wall_bridge, walls.slot[k])[BridgeLayout::kVolume];
      const bool bridged = vb > 0.0;
      count[walls.particle[k]] += bridged;
      cell_count[walls.element[k]] += bridged;
      seen += bridged;
      volume_seen += kept_or_zero(bridged, vb);
    }
    res.bridges_seen = seen;
    res.volume_seen = volume_seen;
  }

  // The partners' film bounds from their liquid at the start of the pass; the
  // events below keep them current as they move liquid.
  void refresh_bounds(const LiquidArrays& a) {
    bound_.resize(a.n_particles);
    for (std::size_t i = 0; i < a.n_particles; ++i) bound_[i] = reach_bound(a.particle_liquid[i], a.radius[i]);
    cell_bound_.resize(a.n_cells);
    for (std::size_t e = 0; e < a.n_cells; ++e) cell_bound_[e] = cell_film(a, static_cast<std::int32_t>(e));
  }

  // A pair may_change() flagged: rupture, or form if the exact films reach.
  void pair_event(double* bridge, double gap, std::size_t i, std::size_t j, const LiquidArrays& a) {
    double& li = a.particle_liquid[i];
    double& lj = a.particle_liquid[j];
    if (bridge[BridgeLayout::kVolume] > 0.0) {
      rupture(bridge, li, lj, count_[i], count_[j]);
    } else if ((li > 0.0 || lj > 0.0) && gap < film_bound(li, a.radius[i]) + film_bound(lj, a.radius[j]) &&
               bridge_forms(gap, particle_film_thickness(li, a.radius[i]), particle_film_thickness(lj, a.radius[j]))) {
      form(bridge, li, lj, count_[i], count_[j]);
    }
    bound_[i] = reach_bound(li, a.radius[i]);
    bound_[j] = reach_bound(lj, a.radius[j]);
  }

  void wall_event(double* bridge, double gap, std::size_t i, std::size_t e, const LiquidArrays& a) {
    double& li = a.particle_liquid[i];
    double& lc = a.cell_liquid[e];
    const auto cell = static_cast<std::int32_t>(e);
    if (bridge[BridgeLayout::kVolume] > 0.0) {
      rupture(bridge, li, lc, count_[i], cell_count_[e]);
    } else if ((li > 0.0 || lc > 0.0) && gap < film_bound(li, a.radius[i]) + cell_film(a, cell) &&
               bridge_forms(gap, particle_film_thickness(li, a.radius[i]), cell_film(a, cell))) {
      form(bridge, li, lc, count_[i], cell_count_[e]);
    }
    bound_[i] = reach_bound(li, a.radius[i]);
    cell_bound_[e] = cell_film(a, cell);
  }

  void form(double* bridge, double& li, double& lj, int& ni, int& nj) {
    const BridgeFormation f = form_bridge(li, ni, lj, nj);
    if (!(f.bridge_volume > 0.0)) return;  // nothing to lend (round-off of a vanishing film)
    apply_formation(f, li, lj, bridge[BridgeLayout::kVolume]);
    bridge[BridgeLayout::kRuptureDistance] = rupture_distance(bridge[BridgeLayout::kVolume], theta_);  // Eq. 15
    ++ni;
    ++nj;
    ++formed_;
  }

  void rupture(double* bridge, double& li, double& lj, int& ni, int& nj) {
    double& vb = bridge[BridgeLayout::kVolume];
    // The additions' rounding residues (at most 2^-53 of each receiver,
    // volume_rules.hpp) are not kept: the balance holds far inside 1e-12 without them.
    apply_rupture(rupture_bridge(vb), vb, li, lj);
    bridge[BridgeLayout::kRuptureDistance] = 0.0;
    --ni;
    --nj;
    ++ruptured_;
  }

  double theta_;
  std::vector<int> count_, cell_count_;
  std::vector<double> bound_, cell_bound_;  // reach_bound of each particle, cell_film of each cell
  std::size_t formed_ = 0, ruptured_ = 0;
};

}  // namespace granula::liquid
