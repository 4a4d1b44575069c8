// SPDX-License-Identifier: MIT
// sensor.solid_fraction_rz: the grid's coordinates and cell volumes, the
// sub-sampling points; a lattice of particles at rest gives the exact cell
// fractions (both assignments), a sphere on a layer boundary is split in
// halves by sub-sampling; a uniform random fill gives the mean fraction
// N V_p / V within its sampling error; the time window; bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "contact_common/testing/descriptor_checks.hpp"
#include "sensor_common/testing/sensor_testing.hpp"
#include "sensor_solid_fraction_rz/rz_grid.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;
namespace st = granula::sensor::testing;

constexpr double kRadius = 2.1e-3;
constexpr double kPi = std::numbers::pi;
const double kVp = 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;

json rz_sensor(json params) { return {{"plugin", "sensor.solid_fraction_rz"}, {"params", params}}; }

// Particles from a list, no forces (a material without elastic constants).
json scene(const std::filesystem::path& dir, const std::vector<granula::test::Particle>& ps, double dt,
           std::uint64_t steps) {
  granula::test::write_particles_csv(dir / "p.csv", ps);
  json doc = granula::test::pellet_scene(dt, steps);
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", 2922.0}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  return doc;
}

// Writer calls at t = 0 and every `every` steps, then finish().
void run_outputs(granula::kernel::Simulation& sim, int steps, int every) {
  std::int32_t frame = 0;
  sim.write_outputs(frame++, false);
  for (int s = 1; s <= steps; ++s) {
    sim.step();
    if (s % every == 0) sim.write_outputs(frame++, false);
  }
  sim.write_outputs(frame, true);
}

double fraction(const st::CsvFile& f, std::size_t row) { return f.rows[row][f.column("solid_fraction")]; }

}  // namespace

TEST(RzGrid, CoordinatesCellsAndVolumes) {
  // A tilted axis through an offset origin: r and z from the projection.
  granula::sensor::RzGrid g;
  g.origin = {1.0, 2.0, 3.0};
  g.axis = Vec3{1.0, 1.0, 0.0} / std::sqrt(2.0);
  g.r_max = 0.3;
  g.z_min = -0.1;
  g.z_max = 0.3;
  g.nr = 3;
  g.nz = 4;
  const Vec3 side = Vec3{0.0, 0.0, 1.0};                                    // perpendicular to the axis
  EXPECT_EQ(g.cell_of(g.origin + 0.25 * g.axis + 0.15 * side), 1 * 4 + 3);  // r 0.15: ring 1; z 0.25: layer 3
  EXPECT_EQ(g.cell_of(g.origin - 0.05 * g.axis + 0.05 * side), 0 * 4 + 0);
  EXPECT_EQ(g.cell_of(g.origin + 0.25 * g.axis + 0.31 * side), -1);  // r >= r_max
  EXPECT_EQ(g.cell_of(g.origin + 0.35 * g.axis), -1);                // z >= z_max
  EXPECT_EQ(g.cell_of(g.origin - 0.15 * g.axis), -1);                // z < z_min
  double total = 0.0;
  for (std::int32_t i = 0; i < 3; ++i)
    for (std::int32_t k = 0; k < 4; ++k) total += g.cell_volume(i, k);
  EXPECT_NEAR(total, kPi * 0.09 * 0.4, 1e-15);
  EXPECT_NEAR(g.cell_volume(2, 0), kPi * (0.09 - 0.04) * 0.1, 1e-16);
  // The sub-sampling points: 136 for m = 6, inside the unit sphere, centred.
  const auto q = granula::sensor::sphere_points(6);
  EXPECT_EQ(q.size(), 136u);
  Vec3 c;
  for (const Vec3& p : q) {
    EXPECT_LE(granula::norm2(p), 1.0);
    c += p;
  }
  EXPECT_NEAR(granula::norm(c), 0.0, 1e-13);
}

