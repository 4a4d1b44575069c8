// SPDX-License-Identifier: MIT
#pragma once
// Test cases and checks shared by the capillary plugins' layer-1 tests: bridge
// cases from the coating paper, gap sweeps up to the rupture distance, a
// comparison of the force a plugin added with an expected magnitude, and the
// built plugin under test with its declarations.
// GCC bug 105651: a .cpp including this must start with the -Wrestrict pragma
// of contact_common/testing/schema_checks.hpp.
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "liquid_capillary_common/testing/capillary_harness.hpp"

namespace granula::liquid::testing {

inline constexpr double kPi = 3.141592653589793238462643383279502884;

inline double radians(double degrees) { return degrees * kPi / 180.0; }
inline double drop_volume(double radius) { return 4.0 / 3.0 * kPi * radius * radius * radius; }

struct Case {
  const char* name;
  double r_i, r_j;       // m
  double volume;         // m^3
  double gamma;          // N/m
  double theta_degrees;  // deg, as in the config
  nlohmann::json params() const { return {{"surface_tension", gamma}, {"contact_angle", theta_degrees}}; }
};

// Paper, Tables 3 and 4: 4.2 mm pellets, water (case II) and binder (case IV),
// a bridge of two 0.2 mm drops; an unequal pair; a large bridge at theta = 0.
inline std::vector<Case> cases() {
  const double drop = drop_volume(1e-4);
  return {{"water", 2.1e-3, 2.1e-3, 2.0 * drop, 75.75e-3, 28.65},
          {"binder", 2.1e-3, 2.1e-3, 2.0 * drop, 42.91e-3, 29.12},
          {"unequal", 2.1e-3, 3.5e-3, 5.0 * drop, 75.75e-3, 17.19},
          {"large_bridge", 1e-3, 1e-3, 5e-11, 20.6e-3, 0.0}};
}

// Rupture distance, Eq. 15 (Lian, Thornton & Adams 1993, J. Colloid Interface
// Sci. 161, 138): (1 + theta/2) V^(1/3), theta in radians.
inline double rupture_distance(double volume, double theta) { return (1.0 + 0.5 * theta) * std::cbrt(volume); }

// Gaps 0 .. h_rup, 41 of them; normals in every direction. The batch starts
// with zero forces, so that a comparison sees the added force alone.
inline std::vector<Entry> sweep(const Case& c) {
  const double h_rup = rupture_distance(c.volume, radians(c.theta_degrees));
  std::vector<Entry> entries;
  for (int s = 0; s <= 40; ++s)
    entries.push_back({c.r_i, c.r_j, h_rup * s / 40.0, c.volume, unit_vector(entries.size()), {}});
  return entries;
}

// |added - expected n| <= rel |expected|, for the force the plugin added to entry k.
inline void expect_added_force(const Batches& b, std::size_t k, const Entry& e, long double expected, double rel,
                               const std::string& what) {
  const Vec3 added = b.force[k] - e.force_before;
  const Vec3 want = static_cast<double>(expected) * e.normal;
  EXPECT_LE(norm(added - want), rel * std::fabs(static_cast<double>(expected)))
      << what << " gap " << e.gap << ": added " << dot(added, e.normal) << ", expected "
      << static_cast<double>(expected);
}

// The built library, and instances created with the schema's defaults filled
// in (as the kernel does), each declared into `decl`.
class PluginUnderTest {
 public:
  explicit PluginUnderTest(const std::string& library)
      : plugin_(contact::testing::load_plugin(library)),
        schema_(nlohmann::json::parse(plugin_.descriptor->schema_json)) {}
  PluginPtr create(const nlohmann::json& params) {
    const auto full = contact::testing::with_defaults(schema_, params);
    EXPECT_TRUE(contact::testing::validate(schema_, full).empty()) << full.dump();
    PluginPtr p(contact::testing::create_instance(*plugin_.descriptor, full), PluginDeleter{plugin_.descriptor});
    decl = RecordingDeclarations{};
    p->declare(decl);
    return p;
  }
  const Descriptor& descriptor() const { return *plugin_.descriptor; }
  const nlohmann::json& schema() const { return schema_; }
  RecordingDeclarations decl;

