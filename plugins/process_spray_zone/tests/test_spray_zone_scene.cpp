// SPDX-License-Identifier: MIT
// process.spray_zone through the real loop: the nozzle's rate, only particles
// inside the zone wet, the share rules, and liquid that waits for particles.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>

#include "spray_common/testing/spray_scene.hpp"

namespace {

using nlohmann::json;
namespace st = granula::spray::testing;
using granula::test::observable;

constexpr double kDt = 2e-6;

json zone_cone(double angle, json extra = json::object()) {
  json p = {{"zone", {{"type", "cone"}, {"apex", {0, 0, 0.03}}, {"axis", {0, 0, -1}}, {"angle", angle}, {"length", 0.04}}}};
  p.update(extra);
  return {{"plugin", "process.spray_zone"}, {"params", p}};
}

}  // namespace

TEST(SprayZone, DeliversTheNozzlesRateToRoundOff) {
  // The same droplet_rate and droplet_diameter as the nozzle it replaces: the
  // liquid injected over 2500 steps is the nozzle's to 1e-12 relative (both
  // count whole droplets by time; only the sums of additions round), and the
  // balance closes at every 100th step in both runs.
  const auto dir = granula::test::scratch_dir("rate");
  json with_nozzle = st::resting_bed(dir, 5, 0.05, 0.06, kDt, 2500);
  with_nozzle["pipeline"].push_back(st::reference_nozzle(4e5, 2e-4));
  json with_zone = st::resting_bed(dir, 5, 0.05, 0.06, kDt, 2500);
  with_zone["pipeline"].push_back(zone_cone(60.0, {{"droplet_rate", 4e5}, {"droplet_diameter", 2e-4}}));
  const double nozzle = st::injected_after(with_nozzle, dir, 2500);
  const double zone = st::injected_after(with_zone, dir, 2500);
  ASSERT_GT(nozzle, 0.0);
  EXPECT_NEAR(zone, nozzle, 1e-12 * nozzle);
}

TEST(SprayZone, OnlyParticlesInsideTheZoneShareItsLiquidEqually) {
  // A 20-degree cone from 3 cm above the centre reaches radius 5.3 mm at the
  // bed: of the 5 x 5 pellets (pitch 6.3 mm) only the centre one, and the four
  // at 6.3 mm are outside. Check by the cone's own inequality, independently.
  const auto dir = granula::test::scratch_dir("inside");
  json doc = st::resting_bed(dir, 5, 0.05, 0.06, kDt, 500);
  doc["pipeline"].push_back(zone_cone(20.0, {{"volume_rate", 1e-6}}));
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 500) sim->step();
  const auto& s = sim->store();
  const double cos_half = std::cos(10.0 * M_PI / 180.0);
  double wet = 0.0, first = -1.0;
  int n_inside = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const granula::Vec3 d = s.position[i] - granula::Vec3{0, 0, 0.03};
    const bool inside = -d.z >= cos_half * granula::norm(d);
    const double got = st::received(*sim, i);
    if (!inside) {
      EXPECT_EQ(got, 0.0) << "particle " << i << " outside the zone got liquid";
      continue;
    }
    ++n_inside;
    wet += got;
    if (first < 0) first = got;
    EXPECT_NEAR(got, first, 1e-12 * first) << "unequal shares";
  }
  EXPECT_EQ(n_inside, 1);
  EXPECT_NEAR(wet, 1e-6 * sim->time(), 1e-12 * 1e-6 * sim->time());
  EXPECT_EQ(observable(*sim, "spray_zone_particles"), 1.0);
}

TEST(SprayZone, ProjectedAreaSharesGoAsRadiusSquared) {
  // Two pellets in a box zone, of radii r and r/2: shares 4 : 1.
  const auto dir = granula::test::scratch_dir("area");
  json doc = st::resting_bed(dir, 0, 0.05, 0.06, kDt, 200);
  granula::test::write_particles_csv(dir / "two.csv", {{{-0.01, 0, 2.1e-3}, {}, {}, 2.1e-3}, {{0.01, 0, 1.05e-3}, {}, {}, 1.05e-3}});
  doc["species"][0]["radius_range"] = {1e-3, 2.1e-3};
  doc["species"][0].erase("radius");
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "two.csv"}, {"species", "p"}}});
  doc["pipeline"].push_back({{"plugin", "process.spray_zone"},
                             {"params", {{"zone", {{"type", "box"}, {"min", {-0.02, -0.01, 0}}, {"max", {0.02, 0.01, 0.01}}}},
                                         {"volume_rate", 1e-6}, {"share", "projected_area"}}}});
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 200) sim->step();
  const auto& s = sim->store();
  const std::size_t big = s.radius[0] > s.radius[1] ? 0 : 1;
  EXPECT_NEAR(st::received(*sim, big) / st::received(*sim, 1 - big), 4.0, 1e-12);
}

TEST(SprayZone, LiquidWaitsInAnEmptyZone) {
  // No particle in the zone: the liquid is in flight, none is lost.
  const auto dir = granula::test::scratch_dir("empty");
  json doc = st::resting_bed(dir, 2, 0.05, 0.06, kDt, 300);
  doc["pipeline"].push_back({{"plugin", "process.spray_zone"},
                             {"params", {{"zone", {{"type", "box"}, {"min", {0.03, 0.03, 0.03}}, {"max", {0.04, 0.04, 0.04}}}},
                                         {"volume_rate", 2e-6}}}});
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 300) sim->step();
  EXPECT_NEAR(observable(*sim, "liquid_in_flight"), 2e-6 * sim->time(), 1e-12 * 2e-6 * sim->time());
  EXPECT_EQ(observable(*sim, "liquid_on_particles"), 0.0);
  EXPECT_EQ(observable(*sim, "spray_zone_particles"), 0.0);
}
