// SPDX-License-Identifier: MIT
#pragma once
// Fill regions. Each region has a local frame (origin, lateral axes u, v, and
// a "bottom-up" axis t) in which lattices are laid out and layers stacked:
//   box:      origin min, u = x, v = y, t = z (layers stack along +z)
//   cylinder: origin base, t = axis (layers stack from the base along the axis)
// A sphere is "inside" when all of it is: box: min <= c - r and c + r <= max
// per coordinate; cylinder: r <= t <= length - r and radial distance <= radius - r.
#include <string>
#include <variant>

#include "granula/vec3.hpp"

namespace granula::kernel {

struct BoxRegion {
  Vec3 min, max;
};

struct CylinderRegion {
  Vec3 base;            // centre of the bottom face
  Vec3 axis{0, 0, 1};   // normalized by validate_region()
  double radius = 0.0;
  double length = 0.0;
};

using Region = std::variant<BoxRegion, CylinderRegion>;

struct RegionFrame {
  Vec3 origin, u, v, t;  // orthonormal, right-handed
};

// Throws std::invalid_argument naming the bad value (max <= min, zero axis,
// non-positive radius or length, non-finite numbers). Returns the region with
// a cylinder's axis normalized.
Region validate_region(const Region& region);

const char* region_kind(const Region& region);  // "box" or "cylinder"
double region_volume(const Region& region);
RegionFrame region_frame(const Region& region);
// Axis-aligned bounding box of the region.
void region_bounds(const Region& region, Vec3& lo, Vec3& hi);
bool sphere_inside(const Region& region, const Vec3& centre, double r);

}  // namespace granula::kernel
