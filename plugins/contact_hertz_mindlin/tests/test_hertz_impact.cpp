// SPDX-License-Identifier: MIT
// Head-on impacts driven through the plugin's per-contact function: the
// elastic Hertz impact against Johnson's closed forms, energy conservation,
// and the Tsuji restitution alpha(e) at impact speeds from 0.01 to 10 m/s.
#include <cmath>

#include <gtest/gtest.h>

#include "hertz_fixture.hpp"
#include "hertz_mindlin_physics.hpp"
#include "tsuji_restitution.hpp"

namespace gh = granula::hertz;
using gh::testing::impact;
using gh::testing::Material;
using gh::testing::partners;

static gh::HertzCoefficients elastic(const gh::testing::Partners& p) {
  return gh::hertz_coefficients(p.e_star, p.g_star, gh::Damping::kTsuji, 0.0, true, 0.5, 0.0);
}

TEST(HertzImpact, ElasticImpactMatchesJohnson) {
  // Johnson 1985, Sec. 11.4: t_c = 2.8683 (m*^2/(R* E*^2 v))^{1/5},
  // delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}, F_max = (4/3) E* sqrt(R*) delta_max^{3/2}.
  // With 20000 steps per contact the Verlet errors are O(1e-5) here (end
  // interpolation, sampling of the peak); 1e-3 leaves room and is still 10x
  // tighter than the 1 % the project asks for.
  const Material m;
  for (const bool wall : {false, true}) {
    const auto p = partners(m, wall);
    for (const double v : {0.01, 0.5, 10.0}) {
      const double t_c = 2.8683 * std::pow(p.m_eff * p.m_eff / (p.r_eff * p.e_star * p.e_star * v), 0.2);
      const double d_max = std::pow(15.0 * p.m_eff * v * v / (16.0 * p.e_star * std::sqrt(p.r_eff)), 0.4);
      const double f_max = 4.0 / 3.0 * p.e_star * std::sqrt(p.r_eff) * std::pow(d_max, 1.5);
      const auto r = impact(elastic(p), p, v, t_c / 20000);
      EXPECT_NEAR(r.contact_time / t_c, 1.0, 1e-3) << "wall " << wall << " v " << v;
      EXPECT_NEAR(r.max_overlap / d_max, 1.0, 1e-3) << "wall " << wall << " v " << v;
      EXPECT_NEAR(r.max_force / f_max, 1.0, 1e-3) << "wall " << wall << " v " << v;
      EXPECT_NEAR(r.restitution, 1.0, 1e-3);
      // The reporting helpers agree with Johnson's constant (given to 5 digits).
      EXPECT_NEAR(gh::hertz_contact_time(p.m_eff, p.r_eff, p.e_star, v) / t_c, 1.0, 2e-5);
      EXPECT_NEAR(gh::hertz_max_overlap(p.m_eff, p.r_eff, p.e_star, v) / d_max, 1.0, 1e-14);
    }
  }
}

TEST(HertzImpact, ElasticContactConservesEnergy) {
  // Without damping the contact is conservative with the Hertz potential
  // (2/5) k delta^{5/2}, k = (4/3) E* sqrt(R*). Velocity Verlet's energy error
  // is O((omega dt)^2) ~ 1e-8 at 5000 steps per contact: 1e-6 is the bound.
  const Material m;
  const auto p = partners(m, false);
  const double v = 1.0;
  const double k = 4.0 / 3.0 * p.e_star * std::sqrt(p.r_eff);
  const double t_c = gh::hertz_contact_time(p.m_eff, p.r_eff, p.e_star, v);
  const auto c = elastic(p);
  const auto r = granula::contact::testing::measure_impact(
      [&](double d, double vn) { return gh::testing::head_on_force(c, p, d, vn, t_c / 5000); }, p.m_eff, v,
      t_c / 5000, [&](double d) { return 0.4 * k * std::pow(d, 2.5); });
  EXPECT_LT(r.max_energy_error, 1e-6);
  EXPECT_NEAR(r.restitution, 1.0, 1e-6);
}

