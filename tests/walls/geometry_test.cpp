// SPDX-License-Identifier: MIT
// Closest points and gaps of each primitive against hand-computed geometry.
// Tolerance 1e-12 throughout: the expected values are exact in a few flops of
// double arithmetic, so only round-off (~1e-16 relative) separates them.
#include <random>

#include <gtest/gtest.h>

#include "walls/wall_geometry.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

using test::expect_near;
constexpr double kTol = 1e-12;

TEST(PlaneGeometry, FrontAndBehind) {
  const Vec3 point{0, 0, 1}, n{0, 0, 1};
  WallPoint p = plane_point({3, 4, 1.5}, point, n);
  EXPECT_NEAR(p.distance - 0.2, 0.3, kTol);  // r = 0.2: gap 0.3
  expect_near(p.point, {3, 4, 1}, kTol);
  expect_near(p.normal, {0, 0, -1}, kTol);
  // A centre behind the plane: negative distance, still pushed to the front.
  p = plane_point({0, 0, 0.7}, point, n);
  EXPECT_NEAR(p.distance, -0.3, kTol);
  expect_near(p.normal, {0, 0, -1}, kTol);
  // Tilted: distance of (1,0,0) from the plane x + y = 0 is 1/sqrt(2).
  const double s = 1.0 / std::sqrt(2.0);
  p = plane_point({1, 0, 0}, {0, 0, 0}, {s, s, 0});
  EXPECT_NEAR(p.distance, s, kTol);
  expect_near(p.point, {0.5, -0.5, 0}, kTol);
}

TEST(DiscGeometry, FaceBothSidesAndRim) {
  const Vec3 c{0, 0, 0}, n{0, 0, 1};
  WallPoint p = disc_point({0.3, 0.4, 0.5}, c, n, 1.0);
  EXPECT_NEAR(p.distance, 0.5, kTol);
  expect_near(p.point, {0.3, 0.4, 0}, kTol);
  expect_near(p.normal, {0, 0, -1}, kTol);
  p = disc_point({0.3, 0.4, -0.5}, c, n, 1.0);  // two-sided
  EXPECT_NEAR(p.distance, 0.5, kTol);
  expect_near(p.normal, {0, 0, 1}, kTol);
  // Beyond the rim: closest point (1, 0, 0), distance sqrt(2).
  p = disc_point({2, 0, 1}, c, n, 1.0);
  EXPECT_NEAR(p.distance, std::sqrt(2.0), kTol);
  expect_near(p.point, {1, 0, 0}, kTol);
  expect_near(p.normal, {-1 / std::sqrt(2.0), 0, -1 / std::sqrt(2.0)}, kTol);
  // In the disc plane outside the rim: the rim point towards it, distance 5 - 1.
  p = disc_point({3, 4, 0}, c, n, 1.0);
  EXPECT_NEAR(p.distance, 4.0, kTol);
  expect_near(p.point, {0.6, 0.8, 0}, kTol);
}

