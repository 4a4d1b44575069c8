// SPDX-License-Identifier: MIT
// The built liquid_viscous_lubrication.so: descriptor, schema, README snippet,
// declarations, hand-built pair and wall batches (with and without a bridge)
// against viscous_force(), the observable, and the time-step report.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact_common/testing/schema_checks.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "viscous_fake_host.hpp"
#include "viscous_lubrication_physics.hpp"

namespace gt = granula::contact::testing;
namespace gv = granula::viscous;
namespace gvt = granula::viscous::testing;
namespace gl = granula::liquid;
using granula::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/liquid_viscous_lubrication";

double rel(const Vec3& a, const Vec3& b) { return granula::norm(a - b) / granula::norm(b); }

// Three particles of two sizes (the plugin reads radius, mass, inertia).
struct Particles {
  std::vector<double> radius{2.1e-3, 2.1e-3, 1.2e-3};
  std::vector<double> mass, inertia;
  std::vector<std::int32_t> material{0, 0, 0};
  Particles() {
    for (const double r : radius) {
      mass.push_back(2922.0 * 4.0 / 3.0 * kPi * r * r * r);
      inertia.push_back(0.4 * mass.back() * r * r);
    }
  }
  granula::ParticleView view() {
    granula::ParticleView v;
    v.size = radius.size();
    v.radius = radius.data();
    v.mass = mass.data();
    v.inertia = inertia.data();
    v.material = material.data();
    return v;
  }
};

}  // namespace

class ViscousPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    loaded_ = gt::load_plugin(gvt::library_path());
    schema_ = nlohmann::json::parse(loaded_.descriptor->schema_json);
  }
  gt::PluginPtr create(const nlohmann::json& params) {
    const auto full = gt::with_defaults(schema_, params);
    EXPECT_TRUE(gt::validate(schema_, full).empty()) << full.dump();
    return gt::PluginPtr(gt::create_instance(*loaded_.descriptor, full), gt::PluginDeleter{loaded_.descriptor});
  }
  gt::LoadedPlugin loaded_;
  nlohmann::json schema_;
};

TEST_F(ViscousPlugin, DescriptorSchemaAndReadme) {
  const granula::Descriptor& d = *loaded_.descriptor;
  EXPECT_EQ(d.abi_version, static_cast<std::uint32_t>(GRANULA_ABI_VERSION));
  EXPECT_STREQ(d.id, "liquid.viscous_lubrication");
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRolePairForce | granula::kRoleWallForce));
  std::ifstream file(kFolder + "/schema.json");
  EXPECT_EQ(schema_, nlohmann::json::parse(file));
  for (const auto& p : gt::convention_problems(schema_)) ADD_FAILURE() << p;
  const auto usage = gt::readme_usage(kFolder + "/README.md");
  ASSERT_TRUE(usage.is_object());
  EXPECT_EQ(usage.at("plugin"), "liquid.viscous_lubrication");
  EXPECT_TRUE(gt::validate(schema_, usage.at("params")).empty());
  // Defaults: 1 % of R (PHYSICS.md) and the exponential scheme.
  const auto full = gt::with_defaults(schema_, {{"viscosity", 1e-3}});
  EXPECT_EQ(full.at("min_gap_fraction"), 0.01);
  EXPECT_EQ(full.at("scheme"), "exponential");
  // Refused: a non-positive viscosity or gap fraction, an unknown scheme, an
  // unknown key. No viscosity at all is the plugin's refusal, not the
  // schema's (it may come from a liquid instead: ViscousLiquidByName).
  EXPECT_TRUE(gt::validate(schema_, nlohmann::json::object()).empty());
  EXPECT_THROW(create(nlohmann::json::object()), std::runtime_error);
  EXPECT_TRUE(gt::validate(schema_, {{"liquid", "water"}}).empty());
  EXPECT_EQ(schema_.at("properties").at("liquid").at("x-unit"), "1");
  EXPECT_FALSE(gt::validate(schema_, {{"viscosity", 0.0}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"viscosity", 1e-3}, {"min_gap_fraction", 0.0}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"viscosity", 1e-3}, {"scheme", "verlet"}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"viscosity", 1e-3}, {"min_gap", 1e-6}}).empty());
}

