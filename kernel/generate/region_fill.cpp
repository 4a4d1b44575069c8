// SPDX-License-Identifier: MIT
// Spec validation, the shared grid and the overfill error; the arrangements
// themselves are in random_fill.cpp and lattice_fill.cpp.
#include "generate/region_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "generate/fill_internal.hpp"

namespace granula::kernel {

namespace fill_detail {

namespace {

// Mean sphere volume for radii uniform in [a, b]: (4/3) pi E[r^3], with
// E[r^3] = (b^4 - a^4) / (4 (b - a)).
double mean_sphere_volume(double a, double b) {
  const double mean_r3 = (b == a) ? a * a * a : (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
  return 4.0 / 3.0 * std::numbers::pi * mean_r3;
}

}  // namespace

SphereGrid make_grid(const Region& region, double query_radius, ExistingSpheres existing, std::size_t new_count) {
  Vec3 lo, hi;
  region_bounds(region, lo, hi);
  // About four cells per sphere at most: a sparse fill of a big region should
  // not allocate a cell per particle diameter.
  const std::size_t max_cells = std::clamp<std::size_t>(4 * (new_count + existing.positions.size()), 4096,
                                                        std::size_t{1} << 23);
  SphereGrid grid(lo, hi, 2.0 * query_radius, max_cells);
  for (std::size_t i = 0; i < existing.positions.size(); ++i) grid.insert(existing.positions[i], existing.radii[i]);
  return grid;
}

void throw_overfill(const FillSpec& spec, std::size_t placed, const std::string& why) {
  const double volume = region_volume(spec.region);
  const double phi = static_cast<double>(spec.count) * mean_sphere_volume(spec.radius_min, spec.radius_max) / volume;
  throw ParticleInputError(
      spec.where, 0,
      fmt::format("only {} of {} particles fit ({}); {} region volume {:.6g} m3, requested packing fraction {:.4g}; "
                  "use a bigger region or fewer particles{}",
                  placed, spec.count, why, region_kind(spec.region), volume, phi,
                  spec.arrangement == Arrangement::kLattice ? " (or a smaller lattice gap)" : ""));
}

}  // namespace fill_detail

namespace {

FillSpec validated(const FillSpec& spec, ExistingSpheres existing) {
  const auto fail = [&](const std::string& message) { throw ParticleInputError(spec.where, 0, message); };
  FillSpec out = spec;
  try {
    out.region = validate_region(spec.region);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  if (!(std::isfinite(spec.radius_min) && spec.radius_min > 0.0)) {
    fail(fmt::format("expected a radius > 0, found {}", spec.radius_min));
  }
  if (!(std::isfinite(spec.radius_max) && spec.radius_max >= spec.radius_min)) {
    fail(fmt::format("expected radius range [min, max] with max >= min, found [{}, {}]", spec.radius_min,
                     spec.radius_max));
  }
  if (spec.arrangement == Arrangement::kRandom && spec.max_attempts == 0) fail("expected max_attempts >= 1, found 0");
  if (!(std::isfinite(spec.gap) && spec.gap >= 0.0)) fail(fmt::format("expected lattice gap >= 0, found {}", spec.gap));
  if (!(spec.jitter >= 0.0 && spec.jitter <= 1.0)) {
    fail(fmt::format("expected lattice jitter in [0, 1], found {}", spec.jitter));
  }
  if (existing.positions.size() != existing.radii.size()) {
    fail(fmt::format("existing particles: {} positions but {} radii", existing.positions.size(),
                     existing.radii.size()));
  }
  return out;
}

}  // namespace

ParticleRecords fill_region(const FillSpec& spec, ExistingSpheres existing) {
  const FillSpec checked = validated(spec, existing);
  if (checked.count == 0) return {};
  return checked.arrangement == Arrangement::kRandom ? fill_detail::fill_random(checked, existing)
                                                     : fill_detail::fill_lattice(checked, existing);
}

std::size_t lattice_site_count(const FillSpec& spec) {
  return fill_detail::count_lattice_sites(validated(spec, {}));
}

}  // namespace granula::kernel