namespace {

// nr = 3 rings of 1 cm, nz = 2 layers of 1 cm about the z axis; cell (i, k)
// holds i + k + 1 particles, at its centre radius and height, at azimuths
// 0.7 rad apart (apart from each other; no forces act anyway).
std::vector<granula::test::Particle> lattice() {
  std::vector<granula::test::Particle> ps;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 2; ++k)
      for (int n = 0; n < i + k + 1; ++n) {
        const double r = 0.005 + 0.01 * i, phi = 0.7 * n, z = 0.005 + 0.01 * k;
        ps.push_back({{r * std::cos(phi), r * std::sin(phi), z}, {}, {}, kRadius});
      }
  return ps;
}

json lattice_grid(const std::string& assignment) {
  return {{"r_max", 0.03},  {"z_min", 0.0}, {"z_max", 0.02}, {"nr", 3}, {"nz", 2}, {"assignment", assignment},
          {"start", 0.001}, {"stop", 0.004}};
}

}  // namespace

TEST(SolidFractionRz, LatticeAtRestGivesTheExactCellFractions) {
  for (const std::string assignment : {"centre", "subsample"}) {
    const auto dir = granula::test::scratch_dir(assignment);
    json doc = scene(dir, lattice(), 1e-4, 60);
    doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
    doc["pipeline"] = json::array({rz_sensor(lattice_grid(assignment))});
    auto sim = granula::test::build(doc, dir);
    run_outputs(*sim, 60, 10);  // outputs at 0, 1, ..., 6 ms; the window keeps 1 to 4 ms
    const auto f = st::read_csv(dir / "out" / "solid_fraction_rz.csv");
    ASSERT_EQ(f.rows.size(), 6u);
    EXPECT_NE(f.comments[0].find("samples=4 "), std::string::npos) << f.comments[0];
    for (std::size_t row = 0; row < 6; ++row) {
      const int i = static_cast<int>(row / 2), k = static_cast<int>(row % 2);  // r outer, z inner
      EXPECT_NEAR(f.rows[row][f.column("r_low")], 0.01 * i, 1e-17);
      EXPECT_NEAR(f.rows[row][f.column("z_low")], 0.01 * k, 1e-17);
      const double v_cell = kPi * (std::pow(0.01 * (i + 1), 2) - std::pow(0.01 * i, 2)) * 0.01;
      // Each sphere lies inside its cell, so both assignments give n V_p / V_cell.
      // Rounding: centre adds n S <= 16 volumes (1e-14 relative); subsample
      // adds 136 shares of V_p / 136 for each, up to 2176 additions of half an
      // ulp each, 2.4e-13 (measured 4e-14): 1e-12.
      const double tolerance = assignment == "centre" ? 1e-14 : 1e-12;
      EXPECT_NEAR(fraction(f, row), (i + k + 1) * kVp / v_cell, tolerance * (i + k + 1) * kVp / v_cell)
          << assignment << " cell " << i << "," << k;
    }
    st::expect_no_temporary_files(dir / "out");
  }
}

TEST(SolidFractionRz, SubsamplingSplitsASphereOnALayerBoundaryInHalves) {
  // One sphere centred on the boundary between the two layers, at r = 1.5 cm.
  // The lattice is symmetric about the boundary plane and has no point on
  // it: 68 points on each side. Centre assignment puts it all in the upper
  // layer (cells are half-open).
  const std::vector<granula::test::Particle> one = {{{0.015, 0, 0.01}, {}, {}, kRadius}};
  const double v_cell = kPi * (0.02 * 0.02 - 0.01 * 0.01) * 0.01;
  for (const std::string assignment : {"centre", "subsample"}) {
    const auto dir = granula::test::scratch_dir(assignment);
    json doc = scene(dir, one, 1e-4, 10);
    doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
    doc["pipeline"] = json::array({rz_sensor(lattice_grid(assignment))});
    doc["pipeline"][0]["params"]["start"] = 0.0;
    auto sim = granula::test::build(doc, dir);
    run_outputs(*sim, 10, 10);
    const auto f = st::read_csv(dir / "out" / "solid_fraction_rz.csv");
    const double lower = fraction(f, 2), upper = fraction(f, 3);  // ring 1, layers 0 and 1
    if (assignment == "centre") {
      EXPECT_EQ(lower, 0.0);
      EXPECT_NEAR(upper, kVp / v_cell, 1e-14 * kVp / v_cell);
    } else {
      EXPECT_NEAR(lower, 0.5 * kVp / v_cell, 1e-14 * kVp / v_cell);
      EXPECT_NEAR(upper, 0.5 * kVp / v_cell, 1e-14 * kVp / v_cell);
    }
  }
}

