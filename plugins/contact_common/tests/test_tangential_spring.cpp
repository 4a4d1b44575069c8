// SPDX-License-Identifier: MIT
// The tangential spring: stick below the Coulomb limit, truncation at it
// (both sliding rules), carrying the spring into a turning contact plane, and
// the torques of the tangential force.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "constant_law.hpp"
#include "contact_common/contact_evaluate.hpp"
#include "contact_common/effective_properties.hpp"
#include "contact_common/tangential_spring.hpp"

namespace gc = granula::contact;
using granula::Vec3;
using gc::testing::ConstantLaw;

// Every check below is a few flops on O(1) numbers: round-off tolerance.
constexpr double kTol = 1e-12;

static void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(TangentialSpring, SticksBelowTheCoulombLimit) {
  // Eq. 7, first case: F_t = -k_t xi - eta_t v_t with xi grown by v_t dt.
  const Vec3 n{0, 0, 1}, v_t{0.3, -0.4, 0};
  const double k = 2e5, eta = 3.0, dt = 1e-6;
  Vec3 xi{1e-7, 2e-7, 0};
  const Vec3 xi_expected = xi + dt * v_t;
  const auto r = gc::tangential_force(xi, n, v_t, k, eta, 1e3, dt, gc::SpringRotation::kRotate,
                                      gc::SlidingRule::kTotalForce);
  EXPECT_FALSE(r.sliding);
  expect_vec_near(xi, xi_expected, 1e-20);
  expect_vec_near(r.force, -k * xi_expected - eta * v_t, kTol);
}

TEST(TangentialSpring, TruncatesAtTheCoulombLimitAndResetsTheSpring) {
  // Eq. 7, second case: |F_t| = mu |F_n| along the trial force, and the spring
  // is reset so that it alone carries that force (k_t xi = -F_t).
  const Vec3 n{0, 0, 1}, v_t{0.2, 0.1, 0};
  const double k = 1e5, eta = 2.0, dt = 1e-6, limit = 0.5;
  Vec3 xi{2e-5, -1e-5, 0};
  const Vec3 trial = -k * (xi + dt * v_t) - eta * v_t;
  const auto r = gc::tangential_force(xi, n, v_t, k, eta, limit, dt, gc::SpringRotation::kRotate,
                                      gc::SlidingRule::kTotalForce);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(granula::norm(r.force), limit, kTol);
  expect_vec_near(r.force, (limit / granula::norm(trial)) * trial, kTol);
  expect_vec_near(-k * xi, r.force, kTol);
  // Held still afterwards, the spring keeps exactly the limit force: static
  // friction at the verge of sliding, not a jump back.
  const auto held = gc::tangential_force(xi, n, Vec3{}, k, eta, limit, dt, gc::SpringRotation::kRotate,
                                         gc::SlidingRule::kTotalForce);
  EXPECT_FALSE(held.sliding);
  expect_vec_near(held.force, r.force, kTol);
}

TEST(TangentialSpring, SteadySlidingOpposesTheMotionWithMuFn) {
  // Coulomb's law of kinetic friction: while sliding, F_t = -mu F_n v_t/|v_t|.
  const Vec3 n{0, 0, 1}, v_t{0.0, 0.05, 0};
  const double k = 1e5, eta = 1.0, dt = 1e-5, limit = 0.3;
  for (const auto rule : {gc::SlidingRule::kTotalForce, gc::SlidingRule::kSpringOnly}) {
    Vec3 xi{};
    gc::TangentialResult r;
    for (int step = 0; step < 2000; ++step) {
      r = gc::tangential_force(xi, n, v_t, k, eta, limit, dt, gc::SpringRotation::kRotate, rule);
    }
    EXPECT_TRUE(r.sliding);
    expect_vec_near(r.force, Vec3{0, -limit, 0}, kTol);
  }
}

TEST(TangentialSpring, LiggghtsRuleTestsTheSpringAloneAndDropsDampingWhileSliding) {
  const Vec3 n{0, 0, 1}, v_t{1.0, 0, 0};
  const double k = 1e5, eta = 10.0, dt = 1e-6, limit = 1.0;
  // Spring force 0.9 N, damping 10 N: the default rule slides, LIGGGHTS does not.
  Vec3 xi_default{-9e-6 - dt * 1.0, 0, 0}, xi_peer = xi_default;
  const auto d = gc::tangential_force(xi_default, n, v_t, k, eta, limit, dt, gc::SpringRotation::kProject,
                                      gc::SlidingRule::kTotalForce);
  const auto p = gc::tangential_force(xi_peer, n, v_t, k, eta, limit, dt, gc::SpringRotation::kProject,
                                      gc::SlidingRule::kSpringOnly);
  EXPECT_TRUE(d.sliding);
  EXPECT_FALSE(p.sliding);
  expect_vec_near(p.force, Vec3{0.9 - 10.0, 0, 0}, 1e-9);  // -k xi - eta v, above mu F_n
  // Spring force 2 N > 1 N: scaled spring force, no damping, spring reset.
  Vec3 xi{-2e-5 - dt * 1.0, 0, 0};
  const auto s = gc::tangential_force(xi, n, v_t, k, eta, limit, dt, gc::SpringRotation::kProject,
                                      gc::SlidingRule::kSpringOnly);
  EXPECT_TRUE(s.sliding);
  expect_vec_near(s.force, Vec3{1.0, 0, 0}, 1e-9);
  expect_vec_near(xi, Vec3{-1e-5, 0, 0}, 1e-15);
}

