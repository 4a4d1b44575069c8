// SPDX-License-Identifier: MIT
#include "walls/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace granula::kernel {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Welded vertex ids of a feature's endpoints; the second is -1 for a vertex.
std::pair<std::int32_t, std::int32_t> feature_vertices(const TriangleMesh::Tri& t, TriangleFeature f) {
  switch (f) {
    case TriangleFeature::kEdgeAB: return {t.v[0], t.v[1]};
    case TriangleFeature::kEdgeBC: return {t.v[1], t.v[2]};
    case TriangleFeature::kEdgeCA: return {t.v[2], t.v[0]};
    case TriangleFeature::kVertexA: return {t.v[0], -1};
    case TriangleFeature::kVertexB: return {t.v[1], -1};
    case TriangleFeature::kVertexC: return {t.v[2], -1};
    case TriangleFeature::kFace: break;
  }
  return {-1, -1};
}

bool has_vertex(const TriangleMesh::Tri& t, std::int32_t v) { return t.v[0] == v || t.v[1] == v || t.v[2] == v; }

}  // namespace

TriangleMesh::TriangleMesh(const std::vector<Triangle>& triangles) {
  if (triangles.empty()) throw std::invalid_argument("a mesh wall needs at least one triangle");
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Triangle& t = triangles[k];
    if (!finite(t.v[0]) || !finite(t.v[1]) || !finite(t.v[2]))
      throw std::invalid_argument("mesh triangle " + std::to_string(k) + " has a non-finite coordinate");
    if (is_degenerate(t)) throw std::invalid_argument("mesh triangle " + std::to_string(k) + " is degenerate (zero area)");
  }
  weld(triangles);
  build_fans();
  build_grid();
}

void TriangleMesh::weld(const std::vector<Triangle>& triangles) {
  const std::size_t n = triangles.size();
  std::vector<std::size_t> corner(3 * n);
  std::iota(corner.begin(), corner.end(), std::size_t{0});
  auto at = [&](std::size_t c) -> const Vec3& { return triangles[c / 3].v[c % 3]; };
  auto key = [&](std::size_t c) { const Vec3& p = at(c); return std::tie(p.x, p.y, p.z); };
  std::sort(corner.begin(), corner.end(), [&](std::size_t l, std::size_t r) { return key(l) < key(r); });
  std::vector<std::int32_t> id(3 * n);
  for (std::size_t i = 0; i < corner.size(); ++i) {
    if (i == 0 || key(corner[i]) != key(corner[i - 1])) vertices_.push_back(at(corner[i]));
    id[corner[i]] = static_cast<std::int32_t>(vertices_.size() - 1);
  }
  tris_.resize(n);
  area_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    Tri& t = tris_[k];
    t.a = triangles[k].v[0];
    t.b = triangles[k].v[1];
    t.c = triangles[k].v[2];
    const Vec3 e1 = t.b - t.a, e2 = t.c - t.a;
    const Vec3 nn = cross(e1, e2);
    t.normal = nn / norm(nn);
    // Dual basis of (e1, e2) in the plane: dot(dual_b, e1) = 1, dot(dual_b, e2) = 0, ...
    const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
    t.dual_b = (g22 * e1 - g12 * e2) / det;
    t.dual_c = (g11 * e2 - g12 * e1) / det;
    t.center = (t.a + t.b + t.c) / 3.0;
    t.bound = std::max({norm(t.a - t.center), norm(t.b - t.center), norm(t.c - t.center)});
    const double twice_area = norm(nn);
    t.altitude[0] = twice_area / norm(t.c - t.b);
    t.altitude[1] = twice_area / norm(t.a - t.c);
    t.altitude[2] = twice_area / norm(t.b - t.a);
    for (int c = 0; c < 3; ++c) t.v[c] = id[3 * k + static_cast<std::size_t>(c)];
    area_[k] = triangle_area(t.a, t.b, t.c);
  }
}