TEST_F(ViscousPlugin, DeclaresTheLiquidContract) {
  auto p = create({{"viscosity", 1e-3}});
  gt::FakeDeclarations d;
  p->declare(d);
  // Requires the liquid field (a scene without liquid.bridges is refused)...
  ASSERT_EQ(d.scalars.size(), 1u);
  EXPECT_EQ(d.scalars[0].name, gl::kLiquidVolumeField);
  EXPECT_EQ(d.scalars[0].use, granula::FieldUse::kRequire);
  // ...reads the bridge volume of pairs and wall contacts...
  ASSERT_EQ(d.histories.size(), 2u);
  for (const auto& h : d.histories) {
    EXPECT_EQ(h.name, gl::kBridgeHistory);
    EXPECT_EQ(h.width, gl::BridgeLayout::kWidth);
    EXPECT_FALSE(h.antisymmetric);
  }
  EXPECT_FALSE(d.histories[0].wall);
  EXPECT_TRUE(d.histories[1].wall);
  // ...needs no material property, reports the mean force and the bridges'
  // relative speed and Stokes number (the capillary number needs the named
  // liquid's surface tension: see CapillaryNumberOfANamedLiquid), and no range.
  EXPECT_TRUE(d.material_properties.empty());
  EXPECT_EQ(d.observables, (std::vector<std::string>{"mean_viscous_force", "bridge_relative_speed", "bridge_stokes_number"}));
  EXPECT_EQ(p->interaction_range(), 0.0);
}

