// SPDX-License-Identifier: MIT
// gas.rz_grid: node values as in the file, the clamping counter (fake host and
// the kernel loop), the drag it drives through body.drag, relative paths,
// descriptor, schema and README, and bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "contact_common/testing/descriptor_checks.hpp"
#include "gas_common/drag.hpp"
#include "rz_test_files.hpp"
#include "support/scene.hpp"

namespace {

namespace gt = granula::contact::testing;
using granula::Vec3;
using granula::gas::RzValues;
using nlohmann::json;

const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/gas_rz_grid";
const std::vector<double> kR{0.0, 0.05, 0.1, 0.15}, kZ{0.0, 0.1, 0.25};

// A swirling, rising field with a pressure gradient; every node different.
RzValues field(double r, double z) { return {0.5 * r, 3.0 + 10.0 * r + z, 1.0 + z, -20.0 * r, -11.58 + 4.0 * z}; }

std::filesystem::path write_field(const std::filesystem::path& dir) {
  const auto file = dir / "field.csv";
  granula::gas::testing::write_rz_field(file, kR, kZ, field, "# test field\n# case_hash: 00ff\n");
  return file;
}

gt::LoadedPlugin load() { return gt::load_plugin(std::string(GRANULA_TEST_PLUGIN_DIR) + "/gas_rz_grid.so"); }

}  // namespace

TEST(GasRzGrid, NodeValuesAreTheFilesAndClampedSamplesAreCounted) {
  const auto dir = granula::test::scratch_dir("fake_host");
  const auto file = write_field(dir);
  const gt::LoadedPlugin plugin = load();
  const json schema = json::parse(plugin.descriptor->schema_json);
  // An axis along +y through (0, 2, 0): the file's (r, z) = (0.1, 0.25) lies at
  // (0, 2.25, 0) + 0.1 e_r; with e_r = +z there, e_theta = y x z = +x. (The
  // offsets from the origin are exact in binary, so the point is the node.)
  const json params =
      gt::with_defaults(schema, {{"file", file.string()}, {"axis_origin", {0.0, 2.0, 0.0}}, {"axis", {0.0, 2.0, 0.0}}});
  gt::PluginPtr gas(gt::create_instance(*plugin.descriptor, params), gt::PluginDeleter{plugin.descriptor});
  gt::FakeDeclarations decl;
  gas->declare(decl);
  ASSERT_EQ(decl.observables.size(), 1u);
  EXPECT_EQ(decl.observables[0], "gas_samples_clamped");
  const std::vector<Vec3> x{{0.0, 2.25, 0.1},  // node (0.1, 0.25), inside
                            {0.0, 2.0, 0.15},  // node (0.15, 0), inside
                            {0.0, 1.9, 0.0},   // z = -0.1: below the grid
                            {0.3, 2.1, 0.0}};  // r = 0.3: beyond it
  std::vector<granula::GasSample> out(x.size());
  gas->sample_gas(x.data(), x.size(), out.data());
  // At a node the sample is the file's value exactly (rotation by unit vectors
  // along the coordinate axes; the interpolation weights are 1 and 0).
  const RzValues a = field(0.1, 0.25);
  EXPECT_EQ(out[0].velocity.x, a.u_theta);
  EXPECT_EQ(out[0].velocity.y, a.u_z);
  EXPECT_EQ(out[0].velocity.z, a.u_r);
  EXPECT_EQ(out[0].pressure_gradient.x, 0.0);
  EXPECT_EQ(out[0].pressure_gradient.y, a.dp_dz);
  EXPECT_EQ(out[0].pressure_gradient.z, a.dp_dr);
  EXPECT_EQ(out[0].density, 1.18);
  EXPECT_EQ(out[0].viscosity, 1.7894e-5);
  const RzValues b = field(0.15, 0.0);
  EXPECT_EQ(out[1].velocity.x, b.u_theta);
  EXPECT_EQ(out[1].velocity.y, b.u_z);
  EXPECT_EQ(out[1].velocity.z, b.u_r);
  // Clamped to the edge: (0, 0) on the axis, and (0.15, 0.1) along e_r = +x.
  EXPECT_EQ(out[2].velocity.y, field(0.0, 0.0).u_z);
  EXPECT_EQ(out[2].velocity.x, 0.0);
  EXPECT_NEAR(out[3].velocity.x, field(0.15, 0.1).u_r, 1e-12);
  EXPECT_NEAR(out[3].velocity.z, -field(0.15, 0.1).u_theta, 1e-12);  // e_theta = y x x = -z
  gt::FakeSink sink;
  const granula::StepContext ctx{};
  gas->observe(ctx, sink);
  EXPECT_EQ(sink.values.at(0), 2.0);
  gas->sample_gas(x.data(), x.size(), out.data());
  gas->observe(ctx, sink);
  EXPECT_EQ(sink.values.at(0), 4.0);  // cumulative
}