void TriangleMesh::build_fans() {
  const std::size_t nv = vertices_.size();
  fan_start_.assign(nv + 1, 0);
  for (const Tri& t : tris_)
    for (std::int32_t v : t.v) ++fan_start_[static_cast<std::size_t>(v) + 1];
  std::partial_sum(fan_start_.begin(), fan_start_.end(), fan_start_.begin());
  fan_items_.resize(static_cast<std::size_t>(fan_start_.back()));
  std::vector<std::int32_t> fill(fan_start_.begin(), fan_start_.end() - 1);
  for (std::size_t k = 0; k < tris_.size(); ++k)
    for (std::int32_t v : tris_[k].v) fan_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<std::int32_t>(k);
  edge_boundary_.assign(3 * tris_.size(), 0);
  vertex_boundary_.assign(nv, 0);
  for (std::size_t k = 0; k < tris_.size(); ++k) {
    const Tri& t = tris_[k];
    for (int e = 0; e < 3; ++e) {
      const std::int32_t i = t.v[e], j = t.v[(e + 1) % 3];
      if (edge_triangle_count(i, j) == 1) {
        edge_boundary_[3 * k + static_cast<std::size_t>(e)] = 1;
        vertex_boundary_[static_cast<std::size_t>(i)] = vertex_boundary_[static_cast<std::size_t>(j)] = 1;
      }
    }
  }
}

int TriangleMesh::edge_triangle_count(std::int32_t i, std::int32_t j) const {
  int count = 0;
  for (std::int32_t t : fan(i))
    if (has_vertex(tris_[static_cast<std::size_t>(t)], j)) ++count;
  return count;
}

void TriangleMesh::build_grid() {
  box_min_ = box_max_ = vertices_.front();
  for (const Vec3& p : vertices_) {
    box_min_ = {std::min(box_min_.x, p.x), std::min(box_min_.y, p.y), std::min(box_min_.z, p.z)};
    box_max_ = {std::max(box_max_.x, p.x), std::max(box_max_.y, p.y), std::max(box_max_.z, p.z)};
  }
  // Cell size: the mean triangle extent, so a triangle spans a few cells and a
  // cell holds a few triangles; coarsened if the grid would get too large.
  double mean_extent = 0.0;
  for (const Tri& t : tris_) {
    const Vec3 lo{std::min({t.a.x, t.b.x, t.c.x}), std::min({t.a.y, t.b.y, t.c.y}), std::min({t.a.z, t.b.z, t.c.z})};
    const Vec3 hi{std::max({t.a.x, t.b.x, t.c.x}), std::max({t.a.y, t.b.y, t.c.y}), std::max({t.a.z, t.b.z, t.c.z})};
    mean_extent += std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  }
  cell_ = mean_extent / static_cast<double>(tris_.size());
  const double max_cells = std::max(64.0, 8.0 * static_cast<double>(tris_.size()));
  for (;;) {
    double total = 1.0;
    for (int d = 0; d < 3; ++d) {
      dims_[d] = std::max(1, static_cast<int>(std::ceil((box_max_[d] - box_min_[d]) / cell_)));
      total *= dims_[d];
    }
    if (total <= max_cells) break;
    cell_ *= 1.5;
  }
  const std::size_t n_cells = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) *
                              static_cast<std::size_t>(dims_[2]);
  std::vector<std::vector<std::int32_t>> cells(n_cells);
  for (std::size_t k = 0; k < tris_.size(); ++k) {
    const Tri& t = tris_[k];
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = clamp_cell(std::min({t.a[d], t.b[d], t.c[d]}), d);
      hi[d] = clamp_cell(std::max({t.a[d], t.b[d], t.c[d]}), d);
    }
    for (int iz = lo[2]; iz <= hi[2]; ++iz)
      for (int iy = lo[1]; iy <= hi[1]; ++iy)
        for (int ix = lo[0]; ix <= hi[0]; ++ix) cells[cell_index(ix, iy, iz)].push_back(static_cast<std::int32_t>(k));
  }
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] = cell_start_[c] + static_cast<std::int32_t>(cells[c].size());
  cell_items_.clear();
  cell_items_.reserve(static_cast<std::size_t>(cell_start_.back()));
  for (const auto& c : cells) cell_items_.insert(cell_items_.end(), c.begin(), c.end());
}

