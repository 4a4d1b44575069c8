// SPDX-License-Identifier: MIT
// Capillary laws against their published formulas, written out here
// literally (in long double, as printed) rather than in the header's
// rearranged form: Eqs. 10 and 11 (paper), the sphere-plate form, Willett
// et al. (2000) and Rabinovich et al. (2005); their contact limits; the
// decay with the gap.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "liquid_common/capillary.hpp"
#include "liquid_common/film.hpp"

namespace gl = granula::liquid;
using ld = long double;

constexpr ld kPiL = 3.141592653589793238462643383279502884L;
constexpr double kPi = std::numbers::pi;

// The header's closed forms and these literal ones differ only by round-off:
// a dozen double operations without cancellation in the header, and the
// literal sqrt(1 + q) - 1 in long double (cancels by ~1/q, q >= 0.05 here, so
// its error stays below 1e-17). 1e-12 relative is the brief's bound; the
// observed differences are about 1e-15.
constexpr double kRel = 1e-12;

struct Case {
  const char* name;
  double r_i, r_j;   // particle radii (m)
  double volume;     // bridge volume (m^3)
  double gamma;      // N/m
  double theta;      // rad
};

// Paper, Tables 3 and 4: 4.2 mm particles; water (case II) and binder (case
// IV) with a bridge of two 0.2 mm drops; one unequal pair and a bigger bridge.
static std::vector<Case> cases() {
  const double drop = gl::sphere_volume(1e-4);
  return {
      {"water", 2.1e-3, 2.1e-3, 2.0 * drop, 75.75e-3, 28.65 * kPi / 180.0},
      {"binder", 2.1e-3, 2.1e-3, 2.0 * drop, 42.91e-3, 29.12 * kPi / 180.0},
      {"unequal", 2.1e-3, 3.5e-3, 5.0 * drop, 75.75e-3, 0.3},
      {"large_bridge", 1e-3, 1e-3, 5e-11, 20.6e-3, 0.0},
  };
}

// Eq. 12.
static double effective_radius(const Case& c) { return c.r_i * c.r_j / (c.r_i + c.r_j); }

// Eqs. 10 and 11 as printed, with h the surface gap (PHYSICS.md). At h = 0
// the IEEE arithmetic gives sqrt(inf) = inf and 1/inf = 0: the contact value.
static ld eq10_11(ld prefactor, ld R, ld h, ld V, ld gamma, ld theta) {
  return prefactor * kPiL * R * gamma * cosl(theta) /
         (1.0L + 1.0L / (sqrtl(1.0L + 2.0L * V / (kPiL * R * h * h)) - 1.0L));
}

// Israelachvili / Rabinovich sphere-plate: 4 pi r gamma cos / (1 + h/d),
// d = h (-1 + sqrt(1 + V / (pi r h^2))).
static ld sphere_plate(ld r, ld h, ld V, ld gamma, ld theta) {
  const ld d = h * (-1.0L + sqrtl(1.0L + V / (kPiL * r * h * h)));
  return 4.0L * kPiL * r * gamma * cosl(theta) / (1.0L + h / d);
}

// Willett et al. (2000), Eqs. 12-13: F = 2 pi R gamma F*, F* = cos / (1 + 2.1 S+ + 10 S+^2),
// S+ = S sqrt(R/V), S the half-separation, R = 2 r_i r_j / (r_i + r_j).
static ld willett(ld r_i, ld r_j, ld gap, ld V, ld gamma, ld theta) {
  const ld R = 2.0L * r_i * r_j / (r_i + r_j);
  const ld s_plus = (gap / 2.0L) * sqrtl(R / V);
  return 2.0L * kPiL * R * gamma * cosl(theta) / (1.0L + 2.1L * s_plus + 10.0L * s_plus * s_plus);
}

