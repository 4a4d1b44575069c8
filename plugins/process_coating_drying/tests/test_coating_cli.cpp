// SPDX-License-Identifier: MIT
// Bad input through the real `granula` executable (the style of tests/cli):
// a refused config exits non-zero, names the place in the file, and writes
// nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Result {
  int exit_code;
  std::string err;
};

Result run_granula(const fs::path& dir, const json& scene) {
  std::ofstream(dir / "scene.json") << scene.dump(2);
  const std::string cmd = std::string(GRANULA_EXECUTABLE) + " run " + (dir / "scene.json").string() + " --out " +
                          (dir / "out").string() + " --quiet >" + (dir / "stdout").string() + " 2>" +
                          (dir / "stderr").string();
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), slurp(dir / "stderr")};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GRANULA_TEST_BINARY_DIR) / "scratch" / ("coating_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A wet bed of a few pellets drying; pipeline 0 is liquid.bridges, 1 the drying.
json wet_scene() {
  return json::parse(R"({
    "time": { "dt": 1e-3, "steps": 20 },
    "domain": { "min": [-0.05, -0.05, -0.05], "max": [0.05, 0.05, 0.05] },
    "output": { "interval": 1e-2 },
    "materials": [ { "name": "m", "density": 2922 } ],
    "species": [ { "name": "p", "material": "m", "radius": 2.1e-3 } ],
    "run": { "require_contact_law": false },
    "walls": [],
    "particles": [ { "type": "fill", "species": "p", "count": 8, "arrangement": "lattice",
                     "region": { "type": "box", "min": [-0.02, -0.02, -0.02], "max": [0.02, 0.02, 0.02] } } ],
    "pipeline": [
      { "plugin": "liquid.bridges", "params": { "contact_angle": 28.65, "initial_liquid_volume": 1e-12 } },
      { "plugin": "process.coating_drying",
        "params": { "drying_rate": 1.5e-9, "wall_drying_rate": 2.7e-5, "loading_coefficient": 0.4, "liquid_density": 1000 } }
    ]
  })");
}

}  // namespace

TEST(CoatingCli, AValidWetSceneRuns) {
  const fs::path dir = scratch("ok");
  const Result r = run_granula(dir, wet_scene());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header = slurp(dir / "out" / "timeseries.csv").substr(0, slurp(dir / "out" / "timeseries.csv").find('\n'));
  EXPECT_NE(header.find("liquid_dried"), std::string::npos) << header;
  EXPECT_NE(header.find("mean_dry_layer_thickness"), std::string::npos) << header;
  const json resolved = json::parse(slurp(dir / "out" / "resolved_config.json"));
  EXPECT_EQ(resolved["pipeline"][1]["params"]["coating_density"], "core") << "the default is recorded";
}

struct BadCase {
  const char* name;
  const char* pointer;   // where the error must point (or a field it must name)
  const char* fragment;  // a phrase the message must contain
};

class CoatingCliRefuses : public ::testing::TestWithParam<BadCase> {};

TEST_P(CoatingCliRefuses, WithTheJsonPathAndNoOutput) {
  const BadCase& c = GetParam();
  const fs::path dir = scratch(c.name);
  json scene = wet_scene();
  const std::string kind = c.name;
  if (kind == "negative_rate") scene["pipeline"][1]["params"]["drying_rate"] = -1.5e-9;
  if (kind == "alpha_above_one") scene["pipeline"][1]["params"]["loading_coefficient"] = 1.5;
  if (kind == "no_bridges") scene["pipeline"].erase(0);
  const Result r = run_granula(dir, scene);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(c.pointer), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.json"), std::string::npos) << "the message names the file: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing may be written for a refused config";
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CoatingCliRefuses,
    ::testing::Values(BadCase{"negative_rate", "/pipeline/1/params/drying_rate", "-1.5e-09"},
                      BadCase{"alpha_above_one", "/pipeline/1/params/loading_coefficient", "1.5"},
                      BadCase{"no_bridges", "liquid_volume", "process.coating_drying"}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });
