// SPDX-License-Identifier: MIT
// The viscosity from the config's liquids section (params "liquid", see
// liquid_common/liquid_params.hpp) instead of params "viscosity": the same run
// bit for bit through the real loop, the same reported step limit through the
// plugin interface, and the refusals of both sources, of neither, and of a
// name that /liquids does not define.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_common/testing/schema_checks.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_common/testing/liquid_by_name.hpp"
#include "support/scene.hpp"
#include "viscous_fake_host.hpp"

namespace {

using nlohmann::json;
namespace gt = granula::contact::testing;
namespace lt = granula::liquid::testing;

constexpr double kRadius = 2.1e-3;  // pellet_scene's species
constexpr std::uint64_t kSteps = 1500;

// The liquid whose film (Eq. 13) is `h` thick on a pellet.
double film_liquid(double h) {
  const double a = kRadius + h;
  return 4.0 / 3.0 * std::numbers::pi * (a * a * a - kRadius * kRadius * kRadius);
}

// A wet pellet 100 um above the plane z = 0, moving down at 5 cm/s, its film
// (110 um) bridged to the floor from the start: over the 1500 steps it closes
// three quarters of the gap, slowed by the lubrication force of Eq. 17, which
// grows as the gap shrinks (no contact law). liquid.bridges is pipeline entry
// 0, the plugin under test entry 1 with `params`.
json falling_pellet(const std::filesystem::path& dir, const json& params) {
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, kRadius + 1e-4}, {0, 0, -0.05}, {}, kRadius}});
  json doc = granula::test::pellet_scene(1e-6, kSteps);
  doc["liquids"] = lt::liquids_with_water();
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "pellet"}}});
  doc["pipeline"] =
      json::array({{{"plugin", "liquid.bridges"},
                    {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", film_liquid(1.1e-4)}}}},
                   {{"plugin", "liquid.viscous_lubrication"}, {"params", params}}});
  return doc;
}

std::vector<double> falling_pellet_trace(const std::string& name, const json& params) {
  const auto dir = granula::test::scratch_dir(name);
  auto sim = granula::test::build(falling_pellet(dir, params), dir);
  // The capillary number needs the named liquid's surface tension: only the
  // run that names it reports one, so the comparison leaves it out.
  std::vector<double> trace = lt::run_trace(*sim, kSteps, {"capillary_number"});
  EXPECT_GT(sim->store().velocity[0].z, -0.05) << name << ": the film slowed the pellet";
  return trace;
}

gt::PluginPtr create(const gt::LoadedPlugin& plugin, const json& params) {
  const json schema = json::parse(plugin.descriptor->schema_json);
  return gt::PluginPtr(gt::create_instance(*plugin.descriptor, gt::with_defaults(schema, params)),
                       gt::PluginDeleter{plugin.descriptor});
}

}  // namespace

TEST(ViscousLiquidByName, TheRunIsTheExplicitViscositysBitForBit) {
  const std::vector<double> by_name = falling_pellet_trace("by_name", {{"liquid", "water"}});
  lt::expect_bitwise_equal(by_name, falling_pellet_trace("explicit", {{"viscosity", lt::kWaterViscosity}}));
  // The comparison sees the viscosity: another one slows the pellet otherwise.
  EXPECT_NE(by_name, falling_pellet_trace("other_viscosity", {{"viscosity", 2.0 * lt::kWaterViscosity}}));
}

TEST(ViscousLiquidByName, TheReportedStepLimitIsTheExplicitViscositys) {
  // report_time_step reads the viscosity, which a named liquid gives in setup().
  const gt::LoadedPlugin plugin = gt::load_plugin(granula::viscous::testing::library_path());
  gt::FakeSetup setup;
  setup.materials = {{"pellet", {}}};
  setup.species_list = {{"p", 0, 2922.0, kRadius}};
  setup.liquids["water"] = granula::LiquidProperties{lt::kWaterDensity, lt::kWaterSurfaceTension, lt::kWaterViscosity,
                                                     lt::kWaterContactAngle};
  std::vector<double> limits;
  for (const json& params : {json{{"liquid", "water"}, {"scheme", "explicit"}},
                             json{{"viscosity", lt::kWaterViscosity}, {"scheme", "explicit"}}}) {
    auto p = create(plugin, params);
    gt::FakeDeclarations d;
    p->declare(d);
    p->setup(setup);
    gt::FakeTimeStepReport report;
    p->report_time_step(setup, report);
    ASSERT_EQ(report.limits.size(), 1u) << params.dump();
    limits.push_back(report.limits[0].first);
  }
  EXPECT_EQ(std::memcmp(&limits[0], &limits[1], sizeof(double)), 0) << limits[0] << " vs " << limits[1];
}

