// SPDX-License-Identifier: MIT
// sensor.film_distribution: known liquid volumes and radii give Eq. 13's h0,
// sorted into a CDF that rises to 1; a drying, growing film is sampled at the
// first output time at or after each requested time; the file appears after
// the last one; the field is required; bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "contact_common/testing/descriptor_checks.hpp"
#include "sensor_common/testing/sensor_testing.hpp"
#include "support/scene.hpp"

namespace {

using nlohmann::json;
namespace st = granula::sensor::testing;

json film_sensor(json params) { return {{"plugin", "sensor.film_distribution"}, {"params", params}}; }

// Eq. 13 as printed, in long double: h0 = cbrt(3 (V_liq + 4/3 pi r^3) / (4 pi)) - r.
// The difference loses log10(r / h0) digits (up to 6 here) of the 19 of long
// double: good to ~1e-13 relative, against the sensor's ~1e-16 (film.hpp).
double eq13(double v_liq, double r) {
  const long double pi = std::numbers::pi_v<long double>, rl = r;
  return static_cast<double>(std::cbrt(3.0L * (v_liq + 4.0L / 3.0L * pi * rl * rl * rl) / (4.0L * pi)) - rl);
}

// Particles far apart (no bridge forms), radii from 1 to 3 mm, films from
// none to ~20 um, in no particular order; one volume twice (a tie in the CDF).
struct Pellet {
  double r, v_liq;
};
const std::vector<Pellet> kPellets = {{2.1e-3, 1e-9},  {1.0e-3, 0.0},   {3.0e-3, 1e-12}, {2.1e-3, 5e-11},
                                      {1.5e-3, 2e-10}, {2.5e-3, 5e-11}, {2.1e-3, 5e-11}, {1.2e-3, 3e-9}};

json scene(const std::filesystem::path& dir, std::uint64_t steps) {
  {
    std::ofstream f(dir / "p.csv");
    f.precision(17);
    f << "x,y,z,radius,liquid_volume\n";
    for (std::size_t k = 0; k < kPellets.size(); ++k)
      f << -0.08 + 0.02 * k << ",0,0," << kPellets[k].r << ',' << kPellets[k].v_liq << '\n';
  }
  json doc = granula::test::pellet_scene(1e-4, steps);
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", 2922.0}}});  // no contact law needed
  doc["species"] = json::array({{{"name", "p"}, {"material", "pellet"}, {"radius_range", {1e-3, 3e-3}}}});
  doc["output"] = {{"interval", 1e-3}};
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  return doc;
}

const json kBridges = {{"plugin", "liquid.bridges"}, {"params", {{"contact_angle", 28.65}}}};

// The analytic h0 of the store's particles now, sorted.
std::vector<double> expected_h0(granula::kernel::Simulation& sim) {
  auto& s = sim.store();
  const std::vector<double>& v = s.scalar(s.find_scalar("liquid_volume"));
  std::vector<double> h;
  for (std::size_t i = 0; i < s.size(); ++i) h.push_back(eq13(v[i], s.radius[i]));
  std::sort(h.begin(), h.end());
  return h;
}

}  // namespace

TEST(FilmDistribution, KnownVolumesGiveEq13AndACdfRisingToOne) {
  const auto dir = granula::test::scratch_dir("known");
  json doc = scene(dir, 20);
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array({kBridges, film_sensor({{"times", {0.0}}})});
  auto sim = granula::test::build(doc, dir);
  const std::vector<double> h = expected_h0(*sim);
  sim->write_outputs(0, false);  // t = 0: the only requested time, so the file is written now
  const auto f = st::read_csv(dir / "out" / "film_thickness_cdf.csv");
  ASSERT_EQ(f.rows.size(), kPellets.size());
  EXPECT_EQ(f.columns, (std::vector<std::string>{"requested_time", "time", "h0", "cdf"}));
  for (std::size_t k = 0; k < h.size(); ++k) {
    const auto& row = f.rows[k];
    // 1e-12 relative: the long-double reference's cancellation (above).
    EXPECT_NEAR(row[f.column("h0")], h[k], 1e-12 * h[k]) << k;
    EXPECT_EQ(row[f.column("cdf")], static_cast<double>(k + 1) / kPellets.size());
    if (k > 0) {
      EXPECT_GE(row[f.column("h0")], f.rows[k - 1][f.column("h0")]);
      EXPECT_GT(row[f.column("cdf")], f.rows[k - 1][f.column("cdf")]);
    }
  }
  EXPECT_EQ(f.rows.front()[f.column("h0")], 0.0);  // the dry particle
  EXPECT_EQ(f.rows.back()[f.column("cdf")], 1.0);
  // Thin films are not lost to cancellation: 1e-12 m^3 on 3 mm is ~8.8 nm.
  EXPECT_NEAR(f.rows[1][f.column("h0")], 1e-12 / (4 * std::numbers::pi * 9e-6), 1e-3 * 8.8e-9);
  st::expect_no_temporary_files(dir / "out");
}

