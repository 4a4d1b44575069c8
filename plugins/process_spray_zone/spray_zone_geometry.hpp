// SPDX-License-Identifier: MIT
#pragma once
// The region of process.spray_zone: a cone (apex at the nozzle tip, opening
// along its axis up to a length) or a box. A particle is in the zone when its
// centre is.
#include <cmath>
#include <numbers>

#include "granula/vec3.hpp"

namespace granula::spray {

struct ZoneCone {
  Vec3 apex, axis;  // axis: unit
  double cos_half_angle = 1.0;
  double length = 0.0;
};

struct ZoneBox {
  Vec3 lo, hi;
};

inline ZoneCone make_zone_cone(const Vec3& apex, const Vec3& axis, double full_angle_deg, double length) {
  return {apex, axis / norm(axis), std::cos(0.5 * full_angle_deg * std::numbers::pi / 180.0), length};
}

// Inside the cone: 0 <= s <= length along the axis, and within the half angle.
inline bool inside(const ZoneCone& c, const Vec3& x) {
  const Vec3 d = x - c.apex;
  const double s = dot(d, c.axis);
  if (s < 0.0 || s > c.length) return false;
  return s >= c.cos_half_angle * norm(d);
}

inline bool inside(const ZoneBox& b, const Vec3& x) {
  return x.x >= b.lo.x && x.x <= b.hi.x && x.y >= b.lo.y && x.y <= b.hi.y && x.z >= b.lo.z && x.z <= b.hi.z;
}

}  // namespace granula::spray
