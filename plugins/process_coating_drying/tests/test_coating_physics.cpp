// SPDX-License-Identifier: MIT
// Layer 1: the drying and coating functions against the paper's Eqs. 24, 26,
// 28, 19 and 29, written out independently here.
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "coating_drying_physics.hpp"

namespace gc = granula::coating;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();  // 2^-52
constexpr double kPi = std::numbers::pi;

// The paper's case: phi_R = 0.0015 mg/s, water, 4.2 mm pellets (Tables 3, 4).
constexpr double kRate = 1.5e-9, kRhoL = 1000.0, kRhoP = 2922.0, kRadius = 2.1e-3;

// (L + D) - V0 without losing the low bits: TwoSum of L + D, then s - V0 is
// exact (Sterbenz, s within a factor 2 of V0).
double conservation_error(double liquid, double dried, double v0) {
  const double s = liquid + dried;
  return (s - v0) + granula::liquid::two_sum_error(liquid, dried);
}

}  // namespace

TEST(CoatingPhysics, DryingRequestsAreEqs24And29) {
  // Eq. 24: phi_R dt / rho_l; the paper's rate takes 1.5e-15 m^3 per ms.
  EXPECT_NEAR(gc::particle_drying_request(kRate, 1e-3, kRhoL), 1.5e-15, 1e-15 * 1e-15);
  EXPECT_EQ(gc::particle_drying_request(0.0, 1e-3, kRhoL), 0.0);  // saturated air
  // Eq. 29 per unit area: a cell of area S loses phi_w S dt / rho_l, so the
  // film thickness V/S falls at phi_w / rho_l whatever the cell's size.
  for (double area : {1e-6, 3.7e-5, 2e-3}) {
    const double dv = gc::wall_drying_request(2.7e-5, area, 1e-3, kRhoL);
    EXPECT_NEAR(dv / area, 2.7e-5 * 1e-3 / kRhoL, 1e-14 * 2.7e-8) << area;
  }
  EXPECT_EQ(gc::wall_drying_request(2.7e-5, 0.0, 1e-3, kRhoL), 0.0);  // unbounded wall: no cell
}

TEST(CoatingPhysics, WetParticleLosesLiquidLinearlyAndStopsExactlyAtZero) {
  // Eq. 24 clipped: V_liq(t) = max(V0 - phi_R t / rho_l, 0), which reaches
  // zero at t_dry = V0 rho_l / phi_R. The film: 20 um on a 4.2 mm pellet,
  // 4/3 pi ((r + h)^3 - r^3), dried at the paper's rate in steps of 0.25 s.
  const double h = 20e-6;
  const double v0 = 4.0 / 3.0 * kPi * (std::pow(kRadius + h, 3) - std::pow(kRadius, 3));
  const double dt = 0.25;
  const double t_dry = v0 * kRhoL / kRate;  // about 747 s
  gc::FilmState s{v0, 0.0, 0.0};
  long first_dry_step = -1;
  for (long n = 1; n <= 4000; ++n) {
    gc::dry_film(s, gc::particle_drying_request(kRate, dt, kRhoL), 0.0);
    const double t = static_cast<double>(n) * dt;
    const double expected = std::max(v0 - kRate * t / kRhoL, 0.0);
    // Each step loses less than 2^-52 of the larger volume to rounding (the
    // grid of dried_this_step) and the reference rounds once more: the
    // tolerance grows with n as 2 (n + 1) 2^-52 V0.
    ASSERT_NEAR(s.liquid, expected, 2.0 * static_cast<double>(n + 1) * kEps * v0) << n;
    ASSERT_GE(s.liquid, 0.0) << "never negative";
    if (s.liquid == 0.0 && first_dry_step < 0) first_dry_step = n;
    if (first_dry_step > 0) {
      ASSERT_EQ(s.liquid, 0.0) << "once dry, it stays at zero exactly: " << n;
    }
  }
  // The film is gone in the step that contains t_dry.
  ASSERT_GT(first_dry_step, 0);
  EXPECT_LT(static_cast<double>(first_dry_step - 1) * dt, t_dry);
  EXPECT_GE(static_cast<double>(first_dry_step) * dt, t_dry);
  EXPECT_NEAR(s.liquid_dried, v0, 2.0 * kEps * v0);  // all of it dried
}

