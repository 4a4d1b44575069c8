// SPDX-License-Identifier: MIT
// The linear spring-dashpot against the damped harmonic oscillator: exact
// restitution, contact duration and maximum overlap at any speed, and the
// tangential oscillation of two solid spheres with k_t/k_n = 2/7.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/effective_properties.hpp"
#include "contact_common/testing/two_body_impact.hpp"
#include "linear_spring_dashpot_physics.hpp"

namespace gc = granula::contact;
namespace gl = granula::lsd;
using granula::Vec3;

namespace {

constexpr double kRadius = 2.1e-3, kDensity = 2922.0, kStiffness = 2e5;

double sphere_mass() { return kDensity * 4.0 / 3.0 * gc::kPi * kRadius * kRadius * kRadius; }

double head_on_force(const gl::LinearCoefficients& c, double m_eff, double delta, double v_n, double dt) {
  gc::ContactState s;
  s.n = Vec3{0, 0, 1};
  s.delta = delta;
  s.v_rel = Vec3{0, 0, v_n};
  s.r_eff = s.r_roll = kRadius / 2;
  s.m_eff = m_eff;
  double spring[3] = {}, rolling[3] = {};
  return -gc::evaluate_contact<gl::LinearLaw, gc::RollingModel::kNone>(c, {}, s, dt, spring, rolling).force.z;
}

}  // namespace

TEST(LinearSpringDashpot, RestitutionDurationAndOverlapAreTheDampedOscillators) {
  // m* x'' = -k x - gamma x' from x = 0, x' = v0 until x = 0 again:
  //   omega = sqrt(k/m*), omega_d = omega sqrt(1 - zeta^2), t_c = pi/omega_d,
  //   e = exp(-zeta omega t_c), x(t) = v0/omega_d exp(-zeta omega t) sin(omega_d t),
  //   maximal where tan(omega_d t) = omega_d/(zeta omega).
  // Velocity Verlet with the dashpot on the half-step velocity is first order
  // in dt: 5000 steps per contact give errors near 1e-4; tolerance 1e-3.
  for (const double e : {0.1, 0.3, 0.5, 0.73, 0.95, 1.0}) {
    const auto c = gl::linear_coefficients(kStiffness, 2.0 / 7.0, e, 0.5, 0.0);
    const double zeta = -std::log(e) / std::sqrt(std::log(e) * std::log(e) + gc::kPi * gc::kPi);
    for (const bool wall : {false, true}) {
      const double m = wall ? sphere_mass() : sphere_mass() / 2;
      const double omega = std::sqrt(kStiffness / m), omega_d = omega * std::sqrt(1 - zeta * zeta);
      const double t_c = gc::kPi / omega_d;
      const double t_max = std::atan2(omega_d, zeta * omega) / omega_d;
      for (const double v : {0.01, 1.0, 10.0}) {
        const double x_max = v / omega_d * std::exp(-zeta * omega * t_max) * std::sin(omega_d * t_max);
        const double dt = t_c / 5000;
        const auto r = gc::testing::measure_impact(
            [&](double d, double vn) { return head_on_force(c, m, d, vn, dt); }, m, v, dt);
        EXPECT_NEAR(r.restitution / e, 1.0, 1e-3) << "e " << e << " v " << v;
        EXPECT_NEAR(r.contact_time / t_c, 1.0, 1e-3) << "e " << e << " v " << v;
        EXPECT_NEAR(r.max_overlap / x_max, 1.0, 1e-3) << "e " << e << " v " << v;
        const auto l = gl::linear_step_limits(c, m);
        EXPECT_NEAR(l.duration / t_c, 1.0, 1e-12);
      }
    }
  }
}

TEST(LinearSpringDashpot, TwoSeventhsGivesTheTangentialModeTheNormalPeriod) {
  // Two solid spheres stuck at a contact, free to translate and rotate: the
  // contact point's tangential motion is a spring k_t on the inverse mass
  // 1/m_i + 1/m_j + c_i^2/I_i + c_j^2/I_j (= 3.5/m* for c = r, I = 0.4 m r^2),
  // so k_t = (2/7) k_n oscillates with the normal period 2 pi sqrt(m*/k_n)
  // (Schaefer, Dippel & Wolf 1996). Integrated through evaluate_contact's
  // forces and torques, which the kernel would apply; the measured period
  // must match to 1e-4 (2000 steps per period, crossing times interpolated).
  const double m = sphere_mass(), inertia = 0.4 * m * kRadius * kRadius, delta = 1e-9;
  const double c_arm = kRadius - delta / 2;
  const auto c = gl::linear_coefficients(kStiffness, 2.0 / 7.0, 1.0, 1e6, 0.0);
  const double inverse_mass = 2.0 / m + 2.0 * c_arm * c_arm / inertia;
  const double period = 2.0 * gc::kPi / std::sqrt(c.k_t * inverse_mass);
  EXPECT_NEAR(period / (2.0 * gc::kPi * std::sqrt(m / 2 / kStiffness)), 1.0, 1e-6);  // the 2/7 claim

  const double dt = period / 2000;
  double v_i = 0.01, v_j = 0.0, w_i = 0.0, w_j = 0.0;  // x velocities, y angular velocities
  double spring[3] = {}, rolling[3] = {};
  double f_i = 0.0, t_i = 0.0, t_j = 0.0, previous = 0.0, t = 0.0;
  std::vector<double> crossings;
  for (int step = 0; step < 7000; ++step) {
    v_i += 0.5 * dt * f_i / m;
    v_j -= 0.5 * dt * f_i / m;
    w_i += 0.5 * dt * t_i / inertia;
    w_j += 0.5 * dt * t_j / inertia;
    gc::ContactState s;
    s.n = Vec3{0, 0, 1};
    s.delta = delta;
    s.c_i = s.c_j = c_arm;
    s.r_eff = s.r_roll = kRadius / 2;
    s.m_eff = m / 2;
    // v_rel = v_i - v_j + w_i x (c_i n) + w_j x (c_j n), as the kernel defines it
    const Vec3 wi{0, w_i, 0}, wj{0, w_j, 0};
    s.v_rel = Vec3{v_i - v_j, 0, 0} + granula::cross(wi, c_arm * s.n) + granula::cross(wj, c_arm * s.n);
    const auto f = gc::evaluate_contact<gl::LinearLaw, gc::RollingModel::kNone>(c, {}, s, dt, spring, rolling);
    f_i = f.force.x;
    t_i = f.torque_i.y;
    t_j = f.torque_j.y;
    v_i += 0.5 * dt * f_i / m;
    v_j -= 0.5 * dt * f_i / m;
    w_i += 0.5 * dt * t_i / inertia;
    w_j += 0.5 * dt * t_j / inertia;
    t += dt;
    if (step > 0 && previous < 0.0 && spring[0] >= 0.0) {
      crossings.push_back(t - dt * spring[0] / (spring[0] - previous));
    }
    previous = spring[0];
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 1e-4);
}
