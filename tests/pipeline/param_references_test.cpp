// SPDX-License-Identifier: MIT
// Params that name a file (x-path: resolved against the config's folder) or
// another pipeline instance of a given role (x-instance-role: checked at load).
#include <gtest/gtest.h>

#include <fstream>

#include "config/config.hpp"
#include "support/scene.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json drag_scene(const std::string& gas) {
  json doc = granula::test::pellet_scene(1e-4, 10);
  doc["pipeline"] = json::array({{{"plugin", "gas.uniform"}, {"params", json::object()}},
                                 {{"plugin", "body.gravity"}, {"params", json::object()}},
                                 {{"plugin", "body.drag"}, {"params", {{"gas", gas}}}}});
  return doc;
}

std::string load_error(const json& doc) {
  try {
    granula::kernel::load_config_json(doc, "scene.json", "/tmp", {}, granula::test::registry());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParamReferences, AnInstanceOfTheRightRoleIsAccepted) { EXPECT_EQ(load_error(drag_scene("gas.uniform")), ""); }

TEST(ParamReferences, AMisspelledInstanceGetsItsPointerAndASuggestion) {
  const std::string e = load_error(drag_scene("gas.unifrm"));
  EXPECT_NE(e.find("/pipeline/2/params/gas: no pipeline instance named \"gas.unifrm\"; did you mean \"gas.uniform\"?"),
            std::string::npos)
      << e;
}

TEST(ParamReferences, AnInstanceOfAnotherRoleIsRefused) {
  const std::string e = load_error(drag_scene("body.gravity"));
  EXPECT_NE(e.find("/pipeline/2/params/gas: \"body.gravity\" is a body_force plugin, expected a gas_field plugin"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("\"gas.uniform\""), std::string::npos) << e;  // the candidates are listed
}

TEST(ParamReferences, RelativeInputPathsResolveAgainstTheConfigFolder) {
  // gas.rz_grid's `file` is marked x-path: run from any working directory,
  // the config's own folder is where a relative file is looked for.
  const auto dir = granula::test::scratch_dir("paths");
  fs::create_directories(dir / "fields");
  std::ofstream(dir / "fields" / "g.csv") << "r,z,u_r,u_theta,u_z,dp_dr,dp_dz\n"
                                              "0,0,0,0,1,0,0\n1,0,0,0,1,0,0\n0,1,0,0,1,0,0\n1,1,0,0,1,0,0\n";
  json doc = granula::test::pellet_scene(1e-4, 10);
  doc["pipeline"] = json::array({{{"plugin", "gas.rz_grid"}, {"params", {{"file", "fields/g.csv"}}}}});
  std::ofstream(dir / "scene.json") << doc.dump();
  const auto c = granula::kernel::load_config(dir / "scene.json", {}, granula::test::registry());
  const fs::path resolved = c.doc["pipeline"][0]["params"]["file"].get<std::string>();
  EXPECT_TRUE(resolved.is_absolute());
  EXPECT_TRUE(fs::equivalent(resolved, dir / "fields" / "g.csv"));
  // An absolute path is kept as it is.
  doc["pipeline"][0]["params"]["file"] = (dir / "fields" / "g.csv").string();
  const auto c2 = granula::kernel::load_config_json(doc, "scene.json", "/elsewhere", {}, granula::test::registry());
  EXPECT_EQ(c2.doc["pipeline"][0]["params"]["file"], (dir / "fields" / "g.csv").string());
}

TEST(FieldDeclarations, TheProvidersInitialValueCountsWhateverThePipelineOrder) {
  // The capillary law requires liquid_volume, liquid.bridges provides it with
  // initial_liquid_volume. With the requirer first in the pipeline, the field
  // used to keep the requirer's 0 and the config's liquid was silently lost.
  json doc = granula::test::pellet_scene(1e-5, 1);
  doc["particles"] = json::array({{{"type", "fill"}, {"species", "p"}, {"count", 5}, {"arrangement", "lattice"},
                                   {"region", {{"type", "box"}, {"min", {-0.05, -0.05, -0.05}}, {"max", {0.05, 0.05, 0.05}}}}}});
  doc["pipeline"] = json::array(
      {{{"plugin", "liquid.capillary_israelachvili"}, {"params", {{"surface_tension", 0.07575}, {"contact_angle", 28.65}}}},
       {{"plugin", "liquid.bridges"}, {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", 3e-10}}}}});
  const auto dir = granula::test::scratch_dir("order");
  auto sim = granula::test::build(doc, dir);
  auto& s = sim->store();
  const auto field = s.find_scalar("liquid_volume");
  ASSERT_TRUE(field.valid());
  ASSERT_EQ(s.size(), 5u);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s.scalar(field)[i], 3e-10) << i;
}