TEST(SolidFractionRz, UniformRandomFillGivesTheMeanFractionWithinItsSamplingError) {
  // N = 2000 centres uniform in the grid's cylinder (r < 5 cm, 0 <= z < 4 cm;
  // overlapping, no forces), a fixed seed. Cells: nr = 5, nz = 4.
  // Centre assignment: every particle's volume is in some cell, so
  //   sum_i phi_i V_i = N V_p exactly (to rounding, 1e-12),
  // and the unweighted mean over the C cells, m = (1/C) sum phi_i, has
  // expectation N V_p / V and, the counts being multinomial with p_i = V_i/V,
  //   Var(m) = (V_p^2 N / C^2) (sum_i 1/(V V_i) - C^2/V^2).
  // 4 sigma: a correct sensor fails with probability 6e-5 over seeds; the seed
  // is fixed, so the test is deterministic. A sensor that dropped one ring or
  // used r dr instead of the annulus' volume would be off by far more.
  const int n = 2000, nr = 5, nz = 4;
  const double r_max = 0.05, z_max = 0.04;
  std::mt19937_64 rng(20240611);
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<granula::test::Particle> ps;
  for (int p = 0; p < n; ++p) {
    const double r = r_max * std::sqrt(uniform()), phi = 2.0 * kPi * uniform(), z = z_max * uniform();
    ps.push_back({{r * std::cos(phi), r * std::sin(phi), z}, {}, {}, kRadius});
  }
  for (const std::string assignment : {"centre", "subsample"}) {
    const auto dir = granula::test::scratch_dir(assignment);
    json doc = scene(dir, ps, 1e-4, 10);
    doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
    doc["pipeline"] = json::array({rz_sensor(
        {{"r_max", r_max}, {"z_min", 0.0}, {"z_max", z_max}, {"nr", nr}, {"nz", nz}, {"assignment", assignment}})});
    auto sim = granula::test::build(doc, dir);
    run_outputs(*sim, 10, 5);  // 3 samples of the same state
    const auto f = st::read_csv(dir / "out" / "solid_fraction_rz.csv");
    ASSERT_EQ(f.rows.size(), static_cast<std::size_t>(nr * nz));
    const double v_region = kPi * r_max * r_max * z_max;
    double weighted = 0.0, mean = 0.0, inverse_volumes = 0.0;
    for (std::size_t row = 0; row < f.rows.size(); ++row) {
      const double r0 = f.rows[row][f.column("r_low")], r1 = f.rows[row][f.column("r_high")];
      const double v_cell =
          kPi * (r1 * r1 - r0 * r0) * (f.rows[row][f.column("z_high")] - f.rows[row][f.column("z_low")]);
      weighted += fraction(f, row) * v_cell;
      mean += fraction(f, row) / (nr * nz);
      inverse_volumes += 1.0 / (v_region * v_cell);
    }
    const double c = nr * nz;
    const double sigma = std::sqrt(kVp * kVp * n / (c * c) * (inverse_volumes - c * c / (v_region * v_region)));
    const double expected = n * kVp / v_region;
    if (assignment == "centre") {
      EXPECT_NEAR(mean, expected, 4.0 * sigma);
      EXPECT_NEAR(weighted, n * kVp, 1e-12 * n * kVp);
    } else {
      // Not N V_p / V here: the parts of spheres outside the cylinder are lost
      // (measured 3 % low, 1.7 sigma); volume conservation is the check.
      // Sub-sampled spheres that cross the cylinder's surface leave part of
      // their volume outside, which the '#' line reports per sample: inside +
      // outside = N V_p. The outside share is a few percent here (spheres of
      // 2 mm in a 5 cm cylinder), read back from the line's 17 digits.
      const std::string& line = f.comments[0];
      const auto at = line.find("per sample ");
      ASSERT_NE(at, std::string::npos) << line;
      const double outside = std::stod(line.substr(at + 11));
      EXPECT_GT(outside, 0.0);
      EXPECT_NEAR(weighted + outside, n * kVp, 1e-12 * n * kVp);
    }
    std::printf("%s: mean %.5f, expected %.5f, sigma %.5f\n", assignment.c_str(), mean, expected, sigma);
  }
}

