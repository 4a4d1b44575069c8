// SPDX-License-Identifier: MIT
// Set-ups that cannot be meant, hardened inputs and the guard's floor, through
// the real `granula` executable (issue 11, items 3 to 6): each refused case
// fails `granula check` and `granula run` alike with exit code 1 and a message
// naming the config file, the JSON pointer (or the particle file and line) and
// what was expected; `run` leaves no output folder. The legitimate neighbours
// of each case (a scene meant to start empty, a small overlap, a single
// particle without a contact law) pass.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/falling_bed.hpp"
#include "support/granula_cli.hpp"

#include "io/run_folder.hpp"
#include "sim/output_claims.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Result = ::granula::test::CliResult;
using ::granula::test::slurp;

fs::path scratch(const std::string& name) { return ::granula::test::scratch_dir("setup_checks_", name); }

// GRANULA_PLUGIN_PATH unset: only the plugins the test names are found.
Result run_cli(const std::string& args, const fs::path& dir) {
  return ::granula::test::run_granula(args, dir, {"-u GRANULA_PLUGIN_PATH"});
}

// 50 pellets in a lattice above a floor, falling: valid as it stands.
json small_scene() { return ::granula::test::falling_bed(20, 1e-5); }

void write_json(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(2); }
void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

json csv_entry(const std::string& file) { return {{"type", "csv"}, {"file", file}, {"species", "p"}}; }

std::string plugin_path(const char* dir) { return std::string(" --plugin-path ") + dir; }

// One refused set-up: how to make it from small_scene() in `dir`, and what the
// message must hold.
struct Refusal {
  const char* name;
  std::function<void(json&, const fs::path&)> make;
  std::vector<std::string> fragments;  // the pointer or file first, then the expected/found words
  std::string extra_args = "";
};

class SetupRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(SetupRefusal, CheckAndRunRefuseItAlike) {
  const Refusal& c = GetParam();
  const fs::path dir = scratch(c.name);
  json scene = small_scene();
  c.make(scene, dir);
  write_json(dir / "scene.json", scene);
  const Result check = run_cli("check " + (dir / "scene.json").string() + c.extra_args, dir);
  EXPECT_EQ(check.exit_code, 1) << check.err;
  EXPECT_EQ(check.out.find("ok:"), std::string::npos) << check.out;
  const Result run =
      run_cli("run " + (dir / "scene.json").string() + " --quiet --out " + (dir / "out").string() + c.extra_args, dir);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  for (const Result* r : {&check, &run}) {
    EXPECT_EQ(r->err.rfind("error: ", 0), 0u) << r->err;
    EXPECT_NE(r->err.find("scene.json"), std::string::npos) << "names the config: " << r->err;
    for (const std::string& f : c.fragments) EXPECT_NE(r->err.find(f), std::string::npos) << f << " in: " << r->err;
  }
  EXPECT_EQ(check.err, run.err) << "check and run give the same message";
  EXPECT_FALSE(fs::exists(dir / "out")) << "a refused set-up writes nothing";
}

// gtest prints a parameter by its bytes unless told otherwise.
void PrintTo(const Refusal& r, std::ostream* os) { *os << r.name; }

