// SPDX-License-Identifier: MIT
// find_contacts on analytic walls: contact geometry and relative velocity
// against hand-computed values, history activity, threads, buffer reuse.

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "walls/wall_set.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

using test::expect_near;
constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;  // O(1) quantities from a few flops

struct Particles {
  std::vector<Vec3> x, v, w;
  std::vector<double> r;
  void add(const Vec3& xi, double ri, const Vec3& vi = {}, const Vec3& wi = {}) {
    x.push_back(xi), v.push_back(vi), w.push_back(wi), r.push_back(ri);
  }
  std::size_t n() const { return x.size(); }
};

void detect(WallSet& walls, const Particles& p, double range, WallContacts& out, bool force = false) {
  walls.update_candidates(p.x.data(), p.r.data(), p.n(), range, 1e-3, force);
  walls.find_contacts(p.x.data(), p.v.data(), p.w.data(), p.r.data(), p.n(), range, out);
}

TEST(WallContactsAnalytic, RotatingDiscRelativeVelocity) {
  // v_rel = v + w x (c n) - omega x (p - c_axis), c = r - delta/2, n = -z.
  const double omega = 300.0 * 2 * kPi / 60, r = 2.1e-3, delta = 1e-5;
  WallSet walls;
  walls.add_disc("rotor", {0, 0, 0}, {0, 0, 1}, 0.134, 0, RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 300.0));
  walls.set_time(0.0123);
  Particles p;
  p.add({0.1, 0, r - delta}, r, {0.1, 0.2, -0.3}, {1, 2, 3});
  WallContacts c;
  detect(walls, p, 0.0, c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.particle[0], 0);
  EXPECT_EQ(c.element[0], 0);
  EXPECT_NEAR(c.gap[0], -delta, kTol);
  expect_near(c.normal[0], {0, 0, -1}, kTol);
  expect_near(c.point[0], {0.1, 0, 0}, kTol);
  const double cr = r - delta / 2;
  // w x (c n) = (1,2,3) x (0,0,-c) = (-2c, c, 0); wall velocity (0, 0.1 omega, 0).
  expect_near(c.v_rel[0], {0.1 - 2 * cr, 0.2 + cr - 0.1 * omega, -0.3}, kTol);
  expect_near(c.wall_angular_velocity[0], {0, 0, omega}, kTol);
}

TEST(WallContactsAnalytic, TranslatingWallsAndCylinderSides) {
  WallSet walls;
  walls.add_plane("belt", {0, 0, 0}, {0, 0, 1}, 0, RigidMotion::translation({0.5, 0, 0}));
  walls.add_cylinder("drum", {0, 0, 0}, {0, 0, 1}, 0.1, 0.2, CylinderSide::kInside, 0,
                     RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 60.0));
  walls.add_cylinder("shaft", {0, 0, 0}, {0, 0, 1}, 0.02, 0.2, CylinderSide::kOutside, 0);
  const double r = 0.002;
  Particles p;
  p.add({0.05, 0.0, 0.0015}, r);     // on the belt, 0.5 mm overlap
  p.add({0.0, 0.099, 0.1}, r);       // at the drum, 1 mm overlap
  p.add({0.0, -0.023, 0.1}, r);      // at the shaft, 1 mm gap, inside range
  p.add({0.0, 0.099, 0.2005}, r);    // above the drum's open top: no contact
  WallContacts c;
  detect(walls, p, 1.5e-3, c);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.particle[0], 0);
  EXPECT_NEAR(c.gap[0], -0.5e-3, kTol);
  expect_near(c.v_rel[0], {-0.5, 0, 0}, kTol);  // particle at rest on a moving belt
  EXPECT_EQ(c.particle[1], 1);
  EXPECT_EQ(c.element[1], 1);
  EXPECT_NEAR(c.gap[1], -1e-3, kTol);
  expect_near(c.normal[1], {0, 1, 0}, kTol);
  // Drum wall at (0, 0.1, 0.1) moves with omega x r = 2 pi (0,0,1) x (0,0.1,0).
  expect_near(c.v_rel[1], {2 * kPi * 0.1, 0, 0}, kTol);
  EXPECT_EQ(c.particle[2], 2);
  EXPECT_NEAR(c.gap[2], 1e-3, kTol);
  expect_near(c.normal[2], {0, 1, 0}, kTol);
}

