// SPDX-License-Identifier: MIT
// sensor.speed_histogram: the bins (half-open, under- and overflow), prescribed
// speeds through a whole run (run_simulation, as `granula run` does), the time
// window with particles accelerating under gravity, and bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "contact_common/testing/descriptor_checks.hpp"
#include "sensor_common/testing/sensor_testing.hpp"
#include "sensor_speed_histogram/histogram.hpp"
#include "sim/run.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;
namespace st = granula::sensor::testing;

constexpr double kRadius = 2.1e-3;

json histogram(json params) { return {{"plugin", "sensor.speed_histogram"}, {"params", params}}; }

// Material without elastic constants: no contact law, no time-step limit.
json free_scene(double dt, std::uint64_t steps, double interval) {
  json doc = granula::test::pellet_scene(dt, steps);
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", 2922.0}}});
  doc["output"] = {{"interval", interval}};
  return doc;
}

}  // namespace

TEST(Histogram, BinsAreHalfOpenWithUnderAndOverflow) {
  granula::sensor::Histogram h({0.5, 1.0, 2.0});
  for (const double v : {0.0, 0.49, 0.5, 0.99, 1.0, 1.5, 2.0, 7.0, std::nan("")}) h.add(v);
  EXPECT_EQ(h.underflow(), 2u);  // 0, 0.49
  EXPECT_EQ(h.bin(0), 2u);       // 0.5, 0.99: [0.5, 1)
  EXPECT_EQ(h.bin(1), 2u);       // 1.0, 1.5: [1, 2)
  EXPECT_EQ(h.overflow(), 3u);   // 2.0, 7, NaN
  EXPECT_EQ(h.total(), 9u);
  const auto e = granula::sensor::Histogram::equal_edges(3, 0.3);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e.front(), 0.0);
  EXPECT_EQ(e.back(), 0.3);  // exactly max_speed, whatever 3 * (0.3 / 3) rounds to
  EXPECT_THROW(granula::sensor::Histogram::check_edges({0.0, 1.0, 1.0}, "edges"), std::invalid_argument);
  EXPECT_THROW(granula::sensor::Histogram::check_edges({1.0}, "edges"), std::invalid_argument);
}

TEST(SpeedHistogram, PrescribedSpeedsLandInTheirBinsThroughAWholeRun) {
  // 11 particles without forces, speeds 0.05, 0.15, ..., 0.95 m/s (one per
  // bin of 10 on [0, 1)), and 1.5 m/s (overflow), in various directions, plus
  // one at exactly 0.5 m/s, an edge: it belongs to [0.5, 0.6). Output every
  // 0.01 s for 0.04 s; window [0.01, 0.03]: 3 output times.
  const auto dir = granula::test::scratch_dir("run");
  std::vector<granula::test::Particle> ps;
  const Vec3 dirs[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6, 0.8, 0}, {0, -0.6, 0.8}};
  for (int k = 0; k < 10; ++k) {
    const double v = 0.05 + 0.1 * k;
    ps.push_back({{-0.05 + 0.01 * k, -0.05, -0.05}, v * dirs[k % 5], {}, kRadius});
  }
  ps.push_back({{0.05, 0.05, 0.05}, {-1.5, 0, 0}, {}, kRadius});
  ps.push_back({{0.0, 0.05, -0.05}, {0.5, 0, 0}, {}, kRadius});
  granula::test::write_particles_csv(dir / "p.csv", ps);
  json doc = free_scene(1e-4, 400, 0.01);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array({histogram({{"bins", 10}, {"max_speed", 1.0}, {"start", 0.01}, {"stop", 0.03}})});
  const auto config = granula::kernel::load_config_json(doc, "<test>", dir, {}, granula::test::registry());
  granula::kernel::RunOptions options;
  options.out_dir = dir / "out";
  options.threads = 1;
  options.progress = false;
  ASSERT_EQ(granula::kernel::run_simulation(config, options, granula::test::registry()), 0);

  const auto f = st::read_csv(dir / "out" / "speed_histogram.csv");
  ASSERT_EQ(f.rows.size(), 11u);  // 10 bins and the overflow row
  ASSERT_EQ(f.comments.size(), 1u);
  EXPECT_NE(f.comments[0].find("samples=36 "), std::string::npos) << f.comments[0];  // 12 particles x 3 times
  EXPECT_NE(f.comments[0].find("output_times=3 "), std::string::npos) << f.comments[0];
  EXPECT_NE(f.comments[0].find("window=[0.01, 0.03] s"), std::string::npos) << f.comments[0];
  double fractions = 0.0;
  for (std::size_t k = 0; k < 11; ++k) {
    const auto& r = f.rows[k];
    const double expected = k == 5 ? 6 : 3;  // [0.5, 0.6) holds 0.55 and the edge 0.5
    EXPECT_EQ(r[f.column("count")], expected) << "row " << k;
    EXPECT_DOUBLE_EQ(r[f.column("fraction")], expected / 36.0);
    fractions += r[f.column("fraction")];
    if (k < 10) {
      EXPECT_NEAR(r[f.column("bin_low")], 0.1 * k, 1e-15);
      EXPECT_NEAR(r[f.column("probability_density")], expected / 36.0 / 0.1, 1e-12);
    }
  }
  // The overflow row: from max_speed to infinity, no density.
  EXPECT_EQ(f.rows[10][f.column("bin_low")], 1.0);
  EXPECT_TRUE(std::isinf(f.rows[10][f.column("bin_high")]));
  EXPECT_TRUE(std::isnan(f.rows[10][f.column("probability_density")]));
  // 12 fractions of k/36 each rounded by half an ulp: 1e-15.
  EXPECT_NEAR(fractions, 1.0, 1e-15);
  // The kernel's files are there and untouched by the sensor; no temporary file left.
  for (const char* name : {"summary.json", "timeseries.csv", "resolved_config.json", "particles_final.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;
  st::expect_no_temporary_files(dir / "out");
}

TEST(SpeedHistogram, OnlyOutputTimesInTheWindowCountAndTheFileAppearsWhenItCloses) {
  // Particles at rest under gravity: at output time t_k = 0.01 k s the speed
  // is g t_k (Verlet is exact for a constant force, up to rounding), so each
  // output time fills its own bin of width 0.0245 m/s: t_k lands in bin
  // floor(g t_k / 0.0245) = 4k. Window [0.015, 0.035]: t = 0.02 and 0.03 only.
  const auto dir = granula::test::scratch_dir("window");
  granula::test::write_particles_csv(dir / "p.csv",
                                     {{{0, 0, 0.05}, {}, {}, kRadius}, {{0.02, 0, 0.05}, {}, {}, kRadius}});
  json doc = free_scene(1e-4, 500, 0.01);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
                                 histogram({{"bins", 20}, {"max_speed", 0.49}, {"start", 0.015}, {"stop", 0.035}})});
  auto sim = granula::test::build(doc, dir);
  const auto file = dir / "out" / "speed_histogram.csv";
  std::filesystem::create_directories(dir / "out");
  std::int32_t frame = 0;
  sim->write_outputs(frame++, false);
  for (int s = 1; s <= 500; ++s) {
    sim->step();
    if (s % 100 != 0) continue;
    sim->write_outputs(frame++, false);
    // Written at the first output time after stop (t = 0.04), not before.
    EXPECT_EQ(std::filesystem::exists(file), sim->time() > 0.035) << sim->time();
  }
  const auto before_finish = std::filesystem::last_write_time(file);
  sim->write_outputs(frame, true);
  EXPECT_EQ(std::filesystem::last_write_time(file), before_finish);  // not rewritten at finish
  const auto f = st::read_csv(file);
  ASSERT_EQ(f.rows.size(), 21u);
  for (std::size_t k = 0; k < 21; ++k)
    EXPECT_EQ(f.rows[k][f.column("count")], (k == 8 || k == 12) ? 2.0 : 0.0) << "bin " << k;
  EXPECT_NE(f.comments[0].find("samples=4 (particle speeds) output_times=2 "), std::string::npos) << f.comments[0];
}

