// SPDX-License-Identifier: MIT
// damping "liggghts" reproduces the peer's physics (LIGGGHTS 3.8 `model hertz
// tangential history`, as written out in shared/bench/README.md,
// "The peer's physics"), formula by formula and in the peer's measured impact.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "contact_common/contact_evaluate.hpp"
#include "hertz_fixture.hpp"
#include "hertz_mindlin_physics.hpp"

namespace gc = granula::contact;
namespace gh = granula::hertz;
using granula::Vec3;

TEST(LiggghtsVariant, ForcesMatchThePeerFormulas) {
  // Random contacts between two different materials; the expected values are
  // the peer's formulas transcribed directly (its normal points from j to i
  // and v_n = v_rel . n_peer, so v_n(peer) = -v_n(ours)). Relative 1e-12:
  // the same arithmetic in a different order.
  const double e_i = 1.68e9, nu_i = 0.25, e_j = 70e9, nu_j = 0.33, restitution = 0.73, mu = 0.456;
  const double y_star = 1.0 / ((1 - nu_i * nu_i) / e_i + (1 - nu_j * nu_j) / e_j);
  const double g_star = 1.0 / (2 * (2 - nu_i) * (1 + nu_i) / e_i + 2 * (2 - nu_j) * (1 + nu_j) / e_j);
  const double beta = std::log(restitution) / std::sqrt(std::pow(std::log(restitution), 2) + gc::kPi * gc::kPi);
  const auto c = gh::hertz_coefficients(gc::effective_youngs_modulus(e_i, nu_i, e_j, nu_j),
                                        gc::effective_shear_modulus(e_i, nu_i, e_j, nu_j), gh::Damping::kLiggghts,
                                        gc::liggghts_beta(restitution), false, mu, 0.0);
  const gc::ContactOptions peer{gc::SpringRotation::kProject, gc::SlidingRule::kSpringOnly, 0.0};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int sliding = 0, sticking = 0;
  for (int k = 0; k < 500; ++k) {
    gc::ContactState s;
    s.n = Vec3{0, 0, 1};
    s.delta = 1e-5 * (1.0 + u(rng));
    s.v_rel = Vec3{0.5 * u(rng), 0.5 * u(rng), u(rng)};
    s.r_eff = s.r_roll = 1e-3 * (1.5 + u(rng));
    s.m_eff = 5e-5 * (1.5 + u(rng));
    s.c_i = s.c_j = 2e-3;
    const double dt = 2e-6;
    const Vec3 old_spring{2e-6 * u(rng), 2e-6 * u(rng), 1e-6 * u(rng)};
    double spring[3] = {old_spring.x, old_spring.y, old_spring.z}, rolling[3] = {};
    const auto f = gc::evaluate_contact<gh::HertzLaw, gc::RollingModel::kNone>(c, peer, s, dt, spring, rolling);

    // Normal: a = sqrt(R* d), k_n = 4/3 Y* a, S_n = 2 Y* a,
    // gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), F_n = k_n d - gamma_n v_n(peer), unclipped.
    const double a = std::sqrt(s.r_eff * s.delta);
    const double kn = 4.0 / 3.0 * y_star * a, sn = 2.0 * y_star * a;
    const double gamma_n = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * s.m_eff);
    const double v_n_peer = -s.v_rel.z;
    const double fn = kn * s.delta - gamma_n * v_n_peer;
    EXPECT_NEAR(f.normal_force / fn, 1.0, 1e-12);
    // Tangential: k_t = 8 G* a, gamma_t = -2 sqrt(5/6) beta sqrt(k_t m*);
    // shear += v_t dt, then projected onto the plane (no length restored);
    // F_t = -k_t shear - gamma_t v_t unless k_t |shear| > mu |F_n|, where it is
    // the spring force scaled to mu |F_n|, without damping.
    const double kt = 8.0 * g_star * a;
    const double gamma_t = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * s.m_eff);
    const Vec3 v_t{s.v_rel.x, s.v_rel.y, 0.0};
    Vec3 shear = old_spring + dt * v_t;
    shear.z = 0.0;
    Vec3 ft = -kt * shear;
    const double limit = mu * std::fabs(fn);
    if (kt * granula::norm(shear) > limit) {
      ft = (limit / (kt * granula::norm(shear))) * ft;
      shear = (-1.0 / kt) * ft;
      ++sliding;
    } else {
      ft = ft - gamma_t * v_t;
      ++sticking;
    }
    const double scale = granula::norm(ft) + 1e-30;
    EXPECT_NEAR(f.force.x, ft.x, 1e-12 * scale);
    EXPECT_NEAR(f.force.y, ft.y, 1e-12 * scale);
    EXPECT_NEAR(spring[0], shear.x, 1e-12 * granula::norm(shear));
    EXPECT_NEAR(spring[1], shear.y, 1e-12 * granula::norm(shear));
    EXPECT_EQ(spring[2], 0.0);
  }
  // Both branches were exercised.
  EXPECT_GT(sliding, 50);
  EXPECT_GT(sticking, 50);
}

TEST(LiggghtsVariant, ReproducesThePeersMeasuredImpacts) {
  // The peer measured, at 0.5 m/s with dt = 2e-6 s and e = 0.73 (bench README):
  // e = 0.7306 (pair) and 0.7310 (wall), contact durations 70 and 80 us, i.e.
  // 35 and 40 steps. The same integrator (velocity Verlet, force from the
  // half-step velocity) must land on the same numbers: 1.5e-4 covers the
  // peer's 4-digit rounding and where in the step it sampled the rebound.
  const gh::testing::Material m;
  const double dt = 2e-6;
  for (const bool wall : {false, true}) {
    const auto p = gh::testing::partners(m, wall);
    const auto c = gh::hertz_coefficients(p.e_star, p.g_star, gh::Damping::kLiggghts,
                                          gc::liggghts_beta(0.73), false, 0.456, 0.0);
    const auto r = gh::testing::impact(c, p, 0.5, dt);
    EXPECT_NEAR(r.restitution, wall ? 0.7310 : 0.7306, 1.5e-4) << "wall " << wall;
    EXPECT_EQ(r.steps, wall ? 40 : 35) << "wall " << wall;
  }
}
