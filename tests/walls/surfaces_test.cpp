// SPDX-License-Identifier: MIT
// Display tessellations: areas against the regular-polygon formulas and the
// plane's section of the box, element mapping, orientation, moving meshes.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "walls/wall_set.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

using test::expect_near;
constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;  // sums of a few hundred O(1) areas

Vec3 tri_normal(const WallSurfaceView& s, int t) {  // area-weighted, x2
  const Vec3& a = s.vertices[s.triangles[3 * t]];
  const Vec3& b = s.vertices[s.triangles[3 * t + 1]];
  const Vec3& c = s.vertices[s.triangles[3 * t + 2]];
  return cross(b - a, c - a);
}

double area(const WallSurfaceView& s) {
  double sum = 0.0;
  for (int t = 0; t < s.n_triangles; ++t) sum += 0.5 * norm(tri_normal(s, t));
  return sum;
}

TEST(WallSurfaces, AnalyticWallsTessellated) {
  WallSet walls;
  walls.add_mesh("tri", {{{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}}}, 0);
  walls.add_disc("rotor", {0, 0, 1}, {0, 0, 1}, 2.0, 0);
  walls.add_cylinder("chamber", {0, 0, 0}, {0, 0, 1}, 1.0, 3.0, CylinderSide::kInside, 0);
  walls.add_plane("floor", {0, 0, 0.5}, {0, 0, 1}, 0);
  walls.add_plane("slant", {0, 0, 0}, {1, 0, 1}, 0);
  const auto& s = walls.surfaces({-1, -2, -1}, {1, 2, 1});
  ASSERT_EQ(s.size(), 5u);
  const int m = WallSet::kDisplaySegments;
  // Regular m-gon of circumradius R: area m/2 R^2 sin(2 pi / m).
  EXPECT_EQ(s[1].n_triangles, m);
  EXPECT_NEAR(area(s[1]), 0.5 * m * 4.0 * std::sin(2 * kPi / m), kTol);
  for (int t = 0; t < s[1].n_triangles; ++t) EXPECT_GT(tri_normal(s[1], t).z, 0.0);
  // Prism of m quads: lateral area m * 2 R sin(pi / m) * L; normals inward.
  EXPECT_EQ(s[2].n_triangles, 2 * m);
  EXPECT_NEAR(area(s[2]), m * 2 * std::sin(kPi / m) * 3.0, kTol);
  for (int t = 0; t < s[2].n_triangles; ++t) {
    const Vec3& a = s[2].vertices[s[2].triangles[3 * t]];
    EXPECT_LT(dot(tri_normal(s[2], t), Vec3{a.x, a.y, 0}), 0.0);
  }
  // Planes clipped to the box: z = 0.5 gives the box section 2 x 4; the slant
  // x + z = 0 cuts it in a 2 sqrt(2) x 4 rectangle.
  EXPECT_NEAR(area(s[3]), 8.0, kTol);
  EXPECT_NEAR(area(s[4]), 4 * 2 * std::sqrt(2.0), kTol);
  for (int t = 0; t < s[4].n_triangles; ++t) EXPECT_GT(dot(tri_normal(s[4], t), Vec3{1, 0, 1}), 0.0);
  for (std::size_t w = 0; w < s.size(); ++w) {
    EXPECT_EQ(std::string(s[w].name), walls.name(static_cast<int>(w)));
    for (int t = 0; t < s[w].n_triangles; ++t) EXPECT_EQ(s[w].triangle_element[t], walls.first_element(static_cast<int>(w)));
  }
  EXPECT_STREQ(s[2].kind, "cylinder");
  // A given half-size smaller than the box: a square of that size.
  EXPECT_NEAR(area(walls.surfaces({-1, -2, -1}, {1, 2, 1}, 0.25)[3]), 0.25, kTol);
}

TEST(WallSurfaces, MeshFollowsItsMotion) {
  WallSet walls;
  walls.add_mesh("plate", test::ring_disc(0.155, 8), 0, RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 300.0).with_translation({0, 0, 0.1}));
  walls.set_time(0.05);  // a quarter turn, 5 mm up
  const auto& s = walls.surfaces({-1, -1, -1}, {1, 1, 1});
  ASSERT_EQ(s[0].n_triangles, 384);
  EXPECT_EQ(s[0].triangle_element[383], 383);
  EXPECT_NEAR(area(s[0]), 48 / 2.0 * 0.155 * 0.155 * std::sin(2 * kPi / 48), kTol);
  // The body vertex (R, 0, 0) is now at (0, R, 0.005).
  bool found = false;
  for (int v = 0; v < s[0].n_vertices; ++v)
    found = found || norm(s[0].vertices[v] - Vec3{0, 0.155, 0.005}) < kTol;
  EXPECT_TRUE(found);
  EXPECT_EQ(s[0].n_vertices, 1 + 6 * (1 + 2 + 3 + 4 + 5 + 6 + 7 + 8));  // welded
}

}  // namespace
}  // namespace granula::kernel
