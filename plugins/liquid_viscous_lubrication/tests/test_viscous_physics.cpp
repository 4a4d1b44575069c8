// SPDX-License-Identifier: MIT
// viscous_force() against Eqs. 17 and 18 written out by hand, the stable
// schemes against their closed forms, the signs, the torques, and the
// tangential effective mass checked by integrating two free rigid spheres.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "viscous_lubrication_physics.hpp"

namespace gv = granula::viscous;
namespace gl = granula::liquid;
using granula::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;

// Two unequal solid spheres of the paper's pellet density.
constexpr double kRho = 2922.0, kRi = 2.1e-3, kRj = 1.4e-3;
const double kMi = kRho * 4.0 / 3.0 * kPi * kRi * kRi * kRi;
const double kMj = kRho * 4.0 / 3.0 * kPi * kRj * kRj * kRj;
const double kIi = 0.4 * kMi * kRi * kRi, kIj = 0.4 * kMj * kRj * kRj;

double rel(const Vec3& a, const Vec3& b) { return granula::norm(a - b) / granula::norm(b); }

gv::ViscousParams params(double eta, gl::DamperScheme scheme, double fraction = 0.01) {
  gv::ViscousParams p;
  p.viscosity = eta;
  p.min_gap_fraction = fraction;
  p.scheme = scheme;
  return p;
}

// A pair contact with an oblique relative velocity (approaching and sliding).
gv::ViscousContact pair_contact(double gap, const Vec3& v_rel) {
  gv::ViscousContact s;
  s.n = Vec3{1.0, 2.0, -2.0} / 3.0;
  s.gap = gap;
  s.v_rel = v_rel;
  s.r_eff = kRi * kRj / (kRi + kRj);  // Eq. 12
  s.normal_mobility = 1.0 / kMi + 1.0 / kMj;
  s.c_i = kRi + 0.5 * gap;
  s.c_j = kRj + 0.5 * gap;
  s.tangential_mobility = 1.0 / gv::tangential_mass(kMi, kIi, s.c_i, kMj, kIj, s.c_j);
  return s;
}

}  // namespace

TEST(ViscousPhysics, ExplicitForceIsEqs17And18) {
  // Eq. 17: F_n = 6 pi eta R^2 u_n / h, Eq. 18: F_t = 2 pi eta R u_t ln(1 + R/(2h)),
  // h = max(gap, h_min), both opposing the relative motion. Written out here
  // with std::log, the code uses log1p: they agree to a few ulp, so 1e-12.
  const double eta = 0.62043;
  const auto p = params(eta, gl::DamperScheme::kExplicit);
  const Vec3 v{0.3, -0.2, -0.5};
  for (const double gap : {1e-4, 3e-5, 9e-6, 2e-6, 0.0, -1e-6}) {
    const auto s = pair_contact(gap, v);
    const double R = s.r_eff, h = std::max(gap, 0.01 * R);
    const double u_n = dot(v, s.n);
    const Vec3 v_t = v - u_n * s.n;
    const Vec3 expected = -(6.0 * kPi * eta * R * R / h) * u_n * s.n -
                          2.0 * kPi * eta * R * std::log(1.0 + R / (2.0 * h)) * v_t;
    const gv::ViscousForces f = gv::viscous_force(p, s, 1e-6);
    EXPECT_LT(rel(f.force, expected), 1e-12) << "gap " << gap;
    EXPECT_NEAR(f.c_n / (6.0 * kPi * eta * R * R / h), 1.0, 1e-12);
    EXPECT_NEAR(f.c_t / (2.0 * kPi * eta * R * std::log(1.0 + R / (2.0 * h))), 1.0, 1e-12);
  }
  // A wall: R = the particle radius.
  gv::ViscousContact w;
  w.n = {0, 0, -1};
  w.gap = 5e-5;
  w.v_rel = {0.1, 0.0, -0.4};  // approaching the floor below at 0.4 m/s
  w.r_eff = kRi;
  w.normal_mobility = 1.0 / kMi;
  w.c_i = kRi + 0.5 * w.gap;
  w.tangential_mobility = 1.0 / gv::wall_tangential_mass(kMi, kIi, w.c_i);
  const Vec3 expected{-2.0 * kPi * eta * kRi * std::log(1.0 + kRi / (2.0 * w.gap)) * 0.1, 0.0,
                      6.0 * kPi * eta * kRi * kRi / w.gap * 0.4};
  EXPECT_LT(rel(gv::viscous_force(p, w, 1e-6).force, expected), 1e-12);
}