// The measured e of a binary impact equals the input e within 1 % at every
// speed (PHYSICS.md). The Verlet lag of the damping force (it sees the
// half-step velocity) is first order in dt: at 5000 steps per elastic contact
// duration it costs at most 4e-4 (unclipped, e = 0.1, where the slow end of an
// almost overdamped contact dominates) and about 1e-5 elsewhere; we hold it
// to 1e-3, ten times tighter than the requirement.
static void check_restitution(bool clipped, std::initializer_list<double> restitutions) {
  const Material m;
  for (const double e : restitutions) {
    const double alpha = gh::tsuji_alpha(e, clipped);
    for (const bool wall : {false, true}) {
      const auto p = partners(m, wall);
      const auto c = gh::hertz_coefficients(p.e_star, p.g_star, gh::Damping::kTsuji, alpha, clipped, 0.5, 0.0);
      for (const double v : {0.01, 0.1, 1.0, 10.0}) {
        const double t_c = gh::hertz_contact_time(p.m_eff, p.r_eff, p.e_star, v);
        const auto r = impact(c, p, v, t_c / 5000);
        EXPECT_NEAR(r.restitution / e, 1.0, 1e-3) << "e " << e << " v " << v << " wall " << wall;
      }
    }
  }
}

TEST(TsujiRestitution, ClippedDampingGivesTheInputRestitutionAtAnySpeed) {
  check_restitution(true, {0.1, 0.3, 0.5, 0.73, 0.95});
}

TEST(TsujiRestitution, UnclippedDampingGivesTheInputRestitutionAtAnySpeed) {
  check_restitution(false, {0.1, 0.3, 0.5, 0.73, 0.95});
}

TEST(TsujiRestitution, AlphaLimitsAndOrdering) {
  EXPECT_EQ(gh::tsuji_alpha(1.0, true), 0.0);
  // The elastic dimensionless impact: x_max = (5/4)^{2/5} from energy
  // conservation, duration 2 (2/5) B(2/5, 1/2) x_max.
  const auto free = gh::tsuji_impact(0.0, true);
  EXPECT_NEAR(free.restitution, 1.0, 1e-10);
  EXPECT_NEAR(free.max_overlap, std::pow(1.25, 0.4), 1e-6);
  const double beta_integral = 0.4 * std::tgamma(0.4) * std::sqrt(granula::contact::kPi) / std::tgamma(0.9);
  EXPECT_NEAR(free.duration, 2.0 * beta_integral * std::pow(1.25, 0.4), 1e-8);
  // A clipped contact cannot pull, so it loses less: it needs a larger alpha
  // for the same e than Tsuji's unclipped original.
  for (const double e : {0.2, 0.73, 0.9}) EXPECT_GT(gh::tsuji_alpha(e, true), gh::tsuji_alpha(e, false));
  EXPECT_THROW(gh::tsuji_alpha(0.0, true), std::invalid_argument);
  EXPECT_THROW(gh::tsuji_alpha(1.2, true), std::invalid_argument);
}

TEST(TsujiRestitution, UnclippedAlphaIsAntypovElliottsClosedForm) {
  // Antypov & Elliott 2011 (EPL 94, 50004) solve the unclipped damped Hertz
  // spring analytically: alpha = (sqrt(5)/2) (-ln e) / sqrt(ln^2 e + pi^2).
  // The numerical inversion is good to about 1e-11; 1e-9 relative.
  for (const double e : {0.05, 0.1, 0.3, 0.5, 0.73, 0.9, 0.99}) {
    const double l = std::log(e);
    const double closed = std::sqrt(5.0) / 2.0 * (-l) / std::sqrt(l * l + granula::contact::kPi * granula::contact::kPi);
    EXPECT_NEAR(gh::tsuji_alpha(e, false) / closed, 1.0, 1e-9) << e;
  }
}
