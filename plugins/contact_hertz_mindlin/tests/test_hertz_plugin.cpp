// SPDX-License-Identifier: MIT
// The built contact_hertz_mindlin.so: descriptor, schema, README snippet, and
// the plugin driven through its Plugin interface by a fake kernel, compared
// with the physics functions called directly.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "hertz_mindlin_physics.hpp"
#include "tsuji_restitution.hpp"

namespace gc = granula::contact;
namespace gh = granula::hertz;
namespace gt = granula::contact::testing;
using granula::Vec3;

namespace {

const std::string kLibrary = std::string(GRANULA_TEST_PLUGIN_DIR) + "/contact_hertz_mindlin.so";
const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/contact_hertz_mindlin";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

using gt::PluginDeleter;
using gt::PluginPtr;

// Two materials: ceramic particles, a steel wall and steel particle.
gt::FakeSetup two_materials() {
  gt::FakeSetup s;
  s.materials = {{"ceramic", {{"youngs_modulus", 1.68e9}, {"poisson_ratio", 0.25}}},
                 {"steel", {{"youngs_modulus", 210e9}, {"poisson_ratio", 0.3}}}};
  s.species_list = {{"pellet", 0, 2922.0, 2.1e-3}, {"ball", 1, 7800.0, 1.0e-3}};
  s.wall_materials = {1, 1};
  return s;
}

// A few particles as the kernel's store would hold them.
struct Particles {
  std::vector<std::int32_t> material;
  std::vector<Vec3> position, velocity, angular_velocity, force, torque;
  std::vector<double> radius, mass, inertia;
  void add(int m, double r, double density, Vec3 w = {}) {
    material.push_back(m);
    radius.push_back(r);
    mass.push_back(density * 4.0 / 3.0 * gc::kPi * r * r * r);
    inertia.push_back(0.4 * mass.back() * r * r);
    angular_velocity.push_back(w);
    position.emplace_back();
    velocity.emplace_back();
    force.emplace_back();
    torque.emplace_back();
  }
  granula::ParticleView view() {
    granula::ParticleView v;
    v.size = radius.size();
    v.material = material.data();
    v.position = position.data();
    v.velocity = velocity.data();
    v.angular_velocity = angular_velocity.data();
    v.force = force.data();
    v.torque = torque.data();
    v.radius = radius.data();
    v.mass = mass.data();
    v.inertia = inertia.data();
    return v;
  }
};

}  // namespace

class HertzPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    plugin_ = gt::load_plugin(kLibrary);
    schema_ = nlohmann::json::parse(plugin_.descriptor->schema_json);
  }
  PluginPtr create(const nlohmann::json& params) {
    const auto full = gt::with_defaults(schema_, params);
    EXPECT_TRUE(gt::validate(schema_, full).empty()) << full.dump();
    return PluginPtr(gt::create_instance(*plugin_.descriptor, full), PluginDeleter{plugin_.descriptor});
  }
  gt::LoadedPlugin plugin_;
  nlohmann::json schema_;
};

TEST_F(HertzPlugin, DescriptorNamesThePlugin) {
  const granula::Descriptor& d = *plugin_.descriptor;
  EXPECT_EQ(d.abi_version, static_cast<std::uint32_t>(GRANULA_ABI_VERSION));
  EXPECT_STREQ(d.id, "contact.hertz_mindlin");
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRolePairForce | granula::kRoleWallForce));
  EXPECT_GT(std::string(d.version).size(), 0u);
  EXPECT_GT(std::string(d.summary).size(), 0u);
  // The embedded schema is the folder's schema.json.
  EXPECT_EQ(schema_, read_json(kFolder + "/schema.json"));
}

TEST_F(HertzPlugin, SchemaFollowsTheConventionsAndGuardsRanges) {
  for (const auto& p : gt::convention_problems(schema_)) ADD_FAILURE() << p;
  const auto usage = gt::readme_usage(kFolder + "/README.md");
  ASSERT_TRUE(usage.is_object());
  EXPECT_EQ(usage.at("plugin"), "contact.hertz_mindlin");
  EXPECT_TRUE(gt::validate(schema_, usage.at("params")).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"restitution", 1.4}, {"friction", 0.4}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"restitution", 0.0}, {"friction", 0.4}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"restitution", 0.7}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"restitution", 0.7}, {"friction", 0.4}, {"fricton", 1}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"restitution", 0.7}, {"friction", 0.4}, {"damping", "hooke"}}).empty());
}

TEST_F(HertzPlugin, DeclaresMaterialPropertiesAndHistories) {
  auto p = create({{"restitution", 0.73}, {"friction", 0.456}, {"rolling_model", "epsd"}, {"rolling_friction", 0.065}});
  gt::FakeDeclarations d;
  p->declare(d);
  EXPECT_EQ(d.material_properties, (std::vector<std::string>{"youngs_modulus", "poisson_ratio"}));
  ASSERT_EQ(d.histories.size(), 4u);
  for (const auto& h : d.histories) EXPECT_EQ(h.width, 3);
  EXPECT_EQ(d.histories[0].name, "tangential_spring");
  EXPECT_TRUE(d.histories[0].antisymmetric);
  EXPECT_FALSE(d.histories[0].wall);
  EXPECT_TRUE(d.histories[1].wall);
  EXPECT_EQ(d.histories[2].name, "rolling_spring");
  EXPECT_TRUE(d.histories[2].antisymmetric);
}

