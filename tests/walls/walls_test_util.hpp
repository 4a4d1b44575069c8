// SPDX-License-Identifier: MIT
#pragma once
// Meshes and helpers shared by the wall tests.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "walls/stl_reader.hpp"

namespace granula::kernel::test {

// A fresh folder for one test's files.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("granula_walls_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The square [x0, x0 + n h] x [y0, y0 + n h] at height z, as n*n squares each
// split into two triangles along the diagonal (normals +z).
inline std::vector<Triangle> flat_grid(int n, double h, double x0 = 0.0, double y0 = 0.0, double z = 0.0) {
  std::vector<Triangle> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 p00{x0 + i * h, y0 + j * h, z}, p10{x0 + (i + 1) * h, y0 + j * h, z};
      const Vec3 p01{x0 + i * h, y0 + (j + 1) * h, z}, p11{x0 + (i + 1) * h, y0 + (j + 1) * h, z};
      out.push_back({{p00, p10, p11}});
      out.push_back({{p00, p11, p01}});
    }
  return out;
}

// A flat disc of radius R at z = 0 (normals +z) in `rings` concentric rings,
// ring k carrying 6k vertices on the circle of radius R k / rings, like the
// rotating-plate benchmark's plate.stl (8 rings: 384 triangles, a 48-gon rim).
inline std::vector<Triangle> ring_disc(double radius, int rings) {
  auto vertex = [&](int k, int i) {
    if (k == 0) return Vec3{0, 0, 0};
    const double a = 2.0 * std::numbers::pi * i / (6 * k), rk = radius * k / rings;
    return Vec3{rk * std::cos(a), rk * std::sin(a), 0.0};
  };
  std::vector<Triangle> out;
  for (int k = 1; k <= rings; ++k) {
    const int ni = k == 1 ? 1 : 6 * (k - 1), no = 6 * k;
    if (k == 1) {
      for (int j = 0; j < no; ++j) out.push_back({{vertex(0, 0), vertex(1, j), vertex(1, (j + 1) % no)}});
      continue;
    }
    // Walk both rings by angle, always advancing the one whose next vertex
    // comes first (the two rings' vertices interleave).
    int i = 0, j = 0;
    while (i < ni || j < no) {
      const double ai = static_cast<double>(i + 1) / ni, ao = static_cast<double>(j + 1) / no;
      if (j < no && (ao <= ai || i >= ni)) {
        out.push_back({{vertex(k - 1, i % ni), vertex(k, j % no), vertex(k, (j + 1) % no)}});
        ++j;
      } else {
        out.push_back({{vertex(k - 1, i % ni), vertex(k, j % no), vertex(k - 1, (i + 1) % ni)}});
        ++i;
      }
    }
  }
  for (Triangle& t : out) {  // orient every normal to +z
    const Vec3 n = cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
    if (n.z < 0) std::swap(t.v[1], t.v[2]);
  }
  return out;
}

// The cube [0, s]^3 as 12 triangles with outward normals.
inline std::vector<Triangle> cube(double s) {
  const Vec3 p[8] = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}, {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  std::vector<Triangle> out;
  for (const auto& q : quads) {
    out.push_back({{p[q[0]], p[q[1]], p[q[2]]}});
    out.push_back({{p[q[0]], p[q[2]], p[q[3]]}});
  }
  return out;
}

inline void expect_near(const Vec3& a, const Vec3& b, double tol, const char* what = "") {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace granula::kernel::test