int TriangleMesh::clamp_cell(double coord, int axis) const {
  const int i = static_cast<int>(std::floor((coord - box_min_[axis]) / cell_));
  return std::clamp(i, 0, dims_[axis] - 1);
}

void TriangleMesh::query(const Vec3& p, double radius, std::vector<std::int32_t>& out,
                         std::vector<std::int32_t>& scratch) const {
  out.clear();
  scratch.clear();
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    if (p[d] + radius < box_min_[d] || p[d] - radius > box_max_[d]) return;
    lo[d] = clamp_cell(p[d] - radius, d);
    hi[d] = clamp_cell(p[d] + radius, d);
  }
  for (int iz = lo[2]; iz <= hi[2]; ++iz)
    for (int iy = lo[1]; iy <= hi[1]; ++iy)
      for (int ix = lo[0]; ix <= hi[0]; ++ix) {
        const std::size_t c = cell_index(ix, iy, iz);
        for (std::int32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::int32_t id = cell_items_[static_cast<std::size_t>(k)];
          const Tri& t = tris_[static_cast<std::size_t>(id)];
          const double reach = radius + t.bound;
          if (norm2(p - t.center) < reach * reach) scratch.push_back(id);
        }
      }
  // A triangle sits in every cell its box touches: sort and drop repeats.
  std::sort(scratch.begin(), scratch.end());
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  WallPoint unused;
  for (const std::int32_t id : scratch)
    if (closest_within(static_cast<std::size_t>(id), p, radius, unused, nullptr)) out.push_back(id);
}

bool TriangleMesh::is_local_minimum(std::size_t k, TriangleFeature feature, const Vec3& x, const Vec3& q,
                                    double tol) const {
  const auto [i, j] = feature_vertices(tris_[k], feature);
  if (i < 0) return true;  // a face point
  for (std::int32_t other : fan(i)) {
    if (static_cast<std::size_t>(other) == k) continue;
    const Tri& t = tris_[static_cast<std::size_t>(other)];
    if (j >= 0 && !has_vertex(t, j)) continue;  // an edge: only the triangles across it
    // q lies on t, so t's closest point is q itself or strictly closer to x.
    if (norm2(closest_on_triangle(x, t.a, t.b, t.c).point - q) > tol * tol) return false;
  }
  return true;
}

bool TriangleMesh::on_boundary(std::size_t k, TriangleFeature feature) const {
  switch (feature) {
    case TriangleFeature::kFace: return false;
    case TriangleFeature::kEdgeAB: return edge_boundary_[3 * k] != 0;
    case TriangleFeature::kEdgeBC: return edge_boundary_[3 * k + 1] != 0;
    case TriangleFeature::kEdgeCA: return edge_boundary_[3 * k + 2] != 0;
    case TriangleFeature::kVertexA: return vertex_boundary_[static_cast<std::size_t>(tris_[k].v[0])] != 0;
    case TriangleFeature::kVertexB: return vertex_boundary_[static_cast<std::size_t>(tris_[k].v[1])] != 0;
    case TriangleFeature::kVertexC: return vertex_boundary_[static_cast<std::size_t>(tris_[k].v[2])] != 0;
  }
  return false;
}

double TriangleMesh::max_distance_from_axis(const Vec3& point, const Vec3& axis) const {
  double best = 0.0;
  for (const Vec3& p : vertices_) {
    const Vec3 rel = p - point;
    best = std::max(best, norm(rel - dot(rel, axis) * axis));
  }
  return best;
}

}  // namespace granula::kernel
