// SPDX-License-Identifier: MIT
// liquid.viscous_lubrication through the real loop, with liquid.bridges forming
// the bridge: a sphere approaching a plane through a viscous film (no gravity),
// against the analytic lubrication solution; and wet impacts with Hertz contact
// (e = 0.9), whose rebound follows this model's closed form over the Stokes
// number and sticks below its critical value.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 2.1e-3, kDensity = 2922.0;  // pellet_scene's species
const double kMass = kDensity * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
constexpr double kMinGap = 0.01 * kRadius;  // the default h_min = 1 % of R, R = r at a wall

// Liquid whose film (Eq. 13) is `film` thick on a pellet: the bridge to the
// dry floor forms while the gap is below it.
double liquid_for_film(double film) {
  const double a = kRadius + film;
  return 4.0 / 3.0 * kPi * (a * a * a - kRadius * kRadius * kRadius);
}

struct Sample {
  double gap, v;  // gap to the floor, and velocity towards it (> 0 approaching)
};

// One wet pellet starting at gap h0 above the plane z = 0, moving down at v0.
// Returns the run's samples, one per step, until `stop` says so.
template <class Stop>
std::vector<Sample> wet_fall(double eta, double h0, double v0, double dt, std::uint64_t max_steps, bool contact,
                             Stop stop, const std::string& scheme = "exponential") {
  const auto dir = granula::test::scratch_dir("fall");
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, kRadius + h0}, {0, 0, -v0}, {}, kRadius}});
  json doc = granula::test::pellet_scene(dt, max_steps);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "pellet"}}});
  // The film reaches 10 % beyond h0, so the bridge forms at the start (it is
  // seen by the force from the first step on: the one-step lag of the contract).
  json pipeline = json::array(
      {{{"plugin", "liquid.bridges"},
        {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", liquid_for_film(1.1 * h0)}}}},
       {{"plugin", "liquid.viscous_lubrication"}, {"params", {{"viscosity", eta}, {"scheme", scheme}}}}});
  if (contact) {
    pipeline.push_back({{"plugin", "contact.hertz_mindlin"},
                        {"params", {{"restitution", 0.9}, {"friction", 0.5}, {"rolling_model", "none"}}}});
  }
  doc["pipeline"] = pipeline;
  auto sim = granula::test::build(doc, dir);
  std::vector<Sample> out;
  const auto& s = sim->store();
  out.push_back({s.position[0].z - kRadius, -s.velocity[0].z});
  while (sim->step_index() < max_steps) {
    sim->step();
    out.push_back({s.position[0].z - kRadius, -s.velocity[0].z});
    if (stop(out)) break;
  }
  return out;
}

// The lubrication invariant at a wall (Eq. 17 with R = r): m dv/dt = -k v/h,
// k = 6 pi eta r^2, and dh/dt = -v give m dv = k dh/h, so
//   v(h) = v0 - (k/m) ln(h0/h)                       for h >= h_min,
//   v(h) = v(h_min) - (k/m) (h_min - h)/h_min         below (constant c = k/h_min).
double lubrication_speed(double eta, double h0, double v0, double h) {
  const double k_over_m = 6.0 * kPi * eta * kRadius * kRadius / kMass;
  if (h >= kMinGap) return v0 - k_over_m * std::log(h0 / h);
  return v0 - k_over_m * (std::log(h0 / kMinGap) + (kMinGap - h) / kMinGap);
}

}  // namespace

TEST(LubricationApproach, VelocityFollowsTheAnalyticSolutionAgainstTheGap) {
  // The paper's binder, a 100 um film, Stokes number St = m v0/(6 pi eta r^2)
  // = 1.2, below ln(h0/h_min) = 1.56: the sphere stops before h_min, at
  // h0 exp(-St) = 30 um. dt = 1e-7 s keeps c dt/m below 2e-3 (the splitting
  // error of the step is of that order relative to the velocity change).
  for (const std::string scheme : {"exponential", "implicit"}) {
    const double eta = 0.62043, h0 = 1e-4, k = 6.0 * kPi * eta * kRadius * kRadius;
    const double st = 1.2, v0 = st * k / kMass;
    const auto run = wet_fall(eta, h0, v0, 1e-7, 40000, false,
                              [&](const std::vector<Sample>& s) { return s.back().v < 0.05 * v0; }, scheme);
    ASSERT_LT(run.back().v, 0.05 * v0) << "the sphere should have slowed to 5 % of v0";
    std::size_t checked = 0;
    for (const Sample& p : run) {
      const double exact = lubrication_speed(eta, h0, v0, p.gap);
      // 1 % of the speed itself while it is above 0.2 v0, 1 % of v0 below.
      EXPECT_NEAR(p.v, exact, 0.01 * std::max(exact, 0.2 * v0)) << scheme << ", gap " << p.gap;
      ++checked;
    }
    EXPECT_GT(checked, 100u);
    // It stops where the invariant says: v = 0 at h0 exp(-St) (within 1 %).
    EXPECT_NEAR(run.back().gap, h0 * std::exp(-st * (1.0 - run.back().v / v0)), 0.01 * h0 * std::exp(-st));
  }
}

