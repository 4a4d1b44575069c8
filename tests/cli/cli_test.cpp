// SPDX-License-Identifier: MIT
// Runs the real `granula` executable: the run output contract on a short run of
// the built-in default scene, and clear refusals (non-zero exit, a message naming
// where, no output folder) for each kind of bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/falling_bed.hpp"
#include "support/granula_cli.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Result = ::granula::test::CliResult;
using ::granula::test::slurp;

fs::path scratch(const std::string& name) { return ::granula::test::scratch_dir("cli_", name); }

Result run_cli(const std::string& args, const fs::path& dir) { return ::granula::test::run_granula(args, dir); }

// A small valid scene: a few particles dropped on a plane.
json small_scene() { return ::granula::test::falling_bed(200, 1e-4); }

void write_json(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(2); }

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TEST(Cli, DefaultSceneWritesTheRunOutputContract) {
  const fs::path dir = scratch("default");
  const Result r = run_cli("run --out " + (dir / "out").string() + " --set /time/duration=0.002 --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "out";
  for (const char* f : {"resolved_config.json", "summary.json", "timeseries.csv", "contacts.csv", "particles_final.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const json summary = json::parse(slurp(out / "summary.json"));
  for (const char* key : {"steps", "simulated_time", "wall_time_s", "particle_steps_per_s", "threads", "n_particles", "plugins"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["steps"].get<int>(), 1000);
  EXPECT_TRUE(summary["plugins"].contains("contact.hertz_mindlin"));
  EXPECT_TRUE(summary["plugins"]["contact.hertz_mindlin"].contains("wall_time_share"));
  // --set reached the run and the resolved config records it, defaults filled in.
  const json resolved = json::parse(slurp(out / "resolved_config.json"));
  EXPECT_DOUBLE_EQ(resolved["time"]["duration"].get<double>(), 0.002);
  EXPECT_TRUE(resolved["neighbor"].contains("sort_every_rebuilds"));
  const std::string header = first_line(slurp(out / "timeseries.csv"));
  EXPECT_EQ(header.rfind("step,time,n_particles,kinetic_energy,", 0), 0u) << header;
  for (const char* col : {"mean_speed", "mean_contact_force", "n_contacts"}) EXPECT_NE(header.find(col), std::string::npos) << col;
  EXPECT_EQ(first_line(slurp(out / "contacts.csv")), "i,j,partner,t_start,t_end,duration,max_overlap,max_normal_force");
  EXPECT_EQ(first_line(slurp(out / "particles_final.csv")).rfind("id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass", 0), 0u);
}

TEST(Cli, CheckAcceptsAValidConfig) {
  const fs::path dir = scratch("check_ok");
  write_json(dir / "scene.json", small_scene());
  const Result r = run_cli("check " + (dir / "scene.json").string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

struct BadCase {
  const char* name;
  const char* pointer;      // where the error must point
  const char* fragment;     // a phrase the message must contain
};

class CliRefuses : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliRefuses, BadInputGetsAClearErrorAndNoOutput) {
  const BadCase& c = GetParam();
  const fs::path dir = scratch(c.name);
  json scene = small_scene();
  const std::string kind = c.name;
  if (kind == "unknown_key") scene["pipeline"][1]["params"]["fricton"] = 0.4;
  if (kind == "wrong_type") scene["time"]["dt"] = "fast";
  if (kind == "out_of_range") scene["pipeline"][1]["params"]["restitution"] = 1.4;
  if (kind == "missing_plugin") scene["pipeline"][1]["plugin"] = "contact.hertz_mindlinn";
  if (kind == "missing_property") scene["materials"][0].erase("youngs_modulus");
  if (kind == "malformed_stl") {
    std::ofstream(dir / "broken.stl") << "solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 x\n";
    scene["walls"].push_back({{"name", "plate"}, {"type", "mesh"}, {"file", "broken.stl"}, {"material", "m"}});
  }
  write_json(dir / "scene.json", scene);
  const Result r = run_cli("run " + (dir / "scene.json").string() + " --out " + (dir / "out").string(), dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(c.pointer), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.json"), std::string::npos) << "the message names the file: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing may be written for a refused config";
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliRefuses,
    ::testing::Values(BadCase{"unknown_key", "/pipeline/1/params/fricton", "did you mean \"friction\""},
                      BadCase{"wrong_type", "/time/dt", "number"},
                      BadCase{"out_of_range", "/pipeline/1/params/restitution", "1.4"},
                      BadCase{"missing_plugin", "/pipeline/1/plugin", "contact.hertz_mindlin"},
                      BadCase{"malformed_stl", "/walls/1", "broken.stl"},
                      BadCase{"missing_property", "/materials/0", "youngs_modulus"}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

TEST(Cli, PluginBuiltForAnotherAbiIsRefusedBeforeLoading) {
  const fs::path dir = scratch("old_abi");
  fs::create_directories(dir / "plugins");
  fs::copy_file(FAKE_ABI0_LIBRARY, dir / "plugins" / "test_old.so");
  json scene = small_scene();
  scene["pipeline"].push_back({{"plugin", "test.old"}});
  write_json(dir / "scene.json", scene);
  const Result r = run_cli("run " + (dir / "scene.json").string() + " --out " + (dir / "out").string() +
                               " --plugin-path " + (dir / "plugins").string(),
                           dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("ABI 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("test_old.so"), std::string::npos) << "the message names the file: " << r.err;
  EXPECT_NE(r.err.find("/pipeline/2"), std::string::npos) << "and where the config names it: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, PluginsListsTheInTreePlugins) {
  const fs::path dir = scratch("plugins");
  const Result r = run_cli("plugins --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json list = json::parse(r.out);
  std::vector<std::string> ids;
  for (const auto& p : list) ids.push_back(p.at("id").get<std::string>());
  for (const char* id : {"body.gravity", "contact.hertz_mindlin", "contact.linear_spring_dashpot", "writer.vtk", "writer.csv"})
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
}
