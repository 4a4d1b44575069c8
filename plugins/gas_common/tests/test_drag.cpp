// SPDX-License-Identifier: MIT
// gas_common/drag.hpp against the printed formulas: Eq. 4, Table 1, the
// corrected Eq. 3 (PHYSICS.md) and the relaxation-rate form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gas_common/drag.hpp"

namespace {

using granula::Vec3;
namespace gas = granula::gas;
constexpr auto kSN = gas::DragCorrelation::kSchillerNaumann;
constexpr double kPi = std::numbers::pi;

// Table 1 exactly as printed, written out independently of the header.
double table1(double re) {
  if (re <= 0.25) return 24.0 / re;
  if (re <= 1000.0) return 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) / re;
  return 0.44;
}

// The paper's air at 26 C and pellet (Tables 2 and 3).
constexpr double kRhoGas = 1.18, kEta = 1.7894e-5, kRadius = 2.1e-3, kRhoPellet = 2922.0;

}  // namespace

TEST(GasDrag, ReynoldsNumberIsEq4) {
  // Re = |u_rel| rho_g d / eta; 2 m/s past a 4.2 mm pellet in air: 553.92869118 by hand
  // (2 * 1.18 * 4.2e-3 / 1.7894e-5). 1e-12 relative: two roundings.
  EXPECT_NEAR(gas::reynolds_number(2.0, 2.0 * kRadius, kRhoGas, kEta), 553.9286911814016, 553.93 * 1e-12);
  EXPECT_EQ(gas::reynolds_number(0.0, 2.0 * kRadius, kRhoGas, kEta), 0.0);
}

TEST(GasDrag, DragCoefficientFollowsTable1InEachRegime) {
  // Chosen Re in each row and on both sides of each switch; the header computes
  // C_D as (C_D Re) / Re, one rounding more than the printed form: 1e-14 relative.
  for (double re :
       {1e-6, 0.01, 0.1, 0.2, 0.25, 0.2500001, 0.5, 1.0, 10.0, 100.0, 500.0, 999.0, 1000.0, 1000.0001, 2000.0, 1e5}) {
    EXPECT_NEAR(gas::drag_coefficient(kSN, re), table1(re), 1e-14 * table1(re)) << "Re = " << re;
    EXPECT_NEAR(gas::drag_coefficient_times_re(kSN, re), table1(re) * re, 1e-14 * table1(re) * re) << "Re = " << re;
  }
  // Re = 0.25 belongs to the laminar row, 1000 to the transition row (<= in Table 1).
  EXPECT_DOUBLE_EQ(gas::drag_coefficient(kSN, 0.25), 96.0);
  EXPECT_DOUBLE_EQ(gas::drag_coefficient(kSN, 1000.0), 24.0 * (1.0 + 0.15 * std::pow(1000.0, 0.687)) / 1000.0);
  EXPECT_DOUBLE_EQ(gas::drag_coefficient(kSN, 1000.5), 0.44);
  // Stokes limit: C_D Re -> 24, C_D -> infinity.
  EXPECT_EQ(gas::drag_coefficient_times_re(kSN, 0.0), 24.0);
  EXPECT_TRUE(std::isinf(gas::drag_coefficient(kSN, 0.0)));
}

TEST(GasDrag, Table1JumpsAtRe025AsPrinted) {
  // Kept as printed (PHYSICS.md): just above 0.25 C_D is 1 + 0.15 * 0.25^0.687 =
  // 1.0579 times the laminar value (a 5.8 % jump); at 1000 the rows differ by
  // 0.4 % (0.43829 vs 0.44). 1e-6: the 1e-7 offset from the switch.
  const double below = gas::drag_coefficient(kSN, 0.25), above = gas::drag_coefficient(kSN, 0.25 + 1e-7);
  EXPECT_NEAR(above / below, 1.05787300656471, 1e-6);
  EXPECT_NEAR(gas::drag_coefficient(kSN, 1000.0), 0.43828814001999694, 1e-12);
}

