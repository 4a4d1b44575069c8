// SPDX-License-Identifier: MIT
// body.drag through the real kernel loop: terminal settling velocity in each
// row of Table 1, a particle carried off by a uniform stream against an RK4
// solution and Stokes' closed form, the pressure-gradient force, the species
// filter, and bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "contact_common/testing/descriptor_checks.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

// The paper's air at 26 C.
constexpr double kAirDensity = 1.18, kAirViscosity = 1.7894e-5;

// A number for RecordProperty (the measured figures land in --gtest_output=xml).
std::string sci(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// Table 1 as printed, independent of gas_common/drag.hpp.
double table1(double re) {
  if (re <= 0.25) return 24.0 / re;
  if (re <= 1000.0) return 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) / re;
  return 0.44;
}

// Eq. 3 as corrected (PHYSICS.md), the acceleration of a sphere of radius r and
// density rho_p by a gas moving at w relative to it (one dimension, w >= 0).
double drag_acceleration(double w, double r, double rho_p, double rho_g, double eta) {
  if (w == 0.0) return 0.0;
  const double re = w * rho_g * 2.0 * r / eta;
  const double m = rho_p * 4.0 / 3.0 * kPi * r * r * r;
  return 0.5 * table1(re) * rho_g * kPi * r * r * w * w / m;
}

json gas_uniform(const Vec3& u, const Vec3& grad_p, double rho_g, double eta) {
  return {{"plugin", "gas.uniform"},
          {"params",
           {{"velocity", {u.x, u.y, u.z}},
            {"pressure_gradient", {grad_p.x, grad_p.y, grad_p.z}},
            {"density", rho_g},
            {"viscosity", eta}}}};
}

json drag(bool pressure_gradient = true) {
  return {{"plugin", "body.drag"}, {"params", {{"gas", "gas.uniform"}, {"pressure_gradient", pressure_gradient}}}};
}

json gravity() { return {{"plugin", "body.gravity"}, {"params", {{"g", {0.0, 0.0, -kG}}}}}; }

// One sphere of radius r and density rho_p at the origin, at rest, in a
// domain of +-half metres, with `pipeline`.
json one_sphere(const std::filesystem::path& dir, double r, double rho_p, double dt, std::uint64_t steps, double half,
                const json& pipeline) {
  granula::test::write_particles_csv(dir / "p.csv", {{{}, {}, {}, r}});
  json doc = granula::test::pellet_scene(dt, steps);
  doc["domain"] = {{"min", {-half, -half, -half}}, {"max", {half, half, half}}};
  doc["materials"] = json::array({{{"name", "sphere"}, {"density", rho_p}}});
  doc["species"] = json::array({{{"name", "s"}, {"material", "sphere"}, {"radius", r}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "s"}}});
  doc["pipeline"] = pipeline;
  return doc;
}

struct Settling {
  double v;   // final velocity along -z (> 0 when falling)
  double re;  // its Reynolds number
};

// Runs a sphere falling from rest in still gas for `relaxations` drag
// relaxation times m/k at the expected terminal velocity, with dt = 1/20 of it.
Settling settle(const std::string& name, double r, double rho_p, double rho_g, double eta, double v_expected,
                const Vec3& grad_p = {}, bool pressure_gradient = true) {
  const double tau = v_expected / kG;  // m/k at terminal velocity: m g = k v_t
  const double dt = tau / 20.0;
  const std::uint64_t steps = 25 * 20;
  const double half = 2.0 * v_expected * steps * dt + 1.0;
  const auto dir = granula::test::scratch_dir(name);
  auto sim = granula::test::build(
      one_sphere(dir, r, rho_p, dt, steps, half,
                 json::array({gas_uniform({}, grad_p, rho_g, eta), drag(pressure_gradient), gravity()})),
      dir);
  while (sim->step_index() < steps) sim->step();
  EXPECT_EQ(sim->store().size(), 1u) << "the sphere left the domain";
  const double v = -sim->store().velocity[0].z;
  return {v, v * rho_g * 2.0 * r / eta};
}

// Why the terminal velocities agree far better than the required 0.5 %:
// velocity Verlet with half-step velocities applies the drag like explicit
// Euler, whose fixed point is the force balance m g = F_D(v) itself, for any
// stable dt. What separates the run from the analytic value is the transient
// left after 25 relaxation times (below exp(-25) = 1e-11, the linearized rate
// being 1 to 2 times k/m) and round-off. 1e-6 relative is asserted: it is
// 5000 times inside the 0.5 % the validation asks for.
constexpr double kTerminalTolerance = 1e-6;

}  // namespace

TEST(BodyDrag, StokesTerminalVelocityWithAndWithoutBuoyancy) {
  // A 20 um sphere of 1000 kg/m^3 in air: v_t = 2 r^2 rho_p g / (9 eta) =
  // 12.2 mm/s, Re_t = 0.016 (laminar row, Re <= 0.25). The gas is hydrostatic,
  // grad p = rho_g g: with the pressure-gradient force off there is no buoyancy;
  // with it on, rho_p becomes rho_p - rho_g (0.118 %, 1000 times the tolerance).
  const double r = 10e-6, rho_p = 1000.0;
  const Vec3 hydrostatic{0.0, 0.0, -kAirDensity * kG};
  const double v_plain = 2.0 * r * r * rho_p * kG / (9.0 * kAirViscosity);
  const Settling a = settle("plain", r, rho_p, kAirDensity, kAirViscosity, v_plain, hydrostatic, false);
  EXPECT_NEAR(a.v, v_plain, kTerminalTolerance * v_plain);
  RecordProperty("relative_error_plain", sci(a.v / v_plain - 1.0));
  EXPECT_LT(a.re, 0.25 / 10.0);
  const double v_buoyant = 2.0 * r * r * (rho_p - kAirDensity) * kG / (9.0 * kAirViscosity);
  const Settling b = settle("buoyant", r, rho_p, kAirDensity, kAirViscosity, v_buoyant, hydrostatic, true);
  EXPECT_NEAR(b.v, v_buoyant, kTerminalTolerance * v_buoyant);
  RecordProperty("relative_error_buoyant", sci(b.v / v_buoyant - 1.0));
}

TEST(BodyDrag, TransitionTerminalVelocityIsTheRootOfTheForceBalance) {
  // A 0.2 mm glass bead (2500 kg/m^3) in air: m g = 0.5 C_D(Re) rho_g pi r^2 v^2
  // with the transition row, solved by bisection to 1e-12 relative:
  // v_t = 1.43 m/s, Re_t = 19 (well inside 0.25 < Re <= 1000).
  const double r = 0.1e-3, rho_p = 2500.0;
  double lo = 0.0, hi = 2.0 * r * r * rho_p * kG / (9.0 * kAirViscosity);  // Stokes: an upper bound
  while (hi - lo > 1e-12 * hi) {
    const double v = 0.5 * (lo + hi);
    const double re = v * kAirDensity * 2.0 * r / kAirViscosity;
    const double cd = 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) / re;
    const double f = 0.5 * cd * kAirDensity * kPi * r * r * v * v;
    (f > rho_p * 4.0 / 3.0 * kPi * r * r * r * kG ? hi : lo) = v;
  }
  const double v_t = 0.5 * (lo + hi);
  const double re_t = v_t * kAirDensity * 2.0 * r / kAirViscosity;
  ASSERT_GT(re_t, 0.25 * 10.0);
  ASSERT_LT(re_t, 1000.0 / 10.0);
  const Settling s = settle("transition", r, rho_p, kAirDensity, kAirViscosity, v_t);
  EXPECT_NEAR(s.v, v_t, kTerminalTolerance * v_t);
  RecordProperty("relative_error", sci(s.v / v_t - 1.0));
}

