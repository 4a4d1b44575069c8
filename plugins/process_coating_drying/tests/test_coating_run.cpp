// SPDX-License-Identifier: MIT
// process.coating_drying through the real loop with liquid.bridges, which
// provides and seeds the liquid: a wet particle drying at rest (Eqs. 24, 26,
// 28, 19 and conservation), wall cells of a mesh drying (Eq. 29), particles a
// source inserts, the liquid density from the config's liquids section (params
// "liquid"), and the library's descriptor, schema and README snippet.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "liquid_common/testing/liquid_by_name.hpp"
#include "liquid_common/volume_rules.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;
namespace gt = granula::contact::testing;

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kRadius = 2.1e-3, kRhoP = 2922.0, kRhoL = 1000.0;
constexpr double kRate = 1.5e-9;  // the paper's 0.0015 mg/s

const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/process_coating_drying";

json bridges(double initial_liquid, double wall_film = 0.0) {
  return {{"plugin", "liquid.bridges"},
          {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", initial_liquid},
                      {"initial_wall_film_thickness", wall_film}}}};
}

json drying(double rate, double alpha, double wall_rate = 0.0) {
  return {{"plugin", "process.coating_drying"},
          {"params", {{"drying_rate", rate}, {"wall_drying_rate", wall_rate}, {"loading_coefficient", alpha},
                      {"liquid_density", kRhoL}}}};
}

// One resting pellet in free space. The material has no elastic constants:
// no contact law runs, so dt may be as long as the drying needs.
json resting_pellet_scene(const std::filesystem::path& dir, double dt, std::uint64_t steps) {
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, 0}, {}, {}, kRadius}});
  json doc = granula::test::pellet_scene(dt, steps);
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", kRhoP}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  return doc;
}

double& field(granula::kernel::Simulation& sim, const char* name, std::size_t i) {
  auto& s = sim.store();
  return s.scalar(s.find_scalar(name))[i];
}

using granula::test::observable;

// As granula::test::build, with the kernel's test plugins (test.source_sink) found too.
std::unique_ptr<granula::kernel::Simulation> build_with_test_source(const json& doc, const std::filesystem::path& dir) {
  granula::test::registry();  // quiet logs
  static granula::kernel::PluginRegistry registry({GRANULA_TEST_PLUGIN_DIR, TEST_SOURCE_SINK_DIR});
  const auto config = granula::kernel::load_config_json(doc, "<test scene>", dir, {}, registry);
  granula::kernel::SceneOptions options;
  options.threads = 1;
  options.progress = false;
  options.output_dir = (dir / "out").string();
  return granula::kernel::build_scene(config, registry, options);
}

// (L + D) - V0 without losing the low bits (TwoSum, then Sterbenz).
double conservation_error(double liquid, double dried, double v0) {
  return (liquid + dried - v0) + granula::liquid::two_sum_error(liquid, dried);
}

}  // namespace

