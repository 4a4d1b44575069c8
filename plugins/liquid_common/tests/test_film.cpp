// SPDX-License-Identifier: MIT
// Film thickness (Eqs. 13, 14), bridge formation, Lian's rupture distance
// (Eq. 15) and the particle volume/mass bookkeeping (Eqs. 19, 25, 28).
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "liquid_common/film.hpp"

namespace gl = granula::liquid;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr long double kPiL = 3.141592653589793238462643383279502884L;

// Paper, Table 3: 4.2 mm particles.
constexpr double kRadius = 2.1e-3;

TEST(Film, ParticleFilmMatchesEq13AsPrinted) {
  // Eq. 13 literally, h0 = cbrt(3 (V_liq + V_dry) / (4 pi)) - r_i with
  // r_i = cbrt(3 V_dry / (4 pi)) (Eq. 28), in long double. The literal form
  // cancels: its own error is about a few ulp(long double) times r / h0, so the
  // tolerance is 16 eps_ld r/h0 plus a few double ulps of the stable form.
  const long double v_dry = 4.0L / 3.0L * kPiL * kRadius * kRadius * kRadius;
  const long double r = cbrtl(3.0L * v_dry / (4.0L * kPiL));
  for (const double v_liq : {1e-15, 1e-13, 4.18879e-12, 1e-10, 1e-9, 3e-8}) {
    const long double literal = cbrtl(3.0L * (v_liq + v_dry) / (4.0L * kPiL)) - r;
    const double h0 = gl::particle_film_thickness(v_liq, static_cast<double>(r));
    const double tol = 16.0 * static_cast<double>(std::numeric_limits<long double>::epsilon()) *
                           static_cast<double>(r / literal) + 8.0 * kEps;
    EXPECT_NEAR(h0 / static_cast<double>(literal), 1.0, tol) << v_liq;
  }
}

TEST(Film, ThinAndThickFilmLimits) {
  // Thin film: h0 -> V_liq / (4 pi r^2) (a shell of area 4 pi r^2), with the
  // first correction -h0^2/r: relative difference h0/r, here ~1e-8.
  const double v = 1e-14;
  const double shell = v / (4.0 * std::numbers::pi * kRadius * kRadius);
  EXPECT_NEAR(gl::particle_film_thickness(v, kRadius) / shell, 1.0, 2.0 * shell / kRadius);
  // Thick film: liquid of 7 dry volumes doubles the radius, so h0 = r exactly
  // (to round-off of a cube root and a few products).
  EXPECT_NEAR(gl::particle_film_thickness(7.0 * gl::sphere_volume(kRadius), kRadius) / kRadius, 1.0,
              8.0 * kEps);
  // No liquid, no film.
  EXPECT_EQ(gl::particle_film_thickness(0.0, kRadius), 0.0);
  EXPECT_EQ(gl::particle_film_thickness(-1e-12, kRadius), 0.0);
}

TEST(Film, ParticleFilmRoundTripsThroughItsInverse) {
  // V -> h0 -> V: each direction is a handful of correctly rounded operations
  // without cancellation, so the round trip holds to a few ulps (1e-14).
  for (const double r : {1e-4, 2.1e-3, 5e-2}) {
    for (double v = 1e-18; v < 1e-6; v *= 7.3) {
      const double h0 = gl::particle_film_thickness(v, r);
      EXPECT_NEAR(gl::particle_liquid_volume_for_film(h0, r) / v, 1.0, 1e-14) << r << " " << v;
    }
    for (const double h0 : {1e-9, 1e-6, 2e-5, r}) {
      const double v = gl::particle_liquid_volume_for_film(h0, r);
      EXPECT_NEAR(gl::particle_film_thickness(v, r) / h0, 1.0, 1e-14) << r << " " << h0;
      // The inverse is the shell volume (4/3) pi ((r + h0)^3 - r^3).
      const long double shell =
          4.0L / 3.0L * kPiL * (powl(r + static_cast<long double>(h0), 3) - powl(r, 3));
      EXPECT_NEAR(v / static_cast<double>(shell), 1.0, 1e-12);
    }
  }
}

TEST(Film, WallCellFilmIsVolumeOverArea) {
  // Eq. 14 and its inverse; a degenerate cell holds no film.
  const double area = 3.7e-5, volume = 2.2e-10;
  EXPECT_DOUBLE_EQ(gl::wall_film_thickness(volume, area), volume / area);
  EXPECT_NEAR(gl::wall_liquid_volume_for_film(gl::wall_film_thickness(volume, area), area) / volume,
              1.0, 2.0 * kEps);
  EXPECT_EQ(gl::wall_film_thickness(volume, 0.0), 0.0);
  EXPECT_EQ(gl::wall_film_thickness(0.0, area), 0.0);
}