// Rabinovich et al. (2005), Eqs. 19, 20, A3, with the Derjaguin radius.
static ld rabinovich(ld r_i, ld r_j, ld H, ld V, ld gamma, ld theta) {
  const ld R = 2.0L * r_i * r_j / (r_i + r_j);
  const ld root = -1.0L + sqrtl(1.0L + 2.0L * V / (kPiL * R * H * H));
  const ld d = H / 2.0L * root;
  const ld alpha = sqrtl(H / R * root);
  return 2.0L * kPiL * R * gamma * cosl(theta) / (1.0L + H / (2.0L * d)) +
         2.0L * kPiL * R * gamma * sinl(alpha) * sinl(theta + alpha);
}

// Gaps 0 .. h_rup in 40 steps; `from_zero` false starts at h_rup / 40
// (the literal Rabinovich and sphere-plate forms are 0/0 at H = 0).
static std::vector<double> gap_sweep(const Case& c, bool from_zero) {
  const double h_rup = gl::rupture_distance(c.volume, c.theta);
  std::vector<double> gaps;
  for (int k = from_zero ? 0 : 1; k <= 40; ++k) gaps.push_back(h_rup * k / 40.0);
  return gaps;
}

TEST(Capillary, PairForceIsEq10OverTheGapSweep) {
  for (const auto& c : cases()) {
    const double R = effective_radius(c);
    for (const double h : gap_sweep(c, true)) {
      const double ref = static_cast<double>(eq10_11(4.0L, R, h, c.volume, c.gamma, c.theta));
      EXPECT_NEAR(gl::israelachvili_pair_force(h, R, c.volume, c.gamma, c.theta) / ref, 1.0, kRel)
          << c.name << " h=" << h;
      EXPECT_EQ(gl::IsraelachviliPair::force(h, R, c.volume, c.gamma, c.theta),
                gl::israelachvili_pair_force(h, R, c.volume, c.gamma, c.theta));
    }
  }
}

TEST(Capillary, WallForceIsEq11OverTheGapSweep) {
  // Wall: R is the particle radius (PHYSICS.md), the paper form is the default.
  for (const auto& c : cases()) {
    const double r = c.r_i;
    for (const double h : gap_sweep(c, true)) {
      const double ref = static_cast<double>(eq10_11(8.0L, r, h, c.volume, c.gamma, c.theta));
      EXPECT_NEAR(gl::israelachvili_wall_force(h, r, c.volume, c.gamma, c.theta) / ref, 1.0, kRel)
          << c.name << " h=" << h;
      EXPECT_EQ(gl::IsraelachviliWallPaper::force(h, r, c.volume, c.gamma, c.theta),
                gl::israelachvili_wall_force(h, r, c.volume, c.gamma, c.theta));
    }
  }
}

TEST(Capillary, SpherePlateOptionIsTheIsraelachviliSpherePlateForm) {
  for (const auto& c : cases()) {
    const double r = c.r_i;
    for (const double h : gap_sweep(c, false)) {
      const double ref = static_cast<double>(sphere_plate(r, h, c.volume, c.gamma, c.theta));
      const double f = gl::israelachvili_wall_force(h, r, c.volume, c.gamma, c.theta,
                                                    gl::WallForm::kSpherePlate);
      EXPECT_NEAR(f / ref, 1.0, kRel) << c.name << " h=" << h;
      EXPECT_EQ(gl::SpherePlateWall::force(h, r, c.volume, c.gamma, c.theta), f);
    }
  }
}

// The batch loops evaluate Law::prepare(gamma, theta)(h, R, V), the law with
// its constants folded in: the same values up to the rounding of a few
// operations, contact and overlap included.
template <class Law>
static void expect_prepared_matches(const char* name) {
  for (const auto& c : cases()) {
    const double R = effective_radius(c);
    const auto law = Law::prepare(c.gamma, c.theta);
    std::vector<double> gaps = gap_sweep(c, true);
    gaps.push_back(-1e-6);
    for (const double h : gaps)
      EXPECT_NEAR(law(h, R, c.volume) / Law::force(h, R, c.volume, c.gamma, c.theta), 1.0, 1e-14)
          << name << " " << c.name << " h=" << h;
    EXPECT_EQ(law(1e-6, R, 0.0), 0.0);
    EXPECT_EQ(law(1e-6, 0.0, c.volume), 0.0);
  }
}