TEST(BodyDrag, TurbulentTerminalVelocityOfThePaperPellet) {
  // The paper's 4.2 mm pellet (2922 kg/m^3) in its air: C_D = 0.44,
  // v_t = sqrt(8 r rho_p g / (3 * 0.44 rho_g)) = 17.6 m/s, Re_t = 4870 (> 1000).
  const double r = 2.1e-3, rho_p = 2922.0;
  const double v_t = std::sqrt(8.0 * r * rho_p * kG / (3.0 * 0.44 * kAirDensity));
  const Settling s = settle("turbulent", r, rho_p, kAirDensity, kAirViscosity, v_t);
  EXPECT_NEAR(s.v, v_t, kTerminalTolerance * v_t);
  RecordProperty("relative_error", sci(s.v / v_t - 1.0));
  EXPECT_GT(s.re, 1000.0 * 4.0);
}

TEST(BodyDrag, ParticleReleasedInAStreamFollowsTheDragLaw) {
  // No gravity; a 0.2 mm glass bead released at rest in air moving at
  // 5 m/s along (0.6, 0, 0.8): Re falls from 66 through the 0.25 switch as
  // the bead catches up. Reference: dv/dt = a_D(|u - v|) along u, RK4 at
  // dt/20 (its error, ~(dt/20)^4 beta^5, is negligible).
  // Kernel: dt = 1e-4 s, dt * beta_0 = 1.2e-3. Velocity Verlet with half-step
  // velocities is first order for a velocity-dependent force (explicit Euler
  // on the half-step velocities): its error is at most about
  // 0.2 dt lambda |u| with the linearized rate lambda <= 2 beta_0, i.e.
  // 4.7e-4 |u|; 5e-4 |u| is asserted (a model of the scheme gives 2.2e-4).
  const double r = 0.1e-3, rho_p = 2500.0, speed = 5.0, dt = 1e-4;
  const Vec3 dir{0.6, 0.0, 0.8};
  const std::uint64_t steps = 4000;  // 0.4 s, 4.7 relaxation times at Re_0
  const auto scratch = granula::test::scratch_dir("stream");
  auto sim =
      granula::test::build(one_sphere(scratch, r, rho_p, dt, steps, 10.0,
                                      json::array({gas_uniform(speed * dir, {}, kAirDensity, kAirViscosity), drag()})),
                           scratch);
  auto rhs = [&](double v) { return drag_acceleration(speed - v, r, rho_p, kAirDensity, kAirViscosity); };
  double v_ref = 0.0, max_error = 0.0;
  const int sub = 20;
  const double h = dt / sub;
  while (sim->step_index() < steps) {
    sim->step();
    for (int k = 0; k < sub; ++k) {
      const double k1 = rhs(v_ref), k2 = rhs(v_ref + 0.5 * h * k1), k3 = rhs(v_ref + 0.5 * h * k2),
                   k4 = rhs(v_ref + h * k3);
      v_ref += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const Vec3 v = sim->store().velocity[0];
    max_error = std::max(max_error, granula::norm(v - v_ref * dir));
  }
  EXPECT_LT(max_error, 5e-4 * speed);
  EXPECT_GT(v_ref, 0.9 * speed);  // it did catch up
  RecordProperty("max_velocity_error_over_u", sci(max_error / speed));
}

TEST(BodyDrag, StokesRegimeFollowsTheClosedForm) {
  // A 20 um sphere (1000 kg/m^3) at rest in air moving at 0.1 m/s (Re_0 = 0.13,
  // laminar throughout): v(t) = u (1 - exp(-t / tau)), tau = 2 rho_p r^2 / (9 eta)
  // = 1.24 ms. dt = tau / 1000; the first-order error bound 0.2 dt/tau |u| of
  // the test above gives 2e-4 |u|, asserted as 3e-4 |u|.
  const double r = 10e-6, rho_p = 1000.0;
  const double tau = 2.0 * rho_p * r * r / (9.0 * kAirViscosity);
  const double dt = tau / 1000.0;
  const Vec3 u{0.06, -0.08, 0.0};
  const std::uint64_t steps = 5000;
  const auto scratch = granula::test::scratch_dir("stokes_stream");
  auto sim = granula::test::build(one_sphere(scratch, r, rho_p, dt, steps, 1.0,
                                             json::array({gas_uniform(u, {}, kAirDensity, kAirViscosity), drag()})),
                                  scratch);
  double max_error = 0.0;
  while (sim->step_index() < steps) {
    sim->step();
    const Vec3 expected = (1.0 - std::exp(-sim->time() / tau)) * u;
    max_error = std::max(max_error, granula::norm(sim->store().velocity[0] - expected));
  }
  EXPECT_LT(max_error, 3e-4 * granula::norm(u));
  RecordProperty("max_velocity_error_over_u", sci(max_error / granula::norm(u)));
}

TEST(BodyDrag, PressureGradientAcceleratesAtMinusVolumeGradOverMass) {
  // A pellet at rest in still air with a uniform grad p: a = -V grad p / m =
  // -grad p / rho_p. The drag it meets once it moves (beta ~ 7e-3 1/s) changes
  // v after t = 1 ms by a relative beta t / 2 ~ 4e-6: 1e-5 relative is asserted.
  // With the force switched off nothing moves at all.
  const double r = 2.1e-3, rho_p = 2922.0, dt = 1e-5;
  const Vec3 grad_p{300.0, -120.0, 2500.0};
  for (bool on : {true, false}) {
    const auto dir = granula::test::scratch_dir(on ? "on" : "off");
    auto sim =
        granula::test::build(one_sphere(dir, r, rho_p, dt, 100, 1.0,
                                        json::array({gas_uniform({}, grad_p, kAirDensity, kAirViscosity), drag(on)})),
                             dir);
    while (sim->step_index() < 100) sim->step();
    const Vec3 v = sim->store().velocity[0];
    const Vec3 expected = on ? (-sim->time() / rho_p) * grad_p : Vec3{};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c], expected[c], 1e-5 * granula::norm(expected)) << "component " << c;
    if (!on) {
      EXPECT_EQ(granula::norm(v), 0.0);
    }
  }
}

