// SPDX-License-Identifier: MIT
// Per-plugin accounting through the real executable (issue 10, item 4): a dry
// scene that loads the liquid models shows them at zero force and warns; a wet
// one reports the bridges' dimensionless numbers; the table ends the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/granula_cli.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kSurfaceTension = 0.07575, kViscosity = 1.01e-3;  // the paper's water

using ::granula::test::slurp;

// A 5 x 5 square of pellets resting on a plane, neighbours touching, with the
// liquid models loaded; `film` is the liquid each pellet starts with (0: a dry
// scene). Contacts that last the whole run, so that every sampled step sees
// the contact law at work (a bed of bouncing particles touches the floor for
// a few steps in thousands, and a sample may miss all of them).
json pellets_with_liquid_models(double film) {
  json doc = json::parse(R"({
    "time": { "dt": 2e-6, "steps": 5000 },
    "domain": { "min": [-0.05, -0.05, -0.01], "max": [0.05, 0.05, 0.1] },
    "output": { "interval": 1e-4 },
    "materials": [ { "name": "m", "density": 2922, "youngs_modulus": 1.68e9, "poisson_ratio": 0.25 } ],
    "liquids": [ { "name": "water", "density": 1000, "surface_tension": 0.07575, "viscosity": 1.01e-3,
                   "contact_angle": 28.65 } ],
    "species": [ { "name": "p", "material": "m", "radius": 2.1e-3 } ],
    "walls": [ { "name": "floor", "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m" } ],
    "particles": [ { "type": "csv", "file": "square.csv", "species": "p" } ],
    "pipeline": [
      { "plugin": "body.gravity" },
      { "plugin": "contact.hertz_mindlin", "params": { "restitution": 0.73, "friction": 0.456 } },
      { "plugin": "liquid.bridges", "params": { "liquid": "water" } },
      { "plugin": "liquid.capillary_israelachvili", "params": { "liquid": "water" } },
      { "plugin": "liquid.viscous_lubrication", "params": { "liquid": "water" } }
    ]
  })");
  doc["pipeline"][2]["params"]["initial_liquid_volume"] = film;
  return doc;
}

struct RunResult {
  int exit_code;
  std::string err;
  json summary;
  fs::path out_dir;
};

RunResult run(const std::string& name, const json& doc) {
  const fs::path dir = ::granula::test::scratch_dir("accounting_", name);
  std::ofstream(dir / "scene.json") << doc.dump(2);
  std::ofstream square(dir / "square.csv");
  square << "x,y,z\n";
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) square << (a - 2) * 4.2e-3 << "," << (b - 2) * 4.2e-3 << "," << 2.1e-3 << "\n";
  square.close();
  const auto cli = ::granula::test::run_granula(
      "run " + (dir / "scene.json").string() + " --out " + (dir / "out").string() + " --threads 1 --quiet", dir);
  RunResult r{cli.exit_code, cli.err, json(), dir / "out"};
  if (fs::exists(dir / "out" / "summary.json")) r.summary = json::parse(slurp(dir / "out" / "summary.json"));
  return r;
}

}  // namespace

