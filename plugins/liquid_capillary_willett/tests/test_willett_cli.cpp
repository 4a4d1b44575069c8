// SPDX-License-Identifier: MIT
// liquid.capillary_willett through the real `granula` executable: bad input is
// refused with a message that names where, and nothing is written.
#include <gtest/gtest.h>

#include "liquid_capillary_common/testing/cli_refusals.hpp"

namespace lt = granula::liquid::testing;

TEST(WillettCli, ANonWettingContactAngleIsRefusedByTheSchema) {
  const auto scene = lt::scene_with(
      {{"plugin", "liquid.capillary_willett"}, {"params", {{"surface_tension", 0.07575}, {"contact_angle", 95}}}});
  const lt::CliResult r = lt::run_granula("willett_contact_angle_95", scene);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/pipeline/2/params/contact_angle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("95"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.json"), std::string::npos) << r.err;
  EXPECT_FALSE(r.wrote_output);
}

TEST(WillettCli, APipelineWithoutLiquidBridgesIsRefused) {
  const auto scene = lt::scene_with(
      {{"plugin", "liquid.capillary_willett"}, {"params", {{"surface_tension", 0.07575}, {"contact_angle", 28.65}}}});
  const lt::CliResult r = lt::run_granula("willett_without_bridges", scene);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("liquid_volume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("liquid.capillary_willett"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.json"), std::string::npos) << r.err;
  EXPECT_FALSE(r.wrote_output);
}