 private:
  contact::testing::LoadedPlugin plugin_;
  nlohmann::json schema_;
};

// Descriptor and schema checks both plugins share: id and roles, the schema
// file embedded as it is, the house conventions, the README's Usage snippet,
// and the ranges of the common params.
inline void check_descriptor_schema_and_readme(const PluginUnderTest& p, const char* id, const std::string& folder) {
  namespace ct = contact::testing;
  const Descriptor& d = p.descriptor();
  EXPECT_EQ(d.abi_version, static_cast<std::uint32_t>(GRANULA_ABI_VERSION));
  EXPECT_STREQ(d.id, id);
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(kRolePairForce | kRoleWallForce));
  std::ifstream file(folder + "/schema.json");
  EXPECT_EQ(p.schema(), nlohmann::json::parse(file));
  for (const auto& problem : ct::convention_problems(p.schema())) ADD_FAILURE() << problem;
  const auto usage = ct::readme_usage(folder + "/README.md");
  ASSERT_TRUE(usage.is_object());
  EXPECT_EQ(usage.at("plugin"), id);
  EXPECT_TRUE(ct::validate(p.schema(), usage.at("params")).empty()) << usage.dump();
  // theta in [0, 90] degrees inclusive, gamma > 0, min_gap >= 0.
  const nlohmann::json ok = {{"surface_tension", 0.07}, {"contact_angle", 30}};
  for (double theta : {0.0, 90.0}) {
    nlohmann::json q = ok;
    q["contact_angle"] = theta;
    EXPECT_TRUE(ct::validate(p.schema(), q).empty()) << theta;
  }
  const std::vector<std::pair<const char*, nlohmann::json>> bad = {
      {"contact_angle", 95}, {"contact_angle", -1}, {"surface_tension", 0}, {"min_gap", -1e-9}, {"viscosity", 1.0}};
  for (const auto& [key, value] : bad) {
    nlohmann::json q = ok;
    q[key] = value;
    EXPECT_FALSE(ct::validate(p.schema(), q).empty()) << key << " = " << value;
  }
  // The liquid by name instead (a string); which source gives gamma and theta,
  // exactly one, the plugin checks when created (check_liquid_sources), not
  // the schema: neither is required there.
  EXPECT_TRUE(ct::validate(p.schema(), {{"liquid", "water"}}).empty());
  EXPECT_FALSE(ct::validate(p.schema(), {{"liquid", 1}}).empty());
  EXPECT_EQ(p.schema().at("properties").at("liquid").at("x-unit"), "1");
  EXPECT_FALSE(p.schema().contains("required"));
  EXPECT_EQ(ct::with_defaults(p.schema(), ok).at("min_gap"), 0);
}

// Params "liquid" (liquid_common/liquid_params.hpp) in layer 1: created with
// the name and set up with a host whose liquids section defines it, the plugin
// adds bit for bit the pair and wall forces of the explicit params (the water
// case's sweeps); params giving a property from both sources, or from
// neither, are refused when the plugin is created, naming the keys.
inline void check_liquid_sources(PluginUnderTest& p) {
  const Case c = cases()[0];
  auto forces = [&](const nlohmann::json& params) {
    PluginPtr plugin = p.create(params);
    contact::testing::FakeSetup host;
    host.liquids["water"] = LiquidProperties{1000.0, c.gamma, 1.01e-3, c.theta_degrees};
    plugin->setup(host);
    const auto pairs = make_pair_batch(p.decl, sweep(c));
    plugin->pair_forces(pairs->ctx, pairs->pairs);
    const auto walls = make_wall_batch(p.decl, sweep(c));
    plugin->wall_forces(walls->ctx, walls->walls);
    std::vector<Vec3> f = pairs->force;
    f.insert(f.end(), walls->force.begin(), walls->force.end());
    return f;
  };
  const std::vector<Vec3> by_name = forces({{"liquid", "water"}});
  const std::vector<Vec3> explicit_params = forces(c.params());
  ASSERT_EQ(by_name.size(), explicit_params.size());
  EXPECT_EQ(std::memcmp(by_name.data(), explicit_params.data(), by_name.size() * sizeof(Vec3)), 0);
  EXPECT_GT(norm(by_name[0]), 0.0) << "the sweep's contact entry has a force";
  const std::vector<std::pair<nlohmann::json, std::string>> refused = {
      {{{"liquid", "water"}, {"contact_angle", 30}}, "params: give either liquid or contact_angle, not both"},
      {{{"liquid", "water"}, {"surface_tension", 0.07}}, "params: give either liquid or surface_tension, not both"},
      {nlohmann::json::object(),
       "params: give liquid (the name of an entry of /liquids) or surface_tension and contact_angle; found neither"},
      {{{"surface_tension", 0.07}}, "params: missing contact_angle"},
      {{{"contact_angle", 30}}, "params: missing surface_tension"}};
  for (const auto& [params, message] : refused) {
    try {
      p.create(params);
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// The liquid state contract of plugins/liquid_bridges/bridge_state.hpp.
inline void check_bridge_declarations(const RecordingDeclarations& d) {
  ASSERT_EQ(d.pair_histories.size(), 1u);
  EXPECT_EQ(d.pair_histories[0].name, kBridgeHistory);
  EXPECT_EQ(d.pair_histories[0].width, BridgeLayout::kWidth);
  EXPECT_FALSE(d.pair_histories[0].antisymmetric);
  ASSERT_EQ(d.wall_histories.size(), 1u);
  EXPECT_EQ(d.wall_histories[0].name, kBridgeHistory);
  EXPECT_EQ(d.wall_histories[0].width, BridgeLayout::kWidth);
  EXPECT_EQ(d.required_particle_fields, std::vector<std::string>{kLiquidVolumeField});
  EXPECT_TRUE(d.provided_particle_fields.empty());
  EXPECT_EQ(d.observables, std::vector<std::string>{"mean_capillary_force"});
}

}  // namespace granula::liquid::testing
