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
// each; a film thickness (a cube root) is computed only for a pair that could
// form a bridge.
#include <algorithm>
#include <cstddef>
#include <cstdint>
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

// Film thickness of a wall cell (Eq. 14); an unbounded wall carries no film.
inline double cell_film(const LiquidArrays& a, std::int32_t e) {
  const double area = a.cell_area[e];
  return area > 0.0 ? wall_film_thickness(a.cell_liquid[e], area) : 0.0;
}

class BridgeLifecycle {
 public:
  explicit BridgeLifecycle(double contact_angle_rad) : theta_(contact_angle_rad) {}

  LifecycleResult step(const PairBatch& pairs, PairHistoryId pair_bridge, const WallBatch& walls,
                       PairHistoryId wall_bridge, const LiquidArrays& a) {
    LifecycleResult res;
    count_bridges(pairs, pair_bridge, walls, wall_bridge, a, res);
    for (std::size_t k = 0; k < pairs.size; ++k) {
      double* bridge = pairs.history.slot(pair_bridge, pairs.slot[k]);
      const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
      double& li = a.particle_liquid[i];
      double& lj = a.particle_liquid[j];
      const double gap = pairs.gap[k];
      if (bridge[BridgeLayout::kVolume] > 0.0) {
        if (gap > bridge[BridgeLayout::kRuptureDistance]) {
          rupture(bridge, li, lj, count_[i], count_[j], res);
          continue;
        }
        keep(bridge, res);
      } else if ((li > 0.0 || lj > 0.0) && gap < film_bound(li, a.radius[i]) + film_bound(lj, a.radius[j]) &&
                 bridge_forms(gap, particle_film_thickness(li, a.radius[i]), particle_film_thickness(lj, a.radius[j]))) {
        form(bridge, li, lj, count_[i], count_[j], res);
      }
    }
    for (std::size_t k = 0; k < walls.size; ++k) {
      double* bridge = walls.history.slot(wall_bridge, walls.slot[k]);
      const auto i = static_cast<std::size_t>(walls.particle[k]);
      const std::int32_t e = walls.element[k];
      double& li = a.particle_liquid[i];
      double& lc = a.cell_liquid[e];
      const double gap = walls.gap[k];
      if (bridge[BridgeLayout::kVolume] > 0.0) {
        if (gap > bridge[BridgeLayout::kRuptureDistance]) {
          rupture(bridge, li, lc, count_[i], cell_count_[static_cast<std::size_t>(e)], res);
          continue;
        }
        keep(bridge, res);
      } else if ((li > 0.0 || lc > 0.0) && gap < film_bound(li, a.radius[i]) + cell_film(a, e) &&
                 bridge_forms(gap, particle_film_thickness(li, a.radius[i]), cell_film(a, e))) {
        form(bridge, li, lc, count_[i], cell_count_[static_cast<std::size_t>(e)], res);
      }
    }
    return res;
  }

 private:
  void count_bridges(const PairBatch& pairs, PairHistoryId pair_bridge, const WallBatch& walls,
                     PairHistoryId wall_bridge, const LiquidArrays& a, LifecycleResult& res) {
    count_.assign(a.n_particles, 0);
    cell_count_.assign(a.n_cells, 0);
    for (std::size_t k = 0; k < pairs.size; ++k) {
      const double vb = pairs.history.slot(pair_bridge, pairs.slot[k])[BridgeLayout::kVolume];
      if (vb <= 0.0) continue;
      ++count_[static_cast<std::size_t>(pairs.i[k])];
      ++count_[static_cast<std::size_t>(pairs.j[k])];
      ++res.bridges_seen;
      res.volume_seen += vb;
    }
    for (std::size_t k = 0; k < walls.size; ++k) {
      const double vb = walls.history.slot(wall_bridge, walls.slot[k])[BridgeLayout::kVolume];
      if (vb <= 0.0) continue;
      ++count_[static_cast<std::size_t>(walls.particle[k])];
      ++cell_count_[static_cast<std::size_t>(walls.element[k])];
      ++res.bridges_seen;
      res.volume_seen += vb;
    }
  }

  static void keep(const double* bridge, LifecycleResult& res) {
    ++res.bridges;
    res.bridge_volume += bridge[BridgeLayout::kVolume];
    res.max_rupture_distance = std::max(res.max_rupture_distance, bridge[BridgeLayout::kRuptureDistance]);
  }

  void form(double* bridge, double& li, double& lj, int& ni, int& nj, LifecycleResult& res) const {
    const BridgeFormation f = form_bridge(li, ni, lj, nj);
    if (!(f.bridge_volume > 0.0)) return;  // nothing to lend (round-off of a vanishing film)
    apply_formation(f, li, lj, bridge[BridgeLayout::kVolume]);
    bridge[BridgeLayout::kRuptureDistance] = rupture_distance(bridge[BridgeLayout::kVolume], theta_);  // Eq. 15
    ++ni;
    ++nj;
    ++res.formed;
    keep(bridge, res);
  }

  static void rupture(double* bridge, double& li, double& lj, int& ni, int& nj, LifecycleResult& res) {
    double& vb = bridge[BridgeLayout::kVolume];
    // The additions' rounding residues (at most 2^-53 of each receiver,
    // volume_rules.hpp) are not kept: the balance holds far inside 1e-12 without them.
    apply_rupture(rupture_bridge(vb), vb, li, lj);
    bridge[BridgeLayout::kRuptureDistance] = 0.0;
    --ni;
    --nj;
    ++res.ruptured;
  }

  double theta_;
  std::vector<int> count_, cell_count_;
};

}  // namespace granula::liquid