TEST(CylinderGeometry, InsideOutsideAndOpenEnds) {
  const Vec3 base{0, 0, 0}, axis{0, 0, 1};
  WallPoint p = cylinder_point({0.5, 0, 1}, base, axis, 1.0, 2.0, true);
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.distance, 0.5, kTol);  // R - rho
  expect_near(p.point, {1, 0, 1}, kTol);
  expect_near(p.normal, {1, 0, 0}, kTol);
  // An inside cylinder with the centre outside it: negative, pushes back in.
  p = cylinder_point({1.2, 0, 1}, base, axis, 1.0, 2.0, true);
  EXPECT_NEAR(p.distance, -0.2, kTol);
  expect_near(p.normal, {1, 0, 0}, kTol);
  // Outside (a shaft): rho - R, normal towards the axis.
  p = cylinder_point({3, 4, 1}, base, axis, 1.0, 2.0, false);
  EXPECT_NEAR(p.distance, 4.0, kTol);
  expect_near(p.point, {0.6, 0.8, 1}, kTol);
  expect_near(p.normal, {-0.6, -0.8, 0}, kTol);
  // Open ends: axial coordinate outside [0, L] means no contact, [0, L] inclusive.
  EXPECT_FALSE(cylinder_point({0.5, 0, -0.01}, base, axis, 1.0, 2.0, true).valid);
  EXPECT_FALSE(cylinder_point({0.5, 0, 2.01}, base, axis, 1.0, 2.0, true).valid);
  EXPECT_TRUE(cylinder_point({0.5, 0, 2.0}, base, axis, 1.0, 2.0, true).valid);
  EXPECT_TRUE(cylinder_point({0.5, 0, 2.01}, base, axis, 1.0, 2.0, true, 0.02).valid);
  // Tilted axis along (1,1,0)/sqrt2 from (1,0,0): (1,0,0) + 1*axis + 0.5 z-offset.
  const double s = 1.0 / std::sqrt(2.0);
  p = cylinder_point(Vec3{1 + s, s, 0.5}, {1, 0, 0}, {s, s, 0}, 2.0, 3.0, true);
  EXPECT_NEAR(p.distance, 1.5, kTol);
  expect_near(p.normal, {0, 0, 1}, kTol);
}

TEST(TriangleGeometry, FaceEdgesAndVertices) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  struct Case { Vec3 x, point; TriangleFeature feature; };
  const Case cases[] = {
      {{0.2, 0.3, 0.5}, {0.2, 0.3, 0}, TriangleFeature::kFace},
      {{0.5, -1, 1}, {0.5, 0, 0}, TriangleFeature::kEdgeAB},
      {{1, 1, 0}, {0.5, 0.5, 0}, TriangleFeature::kEdgeBC},
      {{-1, 0.5, 0.3}, {0, 0.5, 0}, TriangleFeature::kEdgeCA},
      {{-1, -1, 2}, a, TriangleFeature::kVertexA},
      {{2, -1, 0}, b, TriangleFeature::kVertexB},
      {{-1, 2, 0}, c, TriangleFeature::kVertexC},
  };
  for (const Case& k : cases) {
    TriangleFeature f{};
    const WallPoint p = triangle_point(k.x, a, b, c, {0, 0, 1}, &f);
    expect_near(p.point, k.point, kTol);
    EXPECT_EQ(f, k.feature);
    EXPECT_NEAR(p.distance, norm(k.x - k.point), kTol);
  }
  // Exactly on the triangle: distance 0, normal pushes towards +face normal.
  const WallPoint on = triangle_point({0.2, 0.2, 0}, a, b, c, {0, 0, 1});
  EXPECT_EQ(on.distance, 0.0);
  expect_near(on.normal, {0, 0, -1}, kTol);
}

// Against a brute-force minimum over a fine barycentric sampling of the
// triangle: the exact closest point is never farther than the best sample, and
// the best sample is within one sampling cell (edge / 400) of it.
TEST(TriangleGeometry, MatchesBruteForceMinimum) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const int m = 400;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    const Vec3 x{2 * u(rng), 2 * u(rng), 2 * u(rng)};
    const Vec3 q = closest_on_triangle(x, a, b, c).point;
    double best = 1e300;
    Vec3 best_p;
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const Vec3 p = a + (double(i) / m) * (b - a) + (double(j) / m) * (c - a);
        if (norm(p - x) < best) best = norm(p - x), best_p = p;
      }
    const double cell = std::max({norm(b - a), norm(c - a), norm(c - b)}) / m;
    EXPECT_LE(norm(q - x), best + 1e-12);
    EXPECT_LE(norm(q - best_p), 2 * cell + std::sqrt(2 * cell * best) + 1e-12);
  }
}

TEST(Geometry, AnyPerpendicularIsUnitAndPerpendicular) {
  for (const Vec3 u : {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0.6, 0.8, 0}, Vec3{1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)}}) {
    const Vec3 p = any_perpendicular(u);
    EXPECT_NEAR(norm(p), 1.0, kTol);
    EXPECT_NEAR(dot(p, u), 0.0, kTol);
  }
}

}  // namespace
}  // namespace granula::kernel