TEST(CoatingRun, WetParticleAtRestDriesLinearlyGrowsAndConservesLiquid) {
  // V0 = 3.05e-13 m^3 at 1.5e-12 m^3/s: dry after 0.2033 s, i.e. within step
  // 204 of 1 ms. alpha = 0.4: the coating ends at 0.4 V0 (Eq. 26), the radius
  // at cbrt(3 (V_ini + 0.4 V0) / (4 pi)) (Eq. 28), the mass at
  // rho_p V_ini + rho_p 0.4 V0 (Eq. 19, coating density "core").
  const double v0 = 3.05e-13, alpha = 0.4, dt = 1e-3;
  const auto dir = granula::test::scratch_dir("resting");
  json doc = resting_pellet_scene(dir, dt, 300);
  doc["pipeline"] = json::array({bridges(v0), drying(kRate, alpha)});
  auto sim = granula::test::build(doc, dir);
  const double v_ini = 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
  EXPECT_NEAR(field(*sim, "initial_volume", 0), v_ini, 4 * kEps * v_ini) << "set in setup from the radius";
  const double t_dry = v0 * kRhoL / kRate;
  bool dried_out = false;
  while (sim->step_index() < 300) {
    sim->step();
    const double t = sim->time();
    const double liquid = field(*sim, "liquid_volume", 0);
    const double liquid_dried = field(*sim, "liquid_dried", 0);
    const double dried = field(*sim, "dried_volume", 0);
    const double n = static_cast<double>(sim->step_index());
    // Eq. 24 clipped. Tolerance: per step the drying may lose under 2^-52 V0
    // to rounding, and the reference rounds once more: 2 (n + 1) 2^-52 V0.
    const double expected = std::max(v0 - kRate * t / kRhoL, 0.0);
    ASSERT_NEAR(liquid, expected, 2.0 * (n + 1.0) * kEps * v0) << "t = " << t;
    if (t >= t_dry + dt) {
      ASSERT_EQ(liquid, 0.0) << "the film stops at zero: t = " << t;
    }
    if (t < t_dry) {
      ASSERT_GT(liquid, 0.0) << "t = " << t;
    }
    dried_out = dried_out || liquid == 0.0;
    // Conservation: liquid on the particle + dried == V0. The film gives up
    // exactly what the dried total takes except when that total enters a
    // higher power of two (once per binade, half an ulp each: a geometric
    // series below 2^-52 V0) and at the clip (half an ulp): the bound is
    // 1.5 * 2^-52 V0 = 3.3e-16 V0 at every step, however many steps; 1e-15
    // leaves room for the check's own rounding. A per-step rounding on both
    // sides would grow as n 2^-52 and fail it after a few dozen steps.
    ASSERT_LE(std::fabs(conservation_error(liquid, liquid_dried, v0)), 1e-15 * v0) << "t = " << t;
    // Eq. 26, alpha of the dried liquid; rounding of the running sums only.
    ASSERT_NEAR(dried, alpha * liquid_dried, 2.0 * (n + 1.0) * kEps * v0);
    // Eq. 28 written out, and Eq. 19 with the free film counted.
    const double r = std::cbrt(3.0 * (v_ini + dried) / (4.0 * kPi));
    ASSERT_NEAR(sim->store().radius[0], r, 4 * kEps * r);
    const double m = kRhoP * v_ini + kRhoP * dried + kRhoL * liquid;
    ASSERT_NEAR(sim->store().mass[0], m, 8 * kEps * m);
    ASSERT_NEAR(sim->store().inertia[0], 0.4 * m * r * r, 16 * kEps * 0.4 * m * r * r);
  }
  EXPECT_TRUE(dried_out);
  EXPECT_NEAR(field(*sim, "liquid_dried", 0), v0, 2 * kEps * v0);
  EXPECT_NEAR(field(*sim, "dried_volume", 0), alpha * v0, 1e-12 * v0);
  // Observables: the total dried, and r - r_ini.
  EXPECT_NEAR(observable(*sim, "liquid_dried"), v0, 2 * kEps * v0);
  const double r_end = std::cbrt(3.0 * (v_ini + alpha * v0) / (4.0 * kPi));
  EXPECT_NEAR(observable(*sim, "mean_dry_layer_thickness"), r_end - kRadius, 1e-6 * (r_end - kRadius));
  // At rest: nothing moved it.
  EXPECT_EQ(granula::norm2(sim->store().position[0]), 0.0);
}

TEST(CoatingRun, LoadingCoefficientZeroKeepsTheRadiusAndOneKeepsAllTheDriedLiquid) {
  for (double alpha : {0.0, 1.0}) {
    const double v0 = 2.0e-13, dt = 1e-3;
    const auto dir = granula::test::scratch_dir(alpha == 0.0 ? "alpha0" : "alpha1");
    json doc = resting_pellet_scene(dir, dt, 200);
    doc["pipeline"] = json::array({bridges(v0), drying(kRate, alpha)});
    auto sim = granula::test::build(doc, dir);
    const double r0 = sim->store().radius[0];
    while (sim->step_index() < 200) sim->step();  // dry after 134 steps
    EXPECT_EQ(field(*sim, "liquid_volume", 0), 0.0);
    const double v_ini = field(*sim, "initial_volume", 0);
    if (alpha == 0.0) {
      EXPECT_EQ(field(*sim, "dried_volume", 0), 0.0);
      EXPECT_EQ(sim->store().radius[0], r0) << "no coating, radius untouched";
      EXPECT_NEAR(sim->store().mass[0], kRhoP * v_ini, 4 * kEps * kRhoP * v_ini) << "the liquid's mass is gone";
    } else {
      EXPECT_EQ(field(*sim, "dried_volume", 0), field(*sim, "liquid_dried", 0));
      const double r = std::cbrt(3.0 * (v_ini + v0) / (4.0 * kPi));
      EXPECT_NEAR(sim->store().radius[0], r, 4 * kEps * r);
    }
  }
}

