// SPDX-License-Identifier: MIT
// The liquid balance of a closed wet scene with the whole wet pipeline:
// bridges forming and breaking under capillary and viscous forces, the films
// drying and turning into coating. At every output,
//   on particles + in bridges + on walls + dried + lost = initial
// to 1e-12 relative (docs/liquid.md). Each transfer is exact or rounds by at
// most 2^-53 of the receiving volume (liquid_common/volume_rules.hpp,
// process_coating_drying/README.md); tens of thousands of events stay orders of
// magnitude below 1e-12, while one bridge lost or counted twice (~1e-3 of the
// total here) or a drying step applied twice would not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/scene.hpp"
#include "support/wet_pour.hpp"

namespace {

using nlohmann::json;

using granula::test::observable;

double balance(granula::kernel::Simulation& sim) {
  return observable(sim, "liquid_on_particles") + observable(sim, "liquid_in_bridges") +
         observable(sim, "liquid_on_walls") + observable(sim, "liquid_dried") + observable(sim, "liquid_lost");
}

// 300 pellets with the paper's water film poured onto a wet floor, with the
// paper's binder-like drying sped up 1e4 times so that films visibly dry and
// coat within the 14 ms simulated.
json wet_pour(const std::filesystem::path& dir, double loading) {
  json doc = granula::test::wet_pour_scene(dir);
  doc["pipeline"] = json::array(
      {{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
       {{"plugin", "contact.hertz_mindlin"},
        {"params", {{"restitution", 0.73}, {"friction", 0.456}, {"rolling_model", "none"}}}},
       {{"plugin", "liquid.bridges"},
        {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", 1e-9}, {"initial_wall_film_thickness", 5e-6}}}},
       {{"plugin", "liquid.capillary_israelachvili"}, {"params", {{"surface_tension", 0.07575}, {"contact_angle", 28.65}}}},
       {{"plugin", "liquid.viscous_lubrication"}, {"params", {{"viscosity", 1.01e-3}}}},
       {{"plugin", "process.coating_drying"},
        {"params", {{"drying_rate", 1.5e-5}, {"wall_drying_rate", 1e-3}, {"loading_coefficient", loading},
                    {"liquid_density", 1000.0}}}}});
  return doc;
}

}  // namespace

class WetBalance : public ::testing::TestWithParam<double> {};

TEST_P(WetBalance, LiquidIsConservedWithBridgesForcesAndDrying) {
  const double loading = GetParam();
  const auto dir = granula::test::scratch_dir("pour");
  auto sim = granula::test::build(wet_pour(dir, loading), dir);
  const double initial = balance(*sim);
  ASSERT_GT(initial, 0.0);
  double most = 0.0;
  for (int s = 0; s < granula::test::kWetPourSteps; ++s) {
    sim->step();
    if (s % 100 != 99) continue;
    most = std::max(most, observable(*sim, "n_bridges"));
    ASSERT_NEAR(balance(*sim), initial, 1e-12 * initial) << "step " << s;
  }
  EXPECT_GT(most, 100.0);
  EXPECT_GT(observable(*sim, "bridges_ruptured"), 100.0);
  // The drying really ran: a visible fraction of the liquid dried ...
  EXPECT_GT(observable(*sim, "liquid_dried"), 0.01 * initial);
  // ... and coated the particles as much as the loading coefficient says.
  if (loading > 0.0) EXPECT_GT(observable(*sim, "mean_dry_layer_thickness"), 0.0);
  else EXPECT_EQ(observable(*sim, "mean_dry_layer_thickness"), 0.0);
  EXPECT_EQ(observable(*sim, "liquid_lost"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Loading, WetBalance, ::testing::Values(0.0, 0.4, 1.0));