const Refusal kRefusals[] = {
    // Files the scene names (check used to say ok to each).
    {"missing_particle_file", [](json& s, const fs::path&) { s["particles"].push_back(csv_entry("nothere.csv")); },
     {"/particles/1: ", "nothere.csv: no such file (expected a particle CSV file)"}},
    {"particle_file_is_a_folder",
     [](json& s, const fs::path& d) {
       fs::create_directories(d / "bed");
       s["particles"].push_back(csv_entry("bed"));
     },
     {"/particles/1: ", "bed: is a folder, expected a particle CSV file"}},
    {"bad_csv",
     [](json& s, const fs::path& d) {
       write_text(d / "bad.csv", "x,y,z\n0,0,0.05\n0.01,0.01\n");
       s["particles"].push_back(csv_entry("bad.csv"));
     },
     {"/particles/1: ", "bad.csv:3: expected 3 columns (as in the header on line 1), found 2"}},
    {"nan_stl_vertex",
     [](json& s, const fs::path& d) {
       write_text(d / "plate.stl",
                  "solid plate\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 nan\nvertex 0 1 0\n"
                  "endloop\nendfacet\nendsolid plate\n");
       s["walls"].push_back({{"name", "plate"}, {"type", "mesh"}, {"file", "plate.stl"}, {"material", "m"}});
     },
     {"/walls/1: ", "plate.stl", "vertex coordinate is not finite (nan)"}},
    {"stl_is_a_folder",
     [](json& s, const fs::path& d) {
       fs::create_directories(d / "meshes");
       s["walls"].push_back({{"name", "plate"}, {"type", "mesh"}, {"file", "meshes"}, {"material", "m"}});
     },
     {"/walls/1: ", "meshes: is a folder, expected an STL file"}},
    {"gas_file_is_a_folder",
     [](json& s, const fs::path& d) {
       fs::create_directories(d / "field");
       s["pipeline"].push_back({{"plugin", "gas.rz_grid"}, {"params", {{"file", "field"}}}});
     },
     {"/pipeline/2/params: ", "field: is a folder, expected the gas-field CSV file"}},
    {"plugin_setup_error",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back({{"plugin", "test.setup_error"}, {"params", {{"reason", "no field covers (0, 0, 0)"}}}});
     },
     {"plugin test.setup_error (setup): no field covers (0, 0, 0)"},
     plugin_path(TEST_SETUP_ERROR_DIR)},
    // Set-ups that cannot be meant.
    {"no_contact_law", [](json& s, const fs::path&) { s["pipeline"].erase(1); },
     {"/pipeline: the scene has 50 particles but no contact law", "pair-force role",
      "/run/require_contact_law to false"}},
    {"no_contact_law_with_a_source",
     [](json& s, const fs::path&) {
       s["particles"] = json::array();
       s["pipeline"].erase(1);
       s["pipeline"].push_back({{"plugin", "test.source"}});
     },
     {"/pipeline: the scene has 0 particles and a source plugin but no contact law"},
     plugin_path(TEST_SETUP_ERROR_DIR)},
    {"force_plugin_twice",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back({{"plugin", "contact.hertz_mindlin"},
                                {"name", "second"},
                                {"params", {{"restitution", 0.5}, {"friction", 0.3}}}});
     },
     {"/pipeline/2/plugin: force plugin \"contact.hertz_mindlin\" appears twice (also at /pipeline/1)"}},
    {"pair_overlap",
     [](json& s, const fs::path& d) {
       // 4.0 mm apart for two 2.1 mm radii: 0.2 mm, 9.52 % of the radius.
       write_text(d / "pair.csv", "x,y,z\n0.03,0.03,0.01\n0.034,0.03,0.01\n");
       s["particles"].push_back(csv_entry("pair.csv"));
     },
     {"/run/initial_overlap_limit: 1 contact overlap at the start by more than 5 % of the radius",
      "particles 51 (/particles/1, ", "pair.csv line 2) and 52 (/particles/1, ", "pair.csv line 3) by 9.52 %"}},
    {"wall_overlap",
     [](json& s, const fs::path& d) {
       write_text(d / "low.csv", "x,y,z\n0.03,0.03,0.0019\n");
       s["particles"].push_back(csv_entry("low.csv"));
     },
     {"/run/initial_overlap_limit: ", "particle 51 (/particles/1, ", "low.csv line 2) and wall floor by 9.52 %"}},
    {"outside_the_domain",
     [](json& s, const fs::path& d) {
       write_text(d / "far.csv", "x,y,z\n0,0,0.05\n0.3,0,0.05\n0,0,0.5\n");
       s["particles"].push_back(csv_entry("far.csv"));
     },
     {"/particles/1: 2 of its 3 particles", "far.csv) lie outside the domain",
      "particle 52 (line 3) at (0.3, 0, 0.05), particle 53 (line 4) at (0, 0, 0.5)"}},
    {"fill_outside_the_domain",
     [](json& s, const fs::path&) {
       s["particles"][0]["region"] = {{"type", "box"}, {"min", {0.04, 0.04, 0.0}}, {"max", {0.2, 0.2, 0.04}}};
     },
     {"/particles/0: ", "lie outside the domain"}},
    {"empty_particle_file",
     [](json& s, const fs::path& d) {
       write_text(d / "empty.csv", "x,y,z\n");
       s["particles"] = json::array({csv_entry("empty.csv")});
     },
     {"/particles/0: the particle CSV file ", "empty.csv holds no particles",
      "no source plugin in the pipeline inserts any"}},
    {"zero_mass",
     [](json& s, const fs::path& d) {
       write_text(d / "dust.csv", "x,y,z,radius\n0.03,0.03,0.05,1e-120\n");
       s["particles"].push_back(csv_entry("dust.csv"));
     },
     {"/particles/1: particle 51 (line 2)", "radius 1e-120 m", "mass 0 kg",
      "expected both positive and finite"}},
    {"duration_below_one_step",
     [](json& s, const fs::path&) { s["time"] = {{"dt", 1e-3}, {"duration", 1e-4}}; },
     {"/time/duration: expected at least one time step (/time/dt = 0.001 s), got 0.0001 s"}},
    // Writers over the kernel's files or each other's.
    {"writer_over_resolved_config",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back(
           {{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "resolved_config.json"}}}});
     },
     {"/pipeline/2/params/file: plugin writer.csv would write \"resolved_config.json\"",
      "over the kernel's file \"resolved_config.json\""}},
    {"writer_over_contacts",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back({{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "contacts.csv"}}}});
     },
     {"/pipeline/2/params/file: ", "over the kernel's file \"contacts.csv\""}},
    {"writer_into_checkpoints",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back(
           {{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "checkpoints/series.csv"}}}});
     },
     {"/pipeline/2/params/file: ", "over the kernel's folder \"checkpoints/\""}},
    {"two_writers_one_file",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back({{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "a.csv"}}}});
       s["pipeline"].push_back(
           {{"plugin", "writer.csv"}, {"name", "again"}, {"params", {{"mode", "observables"}, {"file", "a.csv"}}}});
     },
     {"/pipeline/3/params/file: plugin again would write \"a.csv\", and plugin writer.csv (at "
      "/pipeline/2/params/file) writes \"a.csv\""}},
    {"two_particle_writers_one_folder",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back({{"plugin", "writer.csv"}, {"params", {{"subdirectory", "frames"}}}});
       s["pipeline"].push_back({{"plugin", "writer.csv"}, {"name", "again"}, {"params", {{"subdirectory", "frames"}}}});
     },
     {"/pipeline/3/params/subdirectory: plugin again would write \"frames/particles_*.csv\""}},
    {"file_where_a_writer_needs_a_folder",
     [](json& s, const fs::path&) {
       s["pipeline"].push_back({{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "vtk"}}}});
       s["pipeline"].push_back({{"plugin", "writer.vtk"}});
     },
     {"/pipeline/3/params/subdirectory: plugin writer.vtk would write \"vtk/particles_*.vtp\", and plugin writer.csv "
      "(at /pipeline/2/params/file) writes \"vtk\""}},
    // Inputs hardened.
    {"nested_too_deep",
     [](json& s, const fs::path&) {
       json deep = json::array();
       for (int k = 0; k < 70; ++k) deep = json::array({deep});
       s["description"] = deep;
     },
     {"/description/0/0/0", "nested deeper than 64 levels of arrays and objects"}},
    {"count_beyond_the_store", [](json& s, const fs::path&) { s["particles"][0]["count"] = 1000000000000000; },
     {"/particles/0/count: must be >= 1 and <= 2147483647, got 1000000000000000"}},
    {"steps_as_1e30", [](json& s, const fs::path&) { s["time"]["steps"] = 1e30; },
     {"/time/steps: ", "expected an integer, got 1e+30"}},
    {"integer_beyond_2_63", [](json& s, const fs::path&) { s["run"]["seed"] = 9223372036854775808ull; },
     {"/run/seed: expected an integer below 2^63 (at most 9223372036854775807), got 9223372036854775808"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, SetupRefusal, ::testing::ValuesIn(kRefusals),
                         [](const ::testing::TestParamInfo<Refusal>& p) { return std::string(p.param.name); });

// Text no JSON library writes: a number beyond a double, deep nesting.
TEST(SetupInputs, NumberOverflowAndDeepNestingInTheFileNameTheirPointer) {
  const fs::path dir = scratch("overflow");
  std::string text = small_scene().dump(2);
  text.replace(text.find("2e-06"), 5, "1e400");
  write_text(dir / "scene.json", text);
  Result r = run_cli("check " + (dir / "scene.json").string(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene.json: 1 problem\n  /time/dt: expected a number within the range of a double "
                       "(magnitude up to 1.8e308), got 1e400"),
            std::string::npos)
      << r.err;
  write_json(dir / "valid.json", small_scene());
  r = run_cli("check " + (dir / "valid.json").string() + " --set /output/interval=-1e999", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/output/interval: cannot set: expected a number within the range of a double"),
            std::string::npos)
      << r.err;

  // 50,000 levels: refused while parsing, before anything recurses (this crashed).
  write_text(dir / "deep.json", std::string(50000, '[') + std::string(50000, ']'));
  r = run_cli("check " + (dir / "deep.json").string(), dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("deep.json: 1 problem"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err;
  write_text(dir / "deep_set.json", small_scene().dump());
  r = run_cli("check " + (dir / "deep_set.json").string() + " --set /description=" + std::string(100, '[') +
                  std::string(100, ']'),
              dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/description: cannot set: nested deeper than 64 levels"), std::string::npos) << r.err;
}

TEST(SetupInputs, AFolderOrAMissingPluginPathIsNamed) {
  const fs::path dir = scratch("folders");
  fs::create_directories(dir / "scene.json");  // a folder with a config's name
  Result r = run_cli("check " + (dir / "scene.json").string(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene.json: 1 problem\n  is a folder, expected a JSON config file"), std::string::npos) << r.err;
  fs::remove_all(dir / "scene.json");
  write_json(dir / "scene.json", small_scene());
  for (const char* command : {"check ", "run --quiet --out out "}) {
    r = run_cli(std::string(command) + (dir / "scene.json").string() + " --plugin-path " + (dir / "no_such").string(),
                dir);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("error: --plugin-path " + (dir / "no_such").string() + ": no such folder"), std::string::npos)
        << r.err;
  }
  r = run_cli("plugins --plugin-path " + (dir / "scene.json").string(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene.json: is a file, expected a folder of plugin libraries"), std::string::npos) << r.err;
}

// The neighbours of the refusals: meant, so check says ok and writes nothing.
TEST(SetupAccepted, LegitimateNeighboursOfTheRefusals) {
  const fs::path dir = scratch("accepted");
  const auto ok = [&](const std::string& name, const json& scene, const std::string& args = "") {
    write_json(dir / (name + ".json"), scene);
    const Result r = run_cli("check " + (dir / (name + ".json")).string() + args, dir);
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, "ok: " + (dir / (name + ".json")).string() + "\n") << name;
  };
  ok("valid", small_scene());
  json s = small_scene();
  s["pipeline"].erase(1);
  s["run"]["require_contact_law"] = false;
  ok("contact_law_not_required", s);
  s = small_scene();
  write_text(dir / "one.csv", "x,y,z\n0,0,0.05\n");
  s["particles"] = json::array({csv_entry("one.csv")});
  s["pipeline"].erase(1);
  ok("one_particle_without_contact_law", s);
  // Starting empty is legitimate where a source plugin fills the scene.
  s = small_scene();
  write_text(dir / "empty.csv", "x,y,z\n");
  s["particles"] = json::array({csv_entry("empty.csv")});
  s["pipeline"].push_back({{"plugin", "test.source"}});
  ok("empty_with_a_source", s, plugin_path(TEST_SETUP_ERROR_DIR));
  s["particles"] = json::array();
  ok("no_entries_with_a_source", s, plugin_path(TEST_SETUP_ERROR_DIR));
  // No particle entry at all: built to start empty (walls, a gas field).
  s = small_scene();
  s["particles"] = json::array();
  ok("no_entries", s);
  // 4 % overlap: within the default 5 %; 9.5 % with the limit raised.
  s = small_scene();
  write_text(dir / "pair4.csv", "x,y,z\n0.03,0.03,0.01\n0.034116,0.03,0.01\n");
  s["particles"].push_back(csv_entry("pair4.csv"));
  ok("small_overlap", s);
  write_text(dir / "pair9.csv", "x,y,z\n0.03,0.03,0.01\n0.034,0.03,0.01\n");
  s["particles"][1] = csv_entry("pair9.csv");
  s["run"]["initial_overlap_limit"] = 0.1;
  ok("overlap_limit_raised", s);
  // Two writers with one subdirectory but different files.
  s = small_scene();
  s["pipeline"].push_back({{"plugin", "writer.csv"}, {"params", {{"subdirectory", "frames"}}}});
  s["pipeline"].push_back({{"plugin", "writer.vtk"}, {"params", {{"subdirectory", "frames"}}}});
  ok("writers_share_a_folder", s);
  EXPECT_FALSE(fs::exists(dir / "out")) << "check writes no output folder";
}

// Runs that go wrong end as failures even with the full guard off (the floor):
// a NaN force, and most particles leaving the domain at once.
TEST(SetupFloor, WithTheGuardOffANanOrAMassLossStillFails) {
  const fs::path dir = scratch("floor");
  json s = small_scene();
  s["run"]["stability_guard"] = {{"enabled", false}};
  s["time"]["steps"] = 200;
  s["pipeline"].push_back({{"plugin", "test.bad_force"}, {"name", "bad"}, {"params", {{"from_step", 1}}}});
  // Two pellets overlapping by 2 % of the radius: the bad force acts on their pair.
  write_text(dir / "pair.csv", "x,y,z\n0.03,0.03,0.01\n0.034158,0.03,0.01\n");
  s["particles"].push_back(csv_entry("pair.csv"));
  write_json(dir / "nan.json", s);
  Result r = run_cli("run " + (dir / "nan.json").string() + " --quiet --out " + (dir / "nan").string() +
                         plugin_path(TEST_BAD_FORCE_DIR),
                     dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("stability guard: non_finite at step 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("has a non-finite velocity"), std::string::npos) << r.err;
  const json summary = json::parse(slurp(dir / "nan" / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_EQ(summary["failure"]["check"], "non_finite");
  EXPECT_EQ(summary["failure"]["particles"].size(), 1u);
  EXPECT_FALSE(fs::exists(dir / "nan" / "particles_final.csv"));

  // 97 % of 100 pellets leave the domain together, as a blown-up step throws
  // them out: 97 in a plane 5 mm from the +x face flying at 100 m/s, 3 at rest.
  std::string rows = "x,y,z,vx,vy,vz\n";
  for (int k = 0; k < 100; ++k)
    rows += std::string(k < 97 ? "0.045," : "-0.03,") + std::to_string(-0.045 + 0.009 * (k % 10)) + "," +
            std::to_string(0.005 + 0.009 * (k / 10)) + "," + (k < 97 ? "100" : "0") + ",0,0\n";
  write_text(dir / "burst.csv", rows);
  s = small_scene();
  s["run"]["stability_guard"] = {{"enabled", false}};
  s["time"]["steps"] = 2000;
  s["particles"] = json::array({csv_entry("burst.csv")});
  write_json(dir / "lost.json", s);
  r = run_cli("run " + (dir / "lost.json").string() + " --quiet --out " + (dir / "lost").string(), dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("stability guard: particles_lost at step "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("97 of 100 particles (97 %) left the domain in one removal (limit 10 %), among them particle "),
            std::string::npos)
      << r.err;
  EXPECT_EQ(json::parse(slurp(dir / "lost" / "summary.json"))["failure"]["check"], "particles_lost");
}

}  // namespace

// The declarations' matching (kernel/sim/output_claims.cpp), and its list of
// the kernel's names against the run folder's (kernel/io/run_folder.cpp).
TEST(OutputClaims, PatternsFoldersAndTheKernelsNames) {
  using granula::kernel::output_claims_collide;
  EXPECT_TRUE(output_claims_collide("a.csv", "a.csv"));
  EXPECT_FALSE(output_claims_collide("a.csv", "b.csv"));
  EXPECT_TRUE(output_claims_collide("csv/particles_*.csv", "csv/particles_000001.csv"));
  EXPECT_TRUE(output_claims_collide("csv/particles_*.csv", "csv/*_000001.csv"));
  EXPECT_FALSE(output_claims_collide("csv/particles_*.csv", "csv/particles_*.csv.tmp"));
  EXPECT_FALSE(output_claims_collide("csv/particles_*.csv", "vtk/particles_*.vtp"));
  EXPECT_FALSE(output_claims_collide("*.csv", "csv/x.csv")) << "'*' does not cross a '/'";
  EXPECT_TRUE(output_claims_collide("checkpoints/", "checkpoints/a/b.csv")) << "a folder claims what is under it";
  EXPECT_TRUE(output_claims_collide("checkpoints", "checkpoints/")) << "a file where a folder must be";
  EXPECT_TRUE(output_claims_collide("vtk", "vtk/particles_*.vtp"));
  EXPECT_TRUE(output_claims_collide("vtk/", "vtk/particles_*.vtp")) << "a folder claim covers every file in it";
  EXPECT_FALSE(output_claims_collide("vtk/a.vtp", "vtk/b.csv")) << "files may share a folder";
  EXPECT_TRUE(output_claims_collide("*", "summary.json"));
  std::vector<std::string> mine;
  for (std::string name : granula::kernel::kernel_output_files()) {
    if (!name.empty() && name.back() == '/') name.pop_back();
    mine.push_back(name);
  }
  EXPECT_EQ(mine, granula::kernel::kernel_output_names());
}