TEST(CoatingRun, MeshWallCellsDryAtTheAreaRateAndNeverGrow) {
  // Two triangles of different areas (0.5 and 2 cm^2) seeded with a 5 um film by liquid.bridges. Eq. 29 per unit area:
  // each cell's film thins at phi_w / rho_l, so both reach zero at
  // t = h rho_l / phi_w; each cell's liquid + its dried total stays h S.
  const auto dir = granula::test::scratch_dir("walls");
  {
    std::ofstream stl(dir / "cells.stl");
    stl << "solid cells\n"
           "facet normal 0 0 1\nouter loop\nvertex 0.02 0 -0.05\nvertex 0.03 0 -0.05\nvertex 0.02 0.01 -0.05\nendloop\nendfacet\n"
           "facet normal 0 0 1\nouter loop\nvertex -0.04 0 -0.05\nvertex -0.02 0 -0.05\nvertex -0.04 0.02 -0.05\nendloop\nendfacet\n"
           "endsolid cells\n";
  }
  // flux: the paper's phi_R over a pellet's surface. Steps of 1 s: nothing
  // moves, and no contact law limits dt.
  const double h = 5e-6, flux = 2.7e-5, dt = 1.0;
  const double t_dry = h * kRhoL / flux;  // 185 s
  json doc = resting_pellet_scene(dir, dt, 250);
  doc["walls"] = json::array({{{"name", "cells"}, {"type", "mesh"}, {"file", "cells.stl"}, {"material", "pellet"}}});
  doc["pipeline"] = json::array({bridges(0.0, h), drying(kRate, 0.4, flux)});
  auto sim = granula::test::build(doc, dir);
  auto& walls = sim->walls();
  const int liquid_field = walls.find_scalar_field("liquid_volume");
  const int dried_field = walls.find_scalar_field("liquid_dried");
  ASSERT_GE(liquid_field, 0);
  ASSERT_GE(dried_field, 0);
  const granula::WallElementView view = walls.element_view();
  ASSERT_EQ(view.size, 2u);
  std::vector<double> v0(2);
  for (std::size_t e = 0; e < 2; ++e) {
    EXPECT_NEAR(view.area[e], e == 0 ? 5e-5 : 2e-4, 1e-12);
    v0[e] = walls.scalar_field(liquid_field)[e];
    EXPECT_NEAR(v0[e], h * view.area[e], 1e-15 * v0[e]);
  }
  double previous[2] = {v0[0], v0[1]};
  while (sim->step_index() < 250) {
    sim->step();
    const double t = sim->time();
    const double n = static_cast<double>(sim->step_index());
    for (std::size_t e = 0; e < 2; ++e) {
      const double liquid = walls.scalar_field(liquid_field)[e];
      const double dried = walls.scalar_field(dried_field)[e];
      const double thickness = liquid / view.area[e];
      ASSERT_NEAR(thickness, std::max(h - flux * t / kRhoL, 0.0), 2.0 * (n + 1.0) * kEps * h) << e << " t = " << t;
      ASSERT_LE(liquid, previous[e]) << "a wall cell never grows";
      previous[e] = liquid;
      ASSERT_LE(std::fabs(conservation_error(liquid, dried, v0[e])), 1e-15 * v0[e]) << e;
      if (t >= t_dry + dt) {
        ASSERT_EQ(liquid, 0.0) << e;
      }
    }
  }
  // The particle was dry: it neither dried nor changed.
  EXPECT_EQ(field(*sim, "liquid_dried", 0), 0.0);
  EXPECT_EQ(sim->store().radius[0], kRadius);
  EXPECT_NEAR(observable(*sim, "liquid_dried"), v0[0] + v0[1], 4 * kEps * (v0[0] + v0[1]));
}