TEST(Film, BridgeFormsBelowTheSumOfTheFilms) {
  // gap < h0_i + h0_j (Section 2.3.1), with a wall's film from Eq. 14.
  const double h_i = 3e-6, h_j = 1e-6;
  EXPECT_TRUE(gl::bridge_forms(3.9e-6, h_i, h_j));
  EXPECT_FALSE(gl::bridge_forms(4.1e-6, h_i, h_j));
  EXPECT_TRUE(gl::bridge_forms(-1e-5, h_i, 0.0));  // overlap, one wet partner
  EXPECT_TRUE(gl::bridge_forms(2e-6, 0.0, gl::wall_film_thickness(1e-10, 4e-5)));
  // Two dry partners never form one, not even in overlap.
  EXPECT_FALSE(gl::bridge_forms(-1e-5, 0.0, 0.0));
}

TEST(Film, RuptureDistanceIsLianEq15) {
  // h_rup = (1 + 0.5 theta) V_b^(1/3), theta in radians. V_b = 8e-12 m^3 has
  // V_b^(1/3) = 2e-4 m, so the values are known by hand; cbrt and one product
  // are within a few ulps (1e-15).
  const double v = 8e-12;
  EXPECT_NEAR(gl::rupture_distance(v, 0.0) / 2e-4, 1.0, 1e-15);
  EXPECT_NEAR(gl::rupture_distance(v, std::numbers::pi / 2.0) / ((1.0 + std::numbers::pi / 4.0) * 2e-4),
              1.0, 1e-15);
  // Paper, Table 4: water, 28.65 degrees = 0.50004 rad; bridge of two 0.2 mm drops.
  const double theta = 28.65 * std::numbers::pi / 180.0;
  const double v_b = 2.0 * gl::sphere_volume(1e-4);
  const double expected = (1.0 + 0.5 * theta) * std::pow(v_b, 1.0 / 3.0);
  EXPECT_NEAR(gl::rupture_distance(v_b, theta) / expected, 1.0, 1e-15);
  EXPECT_NEAR(gl::rupture_distance(v_b, theta), 2.53877e-4, 1e-9);  // 1.250018 * 2.030983e-4 m
  // Degrees would give a 50 times larger distance: theta must be in radians.
  EXPECT_GT(gl::rupture_distance(v_b, 28.65), 10.0 * gl::rupture_distance(v_b, theta));
  // The bridge lives up to h_rup and breaks beyond it.
  const double h_rup = gl::rupture_distance(v_b, theta);
  EXPECT_FALSE(gl::bridge_ruptures(0.999 * h_rup, v_b, theta));
  EXPECT_FALSE(gl::bridge_ruptures(-1e-6, v_b, theta));
  EXPECT_TRUE(gl::bridge_ruptures(1.001 * h_rup, v_b, theta));
}

TEST(Film, DryRadiusAndMassFromVolumes) {
  // Eq. 28: r = cbrt(3 V_dry / (4 pi)) inverts the sphere volume.
  const double v_ini = gl::sphere_volume(kRadius);
  EXPECT_NEAR(gl::dry_radius(v_ini) / kRadius, 1.0, 4.0 * kEps);
  // A 20 um dried shell (paper, Section 3.2) grows the radius by 20 um.
  const double v_dry = gl::sphere_volume(kRadius + 20e-6);
  EXPECT_NEAR(gl::dry_radius(v_dry) - kRadius, 20e-6, 1e-15);
  EXPECT_DOUBLE_EQ(gl::particle_volume(v_dry, 1e-10), v_dry + 1e-10);
  // Eq. 19 with densities per PHYSICS.md: core rho_p, dried coating rho_c, liquid rho_l.
  const double rho_p = 2922.0, rho_c = 1300.0, rho_l = 1026.0, v_liq = 3e-10;
  const double shell = v_dry - v_ini;
  EXPECT_NEAR(gl::particle_mass(v_ini, v_dry, v_liq, rho_p, rho_c, rho_l) /
                  (rho_p * v_ini + rho_c * shell + rho_l * v_liq),
              1.0, 4.0 * kEps);
  // Coating density = core density: the dry volume has one density.
  EXPECT_NEAR(gl::particle_mass(v_ini, v_dry, v_liq, rho_p, rho_p, rho_l) / (rho_p * v_dry + rho_l * v_liq),
              1.0, 4.0 * kEps);
  // The paper's particle: 2922 kg/m^3 and 4.2 mm give 113.35 mg.
  EXPECT_NEAR(gl::particle_mass(v_ini, v_ini, 0.0, rho_p, rho_c, rho_l), 1.1335e-4, 1e-8);
}