TEST(CoatingPhysics, DriedVolumeIsAlphaTimesTheDriedLiquid) {
  // Eq. 26: V_dry grows by alpha phi_R dt / rho_l per step while liquid is
  // left; after the clip by alpha times the last of the film.
  const double v0 = 1e-10, dv = 7.3e-13;
  for (double alpha : {0.0, 0.4, 1.0}) {
    gc::FilmState s{v0, 0.0, 0.0};
    for (int n = 1; n <= 200; ++n) {
      const double before = s.liquid;
      const double r = gc::dry_film(s, dv, alpha);
      ASSERT_EQ(r, before - s.liquid);  // what left the film is what dried
      ASSERT_NEAR(s.dried_volume, alpha * s.liquid_dried, 2.0 * n * kEps * v0) << alpha << " " << n;
    }
    EXPECT_EQ(s.liquid, 0.0);  // 137 steps of dv dry 1e-10
    if (alpha == 0.0) {
      EXPECT_EQ(s.dried_volume, 0.0) << "no coating without solids";
    }
    if (alpha == 1.0) {
      EXPECT_EQ(s.dried_volume, s.liquid_dried) << "alpha = 1: every dried m^3 stays";
    }
    EXPECT_NEAR(s.dried_volume, alpha * v0, 400.0 * kEps * v0) << alpha;
  }
}

TEST(CoatingPhysics, RadiusIsEq28AndMassIsEq19) {
  const double v_ini = 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
  const double rho_coat = 1100.0;  // polyvinyl butyral-like, unlike the core
  for (double v_dry : {0.0, 1e-12, 3.3e-10, 5e-9}) {
    for (double v_liq : {0.0, 2e-10}) {
      const gc::CoatedBody b = gc::coated_body(v_ini, v_dry, v_liq, kRhoP, rho_coat, kRhoL);
      // Eq. 28 with Eq. 25, in long double.
      const long double r = std::cbrt(3.0L * ((long double)v_ini + v_dry) / (4.0L * std::numbers::pi_v<long double>));
      // The double path rounds its cube-root argument (a few ulps, a third of
      // which reaches the root) and cbrt itself (1 ulp): 4 machine epsilons.
      // 2e-16 was below one ulp at this radius and failed at -O1 (the
      // sanitizer build), where the result came out one ulp lower.
      EXPECT_NEAR(b.radius, (double)r, 4.0 * kEps * (double)r);
      // Eq. 19: core, coating and free liquid each with their density.
      const long double m = (long double)kRhoP * v_ini + (long double)rho_coat * v_dry + (long double)kRhoL * v_liq;
      EXPECT_NEAR(b.mass, (double)m, 4e-16 * (double)m);
      EXPECT_NEAR(b.inertia, (double)(0.4L * m * r * r), 1e-15 * (double)(0.4L * m * r * r));
    }
  }
  // No coating and no liquid: the pellet of Table 3 (113.35 mg).
  const gc::CoatedBody dry = gc::coated_body(v_ini, 0.0, 0.0, kRhoP, rho_coat, kRhoL);
  EXPECT_NEAR(dry.mass, 113.35e-6, 0.01e-6);
  EXPECT_NEAR(dry.radius, kRadius, 2e-16 * kRadius);
  // The layer thickness r - r_ini, without cancellation: against long double.
  for (double v_dry : {1e-16, 1e-12, 3.3e-10}) {
    const long double r_ini = std::cbrt(3.0L * v_ini / (4.0L * std::numbers::pi_v<long double>));
    const long double r = std::cbrt(3.0L * ((long double)v_ini + v_dry) / (4.0L * std::numbers::pi_v<long double>));
    // r - r_ini in long double keeps 64 - log2(r/h) bits: >= 40 here.
    EXPECT_NEAR(gc::dry_layer_thickness(v_ini, v_dry), (double)(r - r_ini), 1e-10 * (double)(r - r_ini)) << v_dry;
  }
}

