// SPDX-License-Identifier: MIT
// source.droplet_nozzle through the real loop: the volume rate it delivers,
// capture by particles and wall cells, losses out of the domain, and the
// liquid balance of the whole wet run.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "config/config.hpp"
#include "spray_common/testing/spray_scene.hpp"
#include "support/scene.hpp"

namespace {

using nlohmann::json;
using granula::test::observable;
namespace st = granula::spray::testing;

constexpr double kDt = 2e-6;

// A nozzle 3 cm above the floor's centre spraying down, without gas.
json nozzle(double cone_angle, double rate, double diameter) {
  return {{"plugin", "source.droplet_nozzle"},
          {"params", {{"position", {0, 0, 0.03}}, {"axis", {0, 0, -1}}, {"cone_angle", cone_angle},
                      {"droplet_diameter", diameter}, {"speed", 35.0}, {"droplet_rate", rate}, {"seed", 3},
                      {"liquid", "water"}, {"drag", false}, {"pressure_gradient", false}}}};
}

}  // namespace

TEST(DropletNozzle, DeliversItsVolumeRateOntoAWall) {
  // No particles: every droplet lands on the floor disc, 3 cm below the tip
  // (0.86 ms of flight, 430 steps). Over 3000 steps (6 ms) at 0.8 droplets per
  // step the nozzle must have emitted floor(4e5 x 6e-3) = 2400 droplets of
  // pi d^3 / 6, i.e. its nominal rate within 1 % (here exactly, by the
  // counting in spray_rate.hpp), all of it on the wall or in flight.
  const auto dir = granula::test::scratch_dir("rate");
  json doc = st::resting_bed(dir, 0, 0.05, 0.06, kDt, 3000);
  doc["particles"] = json::array();
  doc["pipeline"].push_back(nozzle(60.0, 4e5, 2e-4));
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 3000) sim->step();
  const double v_drop = std::numbers::pi / 6.0 * 8e-12;
  const double injected = observable(*sim, "liquid_injected");
  EXPECT_NEAR(injected, 4e5 * v_drop * sim->time(), 0.01 * 4e5 * v_drop * sim->time());
  EXPECT_DOUBLE_EQ(injected, 2400 * v_drop);
  EXPECT_GT(observable(*sim, "droplet_hits_walls"), 1500.0);  // those emitted in the first 5.1 ms
  EXPECT_EQ(observable(*sim, "droplet_hits_particles"), 0.0);
  EXPECT_NEAR(observable(*sim, "liquid_on_walls") + observable(*sim, "liquid_in_flight"), injected, 1e-12 * injected);
  EXPECT_EQ(observable(*sim, "n_droplets") + observable(*sim, "droplet_hits_walls"), 2400.0);
}

TEST(DropletNozzle, LiquidBalanceClosesWithParticlesWallsAndLosses) {
  // A wide cone (150 degrees) over 25 pellets on a small floor disc: droplets
  // land on pellets, on the floor, and past its rim, where they fall out of
  // the domain and are lost. At every 100th step
  //   initial + injected = particles + bridges + walls + in flight + lost
  // to 1e-12 relative (the sums of a few thousand additions round at ~1e-16
  // each); all three outcomes must have happened.
  const auto dir = granula::test::scratch_dir("balance");
  json doc = st::resting_bed(dir, 5, 0.02, 0.03, kDt, 4000);
  doc["pipeline"].push_back(nozzle(150.0, 2e6, 2e-4));
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 4000) {
    sim->step();
    if (sim->step_index() % 100 == 0) {
      ASSERT_LT(st::balance_error(*sim), 1e-12) << "step " << sim->step_index();
    }
  }
  EXPECT_GT(observable(*sim, "droplet_hits_particles"), 100.0);
  EXPECT_GT(observable(*sim, "droplet_hits_walls"), 100.0);
  EXPECT_GT(observable(*sim, "droplets_lost"), 100.0);
  EXPECT_GT(observable(*sim, "liquid_on_particles") + observable(*sim, "liquid_in_bridges"), 0.0);
  // Every emitted droplet is accounted for exactly once.
  const double emitted = std::floor(2e6 * sim->time() + 1e-6);
  EXPECT_EQ(observable(*sim, "n_droplets") + observable(*sim, "droplet_hits_particles") +
                observable(*sim, "droplet_hits_walls") + observable(*sim, "droplets_lost"),
            emitted);
}

TEST(DropletNozzle, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  auto refused = [&](json entry) -> std::string {
    json doc = st::resting_bed(dir, 1, 0.02, 0.03, kDt, 10);
    doc["pipeline"].push_back(entry);
    try {
      granula::test::build(doc, dir);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  json unknown_liquid = nozzle(60.0, 4e5, 2e-4);
  unknown_liquid["params"]["liquid"] = "watr";
  EXPECT_NE(refused(unknown_liquid).find("/pipeline/3/params/liquid"), std::string::npos);
  EXPECT_NE(refused(unknown_liquid).find("did you mean \"water\""), std::string::npos) << refused(unknown_liquid);
  json negative = nozzle(60.0, 4e5, 2e-4);
  negative["params"]["droplet_diameter"] = -1e-4;
  EXPECT_NE(refused(negative).find("/pipeline/3/params/droplet_diameter"), std::string::npos);
  json typo = nozzle(60.0, 4e5, 2e-4);
  typo["params"]["sped"] = 30.0;
  EXPECT_NE(refused(typo).find("/pipeline/3/params/sped"), std::string::npos);
  json no_gas = nozzle(60.0, 4e5, 2e-4);
  no_gas["params"].erase("drag");
  const std::string msg = refused(no_gas);
  EXPECT_NE(msg.find("gas"), std::string::npos) << msg;
  json no_bridges = nozzle(60.0, 4e5, 2e-4);
  json doc = st::resting_bed(dir, 1, 0.02, 0.03, kDt, 10);
  doc["pipeline"].erase(2);  // liquid.bridges
  doc["pipeline"].push_back(no_bridges);
  try {
    granula::test::build(doc, dir);
    ADD_FAILURE() << "a nozzle without liquid.bridges was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("liquid_volume"), std::string::npos) << e.what();
  }
}