TEST_F(ViscousPlugin, PairAndWallBatchesActOnlyWhileABridgeExists) {
  const double eta = 0.62043, dt = 2e-5;
  auto p = create({{"viscosity", eta}, {"scheme", "exponential"}, {"min_gap_fraction", 0.02}});
  gt::FakeDeclarations d;
  p->declare(d);
  Particles parts;

  // Pairs: 0-1 bridged and approaching, 0-2 without a bridge, 1-2 bridged and
  // separating and sliding (gap beyond contact).
  const std::vector<std::int32_t> is{0, 0, 1}, js{1, 2, 2}, slots{2, 0, 1};
  const std::vector<Vec3> normals{{1, 0, 0}, {0, 1, 0}, Vec3{0, 0.6, 0.8}};
  const std::vector<double> gaps{2e-5, 1e-5, 3e-4};
  const std::vector<Vec3> v_rel{{0.3, 0.05, 0}, {0, 0.4, 0}, {0.1, -0.2, -0.2}};
  const Vec3 preset{1e-3, -2e-3, 3e-3};  // another plugin's contribution, kept (+=)
  std::vector<Vec3> force(3, preset), torque_i(3, preset), torque_j(3, preset);
  gt::FakeHistory histories(d, 3);
  histories.field(0)[2 * granula::liquid::BridgeLayout::kWidth] = 1e-9;  // volume of slot 2, pair 0-1
  histories.field(0)[1 * granula::liquid::BridgeLayout::kWidth] = 4e-9;  // volume of slot 1, pair 1-2
  granula::PairBatch b;
  b.size = 3;
  b.i = is.data();
  b.j = js.data();
  b.slot = slots.data();
  b.normal = normals.data();
  b.gap = gaps.data();
  b.v_rel = v_rel.data();
  b.force = force.data();
  b.torque_i = torque_i.data();
  b.torque_j = torque_j.data();
  b.history = histories.arrays();
  granula::StepContext ctx;
  ctx.step = 7;
  ctx.dt = dt;
  ctx.particles = parts.view();
  p->pair_forces(ctx, b);

  gv::ViscousParams params;
  params.viscosity = eta;
  params.min_gap_fraction = 0.02;
  params.scheme = gl::DamperScheme::kExponential;
  double magnitude_sum = 0.0, speed_sum = 0.0, stokes_sum = 0.0;
  for (const std::size_t k : {0u, 2u}) {
    const int i = is[k], j = js[k];
    gv::ViscousContact s;
    s.n = normals[k];
    s.gap = gaps[k];
    s.v_rel = v_rel[k];
    s.r_eff = parts.radius[i] * parts.radius[j] / (parts.radius[i] + parts.radius[j]);
    s.normal_mobility = 1.0 / parts.mass[i] + 1.0 / parts.mass[j];
    s.c_i = parts.radius[i] + 0.5 * gaps[k];
    s.c_j = parts.radius[j] + 0.5 * gaps[k];
    s.tangential_mobility = 1.0 / gv::tangential_mass(parts.mass[i], parts.inertia[i], s.c_i, parts.mass[j], parts.inertia[j], s.c_j);
    const gv::ViscousForces f = gv::viscous_force(params, s, dt);
    // The same function on the same inputs: round-off of the += only.
    EXPECT_LT(rel(force[k] - preset, f.force), 1e-12) << k;
    EXPECT_LT(rel(torque_i[k] - preset, f.torque_i), 1e-12) << k;
    EXPECT_LT(rel(torque_j[k] - preset, f.torque_j), 1e-12) << k;
    magnitude_sum += granula::norm(f.force);
    // The viscous Stokes number of the pair, m* |u_n| / (6 pi eta R^2)
    // (Barnocky and Davis 1988, with the reduced mass and radius of Eq. 12).
    const double m_eff = parts.mass[i] * parts.mass[j] / (parts.mass[i] + parts.mass[j]);
    speed_sum += granula::norm(v_rel[k]);
    stokes_sum += m_eff * std::abs(dot(v_rel[k], normals[k])) / (6.0 * kPi * eta * s.r_eff * s.r_eff);
  }
  EXPECT_LT(dot(force[0] - preset, normals[0]), 0.0);  // approach: pushed apart
  EXPECT_GT(dot(force[2] - preset, normals[2]), 0.0);  // separation: held together
  EXPECT_EQ(granula::norm(force[1] - preset), 0.0);  // no bridge, no force
  EXPECT_EQ(granula::norm(torque_i[1] - preset), 0.0);
  EXPECT_EQ(granula::norm(torque_j[1] - preset), 0.0);

  // Walls: particle 2 bridged to a wall below it, particle 0 not bridged.
  const std::vector<std::int32_t> particle{2, 0}, element{0, 0}, wslots{0, 1};
  const std::vector<Vec3> wnormals{{0, 0, -1}, {0, 0, -1}}, wv{{0.2, 0, -0.1}, {0, 0, -1}}, ww(2);
  const std::vector<double> wgaps{-1e-6, 1e-5};
  std::vector<Vec3> wforce(2), wtorque(2);
  granula::WallBatch w;
  w.size = 2;
  w.particle = particle.data();
  w.element = element.data();
  w.slot = wslots.data();
  w.normal = wnormals.data();
  w.gap = wgaps.data();
  w.v_rel = wv.data();
  w.wall_angular_velocity = ww.data();
  w.force = wforce.data();
  w.torque = wtorque.data();
  w.history = histories.arrays();
  histories.field(1)[granula::liquid::BridgeLayout::kVolume] = 2e-9;  // slot 0
  p->wall_forces(ctx, w);
  gv::ViscousContact s;
  s.n = wnormals[0];
  s.gap = wgaps[0];
  s.v_rel = wv[0];
  s.r_eff = parts.radius[2];
  s.normal_mobility = 1.0 / parts.mass[2];
  s.c_i = parts.radius[2] + 0.5 * wgaps[0];
  s.tangential_mobility = 1.0 / gv::wall_tangential_mass(parts.mass[2], parts.inertia[2], s.c_i);
  const gv::ViscousForces f = gv::viscous_force(params, s, dt);
  EXPECT_LT(rel(wforce[0], f.force), 1e-14);
  EXPECT_LT(rel(wtorque[0], f.torque_i), 1e-14);
  EXPECT_GT(wforce[0].z, 0.0);  // approaching the floor in overlap: pushed up (h = h_min)
  EXPECT_EQ(granula::norm(wforce[1]), 0.0);
  EXPECT_EQ(granula::norm(wtorque[1]), 0.0);
  magnitude_sum += granula::norm(f.force);

  // The observable: mean |F| over the 3 bridged contacts of this step.
  gt::FakeSink sink;
  p->observe(ctx, sink);
  EXPECT_NEAR(sink.values.at(0), magnitude_sum / 3.0, 1e-12 * magnitude_sum);
  // The bridges' relative speed and Stokes number: means over the two bridged
  // particle pairs (wall contacts are not particle collisions, PHYSICS.md on
  // Eq. 16); the same formula evaluated in another order, so round-off only.
  EXPECT_NEAR(sink.values.at(1), speed_sum / 2.0, 1e-12 * speed_sum);
  EXPECT_NEAR(sink.values.at(2), stokes_sum / 2.0, 1e-12 * stokes_sum);
  EXPECT_EQ(sink.values.count(3), 0u);  // no capillary number without the liquid's surface tension
  // At a later step with no batch evaluated, nothing stale is reported.
  ctx.step = 8;
  p->observe(ctx, sink);
  EXPECT_EQ(sink.values.at(0), 0.0);
  EXPECT_EQ(sink.values.at(1), 0.0);
  EXPECT_EQ(sink.values.at(2), 0.0);
}

