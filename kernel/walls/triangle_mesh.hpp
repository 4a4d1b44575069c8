// SPDX-License-Identifier: MIT
#pragma once
// A triangle mesh in its body frame: welded vertices (exactly equal coordinates
// are one vertex), the triangles around each vertex, and a uniform grid over
// the triangles' bounding boxes, so that finding the triangles near a point
// costs O(local triangles) rather than O(all triangles).
//
// The topology serves the edge/vertex de-duplication of contacts: a sphere
// touching a mesh has one contact per local minimum of the distance over the
// surface. A closest point on a triangle's face is always such a minimum; one on
// an edge or vertex is a minimum only if every other triangle sharing that edge
// or vertex has the same closest point (is_local_minimum).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "granula/span.hpp"
#include "granula/vec3.hpp"
#include "walls/stl_reader.hpp"
#include "walls/wall_geometry.hpp"

namespace granula::kernel {

class TriangleMesh {
 public:
  struct Tri {
    Vec3 a, b, c;
    Vec3 normal;        // unit, (b - a) x (c - a)
    Vec3 dual_b, dual_c;  // barycentric weights of b and c: dot(dual, p - a)
    Vec3 center;        // of the bounding sphere (the centroid)
    double bound = 0.0;  // bounding-sphere radius about `center`
    double altitude[3] = {0, 0, 0};  // from a, b, c to the opposite edge
    std::int32_t v[3];  // welded vertex ids
  };

  // Throws std::invalid_argument naming the triangle for non-finite
  // coordinates or a degenerate triangle, or for an empty list.
  explicit TriangleMesh(const std::vector<Triangle>& triangles);

  std::size_t size() const { return tris_.size(); }
  const Tri& tri(std::size_t k) const { return tris_[k]; }
  double area(std::size_t k) const { return area_[k]; }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  Span<const std::int32_t> fan(std::int32_t vertex) const {
    const auto b = fan_start_[static_cast<std::size_t>(vertex)];
    const auto e = fan_start_[static_cast<std::size_t>(vertex) + 1];
    return {fan_items_.data() + b, static_cast<std::size_t>(e - b)};
  }
  const Vec3& box_min() const { return box_min_; }
  const Vec3& box_max() const { return box_max_; }
  double cell_size() const { return cell_; }

  // Ids (ascending, unique) of the triangles within `radius` of body-frame
  // point p: grid cells overlapping the cube around p, then bounding spheres,
  // then the exact distance. `scratch` is reused storage.
  void query(const Vec3& p, double radius, std::vector<std::int32_t>& out, std::vector<std::int32_t>& scratch) const;

  // Closest point of triangle k to p (body frame) with its feature, or false
  // if the triangle is certainly `reach` or farther from p. The barycentric
  // weights (from the precomputed dual basis) settle most cases: inside the
  // face the projection is the answer; outside, a negative weight w_k means
  // the projection lies at least -w_k * altitude_k beyond an edge, a lower
  // bound on the in-plane distance. Only the rest go through Ericson's regions.
  bool closest_within(std::size_t k, const Vec3& p, double reach, WallPoint& out, TriangleFeature* feature) const {
    const Tri& t = tris_[k];
    const Vec3 q = p - t.a;
    const double wb = dot(t.dual_b, q), wc = dot(t.dual_c, q), wa = 1.0 - wb - wc;
    const double h = dot(q, t.normal);
    if (wa > 0.0 && wb > 0.0 && wc > 0.0) {
      if (std::fabs(h) >= reach) return false;
      if (feature) *feature = TriangleFeature::kFace;
      out = {p - h * t.normal, h < 0.0 ? t.normal : -t.normal, std::fabs(h), true};
      return true;
    }
    const double e = std::max({-wa * t.altitude[0], -wb * t.altitude[1], -wc * t.altitude[2]});
    if (h * h + e * e >= reach * reach) return false;
    out = triangle_point(p, t.a, t.b, t.c, t.normal, feature);
    return out.distance < reach;
  }
  // The same without a cut-off.
  WallPoint closest(std::size_t k, const Vec3& p, TriangleFeature* feature) const {
    WallPoint out;
    closest_within(k, p, std::numeric_limits<double>::infinity(), out, feature);
    return out;
  }

  // For a closest point q on an edge or vertex of triangle k (from centre x):
  // true if every other triangle sharing that edge or vertex has its closest
  // point to x within `tol` of q, i.e. q is a local minimum of the distance.
  bool is_local_minimum(std::size_t k, TriangleFeature feature, const Vec3& x, const Vec3& q, double tol) const;
  // True if the edge has no other triangle, or the vertex lies on such an edge.
  bool on_boundary(std::size_t k, TriangleFeature feature) const;

  // Largest distance of a vertex from the line through `point` along unit `axis`
  // (the largest over the surface, since distance from a line is convex).
  double max_distance_from_axis(const Vec3& point, const Vec3& axis) const;

 private:
  void weld(const std::vector<Triangle>& triangles);
  void build_fans();
  void build_grid();
  int edge_triangle_count(std::int32_t i, std::int32_t j) const;
  std::size_t cell_index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(iy)) *
               static_cast<std::size_t>(dims_[0]) + static_cast<std::size_t>(ix);
  }
  int clamp_cell(double coord, int axis) const;

  std::vector<Tri> tris_;
  std::vector<double> area_;
  std::vector<Vec3> vertices_;
  std::vector<std::int32_t> fan_start_, fan_items_;
  std::vector<std::uint8_t> edge_boundary_;    // 3 per triangle: AB, BC, CA
  std::vector<std::uint8_t> vertex_boundary_;  // per welded vertex
  Vec3 box_min_, box_max_;
  double cell_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<std::int32_t> cell_start_, cell_items_;
};

}  // namespace granula::kernel
