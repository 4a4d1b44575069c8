// SPDX-License-Identifier: MIT
// Rolling resistance: the CDT torque's size and direction, and the EPSD
// spring's elastic slope (Ai et al. 2011), its cap and its hysteresis loop.
#include <cmath>

#include <gtest/gtest.h>

#include "constant_law.hpp"
#include "contact_common/contact_evaluate.hpp"
#include "contact_common/rolling_resistance.hpp"

namespace gc = granula::contact;
using granula::Vec3;
using gc::testing::ConstantLaw;

constexpr double kTol = 1e-12;  // round-off on O(1) numbers

static gc::ContactState rolling_state(const Vec3& w_rel) {
  gc::ContactState s;
  s.n = Vec3{0, 0, 1};
  s.delta = 1e-5;
  s.w_rel = w_rel;
  s.r_eff = s.r_roll = 1e-3;
  s.c_i = s.c_j = 2e-3;
  return s;
}

TEST(RollingCdt, ConstantTorqueAgainstTheRollingDirection) {
  // M_r = -mu_r F_n,el R* w_r/|w_r| on i, +M_r on j; the twisting part of w
  // (along n) is not rolling and is removed first.
  ConstantLaw::Coefficients c;
  c.force = 2.0;
  c.mu_r = 0.065;
  double spring[3] = {}, rolling[3] = {};
  const auto f = gc::evaluate_contact<ConstantLaw>(c, {}, gc::RollingModel::kCdt,
                                                   rolling_state(Vec3{0, 30, 7}), 1e-6, spring, rolling);
  const double m = 0.065 * 2.0 * 1e-3;
  EXPECT_NEAR(f.torque_i.x, 0.0, kTol);
  EXPECT_NEAR(f.torque_i.y, -m, kTol);
  EXPECT_NEAR(f.torque_i.z, 0.0, kTol);
  EXPECT_NEAR(f.torque_j.y, m, kTol);
  // Independent of |w_r| (hence the chatter: it flips with w_r's sign).
  const Vec3 slow = gc::cdt_torque(Vec3{0, 1e-9, 0}, Vec3{0, 0, 1}, 0.065, 2.0, 1e-3);
  const Vec3 back = gc::cdt_torque(Vec3{0, -1e-9, 0}, Vec3{0, 0, 1}, 0.065, 2.0, 1e-3);
  EXPECT_NEAR(slow.y, -m, kTol);
  EXPECT_NEAR(back.y, m, kTol);
  // Pure twist and rest give no rolling torque.
  EXPECT_EQ(granula::norm(gc::cdt_torque(Vec3{0, 0, 5}, Vec3{0, 0, 1}, 0.065, 2.0, 1e-3)), 0.0);
  EXPECT_EQ(granula::norm(gc::cdt_torque(Vec3{}, Vec3{0, 0, 1}, 0.065, 2.0, 1e-3)), 0.0);
}

TEST(RollingEpsd, ElasticSlopeIsAiStiffnessThenCapsAtMuRRFn) {
  // Ai et al. 2011: k_r = 2.25 k_n mu_r^2 R*^2; below the cap M = -k_r theta_r,
  // then |M| = mu_r R* F_n while rolling continues.
  ConstantLaw::Coefficients c;
  c.force = 1.0;
  c.k_normal = 2e5;
  c.mu_r = 0.1;
  const double r = 1e-3, k_r = 2.25 * 2e5 * 0.1 * 0.1 * r * r, m_max = 0.1 * r * 1.0;
  const double w = 2.0, dt = 1e-6;
  double spring[3] = {}, rolling[3] = {};
  const gc::ContactState s = rolling_state(Vec3{w, 0, 0});
  const int elastic_steps = static_cast<int>(0.5 * m_max / (k_r * w * dt));
  gc::ContactForces f;
  for (int k = 1; k <= elastic_steps; ++k) {
    f = gc::evaluate_contact<ConstantLaw>(c, {}, gc::RollingModel::kEpsd, s, dt, spring, rolling);
  }
  EXPECT_NEAR(f.torque_i.x / (-k_r * w * dt * elastic_steps), 1.0, 1e-12);
  for (int k = 0; k < 4 * elastic_steps; ++k) {
    f = gc::evaluate_contact<ConstantLaw>(c, {}, gc::RollingModel::kEpsd, s, dt, spring, rolling);
  }
  EXPECT_NEAR(f.torque_i.x, -m_max, kTol);
  EXPECT_NEAR(f.torque_j.x, m_max, kTol);
}

TEST(RollingEpsd, HysteresisLoopDissipatesTheElasticPlasticArea) {
  // Cycling the rolling angle between -A and +A, an elastic-perfectly-plastic
  // spring (stiffness k_r, cap M) traces a parallelogram of area
  // 4 M (A - M/k_r) per cycle: the work the rolling resistance dissipates.
  // Discretisation error O(k_r w dt / M) = 1e-3 of the area.
  const double k_r = 1.0, m_max = 0.1, amplitude = 0.3, w = 1.0, dt = 1e-4;
  Vec3 spring{};
  const Vec3 n{0, 0, 1};
  auto run = [&](double sign, double angle) {
    double work = 0.0;
    for (int k = 0; k < static_cast<int>(std::lround(angle / (w * dt))); ++k) {
      const Vec3 wr{sign * w, 0, 0};
      const auto r = gc::epsd_torque(spring, wr, n, k_r, m_max, 0.0, dt, gc::SpringRotation::kRotate);
      work -= granula::dot(r.torque, wr) * dt;  // work done against the torque
    }
    return work;
  };
  run(+1, amplitude);  // first loading, not part of the steady loop
  const double dissipated = run(-1, 2 * amplitude) + run(+1, 2 * amplitude);
  EXPECT_NEAR(dissipated / (4 * m_max * (amplitude - m_max / k_r)), 1.0, 2e-3);
}

TEST(RollingEpsd, ViscousPartOnlyBelowTheCap) {
  const Vec3 n{0, 0, 1}, w{0, 3, 0};
  const double k_r = 10.0, c_r = 0.01, dt = 1e-4;
  Vec3 spring{};
  const auto below = gc::epsd_torque(spring, w, n, k_r, 1.0, c_r, dt, gc::SpringRotation::kRotate);
  EXPECT_FALSE(below.at_limit);
  EXPECT_NEAR(below.torque.y, -k_r * 3 * dt - c_r * 3, kTol);
  Vec3 full{0, -0.999, 0};
  const auto at = gc::epsd_torque(full, w, n, k_r, 1.0, c_r, dt, gc::SpringRotation::kRotate);
  EXPECT_TRUE(at.at_limit);
  EXPECT_NEAR(at.torque.y, -1.0, kTol);
  // The damping coefficient of Ai et al.: C_r = eta_r 2 sqrt(I_r k_r).
  EXPECT_NEAR(gc::epsd_damping(0.3, 2e-9, 5e-3), 0.3 * 2 * std::sqrt(2e-9 * 5e-3), 1e-20);
}