TEST(Accounting, ADryScenesLiquidModelsShowZeroForceAndAWarning) {
  const RunResult r = run("dry", pellets_with_liquid_models(0.0));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json& plugins = r.summary.at("plugins");
  // No film, no bridge, no force: exactly zero, not merely small.
  for (const char* name : {"liquid.capillary_israelachvili", "liquid.viscous_lubrication"}) {
    EXPECT_EQ(plugins.at(name).at("force_share").get<double>(), 0.0) << name;
    EXPECT_TRUE(plugins.at(name).at("below_min_force_share").get<bool>()) << name;
    EXPECT_NE(r.err.find("plugin " + std::string(name) + " (" + name + ") contributed 0.00 % of the force"), std::string::npos)
        << r.err;
  }
  // The contact law and gravity carry all of it; a process has no force share.
  const double contact = plugins.at("contact.hertz_mindlin").at("force_share").get<double>();
  const double gravity = plugins.at("body.gravity").at("force_share").get<double>();
  EXPECT_GT(contact, 0.0);
  EXPECT_GT(gravity, 0.0);
  EXPECT_NEAR(contact + gravity, 1.0, 1e-12);
  EXPECT_TRUE(plugins.at("liquid.bridges").at("force_share").is_null());
  EXPECT_FALSE(plugins.at("contact.hertz_mindlin").contains("below_min_force_share"));
  const json& accounting = r.summary.at("accounting");
  EXPECT_EQ(accounting.at("below_min_force_share"),
            json::array({"liquid.capillary_israelachvili", "liquid.viscous_lubrication"}));
  // Step 0 and one step in 100 on average, hashed (plugin_accounting.hpp):
  // about 50 of 5000, binomial sd 7, so [25, 75] holds whatever the hash.
  EXPECT_GE(accounting.at("force_samples").get<int>(), 25);
  EXPECT_LE(accounting.at("force_samples").get<int>(), 75);
  // The bridges' numbers are listed, never non-zero in a dry scene.
  EXPECT_EQ(accounting.at("dimensionless_numbers").at("bridge_stokes_number").at("rows").get<int>(), 0);
  // The table ends the run (--quiet keeps warnings, so the info table is absent there).
  EXPECT_EQ(r.err.find("accounting (wall time"), std::string::npos);
}

TEST(Accounting, TheThresholdIsConfigurable) {
  json doc = pellets_with_liquid_models(0.0);
  doc["run"]["accounting"] = {{"min_force_share", 0.0}};
  const RunResult r = run("no_warning", doc);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("contributed"), std::string::npos) << r.err;
  EXPECT_TRUE(r.summary.at("accounting").at("below_min_force_share").empty());
}

TEST(Accounting, AWetSceneReportsItsBridgesCapillaryAndStokesNumbers) {
  const RunResult r = run("wet", pellets_with_liquid_models(1e-9));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(r.summary.at("plugins").at("liquid.capillary_israelachvili").at("force_share").get<double>(), 1e-3);
  // Row by row in timeseries.csv, Ca = eta |u| / gamma (Eq. 16) of the mean
  // relative speed of the bridged pairs: the same product, so round-off only.
  std::istringstream csv(slurp(r.out_dir / "timeseries.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t ca_col = column("capillary_number"), speed_col = column("bridge_relative_speed"),
                    st_col = column("bridge_stokes_number");
  ASSERT_LT(ca_col, header.size());
  ASSERT_LT(speed_col, header.size());
  ASSERT_LT(st_col, header.size());
  double ca_sum = 0.0, st_sum = 0.0;
  int ca_rows = 0, st_rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    for (std::istringstream row(line); std::getline(row, line, ',');) v.push_back(std::stod(line));
    ASSERT_EQ(v.size(), header.size());
    EXPECT_NEAR(v[ca_col], kViscosity * v[speed_col] / kSurfaceTension, 1e-12 * v[ca_col]);
    if (v[ca_col] != 0.0) ca_sum += v[ca_col], ++ca_rows;
    if (v[st_col] != 0.0) st_sum += v[st_col], ++st_rows;
  }
  // summary.json's time means are over the rows where the number is non-zero.
  const json& numbers = r.summary.at("accounting").at("dimensionless_numbers");
  ASSERT_GT(ca_rows, 0);
  EXPECT_EQ(numbers.at("capillary_number").at("rows").get<int>(), ca_rows);
  EXPECT_EQ(numbers.at("bridge_stokes_number").at("rows").get<int>(), st_rows);
  // %.17g round-trips and the sums run in the same order: 1e-12 is round-off.
  EXPECT_NEAR(numbers.at("capillary_number").at("mean").get<double>(), ca_sum / ca_rows, 1e-12 * ca_sum / ca_rows);
  EXPECT_NEAR(numbers.at("bridge_stokes_number").at("mean").get<double>(), st_sum / st_rows, 1e-12 * st_sum / st_rows);
  EXPECT_FALSE(numbers.contains("bridge_relative_speed"));  // m/s, not a dimensionless number
}
