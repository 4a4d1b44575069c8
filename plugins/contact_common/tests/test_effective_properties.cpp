// SPDX-License-Identifier: MIT
// Mixing rules and damping relations against their textbook forms.
#include <cmath>

#include <gtest/gtest.h>

#include "contact_common/effective_properties.hpp"

namespace gc = granula::contact;

// Round-off only: each formula is a handful of flops.
constexpr double kRoundOff = 1e-14;

TEST(EffectiveProperties, IdenticalMaterialsReduceToTextbookForms) {
  // Two equal spheres: E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu)),
  // R* = r/2, m* = m/2 (Johnson 1985, Ch. 4 and 7).
  const double e = 1.68e9, nu = 0.25;
  const double g = e / (2.0 * (1.0 + nu));
  EXPECT_NEAR(gc::effective_youngs_modulus(e, nu, e, nu) / (e / (2.0 * (1.0 - nu * nu))), 1.0, kRoundOff);
  EXPECT_NEAR(gc::effective_shear_modulus(e, nu, e, nu) / (g / (2.0 * (2.0 - nu))), 1.0, kRoundOff);
  EXPECT_NEAR(gc::reduced(2.1e-3, 2.1e-3), 1.05e-3, 1e-18);
}

TEST(EffectiveProperties, ShearMixingMatchesTheLiggghtsForm) {
  // LIGGGHTS writes G* = 1 / (2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j);
  // with G = E / (2 (1 + nu)) that is the Mindlin sum (2 - nu)/G.
  const double ei = 1.68e9, nui = 0.25, ej = 210e9, nuj = 0.3;
  const double liggghts = 1.0 / (2.0 * (2.0 - nui) * (1.0 + nui) / ei + 2.0 * (2.0 - nuj) * (1.0 + nuj) / ej);
  EXPECT_NEAR(gc::effective_shear_modulus(ei, nui, ej, nuj) / liggghts, 1.0, kRoundOff);
  // Hertz mixing is symmetric and dominated by the softer body.
  const double y = gc::effective_youngs_modulus(ei, nui, ej, nuj);
  EXPECT_NEAR(y / gc::effective_youngs_modulus(ej, nuj, ei, nui), 1.0, kRoundOff);
  EXPECT_NEAR(1.0 / y, (1 - nui * nui) / ei + (1 - nuj * nuj) / ej, kRoundOff / y);
}

TEST(EffectiveProperties, LinearDampingRatioGivesItsRestitution) {
  // A linear spring-dashpot with damping ratio zeta rebounds with
  // e = exp(-zeta pi / sqrt(1 - zeta^2)) (underdamped oscillator, half period).
  for (const double e : {0.05, 0.3, 0.73, 0.99, 1.0}) {
    const double zeta = gc::linear_damping_ratio(e);
    EXPECT_NEAR(std::exp(-zeta * gc::kPi / std::sqrt(1.0 - zeta * zeta)), e, 1e-13) << e;
    EXPECT_DOUBLE_EQ(gc::liggghts_beta(e), -zeta);
  }
}

// Integrates x'' = -w^2 x - 2 zeta w x' with the kernel's velocity Verlet
// (force from the half-step velocity); true if it blows up.
static bool verlet_unstable(double dt, double zeta) {
  double x = 1.0, v = 0.0, a = -x;
  for (int n = 0; n < 20000; ++n) {
    const double vh = v + 0.5 * dt * a;
    x += dt * vh;
    a = -x - 2.0 * zeta * vh;
    v = vh + 0.5 * dt * a;
    if (std::fabs(x) > 1e6) return true;
  }
  return false;
}

TEST(EffectiveProperties, ExplicitStepLimitIsWhereVerletBecomesUnstable) {
  // The limit is the boundary of linear stability: 2 % below it the oscillator
  // stays bounded for 20000 steps, 2 % above it grows past 1e6 (the growth
  // factor per step just above the boundary is about 1 + O(2 %)).
  for (const double zeta : {0.0, 0.1, 0.3, 0.5, 1.0}) {
    const double limit = gc::explicit_step_limit(1.0, zeta);
    EXPECT_FALSE(verlet_unstable(0.98 * limit, zeta)) << zeta;
    EXPECT_TRUE(verlet_unstable(1.02 * limit, zeta)) << zeta;
  }
}