TEST_F(HertzPlugin, PairForcesAreThePhysicsFunctionsPerMaterialPair) {
  auto p = create({{"restitution", 0.73}, {"friction", 0.456}, {"rolling_model", "cdt"}, {"rolling_friction", 0.065},
                   {"pairs", {{{"materials", {"steel", "ceramic"}}, {"friction", 0.1}, {"restitution", 0.5}}}}});
  gt::FakeDeclarations d;
  p->declare(d);
  const gt::FakeSetup setup = two_materials();
  p->setup(setup);

  Particles parts;
  parts.add(0, 2.1e-3, 2922.0, Vec3{0, 40, 0});
  parts.add(0, 2.1e-3, 2922.0);
  parts.add(1, 1.0e-3, 7800.0);
  // Pair 0: ceramic-ceramic touching; pair 1: ceramic-steel touching and
  // sliding; pair 2: in range but apart, with a stale spring.
  const std::vector<std::int32_t> i{0, 0, 1}, j{1, 2, 2}, slot{0, 1, 2};
  const std::vector<Vec3> normal{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<double> gap{-2e-5, -1e-5, 3e-5};
  const std::vector<Vec3> v_rel{{0.01, 0, 0.3}, {0.4, 0.3, 0}, {0, 0, 0}};
  std::vector<Vec3> force(3), torque_i(3), torque_j(3);
  gt::FakeHistory history(d, 3);
  history.field(0)[2 * 3] = 1e-6;  // the stale spring of slot 2
  granula::PairBatch b;
  b.size = 3;
  b.i = i.data();
  b.j = j.data();
  b.slot = slot.data();
  b.normal = normal.data();
  b.gap = gap.data();
  b.v_rel = v_rel.data();
  b.force = force.data();
  b.torque_i = torque_i.data();
  b.torque_j = torque_j.data();
  b.history = history.arrays();
  granula::StepContext ctx;
  ctx.dt = 1e-6;
  ctx.particles = parts.view();
  p->pair_forces(ctx, b);

  const double e_c = 1.68e9, nu_c = 0.25, e_s = 210e9, nu_s = 0.3;
  const gc::ContactOptions o{gc::SpringRotation::kRotate, gc::SlidingRule::kTotalForce, 0.0};
  for (int k = 0; k < 2; ++k) {
    const bool mixed = k == 1;
    const auto c = gh::hertz_coefficients(
        gc::effective_youngs_modulus(e_c, nu_c, mixed ? e_s : e_c, mixed ? nu_s : nu_c),
        gc::effective_shear_modulus(e_c, nu_c, mixed ? e_s : e_c, mixed ? nu_s : nu_c), gh::Damping::kTsuji,
        gh::tsuji_alpha(mixed ? 0.5 : 0.73, true), true, mixed ? 0.1 : 0.456, 0.065);
    gc::ContactState s;
    s.n = normal[k];
    s.delta = -gap[k];
    s.v_rel = v_rel[k];
    s.w_rel = parts.angular_velocity[i[k]] - parts.angular_velocity[j[k]];
    s.r_eff = s.r_roll = gc::reduced(parts.radius[i[k]], parts.radius[j[k]]);
    s.m_eff = gc::reduced(parts.mass[i[k]], parts.mass[j[k]]);
    s.c_i = parts.radius[i[k]] + 0.5 * gap[k];
    s.c_j = parts.radius[j[k]] + 0.5 * gap[k];
    double spring[3] = {}, rolling[3] = {};
    const auto f = gc::evaluate_contact<gh::HertzLaw>(c, o, gc::RollingModel::kCdt, s, ctx.dt, spring, rolling);
    // Same code, same inputs: equal to round-off (1e-12 relative).
    const double scale = granula::norm(f.force);
    EXPECT_NEAR(force[k].x, f.force.x, 1e-12 * scale) << k;
    EXPECT_NEAR(force[k].y, f.force.y, 1e-12 * scale) << k;
    EXPECT_NEAR(force[k].z, f.force.z, 1e-12 * scale) << k;
    const double tscale = granula::norm(f.torque_i) + granula::norm(f.torque_j);
    EXPECT_NEAR(granula::norm(torque_i[k] - f.torque_i), 0.0, 1e-12 * tscale) << k;
    EXPECT_NEAR(granula::norm(torque_j[k] - f.torque_j), 0.0, 1e-12 * tscale) << k;
    EXPECT_NEAR(history.field(0)[k * 3 + 0], spring[0], 1e-20);
    if (mixed) {
      EXPECT_TRUE(f.sliding);  // the override's friction 0.1 applied
      EXPECT_NEAR(std::hypot(force[k].y, force[k].z), 0.1 * f.normal_force, 1e-12 * scale);
    }
  }
  // The apart pair: no force, and its spring is zeroed.
  EXPECT_EQ(granula::norm(force[2]), 0.0);
  EXPECT_EQ(history.field(0)[6], 0.0);
}

TEST_F(HertzPlugin, WallForcesUseTheWallMaterial) {
  auto p = create({{"restitution", 0.73}, {"friction", 0.456}});
  gt::FakeDeclarations d;
  p->declare(d);
  const gt::FakeSetup setup = two_materials();
  p->setup(setup);
  Particles parts;
  parts.add(0, 2.1e-3, 2922.0);
  const std::vector<std::int32_t> particle{0}, element{1}, slot{0};
  const std::vector<Vec3> normal{{0, 0, -1}}, v_rel{{0, 0, -0.2}}, w_wall{{0, 0, 31.4}};
  const std::vector<double> gap{-1e-5};
  std::vector<Vec3> force(1), torque(1);
  gt::FakeHistory history(d, 1);
  granula::WallBatch b;
  b.size = 1;
  b.particle = particle.data();
  b.element = element.data();
  b.slot = slot.data();
  b.normal = normal.data();
  b.gap = gap.data();
  b.v_rel = v_rel.data();
  b.wall_angular_velocity = w_wall.data();
  b.force = force.data();
  b.torque = torque.data();
  b.history = history.arrays();
  granula::StepContext ctx;
  ctx.dt = 1e-6;
  ctx.particles = parts.view();
  const std::vector<std::int32_t> wall_material{1, 1};
  ctx.wall_elements.size = 2;
  ctx.wall_elements.material = wall_material.data();
  p->wall_forces(ctx, b);
  // Ceramic on a steel wall: R* = r, m* = m, E* from both materials; the
  // particle approaches (v_n > 0), so damping adds to the elastic force.
  const double e_star = gc::effective_youngs_modulus(1.68e9, 0.25, 210e9, 0.3);
  const double elastic = 4.0 / 3.0 * e_star * std::sqrt(2.1e-3) * std::pow(1e-5, 1.5);
  const double alpha = gh::tsuji_alpha(0.73, true);
  const double k = 4.0 / 3.0 * e_star * std::sqrt(2.1e-3 * 1e-5);
  const double damping = 2.0 * alpha * std::sqrt(parts.mass[0] * k) * 0.2;  // Eq. 8
  EXPECT_NEAR(force[0].z / (elastic + damping), 1.0, 1e-12);  // pushed away from the wall (+z)
  EXPECT_EQ(force[0].x, 0.0);
}

TEST_F(HertzPlugin, SetupNamesAnUnknownMaterial) {
  auto p = create({{"restitution", 0.73}, {"friction", 0.456}, {"pairs", {{{"materials", {"ceramic", "stel"}}}}}});
  gt::FakeDeclarations d;
  p->declare(d);
  try {
    p->setup(two_materials());
    FAIL() << "setup accepted an unknown material";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("params/pairs/0/materials/1"), std::string::npos) << what;
    EXPECT_NE(what.find("\"stel\""), std::string::npos) << what;
    EXPECT_NE(what.find("ceramic, steel"), std::string::npos) << what;
  }
}

