// SPDX-License-Identifier: MIT
// gas.uniform: the plugin answers its params at every point; descriptor,
// schema and README; bad input refused with its JSON pointer.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "contact_common/testing/descriptor_checks.hpp"
#include "support/scene.hpp"

namespace {

namespace gt = granula::contact::testing;
using granula::Vec3;
using nlohmann::json;

const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/gas_uniform";

gt::LoadedPlugin load() { return gt::load_plugin(std::string(GRANULA_TEST_PLUGIN_DIR) + "/gas_uniform.so"); }

}  // namespace

TEST(GasUniform, SamplesTheSameGasEverywhere) {
  const gt::LoadedPlugin plugin = load();
  const json schema = json::parse(plugin.descriptor->schema_json);
  const json params = gt::with_defaults(
      schema, {{"velocity", {1.0, -2.0, 27.0}}, {"pressure_gradient", {0.5, 0.0, -11.58}}, {"density", 1.2}});
  gt::PluginPtr gas(gt::create_instance(*plugin.descriptor, params), gt::PluginDeleter{plugin.descriptor});
  const std::vector<Vec3> x{{0.0, 0.0, 0.0}, {1e3, -5.0, 0.1}, {-0.134, 0.0, 0.4}};
  std::vector<granula::GasSample> out(x.size());
  gas->sample_gas(x.data(), x.size(), out.data());
  for (const auto& s : out) {
    EXPECT_EQ(s.velocity.x, 1.0);
    EXPECT_EQ(s.velocity.y, -2.0);
    EXPECT_EQ(s.velocity.z, 27.0);
    EXPECT_EQ(s.pressure_gradient.x, 0.5);
    EXPECT_EQ(s.pressure_gradient.z, -11.58);
    EXPECT_EQ(s.density, 1.2);
    EXPECT_EQ(s.viscosity, 1.7894e-5);  // the default: the paper's air at 26 C
  }
  gas->sample_gas(nullptr, 0, nullptr);  // an empty batch is fine
}

TEST(GasUniform, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  auto refused = [&](const json& params, const std::string& pointer) {
    json doc = granula::test::pellet_scene(1e-5, 10);
    doc["pipeline"] = json::array({{{"plugin", "gas.uniform"}, {"params", params}}});
    try {
      granula::kernel::load_config_json(doc, "<test>", dir, {}, granula::test::registry());
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const granula::kernel::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
    }
  };
  refused({{"viscosity", -1.8e-5}}, "/pipeline/0/params/viscosity");
  refused({{"viscosity", 0}}, "/pipeline/0/params/viscosity");
  refused({{"density", 0}}, "/pipeline/0/params/density");
  refused({{"velocity", {1.0, 2.0}}}, "/pipeline/0/params/velocity");
  refused({{"pressure_gradient", {1.0, "x", 2.0}}}, "/pipeline/0/params/pressure_gradient");
  refused({{"temperature", 299.15}}, "/pipeline/0/params/temperature");  // unknown key
}

TEST(GasUniform, DescriptorSchemaAndReadme) {
  gt::expect_descriptor_schema_and_readme("gas_uniform", "gas.uniform", granula::kRoleGasField);
}