TEST(WallContactsAnalytic, EndedContactRestartsWithZeroHistory) {
  WallSet walls;
  walls.add_plane("floor", {0, 0, 0}, {0, 0, 1}, 0);
  const PairHistoryId h = walls.history().add_field("spring", 2, false);
  Particles p;
  p.add({0, 0, 0.0019}, 0.002);
  WallContacts c;
  detect(walls, p, 0.0, c);
  ASSERT_EQ(c.size(), 1u);
  const std::int32_t s = c.slot[0];
  walls.history().arrays().slot(h, s)[0] = 4.0;
  detect(walls, p, 0.0, c);
  EXPECT_EQ(walls.history().arrays().slot(h, s)[0], 4.0);  // still in contact: kept
  EXPECT_EQ(walls.history().active()[s], 1);
  EXPECT_TRUE(walls.ended_contacts().empty());
  p.x[0].z = 0.0021;  // lifts off, still a candidate
  detect(walls, p, 0.0, c);
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(walls.history().active()[s], 0);
  // Reported as ended, its history readable until the next call...
  ASSERT_EQ(walls.ended_contacts().size(), 1u);
  EXPECT_EQ(walls.ended_contacts()[0].particle, 0);
  EXPECT_EQ(walls.ended_contacts()[0].element, 0);
  EXPECT_EQ(walls.ended_contacts()[0].slot, s);
  EXPECT_EQ(walls.history().arrays().slot(h, s)[0], 4.0);
  // ... then zeroed.
  detect(walls, p, 0.0, c);
  EXPECT_TRUE(walls.ended_contacts().empty());
  EXPECT_EQ(walls.history().arrays().slot(h, s)[0], 0.0);
  // Land, build up history, lift off for one step and land again: a new contact.
  p.x[0].z = 0.0019;
  detect(walls, p, 0.0, c);
  ASSERT_EQ(c.size(), 1u);
  walls.history().arrays().slot(h, c.slot[0])[0] = 5.0;
  p.x[0].z = 0.0021;
  detect(walls, p, 0.0, c);
  p.x[0].z = 0.0019;
  detect(walls, p, 0.0, c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(walls.history().arrays().slot(h, c.slot[0])[0], 0.0);
}

// The same contacts for 1 and 3 threads, in particle order, and a buffer that
// keeps its storage from step to step; force and torque come back zeroed.
TEST(WallContactsAnalytic, DeterministicAcrossThreadsAndReusesBuffers) {
  WallSet walls;
  walls.add_plane("floor", {0, 0, 0}, {0, 0, 1}, 0);
  walls.add_cylinder("chamber", {0, 0, 0}, {0, 0, 1}, 0.05, 0.1, CylinderSide::kInside, 0);
  walls.add_mesh("plate", test::ring_disc(0.04, 4), 0, RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 100.0));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05), z(0.0, 0.01);
  Particles p;
  for (int i = 0; i < 4000; ++i) p.add({u(rng), u(rng), z(rng)}, 0.002, {u(rng), u(rng), u(rng)}, {u(rng), 0, 0});
  walls.set_time(0.01);
  WallContacts one, three;
  walls.set_threads(1);
  detect(walls, p, 1e-4, one, true);
  walls.set_threads(3);
  detect(walls, p, 1e-4, three, true);
  ASSERT_GT(one.size(), 500u);
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one.particle[k], three.particle[k]);
    EXPECT_EQ(one.element[k], three.element[k]);
    EXPECT_EQ(one.gap[k], three.gap[k]);
    EXPECT_EQ(one.v_rel[k].y, three.v_rel[k].y);
    if (k > 0) {
      EXPECT_LE(one.particle[k - 1], one.particle[k]);
    }
  }
  for (auto& f : three.force) f = {1, 1, 1};
  const Vec3* storage = three.normal.data();
  WallBatch b = three.batch(walls.history().arrays());
  EXPECT_EQ(b.size, three.size());
  detect(walls, p, 1e-4, three);
  EXPECT_EQ(three.normal.data(), storage);
  b = three.batch(walls.history().arrays());
  EXPECT_EQ(b.force[0].x, 0.0);
  EXPECT_EQ(b.normal, three.normal.data());
}

TEST(WallElements, ViewAreasAndScalarFields) {
  WallSet walls;
  const int liquid = walls.add_scalar_field("liquid_volume", 0.5);
  walls.add_plane("floor", {0, 0, 0}, {0, 0, 1}, 2);
  walls.add_disc("rotor", {0, 0, 0}, {0, 0, 1}, 0.1, 1);
  walls.add_cylinder("chamber", {0, 0, 0}, {0, 0, 1}, 0.1, 0.3, CylinderSide::kInside, 1);
  walls.add_mesh("tri", {{{Vec3{0, 0, 0}, Vec3{0.3, 0, 0}, Vec3{0, 0.4, 0}}}, {{Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{0, 1, 1}}}}, 3);
  EXPECT_EQ(walls.add_scalar_field("liquid_volume", 9.0), liquid);
  const int film = walls.add_scalar_field("film", -1.0);
  const WallElementView v = walls.element_view();
  ASSERT_EQ(v.size, 5u);
  const std::int32_t wall_of[] = {0, 1, 2, 3, 3}, material_of[] = {2, 1, 1, 3, 3};
  const double area[] = {0.0, kPi * 0.01, 2 * kPi * 0.1 * 0.3, 0.06, 0.5};
  for (int e = 0; e < 5; ++e) {
    EXPECT_EQ(v.wall[e], wall_of[e]);
    EXPECT_EQ(v.material[e], material_of[e]);
    EXPECT_NEAR(v.area[e], area[e], kTol);
    EXPECT_EQ(v.scalar(WallScalarId{liquid})[e], 0.5);
    EXPECT_EQ(v.scalar(WallScalarId{film})[e], -1.0);
  }
  EXPECT_EQ(walls.first_element(3), 3);
  EXPECT_EQ(walls.element_count(3), 2);
  EXPECT_THROW(walls.add_disc("bad", {0, 0, 0}, {0, 0, 0}, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(walls.add_cylinder("bad", {0, 0, 0}, {0, 0, 1}, -1.0, 1.0, CylinderSide::kInside, 0), std::invalid_argument);
}

}  // namespace
}  // namespace granula::kernel
