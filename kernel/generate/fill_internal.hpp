// SPDX-License-Identifier: MIT
#pragma once
// Pieces shared by the random and lattice fills (not part of the public API).
#include <string>

#include "generate/deterministic_random.hpp"
#include "generate/region_fill.hpp"
#include "generate/sphere_grid.hpp"

namespace granula::kernel::fill_detail {

// A uniform radius in [radius_min, radius_max] (no draw for a fixed radius, so
// a monodisperse fill uses its random numbers for positions only).
inline double draw_radius(Rng& rng, const FillSpec& spec) {
  if (spec.radius_max == spec.radius_min) return spec.radius_min;
  return uniform_double(rng, spec.radius_min, spec.radius_max);
}

// A grid over the region's bounding box holding the existing spheres, with
// cells sized for queries of radius `query_radius`.
SphereGrid make_grid(const Region& region, double query_radius, ExistingSpheres existing, std::size_t new_count);

// The count did not fit: "only <placed> of <count> particles fit (<why>); region
// <kind> volume V m3, requested packing fraction phi; ...".
[[noreturn]] void throw_overfill(const FillSpec& spec, std::size_t placed, const std::string& why);

ParticleRecords fill_random(const FillSpec& spec, ExistingSpheres existing);
ParticleRecords fill_lattice(const FillSpec& spec, ExistingSpheres existing);
std::size_t count_lattice_sites(const FillSpec& spec);

}  // namespace granula::kernel::fill_detail