TEST(BodyDrag, ActsOnTheListedSpeciesOnlyAndReportsTheMeanForce) {
  // Two pellets of species a and b in a 1 m/s stream; body.drag lists only a.
  // b stays exactly at rest; mean_drag_force is |F_D| of a (averaged over the
  // particles acted on), 0.5 C_D rho_g pi r^2 |u_rel|^2 of the last force
  // evaluation. That used the half-step velocity, which differs from the
  // stored full-step one by dt/2 a = 2.5e-6 m/s (a = beta |u_rel| = 0.05 m/s^2),
  // changing |F_D| ~ |u_rel|^1.6 by 4e-6 relative: 2e-5 is asserted.
  const auto dir = granula::test::scratch_dir("species");
  const double r = 2.1e-3, dt = 1e-4;
  granula::test::write_particles_csv(dir / "a.csv", {{{0.0, 0.0, 0.0}, {}, {}, r}});
  granula::test::write_particles_csv(dir / "b.csv", {{{0.05, 0.0, 0.0}, {}, {}, r}});
  json doc = granula::test::pellet_scene(dt, 10);
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", 2922.0}}});  // no contact: no elastic data
  doc["species"] = json::array(
      {{{"name", "a"}, {"material", "pellet"}, {"radius", r}}, {{"name", "b"}, {"material", "pellet"}, {"radius", r}}});
  doc["particles"] = json::array(
      {{{"type", "csv"}, {"file", "a.csv"}, {"species", "a"}}, {{"type", "csv"}, {"file", "b.csv"}, {"species", "b"}}});
  json d = drag();
  d["params"]["species"] = {"a"};
  doc["pipeline"] = json::array({gas_uniform({1.0, 0.0, 0.0}, {}, kAirDensity, kAirViscosity), d});
  doc["run"] = {{"require_contact_law", false}};  // 5 cm apart for 10 steps: they never meet
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 10) sim->step();
  const auto& s = sim->store();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.species[i] == 1) {
      EXPECT_EQ(granula::norm(s.velocity[i]), 0.0);
    } else {
      EXPECT_GT(s.velocity[i].x, 0.0);
      const double w = 1.0 - s.velocity[i].x;
      const double re = w * kAirDensity * 2.0 * r / kAirViscosity;
      const double f = 0.5 * table1(re) * kAirDensity * kPi * r * r * w * w;
      EXPECT_NEAR(granula::test::observable(*sim, "mean_drag_force"), f, 2e-5 * f);
    }
  }
}

