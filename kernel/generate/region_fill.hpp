// SPDX-License-Identifier: MIT
#pragma once
// Filling a region with non-overlapping spheres, each wholly inside the region
// and clear of the particles placed before (passed in as `existing`).
//
// Arrangements:
//  - kRandom: random sequential addition. For each particle in turn a radius is
//    drawn, then centres are drawn uniformly where the sphere fits inside the
//    region until one overlaps nothing (a cell grid makes a try O(1)); after
//    max_attempts failed tries for one particle the fill gives up. RSA of equal
//    spheres jams near a packing fraction of 0.38 (Torquato 2006), so ask for
//    well below that.
//  - kLattice: simple cubic or hexagonal close packed sites with nearest-site
//    distance a = 2 r_max (1 + gap) (times 1 + 1e-10, so that spheres meant
//    to touch never overlap by rounding). Sites keep a/2 from every face of the
//    region, layers are filled bottom-up along the region's t axis (box: +z,
//    cylinder: its axis from the base); in the one partially filled layer the
//    sites are a seeded random subset, so a partial fill looks like a settled
//    stack. Lateral placement: a box's lattice is centred in x and y; a
//    cylinder's has a site on the axis. Sites whose sphere (any jitter) could
//    touch an existing particle are skipped. Optional jitter moves each centre
//    by a random vector of length <= jitter * gap * r_max, which keeps every
//    pair and every face clear (two spheres move at most 2 gap r_max closer).
//    Simple cubic sites in a box number floor(Lx/a) floor(Ly/a) floor(Lz/a).
//
// Radii: uniform in [radius_min, radius_max] (equal: one fixed radius).
// Random numbers: std::mt19937_64 seeded with `seed`, turned into numbers by
// deterministic_random.hpp, so a fill is bit-identical on every machine built
// with IEEE doubles and no floating-point contraction.
//
// Throws ParticleInputError (source = spec.where, no line) when the count does
// not fit, saying how many did, the region's volume and the packing fraction
// requested, e.g.
//   cfg.json: /particles/0: only 301 of 400 particles fit (random sequential
//   addition found no free place for particle 302 in 10000 tries); box region
//   volume 0.001 m3, requested packing fraction 0.41; use a bigger region or
//   fewer particles
// and likewise for a bad spec (max <= min, zero axis, radius <= 0, jitter
// outside [0, 1], ...).
#include <cstdint>
#include <span>
#include <string>

#include "generate/particle_records.hpp"
#include "generate/region.hpp"

namespace granula::kernel {

enum class Arrangement { kRandom, kLattice };
enum class LatticeType { kSimpleCubic, kHexagonalClosePacked };

struct FillSpec {
  Region region = BoxRegion{};
  std::size_t count = 0;
  Arrangement arrangement = Arrangement::kRandom;
  std::int32_t species = 0;
  double radius_min = 0.0;  // radius_min == radius_max: one radius
  double radius_max = 0.0;
  Vec3 velocity;            // of every filled particle; angular velocity is 0
  std::uint64_t seed = 1;
  std::uint64_t first_id = 1;  // ids first_id, first_id + 1, ... in fill order
  // random
  std::size_t max_attempts = 10000;  // failed tries for one particle before giving up
  // lattice
  LatticeType lattice = LatticeType::kHexagonalClosePacked;
  double gap = 0.05;    // a = 2 r_max (1 + gap)
  double jitter = 0.0;  // 0..1, fraction of the clearance gap * r_max
  // Names the config entry in errors, e.g. "configs/drum.json: /particles/0".
  std::string where = "region fill";
};

// The spheres already in the scene (positions[i], radii[i]).
struct ExistingSpheres {
  std::span<const Vec3> positions;
  std::span<const double> radii;
};

ParticleRecords fill_region(const FillSpec& spec, ExistingSpheres existing = {});

// Number of lattice sites (ignoring existing particles) the spec's region holds.
std::size_t lattice_site_count(const FillSpec& spec);

}  // namespace granula::kernel