TEST(LubricationApproach, WetRestitutionFallsWithTheStokesNumberAndSticksBelowTheCriticalOne) {
  // A liquid twice as viscous as water (so the slow runs stay short), Hertz
  // contact with e = 0.9, start and measurement at h0 = 100 um.
  // In this model the lubrication force takes (k/m) L from the speed on the way
  // in (L = ln(h0/h_min) + 1, from h0 to h_min and from h_min to contact: see
  // lubrication_speed) and again on the way out, and the net impulse of the
  // constant damper during the overlap is zero (c_max times a net displacement
  // of zero). So
  //   e_wet = v_out(h0)/v0 = e (1 - L/St) - L/St,  sticking for St < St_c = (1 + e) L / e.
  // Literature (qualitative bound, not this model's numbers): Gondret, Lance &
  // Petit (2002), Phys. Fluids 14, 643, and Legendre et al. (2006), Chem. Eng.
  // Sci. 61, 3543, measure e_wet/e_dry rising with St roughly as exp(-35/St) and
  // no rebound below St_c ~ 10; Davis, Serayssol & Hinch (1986), J. Fluid Mech.
  // 163, 479, predict St_c of order 1-10 depending on elasticity and the
  // roughness cut-off. The model must show the same shape: e_wet < e, rising
  // monotonically with St towards e, zero below an St_c of order 1-10.
  const double eta = 2e-3, h0 = 1e-4, e = 0.9, k = 6.0 * kPi * eta * kRadius * kRadius;
  const double L = std::log(h0 / kMinGap) + 1.0, st_c = (1.0 + e) * L / e;
  ASSERT_GT(st_c, 1.0);
  ASSERT_LT(st_c, 10.0);
  double previous = 0.0;
  for (const double st : {0.7 * st_c, 1.5 * st_c, 3.0 * st_c, 10.0 * st_c, 30.0 * st_c}) {
    const double v0 = st * k / kMass;
    // Resolve the slowest contact (impact speed v0 (1 - L/St)) with > 300 steps
    // at the fastest: dt = 1e-6 s against a Hertz duration of 1e-4 s and more.
    const double dt = 1e-6;
    const auto max_steps = static_cast<std::uint64_t>(30.0 * h0 / v0 / dt);
    bool touched = false;
    const auto run = wet_fall(eta, h0, v0, dt, max_steps, true, [&](const std::vector<Sample>& s) {
      touched = touched || s.back().gap < 0.0;
      // Back at the start height, or come to rest after leaving contact.
      return touched && s.back().gap > 0.0 && (s.back().gap >= h0 || std::fabs(s.back().v) < 0.05 * v0);
    });
    ASSERT_TRUE(touched) << "St " << st;
    const double e_model = e * (1.0 - L / st) - L / st;
    if (st < st_c) {
      // Sticks: the rebound e v_c (v_c = v0 (1 - L/St)) is used up before h0.
      // On the way out the invariant is v(h) = e v_c - (k/m) G(h), with
      // G = h/h_min below h_min and 1 + ln(h/h_min) above, so at speed |v|
      // the sphere is where G(h) = e (St - L) - St |v|/v0, creeping to rest.
      // Checked when the speed has fallen to 5 % of v0, to 2 % of h_min (the
      // errors of the rebound itself are below 1 %, as above).
      ASSERT_LT(std::fabs(run.back().v), 0.05 * v0) << "St " << st;
      ASSERT_LT(run.back().gap, h0) << "St " << st;
      const double g = e * (st - L) - st * std::fabs(run.back().v) / v0;
      const double h_expected = g < 1.0 ? kMinGap * g : kMinGap * std::exp(g - 1.0);
      EXPECT_NEAR(run.back().gap, h_expected, 0.02 * kMinGap) << "St " << st;
      continue;
    }
    ASSERT_GE(run.back().gap, h0) << "St " << st << ": no rebound to h0";
    const double e_wet = -run.back().v / v0;
    // 0.01: the lubrication damper also acts during the 1e-4 s contact and
    // shifts the Hertz rebound by about c_max t_c/m ~ (overlap)/(St h_min),
    // below 0.5 % (observed: 0.004 below the model at every St), plus the
    // splitting error of the step, below 0.1 %.
    EXPECT_NEAR(e_wet, e_model, 0.01) << "St " << st;
    EXPECT_LT(e_wet, e) << "St " << st;
    EXPECT_GT(e_wet, previous) << "St " << st << ": must rise with St";
    previous = e_wet;
  }
  EXPECT_GT(previous, 0.8);  // at 30 St_c: close to the dry e = 0.9
}

TEST(LubricationApproach, WithoutLiquidBridgesTheSceneIsRefused) {
  const auto dir = granula::test::scratch_dir("refused");
  json doc = granula::test::pellet_scene(1e-6, 10);
  doc["pipeline"] = json::array({{{"plugin", "liquid.viscous_lubrication"}, {"params", {{"viscosity", 1e-3}}}}});
  try {
    granula::test::build(doc, dir);
    ADD_FAILURE() << "a scene without liquid.bridges must be refused";
  } catch (const std::exception& ex) {
    EXPECT_NE(std::string(ex.what()).find("liquid_volume"), std::string::npos) << ex.what();
  }
}

TEST(LubricationApproach, DryScenesFeelNothing) {
  // A dry pellet moving into the floor (no contact law): the wall contact is
  // in the batch once it overlaps, but liquid.bridges forms no bridge, so the
  // sphere keeps its speed exactly.
  const auto dir = granula::test::scratch_dir("dry");
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, kRadius + 5e-6}, {0, 0, -0.01}, {}, kRadius}});
  json doc = granula::test::pellet_scene(1e-6, 2000);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "pellet"}}});
  doc["pipeline"] = json::array({{{"plugin", "liquid.bridges"}, {"params", {{"contact_angle", 28.65}}}},
                                 {{"plugin", "liquid.viscous_lubrication"}, {"params", {{"viscosity", 1.0}}}}});
  auto sim = granula::test::build(doc, dir);
  for (int s = 0; s < 2000; ++s) sim->step();
  EXPECT_LT(sim->store().position[0].z - kRadius, -1e-5);  // deep in overlap by now
  EXPECT_EQ(sim->store().velocity[0].z, -0.01);
}
