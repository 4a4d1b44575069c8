// SPDX-License-Identifier: MIT
// liquid_params.hpp: exactly one source of a plugin's liquid properties (params
// "liquid" or the explicit keys), the messages that name the keys, and the
// named liquid read from the host.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "contact_common/testing/fake_host.hpp"
#include "liquid_common/liquid_params.hpp"

namespace gl = granula::liquid;
using nlohmann::json;

namespace {

// The message of liquid_name's refusal ("" if it accepts).
std::string refusal(const json& params) {
  try {
    gl::liquid_name(params, {"surface_tension", "contact_angle"});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(LiquidParams, TheNameOrEveryExplicitKey) {
  EXPECT_EQ(gl::liquid_name({{"liquid", "water"}, {"min_gap", 0}}, {"surface_tension", "contact_angle"}), "water");
  EXPECT_FALSE(
      gl::liquid_name({{"surface_tension", 0.07}, {"contact_angle", 30}}, {"surface_tension", "contact_angle"}));
  EXPECT_FALSE(gl::liquid_name({{"viscosity", 1e-3}}, {"viscosity"}));
}

TEST(LiquidParams, BothSourcesOrNeitherAreRefusedNamingTheKeys) {
  EXPECT_EQ(refusal({{"liquid", "water"}, {"surface_tension", 0.07}}),
            "params: give either liquid or surface_tension, not both (the liquid defines surface_tension)");
  EXPECT_EQ(refusal({{"liquid", "water"}, {"surface_tension", 0.07}, {"contact_angle", 30}}),
            "params: give either liquid or surface_tension and contact_angle, not both (the liquid defines "
            "surface_tension and contact_angle)");
  EXPECT_EQ(refusal({{"min_gap", 0}}),
            "params: give liquid (the name of an entry of /liquids) or surface_tension and contact_angle; found "
            "neither");
  EXPECT_EQ(refusal({{"contact_angle", 30}}),
            "params: missing surface_tension: give surface_tension and contact_angle, or liquid (the name of an "
            "entry of /liquids) instead");
  EXPECT_EQ(refusal({{"liquid", "water"}}), "");
}

TEST(LiquidParams, TheNamedLiquidComesFromTheHost) {
  granula::contact::testing::FakeSetup host;
  host.liquids["water"] = granula::LiquidProperties{1000.0, 0.07575, 1.01e-3, 28.65};
  const granula::LiquidProperties l = gl::named_liquid(host, "water");
  EXPECT_EQ(l.density, 1000.0);
  EXPECT_EQ(l.surface_tension, 0.07575);
  EXPECT_EQ(l.viscosity, 1.01e-3);
  EXPECT_EQ(l.contact_angle, 28.65);
  try {
    gl::named_liquid(host, "oil");
    ADD_FAILURE() << "an undefined liquid was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "params/liquid: no liquid \"oil\" in /liquids");
  }
}