TEST(CoatingRun, ParticlesInsertedLaterGetTheirInitialVolumeAndDry) {
  // test.source_sink inserts a wet particle (liquid.bridges seeds every new
  // particle with V0) every 10 steps; its source_tag is the step it came in.
  // Each gets V_ini = 4/3 pi r^3 at its first drying step (its initial_volume
  // is 0 until then) and then dries like the first: V0 - (n - tag) dv.
  const double v0 = 1e-13, dt = 1e-3, dv = kRate * dt / kRhoL;
  const auto dir = granula::test::scratch_dir("inserted");
  json doc = resting_pellet_scene(dir, dt, 45);
  doc["pipeline"] = json::array({bridges(v0), drying(kRate, 0.4),
                                 {{"plugin", "test.source_sink"},
                                  {"params", {{"every", 10}, {"position", {0.05, 0.0, 0.05}}, {"sink_z", -0.09}}}}});
  doc["run"]["require_contact_law"] = false;  // drying only: no contact law
  auto sim = build_with_test_source(doc, dir);
  while (sim->step_index() < 45) sim->step();
  const auto& store = sim->store();
  ASSERT_EQ(store.size(), 6u) << "the CSV particle and 5 inserted ones";
  const double n = static_cast<double>(sim->step_index());
  int inserted = 0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    const double tag = field(*sim, "source_tag", i);
    const double v_ini = 4.0 / 3.0 * kPi * store.radius[i] * store.radius[i] * store.radius[i];
    const double dried = field(*sim, "dried_volume", i);
    // The radius has grown by the coating: V_ini from the radius before it.
    EXPECT_NEAR(field(*sim, "initial_volume", i), v_ini - dried, 1e-12 * v_ini) << "particle " << i;
    const double steps = tag < 0.0 ? n : n - tag;  // the CSV particle has the field's initial -1
    EXPECT_NEAR(field(*sim, "liquid_volume", i), v0 - steps * dv, 1e-12 * v0) << "particle " << i;
    inserted += tag >= 0.0;
  }
  EXPECT_EQ(inserted, 5);
}

TEST(CoatingRun, BridgeLiquidDoesNotDryAndLeavesTheMass) {
  // Two wet pellets 1 um apart at rest: liquid.bridges forms a bridge at once
  // (the films are 1.8 um each) and each lends it all its free liquid. The
  // bridge does not dry (only the free film does) and the mass counts the
  // free film only, so both pellets fall back to rho_p V_ini although they
  // never dried anything. Liquid on particles + in bridges + dried == 2 V0.
  const double v0 = 1e-10, gap = 1e-6, dt = 1e-3;
  const auto dir = granula::test::scratch_dir("bridge");
  const double x = kRadius + gap / 2;
  granula::test::write_particles_csv(dir / "p.csv", {{{-x, 0, 0}, {}, {}, kRadius}, {{x, 0, 0}, {}, {}, kRadius}});
  json doc = granula::test::pellet_scene(dt, 50);
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", kRhoP}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({bridges(v0), drying(kRate, 0.4)});
  doc["run"]["require_contact_law"] = false;  // drying only: no contact law
  auto sim = granula::test::build(doc, dir);
  for (int k = 0; k < 50; ++k) {
    sim->step();
    const double in_bridges = observable(*sim, "liquid_in_bridges");
    ASSERT_EQ(observable(*sim, "n_bridges"), 1.0) << k;
    ASSERT_NEAR(in_bridges, 2.0 * v0, 4 * kEps * v0) << "the bridge keeps its liquid: step " << k;
    const double total = observable(*sim, "liquid_on_particles") + in_bridges + observable(*sim, "liquid_dried");
    ASSERT_NEAR(total, 2.0 * v0, 4 * kEps * v0) << k;
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_EQ(field(*sim, "liquid_volume", i), 0.0);
      const double m = kRhoP * field(*sim, "initial_volume", i);
      ASSERT_NEAR(sim->store().mass[i], m, 1e-14 * m) << "no free film, no liquid mass: step " << k;
    }
  }
}

