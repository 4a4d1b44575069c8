// SPDX-License-Identifier: MIT
#pragma once
// Closest points between a particle centre and the wall primitives, as pure
// inline functions (tested without a WallSet). Every function returns the
// closest surface point, the unit normal from the centre towards that point and
// a distance such that the contact gap is `distance - r` for all wall types:
//   plane    signed distance to the plane (negative behind it, so a particle
//            that tunnelled through is pushed back to the front side)
//   disc     |x - p| (two-sided; the rim is part of the disc)
//   cylinder R - rho inside, rho - R outside (negative on the wrong side)
//   triangle |x - p| (two-sided), with the feature (face, edge, vertex) that
//            holds the closest point, which the mesh de-duplication needs.
#include <cmath>
#include <cstdint>

#include "granula/vec3.hpp"

namespace granula::kernel {

struct WallPoint {
  Vec3 point;             // closest point on the surface
  Vec3 normal;            // unit, from the particle centre towards `point`
  double distance = 0.0;  // gap = distance - r
  bool valid = true;      // false: the wall cannot touch this particle (open cylinder end)
};

// A unit vector perpendicular to the unit vector u (deterministic choice).
inline Vec3 any_perpendicular(const Vec3& u) {
  // Cross with the coordinate axis least aligned with u: well conditioned.
  const Vec3 e = (std::fabs(u.x) <= std::fabs(u.y) && std::fabs(u.x) <= std::fabs(u.z)) ? Vec3{1, 0, 0}
                 : (std::fabs(u.y) <= std::fabs(u.z))                                   ? Vec3{0, 1, 0}
                                                                                        : Vec3{0, 0, 1};
  const Vec3 p = cross(u, e);
  return p / norm(p);
}

// One-sided infinite plane; particles live on the side `unit_normal` points to.
inline WallPoint plane_point(const Vec3& x, const Vec3& point, const Vec3& unit_normal) {
  const double d = dot(x - point, unit_normal);
  return {x - d * unit_normal, -unit_normal, d, true};
}

// Two-sided flat disc: closest point on the face, or on the rim beyond it.
inline WallPoint disc_point(const Vec3& x, const Vec3& center, const Vec3& unit_normal, double radius) {
  const Vec3 rel = x - center;
  const double h = dot(rel, unit_normal);
  const Vec3 in_plane = rel - h * unit_normal;
  const double rho = norm(in_plane);
  if (rho <= radius) {
    // Centre exactly in the disc plane: no side is preferred, push towards +normal.
    const Vec3 n = h < 0.0 ? unit_normal : -unit_normal;
    return {center + in_plane, n, std::fabs(h), true};
  }
  const Vec3 p = center + (radius / rho) * in_plane;
  const Vec3 to_p = p - x;
  const double dist = norm(to_p);  // > 0 since rho > radius
  return {p, to_p / dist, dist, true};
}

// Open cylinder: axis through `base` along `unit_axis`, covering axial
// coordinates [0, length]. `inside`: particles live inside (gap = R - rho - r),
// else outside (gap = rho - R - r). A centre whose axial coordinate lies outside
// [-axial_margin, length + axial_margin] gets valid = false; contact detection
// uses margin 0 (open ends), candidate building a margin of range + skin.
inline WallPoint cylinder_point(const Vec3& x, const Vec3& base, const Vec3& unit_axis, double radius,
                                double length, bool inside, double axial_margin = 0.0) {
  const Vec3 rel = x - base;
  const double s = dot(rel, unit_axis);
  WallPoint out;
  out.valid = s >= -axial_margin && s <= length + axial_margin;
  const Vec3 radial = rel - s * unit_axis;
  const double rho = norm(radial);
  // On the axis every radial direction is equally close: take a fixed one.
  const Vec3 e = rho > 0.0 ? radial / rho : any_perpendicular(unit_axis);
  out.point = base + s * unit_axis + radius * e;
  out.normal = inside ? e : -e;
  out.distance = inside ? radius - rho : rho - radius;
  return out;
}

enum class TriangleFeature : std::uint8_t { kFace, kEdgeAB, kEdgeBC, kEdgeCA, kVertexA, kVertexB, kVertexC };

struct TrianglePoint {
  Vec3 point;
  TriangleFeature feature = TriangleFeature::kFace;
};

// Closest point on triangle abc to p, with the Voronoi region that holds it
// (Ericson 2005, Real-Time Collision Detection, Sec. 5.1.5). Ties on region
// boundaries go to the vertex or edge, so a point above a shared edge is
// reported as that edge by both triangles. The triangle must not be degenerate.
inline TrianglePoint closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::kVertexA};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::kVertexB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, TriangleFeature::kEdgeAB};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::kVertexC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, TriangleFeature::kEdgeCA};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleFeature::kEdgeBC};
  const double denom = 1.0 / (va + vb + vc);
  return {a + (vb * denom) * ab + (vc * denom) * ac, TriangleFeature::kFace};
}

// Two-sided triangle with unit face normal `unit_normal` = (b-a)x(c-a)/|...|.
// A centre exactly on the triangle is pushed towards +unit_normal.
inline WallPoint triangle_point(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                                const Vec3& unit_normal, TriangleFeature* feature = nullptr) {
  const TrianglePoint tp = closest_on_triangle(x, a, b, c);
  if (feature) *feature = tp.feature;
  if (tp.feature == TriangleFeature::kFace) {
    // From the signed height: exact normal even when the centre is (nearly) on
    // the face, where the difference vector would be round-off only.
    const double h = dot(x - a, unit_normal);
    return {x - h * unit_normal, h < 0.0 ? unit_normal : -unit_normal, std::fabs(h), true};
  }
  const Vec3 to_p = tp.point - x;
  const double dist = norm(to_p);
  const Vec3 n = dist > 0.0 ? to_p / dist : -unit_normal;
  return {tp.point, n, dist, true};
}

// Area of triangle abc.
inline double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * norm(cross(b - a, c - a)); }

}  // namespace granula::kernel