TEST_F(ViscousPlugin, ReportsTheExplicitLimitOfTheLightestCase) {
  // Two species and a wall. Every case is written out by hand: 2 m*/c_n with
  // c_n = 6 pi eta R^2/h_min, h_min = f R, R and m* of Eq. 12 (wall: r, m).
  const double eta = 0.62043, f = 0.01, rho = 2922.0, r1 = 2.1e-3, r2 = 0.5e-3;
  gt::FakeSetup setup;
  setup.materials = {{"pellet", {}}, {"steel", {}}};
  setup.species_list = {{"big", 0, rho, r1}, {"small", 0, rho, r2}};
  setup.wall_materials = {1};
  auto mass = [&](double r) { return rho * 4.0 / 3.0 * kPi * r * r * r; };
  auto limit = [&](double R, double m) { return 2.0 * m * f * R / (6.0 * kPi * eta * R * R); };
  auto red = [](double a, double b) { return a * b / (a + b); };
  const double expected = std::min({limit(red(r1, r1), red(mass(r1), mass(r1))),
                                    limit(red(r1, r2), red(mass(r1), mass(r2))),
                                    limit(red(r2, r2), red(mass(r2), mass(r2))), limit(r1, mass(r1)),
                                    limit(r2, mass(r2))});
  for (const std::string scheme : {"explicit", "exponential", "implicit"}) {
    auto p = create({{"viscosity", eta}, {"scheme", scheme}, {"min_gap_fraction", f}});
    gt::FakeDeclarations d;
    p->declare(d);
    p->setup(setup);
    gt::FakeTimeStepReport report;
    p->report_time_step(setup, report);
    if (scheme == "explicit") {
      ASSERT_EQ(report.limits.size(), 1u);
      EXPECT_TRUE(report.time_scales.empty());
      EXPECT_NEAR(report.limits[0].first / expected, 1.0, 1e-12) << report.limits[0].second;
      EXPECT_NE(report.limits[0].second.find("small"), std::string::npos) << report.limits[0].second;
    } else {
      EXPECT_TRUE(report.limits.empty()) << scheme;  // stable: no limit
      ASSERT_EQ(report.time_scales.size(), 1u);
      EXPECT_NEAR(report.time_scales[0].first / expected, 1.0, 1e-12);
    }
  }
}