TEST(Capillary, PreparedLawsAreTheLaws) {
  expect_prepared_matches<gl::IsraelachviliPair>("pair");
  expect_prepared_matches<gl::IsraelachviliWallPaper>("paper wall");
  expect_prepared_matches<gl::SpherePlateWall>("sphere-plate");
  expect_prepared_matches<gl::Willett2000>("Willett");
  expect_prepared_matches<gl::Rabinovich2005>("Rabinovich");
}

TEST(Capillary, ContactLimits) {
  // h = 0 and any overlap (gap < 0, clamped to 0) give the contact values:
  // pair 4 pi R gamma cos, paper wall 8 pi r gamma cos, sphere-plate
  // 4 pi r gamma cos, Willett 2 pi R_W gamma cos = 4 pi R gamma cos.
  // Each is a product of five factors and one division by 1: 1e-15.
  for (const auto& c : cases()) {
    const double R = effective_radius(c), r = c.r_i;
    const double cos_t = std::cos(c.theta);
    for (const double gap : {0.0, -1e-6, -1e-3}) {
      EXPECT_NEAR(gl::israelachvili_pair_force(gap, R, c.volume, c.gamma, c.theta) /
                      (4.0 * kPi * R * c.gamma * cos_t), 1.0, 1e-15) << c.name;
      EXPECT_NEAR(gl::israelachvili_wall_force(gap, r, c.volume, c.gamma, c.theta) /
                      (8.0 * kPi * r * c.gamma * cos_t), 1.0, 1e-15) << c.name;
      EXPECT_NEAR(gl::israelachvili_wall_force(gap, r, c.volume, c.gamma, c.theta,
                                               gl::WallForm::kSpherePlate) /
                      (4.0 * kPi * r * c.gamma * cos_t), 1.0, 1e-15) << c.name;
      const double r_w = 2.0 * c.r_i * c.r_j / (c.r_i + c.r_j);
      EXPECT_NEAR(gl::willett_force(gap, R, c.volume, c.gamma, c.theta) /
                      (2.0 * kPi * r_w * c.gamma * cos_t), 1.0, 1e-15) << c.name;
      // Rabinovich: plus the contact-line term with alpha0 = (2 V / (pi R_D^3))^(1/4).
      const double alpha0 = std::pow(2.0 * c.volume / (kPi * r_w * r_w * r_w), 0.25);
      EXPECT_NEAR(gl::rabinovich_force(gap, R, c.volume, c.gamma, c.theta) /
                      (2.0 * kPi * r_w * c.gamma * (cos_t + std::sin(alpha0) * std::sin(c.theta + alpha0))),
                  1.0, 1e-14) << c.name;
    }
  }
}

TEST(Capillary, WillettClosedFormOverTheGapSweep) {
  // Half-separation form (2.1, 10.0) in the reference; the same in full-gap
  // variables is 1 + 1.05 s + 2.5 s^2, s = h sqrt(R/V) (checked as well).
  for (const auto& c : cases()) {
    const double R = effective_radius(c);
    const ld r_w = 2.0L * c.r_i * c.r_j / (c.r_i + c.r_j);
    for (const double h : gap_sweep(c, true)) {
      const double ref = static_cast<double>(willett(c.r_i, c.r_j, h, c.volume, c.gamma, c.theta));
      const double f = gl::willett_force(h, R, c.volume, c.gamma, c.theta);
      EXPECT_NEAR(f / ref, 1.0, kRel) << c.name << " h=" << h;
      const ld s = h * sqrtl(r_w / c.volume);
      const ld full_gap = 2.0L * kPiL * r_w * c.gamma * cosl(c.theta) / (1.0L + 1.05L * s + 2.5L * s * s);
      EXPECT_NEAR(f / static_cast<double>(full_gap), 1.0, kRel) << c.name;
      EXPECT_EQ(gl::Willett2000::force(h, R, c.volume, c.gamma, c.theta), f);
    }
  }
  // By hand: S+ = 0.1 gives F* = cos(theta) / (1 + 0.21 + 0.1) = cos(theta) / 1.31.
  const double r = 2.0e-3, v = 1e-10;  // equal spheres: R_W = r, R = r/2
  const double gap = 2.0 * 0.1 * std::sqrt(v / r);
  EXPECT_NEAR(gl::willett_force(gap, r / 2.0, v, 0.07, 0.0) / (2.0 * kPi * r * 0.07), 1.0 / 1.31, 1e-14);
}