TEST(SolidFractionRz, OnlyOutputTimesInTheWindowCount) {
  // One particle on the axis rising at 1 m/s through four layers of 5 mm:
  // at output times 0, 5, 10, 15, 20 ms it is in layers 0, 1, 2, 3 and above.
  // The window [4, 16] ms keeps 5, 10 and 15 ms: a third of the time in each
  // of layers 1-3, none in layer 0; the file is written at 20 ms, when the
  // window closes.
  const auto dir = granula::test::scratch_dir("window");
  json doc = scene(dir, {{{0, 0, 0.0025}, {0, 0, 1.0}, {}, kRadius}}, 1e-4, 200);
  doc["run"]["require_contact_law"] = false;  // the sensor alone: particles meant not to interact
  doc["pipeline"] = json::array({rz_sensor(
      {{"r_max", 0.01}, {"z_min", 0.0}, {"z_max", 0.02}, {"nr", 1}, {"nz", 4}, {"start", 0.004}, {"stop", 0.016}})});
  auto sim = granula::test::build(doc, dir);
  const auto file = dir / "out" / "solid_fraction_rz.csv";
  std::int32_t frame = 0;
  sim->write_outputs(frame++, false);
  for (int s = 1; s <= 200; ++s) {
    sim->step();
    if (s % 50 != 0) continue;
    sim->write_outputs(frame++, false);
    EXPECT_EQ(std::filesystem::exists(file), s >= 200) << s;
  }
  const auto f = st::read_csv(file);
  const double v_cell = kPi * 0.01 * 0.01 * 0.005;
  EXPECT_EQ(fraction(f, 0), 0.0);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_NEAR(fraction(f, k), kVp / v_cell / 3.0, 1e-14) << k;
  EXPECT_NE(f.comments[0].find("samples=3 "), std::string::npos) << f.comments[0];
}

TEST(SolidFractionRz, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  const json good = {{"r_max", 0.1}, {"z_min", 0.0}, {"z_max", 0.1}, {"nr", 4}, {"nz", 4}};
  const auto with = [&](const char* key, json value) {
    json p = good;
    p[key] = value;
    return rz_sensor(p);
  };
  st::expect_refused(with("axis", {0.0, 0.0, 0.0}), dir, {"/pipeline/0/params", "params/axis", "non-zero"});
  st::expect_refused(with("axis", {0.0, 1.0}), dir, {"/pipeline/0/params/axis"});
  st::expect_refused(with("z_max", -0.1), dir, {"/pipeline/0/params", "params/z_max", "> z_min"});
  st::expect_refused(with("nr", 0), dir, {"/pipeline/0/params/nr"});
  st::expect_refused(with("r_max", 0.0), dir, {"/pipeline/0/params/r_max"});
  st::expect_refused(with("assignment", "volume"), dir, {"/pipeline/0/params/assignment"});
  st::expect_refused(with("subsample_resolution", 1), dir, {"/pipeline/0/params/subsample_resolution"});
  st::expect_refused(with("file", "resolved_config.json"), dir, {"/pipeline/0/params", "kernel's own"});
  st::expect_refused(with("stop", -1.0), dir, {"/pipeline/0/params/stop"});
  st::expect_refused(with("r_min", 0.0), dir, {"/pipeline/0/params/r_min"});
  json missing = good;
  missing.erase("nz");
  st::expect_refused(rz_sensor(missing), dir, {"/pipeline/0/params", "nz"});
}

TEST(SolidFractionRz, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("sensor_solid_fraction_rz", "sensor.solid_fraction_rz",
                                                                 granula::kRoleWriter);
}