TEST(GasDrag, ForceIsTheCorrectedEq3) {
  // F = 0.5 C_D rho_g pi r^2 |u_rel| u_rel, evaluated literally, in each regime
  // (|u_rel| from 1e-5 to 50 m/s past a pellet: Re from 0.003 to 14000).
  // 1e-13 relative: the header's (C_D Re)-form rounds differently.
  for (double speed : {1e-5, 5e-4, 0.01, 0.3, 2.0, 10.0, 50.0}) {
    const Vec3 dir{0.48, -0.6, 0.64};  // unit
    const Vec3 u_rel = speed * dir;
    const double re = speed * kRhoGas * 2.0 * kRadius / kEta;
    const double f_printed = 0.5 * table1(re) * kRhoGas * kPi * kRadius * kRadius * speed * speed;
    const Vec3 f = gas::drag_force(u_rel, kRadius, kRhoGas, kEta, kSN);
    EXPECT_NEAR(granula::norm(f), f_printed, 1e-13 * f_printed) << "|u_rel| = " << speed;
    EXPECT_NEAR(granula::dot(f, dir), f_printed, 1e-13 * f_printed);  // along u_rel
  }
  // Laminar row: Stokes' 6 pi eta r u_rel, also at u_rel = 0 (finite drag factor).
  const double stokes = 6.0 * kPi * kEta * kRadius;
  EXPECT_NEAR(gas::drag_factor(1e-6, kRadius, kRhoGas, kEta), stokes, 1e-15 * stokes);
  EXPECT_NEAR(gas::drag_factor(0.0, kRadius, kRhoGas, kEta), stokes, 1e-15 * stokes);
  const Vec3 zero = gas::drag_force({}, kRadius, kRhoGas, kEta);
  EXPECT_EQ(zero.x, 0.0);
  EXPECT_EQ(zero.z, 0.0);
}

TEST(GasDrag, DragRateIsForcePerMassAndSpeed) {
  // F_D = m beta u_rel with m = rho_p 4/3 pi r^3, in each regime; in the laminar
  // row beta = 1 / tau_Stokes = 9 eta / (2 rho_p r^2). 1e-13 relative.
  const double m = kRhoPellet * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
  for (double speed : {1e-5, 0.3, 10.0, 50.0}) {
    const double beta = gas::drag_rate(speed, kRadius, kRhoPellet, kRhoGas, kEta);
    const double f = granula::norm(gas::drag_force({0.0, 0.0, speed}, kRadius, kRhoGas, kEta));
    EXPECT_NEAR(m * beta * speed, f, 1e-13 * f) << "|u_rel| = " << speed;
  }
  const double tau = gas::stokes_relaxation_time(kRadius, kRhoPellet, kEta);
  EXPECT_NEAR(tau, 2.0 * kRhoPellet * kRadius * kRadius / (9.0 * kEta), 1e-14 * tau);
  EXPECT_NEAR(gas::drag_rate(0.0, kRadius, kRhoPellet, kRhoGas, kEta), 1.0 / tau, 1e-14 / tau);
}

TEST(GasDrag, ImplicitUpdateWithTheRateSettlesAtStokesTerminalVelocity) {
  // The droplet nozzle's backward-Euler update v = (v + dt (g + beta u_gas)) / (1 + dt beta)
  // in still gas has the fixed point g / beta = 2 r^2 rho_p g / (9 eta) in the
  // laminar row, for any dt (here 10 tau). A 20 um water droplet: Re_t = 0.03.
  const double r = 10e-6, rho_w = 998.0, g = -9.81, dt = 0.1;
  double v = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double beta = gas::drag_rate(std::fabs(v), r, rho_w, kRhoGas, kEta);
    v = (v + dt * g) / (1.0 + dt * beta);
  }
  const double v_t = 2.0 * r * r * rho_w * g / (9.0 * kEta);
  EXPECT_NEAR(v, v_t, 1e-12 * std::fabs(v_t));
  EXPECT_LT(gas::reynolds_number(std::fabs(v), 2.0 * r, kRhoGas, kEta), 0.25);
}

TEST(GasDrag, PressureGradientForceIsMinusVolumeTimesGradient) {
  const double v = gas::sphere_volume(kRadius);
  EXPECT_NEAR(v, 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius, 1e-15 * v);
  const Vec3 f = gas::pressure_gradient_force(v, {100.0, -20.0, 3000.0});
  EXPECT_EQ(f.x, -v * 100.0);
  EXPECT_EQ(f.y, v * 20.0);
  EXPECT_EQ(f.z, -v * 3000.0);
}

TEST(GasDrag, CorrelationNames) {
  gas::DragCorrelation c{};
  EXPECT_TRUE(gas::parse_drag_correlation("schiller_naumann", &c));
  EXPECT_EQ(c, kSN);
  EXPECT_STREQ(gas::correlation_name(kSN), "schiller_naumann");
  EXPECT_FALSE(gas::parse_drag_correlation("di_felice", &c));
}
