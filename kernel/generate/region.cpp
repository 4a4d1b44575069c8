// SPDX-License-Identifier: MIT
#include "generate/region.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace granula::kernel {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

bool finite(const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

// A unit vector perpendicular to unit vector a, from the coordinate axis least
// aligned with a (so the cross product is never near zero).
Vec3 perpendicular(const Vec3& a) {
  const double ax = std::abs(a.x), ay = std::abs(a.y), az = std::abs(a.z);
  const Vec3 e = (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 p = cross(a, e);
  return p / norm(p);
}

}  // namespace

Region validate_region(const Region& region) {
  return std::visit(
      Overloaded{
          [](const BoxRegion& b) -> Region {
            if (!finite(b.min) || !finite(b.max)) throw std::invalid_argument("box region: min and max must be finite");
            for (int k = 0; k < 3; ++k) {
              if (!(b.max[k] > b.min[k])) {
                throw std::invalid_argument(fmt::format("box region: expected max > min in every coordinate, found "
                                                        "min[{0}] = {1}, max[{0}] = {2}",
                                                        k, b.min[k], b.max[k]));
              }
            }
            return b;
          },
          [](const CylinderRegion& c) -> Region {
            if (!finite(c.base) || !finite(c.axis) || !std::isfinite(c.radius) || !std::isfinite(c.length)) {
              throw std::invalid_argument("cylinder region: base, axis, radius and length must be finite");
            }
            const double a = norm(c.axis);
            if (!(a > 0.0)) throw std::invalid_argument("cylinder region: axis must not be the zero vector");
            if (!(c.radius > 0.0)) {
              throw std::invalid_argument(fmt::format("cylinder region: expected radius > 0, found {}", c.radius));
            }
            if (!(c.length > 0.0)) {
              throw std::invalid_argument(fmt::format("cylinder region: expected length > 0, found {}", c.length));
            }
            CylinderRegion out = c;
            out.axis = c.axis / a;
            return out;
          }},
      region);
}

const char* region_kind(const Region& region) {
  return std::holds_alternative<BoxRegion>(region) ? "box" : "cylinder";
}

double region_volume(const Region& region) {
  return std::visit(Overloaded{[](const BoxRegion& b) {
                                 const Vec3 d = b.max - b.min;
                                 return d.x * d.y * d.z;
                               },
                               [](const CylinderRegion& c) { return std::numbers::pi * c.radius * c.radius * c.length; }},
                    region);
}

RegionFrame region_frame(const Region& region) {
  return std::visit(Overloaded{[](const BoxRegion& b) {
                                 return RegionFrame{b.min, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
                               },
                               [](const CylinderRegion& c) {
                                 const Vec3 u = perpendicular(c.axis);
                                 return RegionFrame{c.base, u, cross(c.axis, u), c.axis};
                               }},
                    region);
}

void region_bounds(const Region& region, Vec3& lo, Vec3& hi) {
  std::visit(Overloaded{[&](const BoxRegion& b) {
                          lo = b.min;
                          hi = b.max;
                        },
                        [&](const CylinderRegion& c) {
                          // Per coordinate k the disc of radius R normal to a
                          // extends R sqrt(1 - a_k^2) either side of its centre.
                          const Vec3 top = c.base + c.length * c.axis;
                          double e[3];
                          for (int k = 0; k < 3; ++k) e[k] = c.radius * std::sqrt(std::max(0.0, 1.0 - c.axis[k] * c.axis[k]));
                          lo = {std::min(c.base.x, top.x) - e[0], std::min(c.base.y, top.y) - e[1],
                                std::min(c.base.z, top.z) - e[2]};
                          hi = {std::max(c.base.x, top.x) + e[0], std::max(c.base.y, top.y) + e[1],
                                std::max(c.base.z, top.z) + e[2]};
                        }},
             region);
}

bool sphere_inside(const Region& region, const Vec3& centre, double r) {
  return std::visit(Overloaded{[&](const BoxRegion& b) {
                                 return b.min.x <= centre.x - r && centre.x + r <= b.max.x &&
                                        b.min.y <= centre.y - r && centre.y + r <= b.max.y &&
                                        b.min.z <= centre.z - r && centre.z + r <= b.max.z;
                               },
                               [&](const CylinderRegion& c) {
                                 const Vec3 d = centre - c.base;
                                 const double t = dot(d, c.axis);
                                 if (!(r <= t && t <= c.length - r) || r > c.radius) return false;
                                 const double rho_max = c.radius - r;
                                 return norm2(d - t * c.axis) <= rho_max * rho_max;
                               }},
                    region);
}

}  // namespace granula::kernel
