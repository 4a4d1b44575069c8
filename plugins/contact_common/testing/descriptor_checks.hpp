// SPDX-License-Identifier: MIT
#pragma once
// One check every plugin's tests make: the built library's descriptor has the
// id and roles expected, embeds the folder's schema.json unchanged, the schema
// follows the house conventions, and the README's Usage snippet validates.
// Include after the -Wrestrict pragma of schema_checks.hpp.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"

namespace granula::contact::testing {

// folder: the plugin's folder under plugins/ (also its library's name).
inline void expect_descriptor_schema_and_readme(const std::string& folder, const char* id, std::uint32_t roles) {
  const std::string dir = std::string(GRANULA_SOURCE_DIR) + "/plugins/" + folder;
  const LoadedPlugin plugin = load_plugin(std::string(GRANULA_TEST_PLUGIN_DIR) + "/" + folder + ".so");
  const Descriptor& d = *plugin.descriptor;
  EXPECT_STREQ(d.id, id);
  EXPECT_EQ(d.roles, roles);
  EXPECT_EQ(d.abi_version, static_cast<std::uint32_t>(GRANULA_ABI_VERSION));
  const nlohmann::json schema = nlohmann::json::parse(d.schema_json);
  std::ifstream file(dir + "/schema.json");
  EXPECT_EQ(schema, nlohmann::json::parse(file)) << "the library embeds another schema than " << dir << "/schema.json";
  for (const auto& p : convention_problems(schema)) ADD_FAILURE() << p;
  const nlohmann::json usage = readme_usage(dir + "/README.md");
  ASSERT_TRUE(usage.is_object()) << dir << "/README.md has no ```json Usage block";
  EXPECT_EQ(usage.at("plugin"), id);
  for (const auto& e : validate(schema, usage.at("params"))) ADD_FAILURE() << "README usage: " << e;
}

}  // namespace granula::contact::testing
