// SPDX-License-Identifier: MIT
// Rigid wall motion against closed-form rotation (Rodrigues' formula) and
// translation, surface velocity against omega x r and a finite difference.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "walls/rigid_motion.hpp"
#include "walls/wall_set.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

using test::expect_near;
constexpr double kPi = std::numbers::pi;
// Positions are O(1) and built from a handful of trig calls: 1e-12 leaves room
// for round-off only.
constexpr double kTol = 1e-12;

// Rodrigues: v cos a + (k x v) sin a + k (k . v)(1 - cos a).
Vec3 rodrigues(const Vec3& v, const Vec3& k, double a) {
  return std::cos(a) * v + std::sin(a) * cross(k, v) + (dot(k, v) * (1 - std::cos(a))) * k;
}

TEST(RigidMotion, PositiveRpmTurnsCounterClockwiseAboutTheAxis) {
  // 60 rpm = 1 turn per second about +z: (1,0,0) reaches (0,1,0) after 1/4 s.
  const RigidMotion m = RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 60.0);
  expect_near(m.pose(0.25).to_lab({1, 0, 0}), {0, 1, 0}, kTol);
  const RigidMotion back = RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, -60.0);
  expect_near(back.pose(0.25).to_lab({1, 0, 0}), {0, -1, 0}, kTol);
  expect_near(m.angular_velocity(), {0, 0, 2 * kPi}, kTol);
}

TEST(RigidMotion, OffsetAndTiltedAxesMatchRodrigues) {
  const Vec3 c{1, 1, 0}, p0{2, 1, 5};
  const RigidMotion m = RigidMotion::rotation(c, {0, 0, 2}, 60.0);  // axis normalised
  expect_near(m.pose(0.125).to_lab(p0), {1 + std::cos(kPi / 4), 1 + std::sin(kPi / 4), 5}, kTol);
  const Vec3 k = Vec3{1, 2, 2} / 3.0;
  const RigidMotion tilted = RigidMotion::rotation(c, {1, 2, 2}, 300.0);
  for (double t : {0.0, 0.013, 0.1, 1.7}) {
    const double a = 300.0 * 2 * kPi / 60 * t;
    expect_near(tilted.pose(t).to_lab(p0), c + rodrigues(p0 - c, k, a), kTol);
    expect_near(tilted.pose(t).to_body(tilted.pose(t).to_lab(p0)), p0, kTol);
  }
}

TEST(RigidMotion, RotationAndTranslationCombine) {
  // x(t) = R(t)(p0 - c0) + c0 + v t: the axis point travels with the wall.
  const Vec3 c{0.5, 0, 0}, v{0.1, -0.2, 0.3}, p0{1, 2, 3};
  const RigidMotion m = RigidMotion::rotation(c, {0, 0, 1}, 120.0).with_translation(v);
  for (double t : {0.0, 0.1, 0.37, 2.0}) {
    const double a = 4 * kPi * t;
    expect_near(m.pose(t).to_lab(p0), c + rodrigues(p0 - c, {0, 0, 1}, a) + t * v, kTol);
    expect_near(m.axis_point(t), c + t * v, kTol);
  }
}

TEST(RigidMotion, SurfaceVelocityIsOmegaCrossRPlusV) {
  const Vec3 c{0.2, -0.1, 0.0}, v{0.0, 0.5, 0.1};
  const RigidMotion m = RigidMotion::rotation(c, {1, 1, 1}, 300.0).with_translation(v);
  const Vec3 p0{0.3, 0.4, -0.2};
  const double t = 0.05;
  const Vec3 p = m.pose(t).to_lab(p0);
  const Vec3 u = m.surface_velocity(p, t);
  expect_near(u, cross(m.angular_velocity(), p - (c + t * v)) + v, kTol);
  // Central difference of the body point's path: error h^2 omega^3 rho / 6 ~ 2e-7.
  const double h = 1e-5;
  const Vec3 fd = (m.pose(t + h).to_lab(p0) - m.pose(t - h).to_lab(p0)) / (2 * h);
  expect_near(u, fd, 1e-6);
}

TEST(RigidMotion, PosesAreExactAtAnyTimeWithoutDrift) {
  // After 1000.25 turns the point is where a quarter turn puts it; the pose at
  // t is the same whether reached in one call or ten thousand steps.
  const RigidMotion m = RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 60.0);
  expect_near(m.pose(1000.25).to_lab({1, 0, 0}), {0, 1, 0}, 1e-9);  // omega t rounding ~ 1e-13 rad
  WallSet walls;
  const std::vector<Triangle> tri = {{{Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{1, 1, 0}}}};
  walls.add_mesh("m", tri, 0, RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 37.0).with_translation({0.1, 0, 0}));
  double t = 0;
  for (int s = 0; s < 10000; ++s) walls.set_time(t = (s + 1) * 1e-4);
  const Pose stepped = walls.pose(0);
  walls.set_time(0.3);
  walls.set_time(t);
  EXPECT_EQ(walls.pose(0).to_lab({1, 0, 0}).x, stepped.to_lab({1, 0, 0}).x);
  EXPECT_EQ(walls.pose(0).to_lab({1, 0, 0}).y, stepped.to_lab({1, 0, 0}).y);
  // And the triangle's closest point moved with it.
  const double a = 37.0 * 2 * kPi / 60 * t;
  const Vec3 corner = rodrigues({1, 0, 0}, {0, 0, 1}, a) + Vec3{0.1 * t, 0, 0};
  const Vec3 outside = corner + 3.0 * rodrigues({-1, -1, 0}, {0, 0, 1}, a);  // beyond vertex A
  expect_near(walls.closest_point(0, outside).point, corner, kTol);
}

TEST(RigidMotion, RejectsBadInput) {
  EXPECT_THROW(RigidMotion::rotation({0, 0, 0}, {0, 0, 0}, 10.0), std::invalid_argument);
  EXPECT_THROW(RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(RigidMotion::translation({0, std::nan(""), 0}), std::invalid_argument);
}

}  // namespace
}  // namespace granula::kernel