TEST(SpeedHistogram, ExplicitEdgesWithAnUnderflowRow) {
  // Edges from 0.2: speeds below it are counted in a first row [0, 0.2).
  const auto dir = granula::test::scratch_dir("edges");
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, 0}, {0.1, 0, 0}, {}, kRadius},
                                                     {{0.02, 0, 0}, {0.3, 0, 0}, {}, kRadius},
                                                     {{0.04, 0, 0}, {0.0, 0.7, 0}, {}, kRadius}});
  json doc = free_scene(1e-4, 10, 1e-3);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array({histogram({{"edges", {0.2, 0.5, 1.0}}, {"file", "speeds/h.csv"}})});
  auto sim = granula::test::build(doc, dir);
  sim->write_outputs(0, false);
  sim->write_outputs(1, true);
  const auto f = st::read_csv(dir / "out" / "speeds" / "h.csv");
  ASSERT_EQ(f.rows.size(), 4u);
  const std::vector<std::vector<double>> expected = {{0.0, 0.2, 1}, {0.2, 0.5, 1}, {0.5, 1.0, 1}};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(f.rows[k][c], expected[k][c]) << k << "," << c;
  EXPECT_EQ(f.rows[3][f.column("count")], 0.0);  // overflow
}

TEST(SpeedHistogram, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  st::expect_refused(histogram({{"bins", 0}, {"max_speed", 1.0}}), dir, {"/pipeline/0/params/bins"});
  st::expect_refused(histogram({{"bins", 10}, {"max_speed", -1.0}}), dir, {"/pipeline/0/params/max_speed"});
  st::expect_refused(histogram({{"edges", {0.0, -1.0}}}), dir, {"/pipeline/0/params/edges/1"});
  st::expect_refused(histogram({{"edges", {0.0, 1.0, 0.5}}}), dir,
                     {"/pipeline/0/params", "params/edges/2", "increase"});
  st::expect_refused(histogram({{"edges", {0.0, 1.0}}, {"bins", 5}}), dir,
                     {"/pipeline/0/params", "either edges or bins"});
  st::expect_refused(histogram({{"bins", 5}}), dir, {"/pipeline/0/params", "bins without max_speed"});
  st::expect_refused(histogram(json::object()), dir, {"/pipeline/0/params", "found neither"});
  st::expect_refused(histogram({{"bins", 5}, {"max_speed", 1.0}, {"file", "timeseries.csv"}}), dir,
                     {"/pipeline/0/params", "kernel's own"});
  st::expect_refused(histogram({{"bins", 5}, {"max_speed", 1.0}, {"file", "/tmp/x.csv"}}), dir,
                     {"/pipeline/0/params/file"});
  st::expect_refused(histogram({{"bins", 5}, {"max_speed", 1.0}, {"start", 1.0}, {"stop", 0.5}}), dir,
                     {"/pipeline/0/params", "must be >= start"});
  st::expect_refused(histogram({{"bins", 5}, {"max_speed", 1.0}, {"bin", 3}}), dir, {"/pipeline/0/params/bin"});
}

TEST(SpeedHistogram, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("sensor_speed_histogram", "sensor.speed_histogram",
                                                                 granula::kRoleWriter);
}
