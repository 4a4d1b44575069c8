// SPDX-License-Identifier: MIT
// WallSet::surfaces: every wall's current surface as triangles for writers.
#include <cmath>
#include <numbers>
#include <vector>

#include "walls/wall_internal.hpp"

namespace granula::kernel {
namespace {

// Sutherland-Hodgman: keep the part of convex polygon `poly` where
// sign * (p[axis] - bound) >= 0.
void clip(std::vector<Vec3>& poly, int axis, double bound, double sign, std::vector<Vec3>& scratch) {
  scratch.clear();
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& a = poly[k];
    const Vec3& b = poly[(k + 1) % n];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0.0) scratch.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) scratch.push_back(a + (da / (da - db)) * (b - a));
  }
  poly.swap(scratch);
}

void fan(std::vector<std::int32_t>& tris, std::int32_t center, std::int32_t first, std::int32_t count, bool closed) {
  const std::int32_t n = closed ? count : count - 1;
  for (std::int32_t k = 0; k < n; ++k) {
    tris.push_back(center);
    tris.push_back(first + k);
    tris.push_back(first + (k + 1) % count);
  }
}

}  // namespace

const std::vector<WallSurfaceView>& WallSet::surfaces(const Vec3& box_min, const Vec3& box_max,
                                                      double plane_half_size) {
  const std::size_t nw = walls_.size();
  surface_vertices_.resize(nw);
  surface_triangles_.resize(nw);
  surface_elements_.resize(nw);
  surfaces_.resize(nw);
  const bool box_valid = box_min.x <= box_max.x && box_min.y <= box_max.y && box_min.z <= box_max.z;
  const int m = kDisplaySegments;
  std::vector<Vec3> poly, scratch;
  for (std::size_t wi = 0; wi < nw; ++wi) {
    const Wall& w = *walls_[wi];
    auto& verts = surface_vertices_[wi];
    auto& tris = surface_triangles_[wi];
    verts.clear();
    tris.clear();
    const Vec3 u = any_perpendicular(w.dir), v = cross(w.dir, u);  // u x v = dir
    auto ring = [&](const Vec3& c, double radius) {
      for (int k = 0; k < m; ++k) {
        const double a = 2.0 * std::numbers::pi * k / m;
        verts.push_back(c + radius * (std::cos(a) * u + std::sin(a) * v));
      }
    };
    switch (w.kind) {
      case WallKind::kPlane: {
        const Vec3 center = box_valid ? 0.5 * (box_min + box_max) : w.point;
        const Vec3 q = center - dot(center - w.point, w.dir) * w.dir;
        double h = plane_half_size;
        if (!(h > 0.0)) h = box_valid ? 0.5 * norm(box_max - box_min) : 1.0;
        poly = {q - h * u - h * v, q + h * u - h * v, q + h * u + h * v, q - h * u + h * v};
        if (box_valid)
          for (int axis = 0; axis < 3 && !poly.empty(); ++axis) {
            clip(poly, axis, box_min[axis], 1.0, scratch);
            if (!poly.empty()) clip(poly, axis, box_max[axis], -1.0, scratch);
          }
        verts = poly;
        if (verts.size() >= 3) fan(tris, 0, 1, static_cast<std::int32_t>(verts.size()) - 1, false);
        break;
      }
      case WallKind::kDisc:
        verts.push_back(w.point);
        ring(w.point, w.radius);
        fan(tris, 0, 1, m, true);
        break;
      case WallKind::kCylinder: {
        ring(w.point, w.radius);
        ring(w.point + w.length * w.dir, w.radius);
        for (std::int32_t k = 0; k < m; ++k) {
          const std::int32_t a0 = k, a1 = (k + 1) % m, b0 = m + k, b1 = m + (k + 1) % m;
          // Outward-facing for `outside`, inward-facing for `inside`: the normal
          // points to where the particles live.
          if (w.inside) {
            tris.insert(tris.end(), {a0, b1, a1, a0, b0, b1});
          } else {
            tris.insert(tris.end(), {a0, a1, b1, a0, b1, b0});
          }
        }
        break;
      }
      case WallKind::kMesh: {
        for (const Vec3& p : w.mesh->vertices()) verts.push_back(w.pose.to_lab(p));
        for (std::size_t k = 0; k < w.mesh->size(); ++k)
          for (std::int32_t id : w.mesh->tri(k).v) tris.push_back(id);
        break;
      }
    }
    auto& elems = surface_elements_[wi];
    const std::size_t nt = tris.size() / 3;
    elems.resize(nt);
    for (std::size_t t = 0; t < nt; ++t)
      elems[t] = w.kind == WallKind::kMesh ? w.first_element + static_cast<std::int32_t>(t) : w.first_element;
    WallSurfaceView& view = surfaces_[wi];
    view.name = w.name.c_str();
    view.kind = wall_kind_name(w.kind);
    view.first_element = w.first_element;
    view.n_elements = w.n_elements;
    view.vertices = verts.data();
    view.n_vertices = static_cast<std::int32_t>(verts.size());
    view.triangles = tris.data();
    view.triangle_element = elems.data();
    view.n_triangles = static_cast<std::int32_t>(nt);
  }
  return surfaces_;
}

}  // namespace granula::kernel
