// SPDX-License-Identifier: MIT
// Lubrication coefficients (Eqs. 17, 18) and the three damper updates: the
// exponential one is the exact 1-DOF solution, the implicit one is bounded at
// any step, the explicit one fails beyond dt = 2 m*/c; and where the paper's
// parameters sit on that map.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "liquid_common/film.hpp"
#include "liquid_common/lubrication.hpp"

namespace gl = granula::liquid;
using granula::Vec3;

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(Lubrication, NormalCoefficientIsEq17WithTheMinimumGap) {
  const double eta = 0.62043, R = 1.05e-3, h_min = gl::default_min_gap(R);
  EXPECT_DOUBLE_EQ(h_min, 0.01 * R);
  for (const double h : {2e-5, 1e-4, 3e-4}) {
    EXPECT_NEAR(gl::normal_damping_coefficient(eta, R, h, h_min) / (6.0 * kPi * eta * R * R / h), 1.0,
                4.0 * kEps);
  }
  // Below h_min, in contact and in overlap the coefficient is that at h_min.
  const double at_min = 6.0 * kPi * eta * R * R / h_min;
  for (const double h : {h_min, 0.5 * h_min, 0.0, -1e-4}) {
    EXPECT_NEAR(gl::normal_damping_coefficient(eta, R, h, h_min) / at_min, 1.0, 4.0 * kEps) << h;
  }
}

TEST(Lubrication, TangentialCoefficientIsEq18WithTheMinimumGap) {
  const double eta = 1.01e-3, R = 2.1e-3, h_min = 1e-6;
  for (const double h : {1e-6, 1e-5, 1e-4, 1e-2}) {
    const double ref = 2.0 * kPi * eta * R * std::log(1.0 + R / (2.0 * h));
    EXPECT_NEAR(gl::tangential_damping_coefficient(eta, R, h, h_min) / ref, 1.0, 1e-14) << h;
  }
  EXPECT_EQ(gl::tangential_damping_coefficient(eta, R, -1e-5, h_min),
            gl::tangential_damping_coefficient(eta, R, h_min, h_min));
}

// 1-DOF relative motion m* du/dt = F, F = -c_eff u held over the step: the
// kernel's velocity update u_{n+1} = u_n + F dt / m*.
template <class Scheme>
static double step(double u, double c, double m, double dt) {
  return u + Scheme::force(c, u, m, dt) * dt / m;
}

TEST(Lubrication, ExplicitStabilityLimitIsTwoMassOverDamping) {
  EXPECT_DOUBLE_EQ(gl::explicit_stability_limit(4.0, 3.0), 1.5);
}

TEST(Lubrication, ExponentialSchemeIsTheExactDecay) {
  // u_n = u_0 exp(-c n dt / m*), far below and far above the explicit limit.
  // Per step the update rounds a few times on the decrement u (1 - g),
  // g = exp(-x), i.e. relative to the new u by ~ (1 - g)/g: the tolerance is
  // n * 8 eps * (1 + (1 - g)/g) (x = 0.5: 6e-13 after 200 steps; x = 5:
  // 1.3e-11 after 50).
  const double m = 5.7e-5, c = 1.2;
  const double limit = gl::explicit_stability_limit(c, m);
  for (const double x : {1e-4, 0.5, 3.0, 5.0}) {
    const double dt = x * m / c;
    const int n = x > 1.0 ? 50 : 200;
    double u = 0.3;
    for (int k = 0; k < n; ++k) u = step<gl::ExponentialDamper>(u, c, m, dt);
    const double g = std::exp(-x);
    const double exact = 0.3 * std::exp(-c * n * dt / m);
    EXPECT_NEAR(u / exact, 1.0, n * 8.0 * kEps * (1.0 + (1.0 - g) / g)) << "dt/limit=" << dt / limit;
  }
  // The effective coefficient tends to c as dt -> 0 and to m*/dt for dt >> m*/c.
  EXPECT_NEAR(gl::ExponentialDamper::effective_coefficient(c, m, 1e-12) / c, 1.0, 1e-7);
  EXPECT_NEAR(gl::ExponentialDamper::effective_coefficient(c, m, 1.0) / (m / 1.0), 1.0, 1e-15);
  EXPECT_EQ(gl::ExponentialDamper::effective_coefficient(c, std::numeric_limits<double>::infinity(), 1e-6), c);
}

TEST(Lubrication, ImplicitSchemeIsBoundedFarBeyondTheExplicitLimit) {
  // Backward Euler: g = 1 / (1 + x) in (0, 1) for any x: |u| decreases every
  // step and never changes sign, even at dt = 1e6 times the explicit limit.
  const double m = 5.7e-5, c = 1289.0;
  const double limit = gl::explicit_stability_limit(c, m);
  for (const double ratio : {0.5, 10.0, 1e3, 1e6}) {
    const double dt = ratio * limit, x = c * dt / m;
    double u = -0.4;
    for (int k = 0; k < 30; ++k) {
      const double next = step<gl::ImplicitDamper>(u, c, m, dt);
      EXPECT_LT(std::fabs(next), std::fabs(u)) << ratio;
      EXPECT_LE(next, 0.0);
      // The backward-Euler factor itself. u + F dt/m* removes nearly all of u
      // when x is large, so the rounding is a few eps of u, not of the result:
      // an absolute tolerance of 8 eps on the factor.
      if (u != 0.0) {
        EXPECT_NEAR(next / u, 1.0 / (1.0 + x), 8.0 * kEps);
      }
      u = next;
      if (u == 0.0 || std::fabs(u) < 1e-290) break;
    }
  }
}