TEST(ViscousLiquidByName, CapillaryNumberOfANamedLiquid) {
  // With the liquid named, its surface tension is known and the plugin reports
  // Ca = eta |u| / gamma (Eq. 16) over its bridged pairs' mean relative speed.
  const gt::LoadedPlugin plugin = gt::load_plugin(granula::viscous::testing::library_path());
  gt::FakeSetup setup;
  setup.liquids["water"] = granula::LiquidProperties{lt::kWaterDensity, lt::kWaterSurfaceTension, lt::kWaterViscosity,
                                                     lt::kWaterContactAngle};
  auto p = create(plugin, {{"liquid", "water"}});
  gt::FakeDeclarations d;
  p->declare(d);
  ASSERT_EQ(d.observables.size(), 4u);
  EXPECT_EQ(d.observables[3], "capillary_number");
  p->setup(setup);
  // One bridged pair of two pellets, approaching at 0.3 m/s and sliding at 0.4 m/s.
  std::vector<double> radius{kRadius, kRadius}, mass(2, 1e-4), inertia(2, 1e-10);
  std::vector<std::int32_t> material{0, 0}, is{0}, js{1}, slots{0};
  std::vector<granula::Vec3> normal{{1, 0, 0}}, v_rel{{0.3, 0.4, 0}}, force(1), torque_i(1), torque_j(1);
  std::vector<double> gap{1e-5};
  gt::FakeHistory histories(d, 1);
  histories.field(0)[granula::liquid::BridgeLayout::kVolume] = 1e-9;
  granula::PairBatch b;
  b.size = 1;
  b.i = is.data();
  b.j = js.data();
  b.slot = slots.data();
  b.normal = normal.data();
  b.gap = gap.data();
  b.v_rel = v_rel.data();
  b.force = force.data();
  b.torque_i = torque_i.data();
  b.torque_j = torque_j.data();
  b.history = histories.arrays();
  granula::StepContext ctx;
  ctx.step = 3;
  ctx.dt = 1e-6;
  ctx.particles.size = 2;
  ctx.particles.radius = radius.data();
  ctx.particles.mass = mass.data();
  ctx.particles.inertia = inertia.data();
  ctx.particles.material = material.data();
  p->pair_forces(ctx, b);
  gt::FakeSink sink;
  p->observe(ctx, sink);
  // |u| = 0.5 m/s exactly; Ca to round-off.
  EXPECT_NEAR(sink.values.at(1), 0.5, 1e-15);
  const double ca = lt::kWaterViscosity * 0.5 / lt::kWaterSurfaceTension;
  EXPECT_NEAR(sink.values.at(3), ca, 1e-12 * ca);
}

TEST(ViscousLiquidByName, BothSourcesOrNeitherAreRefused) {
  // When the plugin is created (layer 1) ...
  const gt::LoadedPlugin plugin = gt::load_plugin(granula::viscous::testing::library_path());
  const std::vector<std::pair<json, std::string>> refused = {
      {{{"liquid", "water"}, {"viscosity", 1e-3}}, "params: give either liquid or viscosity, not both"},
      {json::object(), "params: give liquid (the name of an entry of /liquids) or viscosity; found neither"},
      {{{"scheme", "implicit"}, {"min_gap_fraction", 0.02}}, "found neither"}};
  for (const auto& [params, message] : refused) {
    try {
      create(plugin, params);
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  // ... and so through the loader, naming the pipeline entry.
  const auto dir = granula::test::scratch_dir("sources");
  lt::expect_refused(falling_pellet(dir, {{"liquid", "water"}, {"viscosity", 1e-3}}), dir,
                     {"/pipeline/1/params", "liquid.viscous_lubrication", "give either liquid or viscosity"});
  lt::expect_refused(falling_pellet(dir, {{"scheme", "implicit"}}), dir,
                     {"/pipeline/1/params", "liquid.viscous_lubrication", "found neither"});
}

TEST(ViscousLiquidByName, AnUnknownLiquidIsRefusedAtItsPointer) {
  const auto dir = granula::test::scratch_dir("unknown");
  lt::expect_refused(falling_pellet(dir, {{"liquid", "oil"}}), dir,
                     {"/pipeline/1/params/liquid", "unknown liquid \"oil\"", "/liquids defines \"water\""});
}