TEST(CoatingRun, DryScenesAreLeftUntouched) {
  // No liquid anywhere: mass, radius and inertia stay the kernel's own, bit
  // for bit (the plugin rewrites a dry particle's mass only when it differs
  // from Eq. 19's by more than 1e-14).
  const auto dir = granula::test::scratch_dir("dry");
  json doc = resting_pellet_scene(dir, 1e-3, 20);
  doc["pipeline"] = json::array({bridges(0.0), drying(kRate, 0.4)});
  auto sim = granula::test::build(doc, dir);
  const double m = sim->store().mass[0], r = sim->store().radius[0], inertia = sim->store().inertia[0];
  while (sim->step_index() < 20) sim->step();
  EXPECT_EQ(sim->store().mass[0], m);
  EXPECT_EQ(sim->store().radius[0], r);
  EXPECT_EQ(sim->store().inertia[0], inertia);
  EXPECT_EQ(field(*sim, "dried_volume", 0), 0.0);
  EXPECT_EQ(observable(*sim, "mean_dry_layer_thickness"), 0.0);
}

// The kernel integrates with inverse masses it refreshes only after the stages
// of a plugin that declared changes_particle_mass(). A wet pellet in free fall
// whose film dries (its mass falling by 1 % over the run) must still fall at
// at g: the gravity force m g and the refreshed 1/m cancel, up to the one
// half kick per step that uses the force of the mass before that step's
// drying, a relative error of at most the mass change of one step,
// delta = 1 % x dt / 0.08 s = 1.25e-5. A stale inverse (the dry mass after
// set-up, or never refreshed) would make it fall at (m_now / m_stale) g, off by
// up to 1e-2: a thousand times the bound.
TEST(CoatingRun, AParticleWhoseMassChangesStillFallsAtG) {
  const auto dir = granula::test::scratch_dir("fall");
  const double dt = 1e-4, g = 9.81;
  const std::uint64_t steps = 1000;
  json doc = resting_pellet_scene(dir, dt, steps);
  const double v_liquid = 0.01 * kRhoP / kRhoL * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;  // 1 % of the mass
  // Fast drying: the whole film dries in 0.08 s, within the 0.1 s of the run.
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -g}}}}}, bridges(v_liquid),
                                 drying(v_liquid * kRhoL / 0.08, 0.0)});
  auto sim = granula::test::build(doc, dir);
  const double m0 = sim->store().mass[0];
  while (sim->step_index() < steps) sim->step();
  const double t = sim->time();
  EXPECT_LT(sim->store().mass[0], 0.995 * m0);  // the film did dry
  const double delta = 0.01 * dt / 0.08;
  EXPECT_NEAR(sim->store().position[0].z, -0.5 * g * t * t, delta * 0.5 * g * t * t);
  EXPECT_NEAR(sim->store().velocity[0].z, -g * t, delta * g * t);
}

TEST(CoatingRun, DescriptorSchemaAndReadme) {
  const gt::LoadedPlugin plugin = gt::load_plugin(std::string(GRANULA_TEST_PLUGIN_DIR) + "/process_coating_drying.so");
  const granula::Descriptor& d = *plugin.descriptor;
  EXPECT_STREQ(d.id, "process.coating_drying");
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRoleProcess));
  const json schema = json::parse(d.schema_json);
  std::ifstream file(kFolder + "/schema.json");
  EXPECT_EQ(schema, json::parse(file));
  for (const auto& p : gt::convention_problems(schema)) ADD_FAILURE() << p;
  const json usage = gt::readme_usage(kFolder + "/README.md");
  ASSERT_TRUE(usage.is_object());
  EXPECT_EQ(usage.at("plugin"), "process.coating_drying");
  EXPECT_TRUE(gt::validate(schema, usage.at("params")).empty()) << usage.dump();
  const json ok = drying(kRate, 0.4)["params"];
  EXPECT_TRUE(gt::validate(schema, ok).empty());
  EXPECT_EQ(gt::with_defaults(schema, ok).at("coating_density"), "core") << "the default is written out";
  for (const json& coat : {json(1100.0), json("core")}) {
    json p = ok;
    p["coating_density"] = coat;
    EXPECT_TRUE(gt::validate(schema, p).empty()) << coat;
  }
  for (const auto& [key, bad] : std::vector<std::pair<std::string, json>>{
           {"drying_rate", -1e-9}, {"loading_coefficient", 1.5}, {"loading_coefficient", -0.1},
           {"liquid_density", 0.0}, {"wall_drying_rate", -1.0}, {"coating_density", -5.0},
           {"coating_density", "shell"}}) {
    json p = ok;
    p[key] = bad;
    EXPECT_FALSE(gt::validate(schema, p).empty()) << key << " = " << bad;
  }
  // No silent liquid density: without liquid_density (or a liquid that gives
  // it, CoatingLiquidByName) the plugin refuses to be created; the schema
  // cannot require the key, which a liquid may replace.
  json missing = ok;
  missing.erase("liquid_density");
  EXPECT_TRUE(gt::validate(schema, missing).empty());
  EXPECT_THROW(gt::create_instance(d, gt::with_defaults(schema, missing)), std::runtime_error);
  EXPECT_EQ(schema.at("properties").at("liquid").at("x-unit"), "1");
}