TEST(Lubrication, ExplicitSchemeBlowsUpBeyondTwoMassOverDamping) {
  // g = 1 - c dt/m*: at 0.95 of the limit |g| = 0.9 (decays, alternating
  // sign), at 1.05 of it |g| = 1.1: after 200 steps |u| has grown by 1.9e8.
  const double m = 5.7e-5, c = 1.2;
  const double limit = gl::explicit_stability_limit(c, m);
  for (const double ratio : {0.95, 1.05}) {
    const double dt = ratio * limit;
    double u = 0.1;
    for (int k = 0; k < 200; ++k) u = step<gl::ExplicitDamper>(u, c, m, dt);
    const double g = 1.0 - c * dt / m;
    EXPECT_NEAR(u / (0.1 * std::pow(g, 200)), 1.0, 200 * 8.0 * kEps * 2.0 / std::fabs(g)) << ratio;
    if (ratio < 1.0) {
      EXPECT_LT(std::fabs(u), 1e-9);
    } else {
      EXPECT_GT(std::fabs(u), 1e6 * 0.1);
    }
  }
  // Well below the limit all three agree to first order in x = c dt/m*.
  const double dt = 1e-3 * limit;
  const double u = 0.2;
  const double f_exp = gl::explicit_damper_force(c, u, m, dt);
  EXPECT_NEAR(gl::implicit_damper_force(c, u, m, dt) / f_exp, 1.0, 2.5e-3);
  EXPECT_NEAR(gl::exponential_damper_force(c, u, m, dt) / f_exp, 1.0, 1.5e-3);
}

TEST(Lubrication, VectorFormsActPerComponent) {
  const Vec3 u{0.1, -0.2, 0.05};
  const double c = 3.0, m = 1e-4, dt = 2e-5;
  for (const auto scheme : {gl::DamperScheme::kExplicit, gl::DamperScheme::kImplicit,
                            gl::DamperScheme::kExponential}) {
    const double ce = gl::effective_damping(scheme, c, m, dt);
    Vec3 f;
    if (scheme == gl::DamperScheme::kExplicit) f = gl::ExplicitDamper::force(c, u, m, dt);
    if (scheme == gl::DamperScheme::kImplicit) f = gl::ImplicitDamper::force(c, u, m, dt);
    if (scheme == gl::DamperScheme::kExponential) f = gl::ExponentialDamper::force(c, u, m, dt);
    EXPECT_DOUBLE_EQ(f.x, -ce * u.x);
    EXPECT_DOUBLE_EQ(f.y, -ce * u.y);
    EXPECT_DOUBLE_EQ(f.z, -ce * u.z);
  }
}

TEST(Lubrication, WhereThePaperSitsOnTheStabilityMap) {
  // Two paper particles (4.2 mm, 2922 kg/m^3: m* = m/2) in the binder of case
  // IV (620.43 mPa s) at the kernel's dt = 2e-6 s (PHYSICS.md).
  const double r = 2.1e-3, R = r / 2.0, eta = 0.62043, dt = 2e-6;
  const double m_star = 0.5 * 2922.0 * gl::sphere_volume(r);
  // h_min = 1 % of R: c ~ 1.23 N s/m, explicit limit ~ 9.2e-5 s, far above dt.
  const double c_paper = gl::normal_damping_coefficient(eta, R, 0.0, gl::default_min_gap(R));
  EXPECT_GT(gl::explicit_stability_limit(c_paper, m_star), 40.0 * dt);
  // h_min = 10 nm (sub-micron roughness): c ~ 1.3e3 N s/m, limit ~ 8.8e-8 s < dt.
  const double c_fine = gl::normal_damping_coefficient(eta, R, 0.0, 1e-8);
  EXPECT_LT(gl::explicit_stability_limit(c_fine, m_star), dt / 20.0);
  // There, 20 explicit steps grow |u| (g ~ -44), the other two decay.
  double u_exp = 0.1, u_imp = 0.1, u_ex = 0.1;
  for (int k = 0; k < 20; ++k) {
    u_exp = step<gl::ExplicitDamper>(u_exp, c_fine, m_star, dt);
    u_imp = step<gl::ImplicitDamper>(u_imp, c_fine, m_star, dt);
    u_ex = step<gl::ExponentialDamper>(u_ex, c_fine, m_star, dt);
  }
  EXPECT_GT(std::fabs(u_exp), 1e20);
  EXPECT_LT(std::fabs(u_imp), 0.1);
  EXPECT_GE(u_imp, 0.0);
  EXPECT_LT(std::fabs(u_ex), 0.1);
  EXPECT_GE(u_ex, 0.0);
}
