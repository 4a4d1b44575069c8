// SPDX-License-Identifier: MIT
// Through the real loop with liquid.bridges: two wet pellets at rest, a small
// gap apart, no gravity. Their initial accelerations must be +-F/m with F from
// Willett et al. (2000) (written out here), the bridge volume being both
// particles' liquid (a first bridge takes all of each partner's free liquid).
// And params "liquid": the same pair with the config's water by name and by
// its values, bit for bit, and the refusals of both sources, neither, and an
// undefined name.
#include <cmath>

#include <gtest/gtest.h>

#include "liquid_capillary_common/testing/wet_pair_scene.hpp"

namespace lt = granula::liquid::testing;

TEST(WillettWetPair, InitialAccelerationIsWillettsForceOverTheMass) {
  const lt::WetPair w;
  const double gamma = 75.75e-3;
  const auto r = lt::run_wet_pair(w, {{"plugin", "liquid.capillary_willett"},
                                      {"params", {{"surface_tension", gamma}, {"contact_angle", w.contact_angle}}}});
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double R_W = w.radius;  // Derjaguin radius 2 r r / (r + r) of equal spheres
  const long double V = 2.0L * w.liquid_per_particle, theta = w.contact_angle * pi / 180.0L;
  const long double s_plus = (w.gap / 2.0L) * sqrtl(R_W / V);  // half-separation, scaled
  const long double F = 2.0L * pi * R_W * gamma * cosl(theta) / (1.0L + 2.1L * s_plus + 10.0L * s_plus * s_plus);
  const long double m = w.density * 4.0L / 3.0L * pi * w.radius * w.radius * w.radius;
  EXPECT_NEAR(r.mass / static_cast<double>(m), 1.0, 1e-14);
  // 1e-9: the gap from the CSV positions carries ~1e-12 relative round-off,
  // the lent volumes at most 2^-51; everything else is a few roundings.
  const double a = static_cast<double>(F / m);
  EXPECT_NEAR(r.acceleration_i / a, 1.0, 1e-9) << "pulled towards its partner (+x)";
  EXPECT_NEAR(r.acceleration_j / -a, 1.0, 1e-9) << "and the partner towards it (-x)";
  EXPECT_NEAR(r.mean_capillary_force / static_cast<double>(F), 1.0, 1e-9);
}

// Params "liquid": the config's water instead of surface_tension and contact_angle.
TEST(WillettWetPair, LiquidByNameIsTheExplicitParamsBitForBit) {
  lt::expect_liquid_by_name_is_explicit("liquid.capillary_willett");
}

TEST(WillettWetPair, BothSourcesOrNeitherAreRefused) { lt::expect_liquid_sources_refused("liquid.capillary_willett"); }

TEST(WillettWetPair, AnUnknownLiquidIsRefusedAtItsPointer) { lt::expect_unknown_liquid_refused("liquid.capillary_willett"); }