namespace {

namespace lt = granula::liquid::testing;

// The drying of WetParticleAtRestDries... (1 ms steps, alpha 0.4) with the
// liquid density from `liquid_params` (params "liquid" or "liquid_density"):
// pipeline entry 0 liquid.bridges, 1 process.coating_drying. The liquids
// section defines water (1000 kg/m^3, the kRhoL of the explicit params).
json drying_pellet(const std::filesystem::path& dir, const json& liquid_params) {
  json doc = resting_pellet_scene(dir, 1e-3, 250);
  doc["liquids"] = lt::liquids_with_water();
  json coating = drying(kRate, 0.4);
  coating["params"].erase("liquid_density");
  coating["params"].update(liquid_params);
  doc["pipeline"] = json::array({bridges(3.05e-13), coating});
  return doc;
}

std::vector<double> drying_pellet_trace(const std::string& name, const json& liquid_params) {
  const auto dir = granula::test::scratch_dir(name);
  auto sim = granula::test::build(drying_pellet(dir, liquid_params), dir);
  std::vector<double> trace = lt::run_trace(*sim, 250);
  EXPECT_EQ(field(*sim, "liquid_volume", 0), 0.0) << name << ": dried out within the run";
  return trace;
}

}  // namespace

TEST(CoatingLiquidByName, TheRunIsTheExplicitLiquidDensitysBitForBit) {
  // The density sets the drying rate (Eq. 24) and the film's mass (Eq. 19):
  // radius, mass, inertia, the films and the observables at every step.
  static_assert(kRhoL == lt::kWaterDensity, "the explicit params are water's");
  const std::vector<double> by_name = drying_pellet_trace("by_name", {{"liquid", "water"}});
  lt::expect_bitwise_equal(by_name, drying_pellet_trace("explicit", {{"liquid_density", kRhoL}}));
  // The comparison sees the density: a denser liquid dries more slowly.
  EXPECT_NE(by_name, drying_pellet_trace("other_density", {{"liquid_density", 1.1 * kRhoL}}));
}

TEST(CoatingLiquidByName, BothSourcesOrNeitherAreRefused) {
  const auto dir = granula::test::scratch_dir("sources");
  lt::expect_refused(drying_pellet(dir, {{"liquid", "water"}, {"liquid_density", kRhoL}}), dir,
                     {"/pipeline/1/params", "process.coating_drying",
                      "params: give either liquid or liquid_density, not both"});
  lt::expect_refused(drying_pellet(dir, json::object()), dir,
                     {"/pipeline/1/params", "process.coating_drying",
                      "params: give liquid (the name of an entry of /liquids) or liquid_density; found neither"});
}

TEST(CoatingLiquidByName, AnUnknownLiquidIsRefusedAtItsPointer) {
  const auto dir = granula::test::scratch_dir("unknown");
  lt::expect_refused(drying_pellet(dir, {{"liquid", "wate"}}), dir,
                     {"/pipeline/1/params/liquid", "unknown liquid \"wate\"", "did you mean \"water\""});
}
