// SPDX-License-Identifier: MIT
// gas.openfoam without OpenFOAM: the case hash, the cache (used when its hash
// matches, recomputed by the script once when it does not, an error naming the
// Debian package when OpenFOAM is missing), the committed rotor field, and the
// descriptor, schema and README.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "case_cache.hpp"
#include "contact_common/testing/descriptor_checks.hpp"
#include "gas_common/rz_field.hpp"
#include "gas_common/rz_grid.hpp"
#include "gas_common/tests/rz_test_files.hpp"
#include "openfoam_testing.hpp"

namespace {

namespace fs = std::filesystem;
namespace of = granula::gas_openfoam;
namespace oft = granula::gas_openfoam::testing;
using granula::Vec3;
using granula::gas::RzValues;
using nlohmann::json;

// A small field file: u = (r, 2 r, 3 + z) m/s, grad p = (-r, -1) Pa/m on a 3 x 2 grid.
void write_small_field(const fs::path& file, const std::string& preamble) {
  granula::gas::testing::write_rz_field(
      file, {0.0, 0.1, 0.2}, {0.0, 0.4},
      [](double r, double z) {
        return RzValues{r, 2.0 * r, 3.0 + z, -r, -1.0};
      },
      preamble);
}

// A PATH holding only `dir` (made, empty): no simpleFoam, not even the real one.
std::string bare_path(const fs::path& dir) {
  fs::create_directories(dir);
  return dir.string();
}

// A PATH whose first folder, dir, holds a fake OpenFOAM (a simpleFoam that
// does nothing), then the system's folders for the stand-in scripts' tools.
std::string fake_openfoam_path(const fs::path& dir) {
  fs::create_directories(dir);
  oft::write_text(dir / "simpleFoam", "#!/bin/sh\nexit 0\n", true);
  return dir.string() + ":/usr/bin:/bin";
}

std::string build_error(const json& params, const fs::path& dir) {
  try {
    granula::test::build(oft::scene(params), dir);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted " << params.dump();
  return {};
}

}  // namespace

TEST(GasOpenFoamHash, ChangesWithEveryHashedByteAndNothingElse) {
  const auto dir = granula::test::scratch_dir("case");
  oft::copy_case(oft::rotor_case(), dir);
  const std::string h0 = of::case_hash(dir);
  EXPECT_EQ(h0.size(), 16u);
  EXPECT_EQ(h0, of::case_hash(dir)) << "not stable";
  EXPECT_EQ(of::case_hash(oft::rotor_case()), h0) << "the copy hashes differently from the original";

  const fs::path transport = dir / "constant" / "transportProperties";
  const std::string text = oft::read_text(transport);
  oft::write_text(transport, text + " ");
  EXPECT_NE(of::case_hash(dir), h0) << "one more byte in constant/";
  oft::write_text(transport, text);
  EXPECT_EQ(of::case_hash(dir), h0) << "the same contents again (only the mtime changed)";

  std::string changed = text;
  changed[changed.find("1.18")] = '2';
  oft::write_text(transport, changed);
  EXPECT_NE(of::case_hash(dir), h0) << "one byte changed, same size";
  oft::write_text(transport, text);

  oft::write_text(dir / "0" / "T", "");
  EXPECT_NE(of::case_hash(dir), h0) << "an empty file added to 0/";
  fs::remove(dir / "0" / "T");
  fs::rename(dir / "system" / "fvSchemes", dir / "system" / "fvSchemes2");
  EXPECT_NE(of::case_hash(dir), h0) << "a file renamed";
  fs::rename(dir / "system" / "fvSchemes2", dir / "system" / "fvSchemes");

  oft::write_text(dir / "README.md", "notes");
  oft::write_text(dir / "rotor_gas_field.csv", "# case_hash: 0\n");
  EXPECT_EQ(of::case_hash(dir), h0) << "files outside 0/, constant/, system/ count";

  EXPECT_THROW(of::case_hash(dir / "nothing"), std::runtime_error);
  EXPECT_EQ(of::fnv1a64(""), of::kFnvOffset);
  EXPECT_EQ(of::fnv1a64("a"), 0xaf63dc4c8601ec8cull);  // the FNV-1a 64 reference value
}

TEST(GasOpenFoamHash, IsTheExportScriptsHash) {
  // export_grid.py writes the case_hash line; the plugin compares with its own.
  if (of::find_executable("python3", std::getenv("PATH")).empty()) GTEST_SKIP() << "no python3";
  const auto dir = granula::test::scratch_dir("py");
  const std::string cmd = "python3 '" + (oft::rotor_case() / "export_grid.py").string() + "' hash '" +
                          oft::rotor_case().string() + "' > '" + (dir / "hash.txt").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::string py = oft::read_text(dir / "hash.txt");
  while (!py.empty() && (py.back() == '\n' || py.back() == '\r')) py.pop_back();
  EXPECT_EQ(py, of::case_hash(oft::rotor_case()));
}

TEST(GasOpenFoamHash, TheCommittedFieldIsTheExportOfTheCommittedCase) {
  const auto grid = granula::gas::RzGrid::read((oft::rotor_case() / "rotor_gas_field.csv").string());
  EXPECT_EQ(grid.case_hash(), of::case_hash(oft::rotor_case()))
      << "configs/rotor_granulator/cfd changed since rotor_gas_field.csv was exported: rerun "
         "configs/rotor_granulator/cfd/run_case.sh configs/rotor_granulator/cfd/rotor_gas_field.csv (README.md there)";
}

TEST(GasOpenFoamCache, AMatchingCachedFieldIsServedWithoutRunningAnything) {
  const auto dir = granula::test::scratch_dir("cached");
  oft::copy_case(oft::rotor_case(), dir / "case");
  write_small_field(dir / "field.csv", "# made by the test\n# case_hash: " + of::case_hash(dir / "case") + "\n");
  // Running anything would show: the script leaves a mark, and OpenFOAM is not on PATH.
  oft::write_text(dir / "script.sh", "#!/bin/sh\ntouch '" + (dir / "ran").string() + "'\nexit 1\n", true);
  oft::ScopedEnv path("PATH", bare_path(dir / "bin"));
  auto sim = granula::test::build(oft::scene({{"case", (dir / "case").string()},
                                              {"field_file", (dir / "field.csv").string()},
                                              {"script", (dir / "script.sh").string()},
                                              {"axis_origin", {0.0, 0.0, 0.1}}}),
                                  dir);
  EXPECT_FALSE(fs::exists(dir / "ran"));
  EXPECT_FALSE(fs::exists(dir / "field.csv.log"));
  // At x = (0, 0.1, 0.3): r = 0.1 on +y, z = 0.2 above the origin; e_r = +y, e_theta = -x.
  const granula::GasSample s = oft::sample(oft::gas_plugin(*sim), {0.0, 0.1, 0.3});
  EXPECT_NEAR(s.velocity.x, -0.2, 1e-12);
  EXPECT_NEAR(s.velocity.y, 0.1, 1e-12);
  EXPECT_NEAR(s.velocity.z, 3.2, 1e-12);
  EXPECT_NEAR(s.pressure_gradient.y, -0.1, 1e-12);
  EXPECT_NEAR(s.pressure_gradient.z, -1.0, 1e-12);
  EXPECT_EQ(s.density, 1.18);
  EXPECT_EQ(s.viscosity, 1.7894e-5);
}

TEST(GasOpenFoamCache, WithoutOpenFoamAMissingOrStaleFieldIsAnErrorNamingThePackage) {
  const auto dir = granula::test::scratch_dir("no_openfoam");
  oft::copy_case(oft::rotor_case(), dir / "case");
  oft::ScopedEnv path("PATH", bare_path(dir / "bin"));
  const json params = {{"case", (dir / "case").string()}, {"field_file", (dir / "field.csv").string()}};
  for (const char* state : {"missing", "stale", "no hash", "unreadable"}) {
    SCOPED_TRACE(state);
    const std::string s = state;
    if (s == "stale") write_small_field(dir / "field.csv", "# case_hash: 0123456789abcdef\n");
    if (s == "no hash") write_small_field(dir / "field.csv", "");
    if (s == "unreadable") oft::write_text(dir / "field.csv", "# case_hash: x\nr,z\n");
    const std::string message = build_error(params, dir);
    EXPECT_NE(message.find("/pipeline/0/params"), std::string::npos) << message;
    EXPECT_NE(message.find((dir / "field.csv").string()), std::string::npos) << message;
    EXPECT_NE(message.find("no simpleFoam on PATH"), std::string::npos) << message;
    EXPECT_NE(message.find("Debian's package 'openfoam' (apt-get install openfoam)"), std::string::npos) << message;
    const char* why = s == "missing"   ? "does not exist"
                      : s == "stale"   ? "another version of the case (its case_hash 0123456789abcdef"
                      : s == "no hash" ? "has no '# case_hash:' line"
                                       : "cannot be read";
    EXPECT_NE(message.find(why), std::string::npos) << message;
  }
}

TEST(GasOpenFoamCache, AStaleFieldIsRecomputedByTheScriptOnceThenReused) {
  const auto dir = granula::test::scratch_dir("rerun");
  oft::copy_case(oft::rotor_case(), dir / "case");
  const std::string hash = of::case_hash(dir / "case");
  write_small_field(dir / "out" / "field.csv", "# case_hash: 0000000000000000\n");
  // A stand-in for run_case.sh: counts its runs, records its arguments and
  // writes a field with the case's hash.
  const fs::path runs = dir / "runs.txt";
  oft::write_text(dir / "script.sh",
                  "#!/bin/sh\n"
                  "echo \"fake export: $*\"\n"
                  "echo run >> '" +
                      runs.string() +
                      "'\n"
                      "cat > \"$1\" <<EOF\n# case_hash: " +
                      hash + "\n" + granula::gas::kRzHeader +
                      "\n0,0,0,0,5,0,0\n1,0,0,0,5,0,0\n0,1,0,0,5,0,0\n1,1,0,0,5,0,0\nEOF\n",
                  true);
  oft::ScopedEnv path("PATH", fake_openfoam_path(dir / "bin"));
  const json params = {{"case", (dir / "case").string()},
                       {"field_file", (dir / "out" / "field.csv").string()},
                       {"script", (dir / "script.sh").string()}};
  {
    auto sim = granula::test::build(oft::scene(params), dir);
    EXPECT_NEAR(oft::sample(oft::gas_plugin(*sim), {0.1, 0.0, 0.2}).velocity.z, 5.0, 1e-12);
  }
  EXPECT_EQ(oft::read_text(runs), "run\n");
  const std::string log = oft::read_text(dir / "out" / "field.csv.log");
  EXPECT_NE(log.find("fake export: " + (dir / "out" / "field.csv").string() + " " +
                     (dir / "out" / "field.csv.work").string() + " --case " + (dir / "case").string()),
            std::string::npos)
      << log;
  {
    auto sim = granula::test::build(oft::scene(params), dir);
    EXPECT_NEAR(oft::sample(oft::gas_plugin(*sim), {0.1, 0.0, 0.2}).velocity.z, 5.0, 1e-12);
  }
  EXPECT_EQ(oft::read_text(runs), "run\n") << "the second set-up ran the script again";

  // A changed case is recomputed.
  oft::write_text(dir / "case" / "constant" / "extra", "x");
  EXPECT_NE(build_error(params, dir).find("with case_hash '" + hash + "', but the case's hash is"), std::string::npos);
  EXPECT_EQ(oft::read_text(runs), "run\nrun\n");
}

TEST(GasOpenFoamCache, AFailingScriptIsReportedWithTheEndOfItsLog) {
  const auto dir = granula::test::scratch_dir("failing");
  oft::copy_case(oft::rotor_case(), dir / "case");
  oft::write_text(dir / "script.sh", "#!/bin/sh\necho 'simpleFoam did not converge' >&2\nexit 3\n", true);
  oft::ScopedEnv path("PATH", fake_openfoam_path(dir / "bin"));
  const std::string message = build_error({{"case", (dir / "case").string()},
                                           {"field_file", (dir / "field.csv").string()},
                                           {"script", (dir / "script.sh").string()}},
                                          dir);
  EXPECT_NE(message.find("failed (exit status 3)"), std::string::npos) << message;
  EXPECT_NE(message.find("simpleFoam did not converge"), std::string::npos) << message;
  EXPECT_NE(message.find((dir / "field.csv.log").string()), std::string::npos) << message;

  const std::string missing = build_error({{"case", (dir / "case").string()},
                                           {"field_file", (dir / "field.csv").string()},
                                           {"script", (dir / "nothing.sh").string()}},
                                          dir);
  EXPECT_NE(missing.find("missing or not executable"), std::string::npos) << missing;
}

TEST(GasOpenFoamCache, RefusesParamsThatContradictTheCase) {
  const auto dir = granula::test::scratch_dir("contradict");
  oft::ScopedEnv path("PATH", bare_path(dir / "bin"));
  const json params = {{"case", oft::rotor_case().string()},
                       {"field_file", (oft::rotor_case() / "rotor_gas_field.csv").string()}};
  json p = params;
  p["density"] = 1.2;
  std::string message = build_error(p, dir);
  EXPECT_NE(message.find("params/density is 1.2 kg/m^3, but the case computed its field with 1.18 kg/m^3"),
            std::string::npos)
      << message;
  p = params;
  p["viscosity"] = 1.8e-5;
  message = build_error(p, dir);
  EXPECT_NE(message.find("params/viscosity"), std::string::npos) << message;
  p = params;
  p["case"] = dir.string();
  message = build_error(p, dir);
  EXPECT_NE(message.find("is not an OpenFOAM case"), std::string::npos) << message;
}

TEST(GasOpenFoam, ServesTheCommittedRotorFieldAsGasRzGridDoes) {
  // No OpenFOAM needed: the committed export's hash is the committed case's.
  const auto dir = granula::test::scratch_dir("committed");
  oft::ScopedEnv path("PATH", bare_path(dir / "bin"));
  const fs::path field = oft::rotor_case() / "rotor_gas_field.csv";
  const json params = {{"case", oft::rotor_case().string()}, {"field_file", field.string()}};
  auto sim = granula::test::build(oft::scene(params), dir);
  const granula::Plugin& gas = oft::gas_plugin(*sim);
  oft::expect_rotor_field_physics(gas);
  // The same numbers as the shared sampler gives on the same file.
  const granula::gas::RzGasField direct(granula::gas::RzGrid::read(field.string()),
                                        granula::gas::AxisFrame::make({}, {0.0, 0.0, 1.0}), 1.18, 1.7894e-5);
  for (const Vec3& x : {Vec3{0.05, 0.02, 0.01}, Vec3{-0.1, 0.08, 0.2}, Vec3{0.0, 0.1355, 0.001}, Vec3{0.0, 0.0, 0.3}}) {
    granula::GasSample a{}, b{};
    gas.sample_gas(&x, 1, &a);
    direct.sample(&x, 1, &b);
    EXPECT_EQ(a.velocity.x, b.velocity.x);
    EXPECT_EQ(a.velocity.y, b.velocity.y);
    EXPECT_EQ(a.velocity.z, b.velocity.z);
    EXPECT_EQ(a.pressure_gradient.x, b.pressure_gradient.x);
    EXPECT_EQ(a.pressure_gradient.z, b.pressure_gradient.z);
  }
}

TEST(GasOpenFoam, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("gas_openfoam", "gas.openfoam",
                                                                 granula::kRoleGasField);
}
