// SPDX-License-Identifier: MIT
#pragma once
// The batch loops of the capillary plugins: for every pair (or particle-wall
// contact) that carries a liquid bridge, evaluate a capillary law from
// liquid_common/capillary.hpp and add the attraction +F n to the entry's force
// (the force on i; the kernel applies -F n to j). The force is central, so no
// torque is added.
//
// Cost: a batch without any bridge costs one serial pass that reads the bridge
// volumes and stops at the first bridge it finds; dry scenes pay nothing else.
// In a wet batch each part first lists its bridged entries without a branch
// (liquid_bridges/bridged_entries.hpp) and evaluates the law for those only,
// with gamma and cos(theta) folded in once per call (Law::prepare).
//
// Determinism: each loop also returns the sum of |F| over the bridges and their
// count (for the mean_capillary_force observable). OpenMP's reduction clause
// does not fix the order in which threads' partial sums are combined (libgomp
// adds them as threads arrive), so the batch is cut here into `team`
// contiguous chunks, each chunk sums its own entries in index order, and the
// chunk sums are added in chunk order afterwards: the result depends only on
// the batch and the thread count.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "granula/parallel.hpp"
#include "granula/views.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_bridges/bridged_entries.hpp"
#include "liquid_capillary_common/capillary_params.hpp"

namespace granula::liquid {

// What one force call saw: the sum of the force magnitudes over the bridges of
// the batch (N) and how many bridges there were.
struct CapillarySums {
  double force_sum = 0.0;
  std::size_t bridges = 0;
};

// Eq. 12 of the coating paper: R = r_i r_j / (r_i + r_j).
inline double pair_effective_radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }

// Scratch of the batch loops, kept by the plugin so that the hot path does not
// allocate once it has grown to the batch and team sizes.
struct CapillaryScratch {
  std::vector<CapillarySums> partials;  // by part
  std::vector<std::int32_t> bridged;    // bridged entries, each part in its own range
};

namespace detail {

inline double bridge_volume(const HistoryArrays& history, PairHistoryId bridge, std::int32_t slot) {
  return history.slot(bridge, slot)[BridgeLayout::kVolume];
}

inline bool any_bridge(const HistoryArrays& history, PairHistoryId bridge, const std::int32_t* slot, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    if (bridge_volume(history, bridge, slot[k]) > 0.0) return true;
  return false;
}

// Entries [begin, end) of chunk c when n entries are cut into `chunks` parts.
inline std::size_t chunk_begin(std::size_t n, int chunks, int c) {
  return n / static_cast<std::size_t>(chunks) * static_cast<std::size_t>(c) +
         std::min(n % static_cast<std::size_t>(chunks), static_cast<std::size_t>(c));
}

inline CapillarySums add_in_order(const std::vector<CapillarySums>& partials) {
  CapillarySums total;
  for (const CapillarySums& s : partials) {
    total.force_sum += s.force_sum;
    total.bridges += s.bridges;
  }
  return total;
}

// The shared loop. Radius(k) gives the radius the law takes for entry k.
template <class Law, class Radius>
CapillarySums add_forces(const CapillaryParams& c, PairHistoryId bridge, int threads, std::size_t n,
                         const std::int32_t* slot, const double* gap, const Vec3* normal, Vec3* force,
                         const HistoryArrays& history, const Radius& radius, CapillaryScratch& scratch) {
  if (n == 0 || !any_bridge(history, bridge, slot, n)) return {};
  const int team = team_size(threads, n);
  scratch.partials.assign(static_cast<std::size_t>(team), CapillarySums{});
  scratch.bridged.resize(n);
  CapillarySums* partials = scratch.partials.data();
  std::int32_t* bridged = scratch.bridged.data();
  const auto law = Law::prepare(c.surface_tension, c.contact_angle);
  const double min_gap = c.min_gap;
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
  for (int part = 0; part < team; ++part) {
    CapillarySums s;
    const std::size_t begin = chunk_begin(n, team, part), end = chunk_begin(n, team, part + 1);
    const std::size_t count = list_bridged(history, bridge, slot, begin, end, bridged + begin);
    for (std::size_t t = 0; t < count; ++t) {
      const auto k = static_cast<std::size_t>(bridged[begin + t]);
      const double f = law(formula_gap(gap[k], min_gap), radius(k), bridge_volume(history, bridge, slot[k]));
      force[k] += f * normal[k];  // attraction: towards j (or the wall)
      s.force_sum += std::fabs(f);
    }
    s.bridges = count;
    partials[part] = s;
  }
  return add_in_order(scratch.partials);
}

}  // namespace detail

// Particle pairs: R from Eq. 12.
template <class Law>
CapillarySums add_pair_capillary_forces(const CapillaryParams& c, PairHistoryId bridge, const StepContext& ctx,
                                        PairBatch& b, CapillaryScratch& scratch) {
  const double* r = ctx.particles.radius;
  const std::int32_t* i = b.i;
  const std::int32_t* j = b.j;
  const auto radius = [r, i, j](std::size_t k) { return pair_effective_radius(r[i[k]], r[j[k]]); };
  return detail::add_forces<Law>(c, bridge, ctx.threads, b.size, b.slot, b.gap, b.normal, b.force, b.history, radius,
                                 scratch);
}

// Particle-wall contacts: the law takes the particle's radius (PHYSICS.md).
template <class Law>
CapillarySums add_wall_capillary_forces(const CapillaryParams& c, PairHistoryId bridge, const StepContext& ctx,
                                        WallBatch& b, CapillaryScratch& scratch) {
  const double* r = ctx.particles.radius;
  const std::int32_t* particle = b.particle;
  const auto radius = [r, particle](std::size_t k) { return r[particle[k]]; };
  return detail::add_forces<Law>(c, bridge, ctx.threads, b.size, b.slot, b.gap, b.normal, b.force, b.history, radius,
                                 scratch);
}

// The mean capillary force over the bridges of the current step, from the sums
// of the last pair and wall calls. The kernel calls a force stage only for a
// non-empty batch, so sums are kept with their step and count only when they
// are the current step's: a batch that emptied leaves no stale value behind.
class CapillaryTally {
 public:
  void record_pairs(std::uint64_t step, const CapillarySums& s) { pairs_ = {step, s}; }
  void record_walls(std::uint64_t step, const CapillarySums& s) { walls_ = {step, s}; }
  double mean(std::uint64_t step) const {
    double sum = 0.0;
    std::size_t count = 0;
    for (const Entry* e : {&pairs_, &walls_}) {
      if (e->step != step) continue;
      sum += e->sums.force_sum;
      count += e->sums.bridges;
    }
    return count ? sum / static_cast<double>(count) : 0.0;
  }

 private:
  struct Entry {
    std::uint64_t step = UINT64_MAX;  // never a real step: nothing recorded yet
    CapillarySums sums;
  };
  Entry pairs_, walls_;
};

}  // namespace granula::liquid