TEST(BodyDrag, BadInputIsRefused) {
  const auto dir = granula::test::scratch_dir("bad");
  auto config = [&](const json& drag_params) {
    json doc = one_sphere(dir, 2.1e-3, 2922.0, 1e-5, 10, 1.0,
                          json::array({gas_uniform({}, {}, kAirDensity, kAirViscosity),
                                       {{"plugin", "body.drag"}, {"params", drag_params}},
                                       gravity()}));
    return doc;
  };
  auto refused = [&](const json& params, const std::string& pointer) {
    try {
      granula::kernel::load_config_json(config(params), "<test>", dir, {}, granula::test::registry());
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const granula::kernel::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
    }
  };
  refused({{"gass", "gas.uniform"}}, "/pipeline/1/params/gass");  // unknown key (and gas missing)
  refused(json::object(), "/pipeline/1/params");                  // gas is required
  refused({{"gas", ""}}, "/pipeline/1/params/gas");
  refused({{"gas", "gas.uniform"}, {"correlation", "di_felice"}}, "/pipeline/1/params/correlation");
  refused({{"gas", "gas.uniform"}, {"pressure_gradient", 1}}, "/pipeline/1/params/pressure_gradient");
  refused({{"gas", "gas.uniform"}, {"species", json::array()}}, "/pipeline/1/params/species");
  // The schema marks gas x-instance-role gas_field: the loader checks that it
  // names a gas-field instance, with the pointer and the candidates.
  refused({{"gas", "gas.rz"}}, "/pipeline/1/params/gas: no pipeline instance named \"gas.rz\"");
  refused({{"gas", "body.gravity"}}, "/pipeline/1/params/gas: \"body.gravity\" is a body_force plugin, expected a gas_field plugin");
  refused({{"gas", "body.drag"}}, "/pipeline/1/params/gas: \"body.drag\" is a body_force plugin");
  // Found only when the scene is set up: the kernel names the entry, the
  // plugin the parameter.
  auto refused_at_setup = [&](const json& params, const std::string& what) {
    try {
      auto sim = granula::test::build(config(params), dir);
      sim->step();
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const std::exception& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("body.drag"), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  };
  refused_at_setup({{"gas", "gas.uniform"}, {"species", {"pellets"}}}, "params/species: no species \"pellets\"");
}

TEST(BodyDrag, DescriptorSchemaAndReadme) {
  namespace gt = granula::contact::testing;
  gt::expect_descriptor_schema_and_readme("body_drag", "body.drag", granula::kRoleBodyForce);
  // The defaults the README's parameter table states.
  const std::string folder = std::string(GRANULA_SOURCE_DIR) + "/plugins/body_drag";
  const json schema = json::parse(std::ifstream(folder + "/schema.json"));
  const json defaults = gt::with_defaults(schema, gt::readme_usage(folder + "/README.md").at("params"));
  EXPECT_EQ(defaults.at("correlation"), "schiller_naumann");
  EXPECT_EQ(defaults.at("pressure_gradient"), true);
}