TEST_F(HertzPlugin, ReportsTheStiffestContactsTimeStep) {
  auto p = create({{"restitution", 0.73}, {"friction", 0.456}});
  gt::FakeDeclarations d;
  p->declare(d);
  const gt::FakeSetup setup = two_materials();
  p->setup(setup);
  gt::FakeTimeStepReport report;
  p->report_time_step(setup, report);
  ASSERT_EQ(report.limits.size(), 2u);
  ASSERT_EQ(report.time_scales.size(), 1u);
  // The smallest, lightest partners: two 1 mm steel balls or a ball on the
  // steel wall; the limits must be the minimum over all of them.
  double normal = INFINITY, duration = INFINITY;
  const double alpha = gh::tsuji_alpha(0.73, true);
  for (const bool wall : {false, true}) {
    const double r = 1e-3, m = 7800.0 * 4.0 / 3.0 * gc::kPi * r * r * r;
    const auto c = gh::hertz_coefficients(gc::effective_youngs_modulus(210e9, 0.3, 210e9, 0.3),
                                          gc::effective_shear_modulus(210e9, 0.3, 210e9, 0.3), gh::Damping::kTsuji,
                                          alpha, true, 0.456, 0.0);
    const auto l = gh::hertz_step_limits(c, wall ? m : m / 2, wall ? r : r / 2, 5.0);
    normal = std::min(normal, l.normal);
    duration = std::min(duration, l.duration);
  }
  EXPECT_NEAR(report.limits[0].first / normal, 1.0, 1e-12) << report.limits[0].second;
  EXPECT_NEAR(report.time_scales[0].first / duration, 1.0, 1e-12) << report.time_scales[0].second;
  EXPECT_LT(report.limits[1].first, report.limits[0].first);  // Mindlin is the stiffer mode
}