TEST(FilmDistribution, EachTimeIsSampledAtTheFirstOutputTimeAtOrAfterIt) {
  // The films dry (1e-9 kg/s per particle, clipped at zero) and leave a coating
  // that grows the radius (loading 0.4), so h0 changes from output to output.
  // Outputs every 1 ms up to 6 ms, the run ends at 6.5 ms. Requested: 0;
  // 2.5 ms (sampled at the 3 ms output); 6.2 ms (sampled at the end of the
  // run, finish()); 1 s (never reached).
  const auto dir = granula::test::scratch_dir("times");
  json doc = scene(dir, 65);
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array(
      {kBridges,
       {{"plugin", "process.coating_drying"},
        {"params",
         {{"drying_rate", 1e-9}, {"wall_drying_rate", 0.0}, {"loading_coefficient", 0.4}, {"liquid_density", 1000.0}}}},
       film_sensor({{"times", {0.0, 2.5e-3, 6.2e-3, 1.0}}})});
  auto sim = granula::test::build(doc, dir);
  const auto file = dir / "out" / "film_thickness_cdf.csv";
  std::vector<std::vector<double>> expected;
  expected.push_back(expected_h0(*sim));
  std::int32_t frame = 0;
  sim->write_outputs(frame++, false);
  for (int s = 1; s <= 65; ++s) {
    sim->step();
    if (s == 30) expected.push_back(expected_h0(*sim));
    if (s % 10 == 0) sim->write_outputs(frame++, false);
  }
  EXPECT_FALSE(std::filesystem::exists(file));  // 1 s is still to come
  expected.push_back(expected_h0(*sim));
  sim->write_outputs(frame, true);
  const auto f = st::read_csv(file);
  const std::size_t n = kPellets.size();
  ASSERT_EQ(f.rows.size(), 3 * n);
  const double requested[] = {0.0, 2.5e-3, 6.2e-3}, sampled[] = {0.0, 3e-3, 6.5e-3};
  for (std::size_t b = 0; b < 3; ++b) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto& row = f.rows[b * n + k];
      EXPECT_EQ(row[f.column("requested_time")], requested[b]);
      EXPECT_NEAR(row[f.column("time")], sampled[b], 1e-15);
      EXPECT_NEAR(row[f.column("h0")], expected[b][k], 1e-12 * expected[b][k]) << b << "," << k;
    }
  }
  // The samples really are of the later states: the films have dried.
  EXPECT_LT(f.rows[2 * n - 1][f.column("h0")], f.rows[n - 1][f.column("h0")]);
  EXPECT_LT(f.rows[3 * n - 1][f.column("h0")], f.rows[2 * n - 1][f.column("h0")]);
  ASSERT_EQ(f.comments.size(), 1u);
  EXPECT_NE(f.comments[0].find("requested 1 s not reached"), std::string::npos) << f.comments[0];
}

TEST(FilmDistribution, WithoutLiquidBridgesTheFieldIsMissing) {
  const auto dir = granula::test::scratch_dir("no_liquid");
  json doc = scene(dir, 10);
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array({film_sensor({{"times", {0.0}}})});
  try {
    granula::test::build(doc, dir);
    ADD_FAILURE() << "accepted a film sensor without a liquid";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("liquid_volume"), std::string::npos) << e.what();
  }
}

TEST(FilmDistribution, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  st::expect_refused(film_sensor(json::object()), dir, {"/pipeline/0/params", "times"});
  st::expect_refused(film_sensor({{"times", json::array()}}), dir, {"/pipeline/0/params/times"});
  st::expect_refused(film_sensor({{"times", {-1.0}}}), dir, {"/pipeline/0/params/times/0"});
  st::expect_refused(film_sensor({{"times", {1.0, 0.5}}}), dir, {"/pipeline/0/params", "params/times/1", "increase"});
  st::expect_refused(film_sensor({{"times", {1.0}}, {"file", "particles_final.csv"}}), dir,
                     {"/pipeline/0/params", "kernel's own"});
  st::expect_refused(film_sensor({{"times", {1.0}}, {"time", 1.0}}), dir, {"/pipeline/0/params/time"});
}

TEST(FilmDistribution, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("sensor_film_distribution", "sensor.film_distribution",
                                                                 granula::kRoleWriter);
}