TEST(ViscousPhysics, StableSchemesAreTheirClosedForms) {
  // c_eff = m (1 - exp(-x))/dt (exponential), c/(1 + x) (implicit), x = c dt/m,
  // with m = m* for the normal part and m_t for the tangential part. Written
  // with std::exp: 1 - exp(-x) loses log10(1/x) digits, so 1e-12 holds for the
  // x >= 1e-3 used here.
  const Vec3 v{-0.1, 0.25, 0.05};
  int checked = 0;
  for (const double eta : {1e-3, 0.62043, 50.0}) {
    for (const double dt : {1e-6, 1e-5, 1e-4}) {
      const auto s = pair_contact(1e-5, v);
      const double u_n = dot(v, s.n);
      const Vec3 v_t = v - u_n * s.n;
      const auto ref = gv::viscous_force(params(eta, gl::DamperScheme::kExplicit), s, dt);
      const double xn = ref.c_n * dt * s.normal_mobility, xt = ref.c_t * dt * s.tangential_mobility;
      if (xt < 1e-3) continue;
      const Vec3 f_exp = -((1.0 - std::exp(-xn)) / (dt * s.normal_mobility)) * u_n * s.n -
                         ((1.0 - std::exp(-xt)) / (dt * s.tangential_mobility)) * v_t;
      const Vec3 f_imp = -(ref.c_n / (1.0 + xn)) * u_n * s.n - (ref.c_t / (1.0 + xt)) * v_t;
      EXPECT_LT(rel(gv::viscous_force(params(eta, gl::DamperScheme::kExponential), s, dt).force, f_exp), 1e-12)
          << eta << " " << dt;
      EXPECT_LT(rel(gv::viscous_force(params(eta, gl::DamperScheme::kImplicit), s, dt).force, f_imp), 1e-12)
          << eta << " " << dt;
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(ViscousPhysics, ForceOpposesTheRelativeMotion) {
  // n points from i to j; u_n > 0 is approach. On approach the force on i
  // pushes it away from j (along -n), on separation it pulls it back (+n);
  // the tangential part is antiparallel to the sliding velocity.
  for (const auto scheme : {gl::DamperScheme::kExplicit, gl::DamperScheme::kImplicit, gl::DamperScheme::kExponential}) {
    const auto p = params(0.1, scheme);
    auto s = pair_contact(2e-5, {});
    s.v_rel = 0.2 * s.n;  // approaching
    EXPECT_LT(dot(gv::viscous_force(p, s, 1e-6).force, s.n), 0.0);
    s.v_rel = -0.2 * s.n;  // separating
    EXPECT_GT(dot(gv::viscous_force(p, s, 1e-6).force, s.n), 0.0);
    const Vec3 t = cross(s.n, Vec3{0, 0, 1});
    s.v_rel = t;  // sliding only
    const Vec3 f = gv::viscous_force(p, s, 1e-6).force;
    EXPECT_NEAR(dot(f, s.n), 0.0, 1e-15 * granula::norm(f));
    EXPECT_NEAR(dot(f, t) / (granula::norm(f) * granula::norm(t)), -1.0, 1e-14);
    s.v_rel = {};  // at rest: no force
    EXPECT_EQ(granula::norm(gv::viscous_force(p, s, 1e-6).force), 0.0);
  }
}

TEST(ViscousPhysics, TorquesAreLeverArmsCrossTheTangentialForce) {
  // torque_i = c_i n x F_t, torque_j = c_j n x F_t (the convention of
  // contact_common/contact_evaluate.hpp), and the pair conserves angular
  // momentum: with x_j - x_i = (c_i + c_j) n, the moments of F on i and -F on
  // j about the origin cancel the two torques exactly.
  const auto p = params(0.62043, gl::DamperScheme::kExponential);
  const Vec3 v{0.3, -0.2, -0.5};
  const auto s = pair_contact(2e-5, v);
  const gv::ViscousForces f = gv::viscous_force(p, s, 2e-6);
  const Vec3 f_t = f.force - dot(f.force, s.n) * s.n;
  EXPECT_LT(rel(f.torque_i, s.c_i * cross(s.n, f_t)), 1e-14);
  EXPECT_LT(rel(f.torque_j, s.c_j * cross(s.n, f_t)), 1e-14);
  const Vec3 x_i{0.01, -0.02, 0.03};
  const Vec3 x_j = x_i + (s.c_i + s.c_j) * s.n;
  const Vec3 total = cross(x_i, f.force) + cross(x_j, -f.force) + f.torque_i + f.torque_j;
  EXPECT_LT(granula::norm(total), 1e-12 * granula::norm(x_j) * granula::norm(f.force));
}

TEST(ViscousPhysics, TangentialMassOfSolidSpheresIsTwoSeventhsOfTheReducedMass) {
  // c = r, I = 0.4 m r^2: 1/m + r^2/I = 3.5/m per sphere.
  const double m_star = kMi * kMj / (kMi + kMj);
  EXPECT_NEAR(gv::tangential_mass(kMi, kIi, kRi, kMj, kIj, kRj) / (2.0 / 7.0 * m_star), 1.0, 1e-14);
  EXPECT_NEAR(gv::wall_tangential_mass(kMi, kIi, kRi) / (2.0 / 7.0 * kMi), 1.0, 1e-14);
}

TEST(ViscousPhysics, ExponentialSchemeDecaysTheContactVelocityExactlyForFreeSpheres) {
  // Two free rigid spheres joined by one bridge, far above the explicit limit:
  // apply F and the torques for one step (v += F dt/m, w += T dt/I), recompute
  // v_rel = v_i - v_j + w_i x (c_i n) + w_j x (c_j n) as the kernel does: the
  // normal part must shrink by exp(-c_n dt/m*) and the tangential part by
  // exp(-c_t dt/m_t). This checks m_t, the torque signs and the scheme
  // together. Implicit: 1/(1 + x). Round-off of a few operations: 1e-12.
  const double dt = 1e-4, eta = 0.62043;
  const Vec3 n = Vec3{1.0, 2.0, -2.0} / 3.0;
  Vec3 v_i{0.1, 0.05, -0.02}, v_j{-0.2, 0.1, 0.03}, w_i{10.0, -5.0, 3.0}, w_j{-4.0, 8.0, 1.0};
  const double gap = 1e-5, c_i = kRi + 0.5 * gap, c_j = kRj + 0.5 * gap;
  auto v_rel = [&](const Vec3& vi, const Vec3& vj, const Vec3& wi, const Vec3& wj) {
    return vi - vj + cross(wi, c_i * n) + cross(wj, c_j * n);
  };
  for (const auto scheme : {gl::DamperScheme::kExponential, gl::DamperScheme::kImplicit}) {
    const Vec3 u0 = v_rel(v_i, v_j, w_i, w_j);
    auto s = pair_contact(gap, u0);
    s.n = n;
    const gv::ViscousForces f = gv::viscous_force(params(eta, scheme), s, dt);
    const Vec3 u1 = v_rel(v_i + f.force * (dt / kMi), v_j - f.force * (dt / kMj), w_i + f.torque_i * (dt / kIi),
                          w_j + f.torque_j * (dt / kIj));
    const double xn = f.c_n * dt * s.normal_mobility, xt = f.c_t * dt * s.tangential_mobility;
    ASSERT_GT(xn, 2.0);  // beyond the explicit limit
    const double gn = scheme == gl::DamperScheme::kExponential ? std::exp(-xn) : 1.0 / (1.0 + xn);
    const double gt = scheme == gl::DamperScheme::kExponential ? std::exp(-xt) : 1.0 / (1.0 + xt);
    const Vec3 u0_t = u0 - dot(u0, n) * n, u1_t = u1 - dot(u1, n) * n;
    EXPECT_NEAR(dot(u1, n), gn * dot(u0, n), 1e-12 * granula::norm(u0));
    EXPECT_LT(rel(u1_t, gt * u0_t), 1e-12);
  }
}

TEST(ViscousPhysics, ExplicitStepLimitIsTwoReducedMassesOverTheLargestNormalCoefficient) {
  const auto p = params(0.62043, gl::DamperScheme::kExplicit, 0.01);
  const double R = 1.05e-3, m = 5e-5;
  EXPECT_NEAR(gv::explicit_normal_step_limit(p, R, m) / (2.0 * m * 0.01 * R / (6.0 * kPi * 0.62043 * R * R)), 1.0,
              1e-14);
}