TEST(TangentialSpring, RotationKeepsTheSpringInThePlaneAndItsLength) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int k = 0; k < 200; ++k) {
    const Vec3 s{g(rng), g(rng), g(rng)};
    Vec3 n{g(rng), g(rng), g(rng)};
    n = n / granula::norm(n);
    const Vec3 r = gc::rotate_spring(s, n, gc::SpringRotation::kRotate);
    const Vec3 p = gc::rotate_spring(s, n, gc::SpringRotation::kProject);
    EXPECT_NEAR(granula::dot(r, n), 0.0, kTol);
    EXPECT_NEAR(granula::norm(r), granula::norm(s), kTol);
    EXPECT_NEAR(granula::dot(p, n), 0.0, kTol);
    EXPECT_NEAR(granula::norm(p), std::sqrt(granula::norm2(s) - std::pow(granula::dot(s, n), 2)), kTol);
  }
}

TEST(TangentialSpring, FollowsARigidlyTurningContact) {
  // A stuck contact turned rigidly by 90 degrees (n from z to x about y) in N
  // steps: the physical spring turns with it, from +x to -z. "rotate" keeps it
  // to O(dtheta) in direction and exactly in length; "project" keeps the
  // direction but shrinks it by cos(dtheta) per step (LIGGGHTS' known loss).
  const int steps = 1000;
  const double dtheta = gc::kPi / 2 / steps;
  Vec3 rotated{1, 0, 0}, projected{1, 0, 0};
  for (int k = 1; k <= steps; ++k) {
    const Vec3 n{std::sin(k * dtheta), 0, std::cos(k * dtheta)};
    rotated = gc::rotate_spring(rotated, n, gc::SpringRotation::kRotate);
    projected = gc::rotate_spring(projected, n, gc::SpringRotation::kProject);
  }
  expect_vec_near(rotated, Vec3{0, 0, -1}, 1e-12);  // in-plane turn: exact
  EXPECT_NEAR(granula::norm(projected), std::pow(std::cos(dtheta), steps), 1e-12);
  expect_vec_near(projected / granula::norm(projected), Vec3{0, 0, -1}, 1e-12);
}

TEST(TangentialSpring, TorquesActAtTheContactPointAndConserveAngularMomentum) {
  // Sphere i at the origin, j at (c_i + c_j) n; the tangential force F_t acts
  // on i at the contact point p = c_i n and -F_t on j at the same point.
  const Vec3 n = Vec3{1, 2, 2} / 3.0;
  gc::ContactState s;
  s.n = n;
  s.delta = 1e-5;
  s.v_rel = Vec3{0.1, -0.3, 0.2};
  s.w_rel = Vec3{3, -1, 2};
  s.c_i = 2e-3;
  s.c_j = 1e-3;
  s.r_eff = s.r_roll = 2e-3 / 3;
  ConstantLaw::Coefficients c;
  c.eta_t = 1.0;
  c.mu_r = 0.1;
  double spring[3] = {1e-6, 0, 0}, rolling[3] = {};
  const auto f = gc::evaluate_contact<ConstantLaw>(c, {}, gc::RollingModel::kCdt, s, 1e-6, spring, rolling);
  const Vec3 x_i{}, x_j = (s.c_i + s.c_j) * n, p = s.c_i * n;
  const Vec3 f_t = f.force + f.normal_force * n;  // remove the normal part
  EXPECT_NEAR(granula::dot(f_t, n), 0.0, kTol);
  const Vec3 rolling_torque = f.torque_i - granula::cross(p - x_i, f_t);
  expect_vec_near(f.torque_j, granula::cross(p - x_j, -f_t) - rolling_torque, kTol);
  // Total angular momentum about the origin is unchanged by the contact.
  const Vec3 total = granula::cross(x_i, f.force) + granula::cross(x_j, -f.force) + f.torque_i + f.torque_j;
  expect_vec_near(total, Vec3{}, kTol);
}