TEST(CoatingPhysics, EachStepMovesTheSameVolumeOffTheFilmAndOntoTheDriedTotal) {
  // dried_this_step's contract on random states over 30 decades: r never
  // exceeds the request or the film, liquid - r is always exact, and the dried
  // total takes r exactly except when it enters a higher binade, at the clip,
  // or for a request below the grid.
  std::mt19937_64 rng(20240511);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-100, -1);
  int as_requested = 0, on_grid = 0, clipped = 0, below_grid = 0;  // which branch each case took
  for (int k = 0; k < 200000; ++k) {
    const double l = std::ldexp(mantissa(rng), exponent(rng));
    const double d = k % 7 == 0 ? 0.0 : std::ldexp(mantissa(rng), exponent(rng));
    const double req = std::ldexp(mantissa(rng), exponent(rng));
    const double r = gc::dried_this_step(l, d, req);
    ASSERT_GE(r, 0.0);
    ASSERT_LE(r, std::min(l, req));
    const double l_new = l - r;
    ASSERT_EQ(granula::liquid::two_sum_error(l_new, r), 0.0);  // l_new + r == l exactly
    ASSERT_EQ(l_new + r, l);
    const bool clip = req >= l;
    const double q = std::max(granula::liquid::ulp_of(l), granula::liquid::ulp_of(d));
    if (clip) {
      ASSERT_EQ(r, l);
    } else if (req >= q) {
      ASSERT_LT(req - r, q) << "the rate loses less than one grid step";
      const double d_new = d + r;
      const bool enters_binade = d > 0.0 && std::ilogb(d_new) > std::ilogb(d);
      if (!enters_binade) {
        ASSERT_EQ(granula::liquid::two_sum_error(d, r), 0.0) << l << " " << d << " " << req;
      }
    }
    if (clip) ++clipped;
    else if (r == req) ++as_requested;
    else if (req >= q) ++on_grid;
    else ++below_grid;
  }
  // Every branch was exercised many times.
  for (int n : {as_requested, on_grid, clipped, below_grid}) EXPECT_GT(n, 1000);
}

TEST(CoatingPhysics, DryingOutConservesLiquidPlusDriedToTheBinadeBound) {
  // A film drying from V0 to zero: liquid + dried stays within
  // 1.5 * 2^-52 * V0 of V0 (one half-ulp rounding per binade the dried total
  // enters, a geometric series, plus the clip), whatever the number of steps.
  // The naive pair "L -= dv; D += dv" rounds on both sides every step and
  // drifts with the number of steps; it is run beside as a check that the
  // bound is not trivially met.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(1.0, 2.0);
  double naive_worst = 0.0;
  for (int c = 0; c < 200; ++c) {
    const double v0 = std::ldexp(unit(rng), -30 - c % 10);
    const double dv = v0 / (50.0 + 4000.0 * (unit(rng) - 1.0));
    gc::FilmState s{v0, 0.0, 0.0};
    double naive_l = v0, naive_d = 0.0;
    while (s.liquid > 0.0) {
      gc::dry_film(s, dv, 0.4);
      ASSERT_LE(std::fabs(conservation_error(s.liquid, s.liquid_dried, v0)), 1.5 * kEps * v0) << c;
      const double t = std::min(dv, naive_l);
      naive_l -= t;
      naive_d += t;
      naive_worst = std::max(naive_worst, std::fabs(conservation_error(naive_l, naive_d, v0)) / v0);
    }
  }
  EXPECT_GT(naive_worst, 1.5 * kEps) << "the naive update should drift past the bound somewhere";
}
