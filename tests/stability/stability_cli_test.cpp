// SPDX-License-Identifier: MIT
// A run the stability guard stops, through the granula executable: exit code
// 3, summary.json "failed" with the failure object the study tool reads, the
// failing state in particles_failed.csv (no particles_final.csv), and every
// file written up to then complete. A plugin error in the loop leaves the same
// output with "kind": "error" and exit code 1.
#include <gtest/gtest.h>

#include <cmath>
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

using Result = ::granula::test::CliResult;
using ::granula::test::slurp;

fs::path scratch(const std::string& name) { return ::granula::test::scratch_dir("stability_cli_", name); }

Result run_cli(const std::string& args, const fs::path& dir) { return ::granula::test::run_granula(args, dir); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::size_t fields(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

// Every row of a CSV file has the header's number of columns.
void expect_complete_csv(const fs::path& file) {
  const auto rows = lines(slurp(file));
  ASSERT_FALSE(rows.empty()) << file;
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_EQ(fields(rows[k]), fields(rows[0])) << file << " row " << k;
}

// A head-on pair of pellets at 5 m/s, written every 10 steps by writer.vtk.
json impact_scene(double dt) {
  json scene = json::parse(R"({
    "time": { "steps": 400 },
    "domain": { "min": [-0.05, -0.05, -0.05], "max": [0.05, 0.05, 0.05] },
    "materials": [ { "name": "m", "density": 2922, "youngs_modulus": 1.68e9, "poisson_ratio": 0.25 } ],
    "species": [ { "name": "p", "material": "m", "radius": 2.1e-3 } ],
    "particles": [ { "type": "csv", "file": "p.csv", "species": "p" } ],
    "pipeline": [
      { "plugin": "contact.hertz_mindlin", "name": "contact", "params": { "restitution": 0.73, "friction": 0.5 } },
      { "plugin": "writer.vtk" }
    ]
  })");
  scene["time"]["dt"] = dt;
  scene["output"] = {{"interval", 10 * dt}};
  return scene;
}

void write_scene(const fs::path& dir, const json& scene) {
  std::ofstream(dir / "p.csv")
      << "x,y,z,vx,vy,vz,radius\n-0.0021005,0,0,2.5,0,0,2.1e-3\n0.0021005,0,0,-2.5,0,0,2.1e-3\n";
  std::ofstream(dir / "scene.json") << scene.dump(2);
}

// What a failed run must leave behind, whatever failed.
void expect_failed_run_output(const fs::path& out, const json& summary) {
  EXPECT_EQ(summary.at("status"), "failed");
  EXPECT_TRUE(summary.at("error").is_string());
  for (const char* key : {"steps", "simulated_time", "wall_time_s", "n_particles", "plugins"})
    EXPECT_TRUE(summary.contains(key)) << "the usual fields too: " << key;
  EXPECT_TRUE(fs::exists(out / "particles_failed.csv"));
  EXPECT_FALSE(fs::exists(out / "particles_final.csv"));
  EXPECT_EQ(lines(slurp(out / "particles_failed.csv")).at(0).rfind("id,species,x,y,z,vx,vy,vz", 0), 0u);
  expect_complete_csv(out / "timeseries.csv");
  expect_complete_csv(out / "contacts.csv");
  expect_complete_csv(out / "particles_failed.csv");
  // writer.vtk finished: the collection is closed and names existing frames.
  const std::string pvd = slurp(out / "vtk" / "particles.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << pvd;
  std::size_t at = 0, frames = 0;
  while ((at = pvd.find("file=\"", at)) != std::string::npos) {
    at += 6;
    const std::string file = pvd.substr(at, pvd.find('"', at) - at);
    EXPECT_TRUE(fs::exists(out / "vtk" / file)) << file;
    ++frames;
  }
  EXPECT_GE(frames, 1u);
}

}  // namespace

TEST(StabilityCli, GuardTripExitsWith3AndWritesTheFailure) {
  const fs::path dir = scratch("trip");
  const double dt = 3e-5;  // the Hertz contact at 5 m/s lasts 43 us: past Verlet's limit
  write_scene(dir, impact_scene(dt));
  const Result r =
      run_cli("run " + (dir / "scene.json").string() + " --out " + (dir / "out").string() + " --quiet", dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("error: stability guard: "), std::string::npos) << r.err;
  const fs::path out = dir / "out";
  const json summary = json::parse(slurp(out / "summary.json"));
  expect_failed_run_output(out, summary);
  const json& f = summary.at("failure");
  EXPECT_EQ(f.at("kind"), "stability");
  EXPECT_TRUE(f.at("check") == "overlap" || f.at("check") == "energy_growth") << f.dump();
  EXPECT_EQ(f.at("particles").size(), 2u);
  EXPECT_TRUE(f.at("wall").is_null());
  EXPECT_EQ(f.at("plugin"), "contact");
  EXPECT_DOUBLE_EQ(f.at("dt").get<double>(), dt);
  EXPECT_LT(f.at("suggested_dt").get<double>(), dt);
  EXPECT_GT(f.at("suggested_dt").get<double>(), 0.0);
  const auto step = f.at("step").get<std::uint64_t>();
  EXPECT_NEAR(f.at("time").get<double>(), static_cast<double>(step) * dt, 1e-12);
  EXPECT_EQ(summary.at("error").get<std::string>().rfind("stability guard: ", 0), 0u);
  // The failing step's row is the last one of the time series.
  const auto rows = lines(slurp(out / "timeseries.csv"));
  EXPECT_EQ(rows.back().substr(0, rows.back().find(',')), std::to_string(step));
}

TEST(StabilityCli, PluginErrorInTheLoopLeavesAFailedSummary) {
  const fs::path dir = scratch("error");
  json scene = impact_scene(1e-7);
  scene["pipeline"].push_back({{"plugin", "test.bad_force"}, {"params", {{"from_step", 1}, {"mode", "throw"}}}});
  write_scene(dir, scene);
  const Result r = run_cli("run " + (dir / "scene.json").string() + " --out " + (dir / "out").string() +
                               " --quiet --plugin-path " + TEST_BAD_FORCE_DIR,
                           dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("asked to fail"), std::string::npos) << r.err;
  const fs::path out = dir / "out";
  const json summary = json::parse(slurp(out / "summary.json"));
  expect_failed_run_output(out, summary);
  EXPECT_EQ(summary.at("failure").at("kind"), "error");
}
