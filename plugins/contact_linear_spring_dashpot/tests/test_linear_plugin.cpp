// SPDX-License-Identifier: MIT
// The built contact_linear_spring_dashpot.so: descriptor, schema, README
// snippet, and the plugin driven by a fake kernel against the physics functions.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "linear_spring_dashpot_physics.hpp"

namespace gc = granula::contact;
namespace gl = granula::lsd;
namespace gt = granula::contact::testing;
using granula::Vec3;

namespace {

const std::string kLibrary = std::string(GRANULA_TEST_PLUGIN_DIR) + "/contact_linear_spring_dashpot.so";
const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/contact_linear_spring_dashpot";

using gt::PluginDeleter;
using gt::PluginPtr;

// No elastic properties: this law must not need them.
gt::FakeSetup one_material() {
  gt::FakeSetup s;
  s.materials = {{"glass", {}}};
  s.species_list = {{"bead", 0, 2500.0, 1e-3}};
  s.wall_materials = {0};
  return s;
}

}  // namespace

class LinearPlugin : public ::testing::Test {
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

TEST_F(LinearPlugin, DescriptorSchemaAndReadme) {
  const granula::Descriptor& d = *plugin_.descriptor;
  EXPECT_EQ(d.abi_version, static_cast<std::uint32_t>(GRANULA_ABI_VERSION));
  EXPECT_STREQ(d.id, "contact.linear_spring_dashpot");
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRolePairForce | granula::kRoleWallForce));
  EXPECT_GT(std::string(d.version).size(), 0u);
  std::ifstream file(kFolder + "/schema.json");
  EXPECT_EQ(schema_, nlohmann::json::parse(file));
  for (const auto& p : gt::convention_problems(schema_)) ADD_FAILURE() << p;
  const auto usage = gt::readme_usage(kFolder + "/README.md");
  ASSERT_TRUE(usage.is_object());
  EXPECT_EQ(usage.at("plugin"), "contact.linear_spring_dashpot");
  EXPECT_TRUE(gt::validate(schema_, usage.at("params")).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"restitution", 0.7}, {"friction", 0.4}}).empty());  // no stiffness
  EXPECT_FALSE(gt::validate(schema_, {{"normal_stiffness", -1.0}, {"restitution", 0.7}, {"friction", 0.4}}).empty());
  EXPECT_FALSE(gt::validate(schema_, {{"normal_stiffness", 1e5}, {"restitution", 0.7}, {"friction", 0.4},
                                      {"youngs_modulus", 1e9}}).empty());
}

TEST_F(LinearPlugin, DrivesPairsAndWallsWithoutMaterialProperties) {
  auto p = create({{"normal_stiffness", 1e5}, {"restitution", 0.6}, {"friction", 0.3},
                   {"rolling_model", "epsd"}, {"rolling_friction", 0.05}, {"rolling_damping", 0.2}});
  gt::FakeDeclarations d;
  p->declare(d);
  EXPECT_TRUE(d.material_properties.empty());
  ASSERT_EQ(d.histories.size(), 4u);
  const gt::FakeSetup setup = one_material();
  p->setup(setup);

  // Two beads touching, one rolling over the other.
  const double r = 1e-3, m = 2500.0 * 4.0 / 3.0 * gc::kPi * r * r * r, inertia = 0.4 * m * r * r;
  std::vector<std::int32_t> material{0, 0};
  std::vector<double> radius{r, r}, mass{m, m}, inertias{inertia, inertia};
  std::vector<Vec3> w{{0, 50, 0}, {0, -10, 0}}, zero(2);
  granula::ParticleView parts;
  parts.size = 2;
  parts.material = material.data();
  parts.radius = radius.data();
  parts.mass = mass.data();
  parts.inertia = inertias.data();
  parts.angular_velocity = w.data();
  parts.position = parts.velocity = parts.force = parts.torque = zero.data();

  const std::int32_t i = 0, j = 1, slot = 0;
  const Vec3 normal{0, 0, 1}, v_rel{0.02, 0, 0.1};
  const double gap = -4e-6;
  Vec3 force, torque_i, torque_j;
  gt::FakeHistory history(d, 1);
  granula::PairBatch b;
  b.size = 1;
  b.i = &i;
  b.j = &j;
  b.slot = &slot;
  b.normal = &normal;
  b.gap = &gap;
  b.v_rel = &v_rel;
  b.force = &force;
  b.torque_i = &torque_i;
  b.torque_j = &torque_j;
  b.history = history.arrays();
  granula::StepContext ctx;
  ctx.dt = 1e-6;
  ctx.particles = parts;
  for (int step = 0; step < 3; ++step) p->pair_forces(ctx, b);  // accumulates 3 steps of forces

  const auto c = gl::linear_coefficients(1e5, 2.0 / 7.0, 0.6, 0.3, 0.05);
  gc::ContactState s;
  s.n = normal;
  s.delta = -gap;
  s.v_rel = v_rel;
  s.w_rel = w[0] - w[1];
  s.r_eff = s.r_roll = r / 2;
  s.m_eff = m / 2;
  s.c_i = s.c_j = r + gap / 2;
  s.rolling_inertia = 0.5 * (inertia + m * r * r);
  const gc::ContactOptions o{gc::SpringRotation::kRotate, gc::SlidingRule::kTotalForce, 0.2};
  double spring[3] = {}, rolling[3] = {};
  Vec3 f_sum, ti_sum, tj_sum;
  for (int step = 0; step < 3; ++step) {
    const auto f = gc::evaluate_contact<gl::LinearLaw>(c, o, gc::RollingModel::kEpsd, s, ctx.dt, spring, rolling);
    f_sum += f.force;
    ti_sum += f.torque_i;
    tj_sum += f.torque_j;
  }
  // Same code on the same inputs: round-off only.
  EXPECT_NEAR(granula::norm(force - f_sum), 0.0, 1e-12 * granula::norm(f_sum));
  EXPECT_NEAR(granula::norm(torque_i - ti_sum), 0.0, 1e-12 * granula::norm(ti_sum));
  EXPECT_NEAR(granula::norm(torque_j - tj_sum), 0.0, 1e-12 * granula::norm(tj_sum));
  EXPECT_NEAR(history.field(2)[1], rolling[1], 1e-12 * std::fabs(rolling[1]));  // EPSD spring kept
  EXPECT_LT(rolling[1], 0.0);  // resisting w_i - w_j along +y

  gt::FakeTimeStepReport report;
  p->report_time_step(setup, report);
  ASSERT_EQ(report.limits.size(), 3u);  // normal, tangential, EPSD rolling
  // The lightest contact: a bead pair (m* = m/2).
  const auto l = gl::linear_step_limits(c, m / 2);
  EXPECT_NEAR(report.limits[0].first / l.normal, 1.0, 1e-12) << report.limits[0].second;
  EXPECT_NEAR(report.limits[1].first / l.tangential, 1.0, 1e-12) << report.limits[1].second;
  EXPECT_NEAR(report.time_scales.at(0).first / l.duration, 1.0, 1e-12);
}