TEST(Capillary, RabinovichOverTheGapSweep) {
  for (const auto& c : cases()) {
    const double R = effective_radius(c);
    for (const double h : gap_sweep(c, false)) {
      const double ref = static_cast<double>(rabinovich(c.r_i, c.r_j, h, c.volume, c.gamma, c.theta));
      const double f = gl::rabinovich_force(h, R, c.volume, c.gamma, c.theta);
      EXPECT_NEAR(f / ref, 1.0, kRel) << c.name << " h=" << h;
      EXPECT_EQ(gl::Rabinovich2005::force(h, R, c.volume, c.gamma, c.theta), f);
    }
  }
}

template <class Law>
static void expect_decays_with_gap(const Case& c, double R) {
  double previous = Law::force(0.0, R, c.volume, c.gamma, c.theta);
  EXPECT_GT(previous, 0.0);
  for (const double h : gap_sweep(c, false)) {
    const double f = Law::force(h, R, c.volume, c.gamma, c.theta);
    EXPECT_LT(f, previous) << c.name << " h=" << h;
    EXPECT_GT(f, 0.0);
    previous = f;
  }
}

TEST(Capillary, EveryLawDecaysMonotonicallyWithTheGap) {
  for (const auto& c : cases()) {
    const double R = effective_radius(c);
    expect_decays_with_gap<gl::IsraelachviliPair>(c, R);
    expect_decays_with_gap<gl::IsraelachviliWallPaper>(c, c.r_i);
    expect_decays_with_gap<gl::SpherePlateWall>(c, c.r_i);
    expect_decays_with_gap<gl::Willett2000>(c, R);
    expect_decays_with_gap<gl::Rabinovich2005>(c, R);
  }
}

TEST(Capillary, PaperWallIsTwiceThePairFormAtTheSameRadius) {
  // Eq. 11 is Eq. 10 with 8 pi instead of 4 pi; the sphere-plate option is
  // half the paper's wall force at contact and differs at finite gaps.
  const Case c = cases()[0];
  for (const double h : gap_sweep(c, true)) {
    EXPECT_NEAR(gl::israelachvili_wall_force(h, c.r_i, c.volume, c.gamma, c.theta) /
                    gl::israelachvili_pair_force(h, c.r_i, c.volume, c.gamma, c.theta),
                2.0, 1e-14);
  }
}

TEST(Capillary, SignFollowsCosThetaAndNoLiquidGivesNoForce) {
  // Positive magnitude = attraction for theta < pi/2; repulsion (negative)
  // for a non-wetting liquid; zero at pi/2 and without liquid.
  const double R = 1.05e-3, v = 8e-12, g = 0.07;
  EXPECT_GT(gl::israelachvili_pair_force(1e-5, R, v, g, 0.5), 0.0);
  EXPECT_LT(gl::israelachvili_pair_force(1e-5, R, v, g, 2.0), 0.0);
  // cos(pi/2) is 6e-17 in doubles: zero to round-off of the contact scale.
  EXPECT_NEAR(gl::israelachvili_pair_force(1e-5, R, v, g, kPi / 2.0), 0.0, 1e-15 * 4.0 * kPi * R * g);
  for (const double gap : {-1e-6, 0.0, 1e-5}) {
    EXPECT_EQ(gl::israelachvili_pair_force(gap, R, 0.0, g, 0.5), 0.0);
    EXPECT_EQ(gl::israelachvili_wall_force(gap, R, 0.0, g, 0.5), 0.0);
    EXPECT_EQ(gl::sphere_plate_wall_force(gap, R, 0.0, g, 0.5), 0.0);
    EXPECT_EQ(gl::willett_force(gap, R, 0.0, g, 0.5), 0.0);
    EXPECT_EQ(gl::rabinovich_force(gap, R, 0.0, g, 0.5), 0.0);
  }
}