TEST(GasRzGrid, DrivesBodyDragThroughTheKernelLoop) {
  // Two pellets at rest: one at the node (r, z) = (0.1, 0.1) on +y, one beyond
  // the grid. Gas at the node: u = u_r e_r + u_theta e_theta + u_z e_z with
  // e_r = +y and e_theta = -x (counterclockwise about +z). After one step of dt = 1e-5 s the pellet moves
  // along u (1e-9: it moved 1e-11 m, and the field is smooth) at
  // |v| = dt k(|u|) |u| / m, to 1e-4 relative (the second half kick sees
  // u - v_1/2, smaller by dt/2 beta = 1e-7). Every sample of the outer pellet
  // is clamped: one per force evaluation (set-up plus each step).
  const auto dir = granula::test::scratch_dir("loop");
  const auto file = write_field(dir);
  const double r = 2.1e-3, rho_p = 2922.0, dt = 1e-5;
  granula::test::write_particles_csv(dir / "p.csv", {{{0.0, 0.1, 0.1}, {}, {}, r}, {{0.5, 0.0, 0.1}, {}, {}, r}});
  json doc = granula::test::pellet_scene(dt, 20);
  doc["domain"] = {{"min", {-1, -1, -1}}, {"max", {1, 1, 1}}};
  doc["materials"] = json::array({{{"name", "pellet"}, {"density", rho_p}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] =
      json::array({{{"plugin", "gas.rz_grid"}, {"name", "air"}, {"params", {{"file", file.string()}}}},
                   {{"plugin", "body.drag"}, {"params", {{"gas", "air"}, {"pressure_gradient", false}}}}});
  doc["run"] = {{"require_contact_law", false}};  // two pellets 0.5 m apart for one step
  auto sim = granula::test::build(doc, dir);
  EXPECT_EQ(granula::test::observable(*sim, "gas_samples_clamped"), 1.0);
  sim->step();
  const auto& s = sim->store();
  const std::size_t inner = std::fabs(s.position[0].x) < 0.25 ? 0 : 1;  // the store may re-sort
  const Vec3 v = s.velocity[inner];
  const RzValues node = field(0.1, 0.1);
  const Vec3 u{-node.u_theta, node.u_r, node.u_z};
  const double speed = granula::norm(u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c] / granula::norm(v), u[c] / speed, 1e-9);
  const double m = rho_p * 4.0 / 3.0 * M_PI * r * r * r;
  const double expected = dt * granula::gas::drag_factor(speed, r, 1.18, 1.7894e-5) * speed / m;
  EXPECT_NEAR(granula::norm(v), expected, 1e-4 * expected);
  while (sim->step_index() < 20) sim->step();
  EXPECT_EQ(granula::test::observable(*sim, "gas_samples_clamped"), 21.0);
}

TEST(GasRzGrid, RelativePathIsTakenFromTheWorkingDirectory) {
  const auto dir = granula::test::scratch_dir("relative");
  write_field(dir);
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(dir);  // each test case runs in its own process under CTest
  const gt::LoadedPlugin plugin = load();
  const json schema = json::parse(plugin.descriptor->schema_json);
  EXPECT_NO_THROW(
      gt::PluginPtr(gt::create_instance(*plugin.descriptor, gt::with_defaults(schema, {{"file", "field.csv"}})),
                    gt::PluginDeleter{plugin.descriptor}));
  std::filesystem::current_path(previous);
}

TEST(GasRzGrid, BadInputIsRefused) {
  const auto dir = granula::test::scratch_dir("bad");
  const auto file = write_field(dir);
  auto config = [&](const json& params) {
    json doc = granula::test::pellet_scene(1e-5, 10);
    doc["pipeline"] = json::array({{{"plugin", "gas.rz_grid"}, {"params", params}}});
    return doc;
  };
  auto refused = [&](const json& params, const std::string& pointer) {
    try {
      granula::kernel::load_config_json(config(params), "<test>", dir, {}, granula::test::registry());
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const granula::kernel::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
    }
  };
  refused({{"axis", {0.0, 0.0, 1.0}}}, "/pipeline/0/params");  // file is required
  refused({{"file", file.string()}, {"axis", {0.0, 0.0, 0.0}}}, "/pipeline/0/params/axis");
  refused({{"file", file.string()}, {"viscosity", -1.7894e-5}}, "/pipeline/0/params/viscosity");
  refused({{"file", file.string()}, {"density", 0}}, "/pipeline/0/params/density");
  refused({{"file", file.string()}, {"axis_origin", {0.0, 0.0}}}, "/pipeline/0/params/axis_origin");
  refused({{"file", file.string()}, {"fiel", "x.csv"}}, "/pipeline/0/params/fiel");  // unknown key
  // A bad file: refused when the plugin is created, naming the entry, file and line.
  auto refused_file = [&](const std::filesystem::path& bad, const std::string& what) {
    try {
      granula::test::build(config({{"file", bad.string()}}), dir);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::exception& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("/pipeline/0/params"), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  };
  granula::gas::testing::write_text(dir / "text.csv",
                                    "r,z,u_r,u_theta,u_z,dp_dr,dp_dz\n0,0,1,2,3,4,5\n0.1,0,1,2,3,x,5\n");
  refused_file(dir / "text.csv", (dir / "text.csv").string() + ":3: column 'dp_dr': expected a number, found 'x'");
  granula::gas::testing::write_text(dir / "header.csv", "r,z,u_r,u_theta,u_z,dp_dr\n");
  refused_file(dir / "header.csv", (dir / "header.csv").string() + ":1: expected the header line");
  refused_file(dir / "absent.csv", (dir / "absent.csv").string() + ": cannot open the gas-field file");
}

TEST(GasRzGrid, DescriptorSchemaAndReadme) {
  gt::expect_descriptor_schema_and_readme("gas_rz_grid", "gas.rz_grid", granula::kRoleGasField);
  // The paper's air as the defaults (README, Parameters).
  const json schema = json::parse(std::ifstream(kFolder + "/schema.json"));
  const json defaults = gt::with_defaults(schema, gt::readme_usage(kFolder + "/README.md").at("params"));
  EXPECT_EQ(defaults.at("density"), 1.18);
  EXPECT_EQ(defaults.at("viscosity"), 1.7894e-5);
}
