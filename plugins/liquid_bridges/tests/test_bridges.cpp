// SPDX-License-Identifier: MIT
// liquid.bridges through the real loop: formation below the sum of the films
// (Eq. 13), rupture at the Lian distance (Eq. 15), the lending rule with several
// bridges, volume conservation in a closed wet scene, seeding, and bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "config/config.hpp"
#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;

constexpr double kRadius = 2.1e-3;
constexpr double kThetaDeg = 28.65;  // the paper's water (Table 4)
const double kTheta = kThetaDeg * std::numbers::pi / 180.0;

json bridges(double initial_liquid, double wall_film = 0.0) {
  return {{"plugin", "liquid.bridges"},
          {"params", {{"contact_angle", kThetaDeg}, {"initial_liquid_volume", initial_liquid},
                      {"initial_wall_film_thickness", wall_film}}}};
}

double observable(granula::kernel::Simulation& sim, const std::string& name) {
  const auto& t = sim.observe();
  for (std::size_t k = 0; k < t.names.size(); ++k)
    if (t.names[k] == name) return t.values[k];
  ADD_FAILURE() << "no observable " << name;
  return 0.0;
}

double liquid_of(granula::kernel::Simulation& sim, std::size_t i) {
  auto& s = sim.store();
  return s.scalar(s.find_scalar("liquid_volume"))[i];
}

// Eq. 13 written out independently: h0 = cbrt(3 (V_liq + 4/3 pi r^3) / (4 pi)) - r.
double film(double v_liq, double r) { return std::cbrt(3.0 * (v_liq + 4.0 / 3.0 * std::numbers::pi * r * r * r) / (4.0 * std::numbers::pi)) - r; }

double gap_of(granula::kernel::Simulation& sim) {
  const auto& s = sim.store();
  return std::sqrt(granula::norm2(s.position[1] - s.position[0])) - s.radius[0] - s.radius[1];
}

}  // namespace

TEST(LiquidBridges, FormsBelowTheFilmSumAndRupturesAtTheLianDistance) {
  // Two wet particles, no forces: they approach at 0.01 m/s, then separate.
  // The bridge must exist exactly while (after formation) the gap has not yet
  // exceeded h_rup, and hold V_i + V_j (each partner's first bridge lends all).
  const double v_i = 2e-10, v_j = 1e-10;  // m^3: films of ~3.6 and ~1.8 um
  const double reach = film(v_i, kRadius) + film(v_j, kRadius);
  const double speed = 0.01, dt = 1e-6;
  const auto dir = granula::test::scratch_dir("pair");
  {
    std::ofstream f(dir / "p.csv");
    f.precision(17);
    f << "x,y,z,vx,vy,vz,radius,liquid_volume\n";
    f << 0.0 << ",0,0," << 0.0 << ",0,0," << kRadius << ',' << v_i << '\n';
    f << 2 * kRadius + 3 * reach << ",0,0," << -speed << ",0,0," << kRadius << ',' << v_j << '\n';
  }
  json doc = granula::test::pellet_scene(dt, 100000);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({bridges(0.0)});
  auto sim = granula::test::build(doc, dir);
  ASSERT_EQ(liquid_of(*sim, 0), v_i);  // from the CSV column
  // Approach: no bridge while gap >= reach; one from the first step below it.
  bool formed = false;
  for (int s = 0; s < 20000 && !formed; ++s) {
    sim->step();
    const double gap = gap_of(*sim);
    formed = observable(*sim, "n_bridges") == 1.0;
    if (formed) {
      EXPECT_LT(gap, reach);
      EXPECT_GE(gap + speed * dt, reach * (1 - 1e-9));  // the step before was not below it
    } else {
      EXPECT_GE(gap, reach * (1 - 1e-12));
    }
  }
  ASSERT_TRUE(formed);
  // The lent shares are exact unless their subtraction would round; then they
  // are rounded down on a 2^-51 grid (liquid_common/volume_rules.hpp), so a
  // partner may keep the last bits: 1e-15 relative.
  const double v_b = observable(*sim, "liquid_in_bridges");
  EXPECT_NEAR(v_b, v_i + v_j, 1e-15 * (v_i + v_j));
  EXPECT_NEAR(liquid_of(*sim, 0) + liquid_of(*sim, 1), 0.0, 1e-15 * (v_i + v_j));
  // Separate: the bridge lives on past contact until gap > h_rup (Eq. 15).
  const double h_rup = (1.0 + 0.5 * kTheta) * std::cbrt(v_b);
  const double away = 10.0 * speed;
  sim->store().velocity[1] = Vec3{away, 0, 0};
  bool ruptured = false;
  for (int s = 0; s < 200000 && !ruptured; ++s) {
    sim->step();
    const double gap = gap_of(*sim);
    ruptured = observable(*sim, "n_bridges") == 0.0;
    if (ruptured) {
      EXPECT_GT(gap, h_rup);
      EXPECT_LE(gap - away * dt, h_rup * (1 + 1e-9));
    } else {
      EXPECT_LE(gap, h_rup * (1 + 1e-12));
    }
  }
  ASSERT_TRUE(ruptured);
  // Half the bridge back to each partner (the conserving form of Eq. 23).
  EXPECT_NEAR(liquid_of(*sim, 0), 0.5 * v_b, 1e-15 * v_b);  // plus the bits kept at formation
  EXPECT_NEAR(liquid_of(*sim, 1), 0.5 * v_b, 1e-15 * v_b);
  EXPECT_EQ(observable(*sim, "liquid_lost"), 0.0);
}

TEST(LiquidBridges, SeveralBridgesShareAParticlesLiquidWithoutCountingItTwice) {
  // A touches B and C (B and C apart). Batch order is (A,B) then (A,C): A's
  // first bridge takes all of A's free liquid and B's; A then holds one bridge
  // and nothing free, so bridge AC holds C's liquid only. The paper's Eq. 22
  // would have put V_A into both (PHYSICS.md).
  const double va = 3e-10, vb = 2e-10, vc = 1e-10;
  const auto dir = granula::test::scratch_dir("three");
  {
    std::ofstream f(dir / "p.csv");
    f.precision(17);
    const double d = 2 * kRadius - 1e-6;  // slight overlap: the gap is below any film sum
    f << "x,y,z,radius,liquid_volume\n";
    f << "0,0,0," << kRadius << ',' << va << '\n';
    f << d << ",0,0," << kRadius << ',' << vb << '\n';
    f << "0," << d << ",0," << kRadius << ',' << vc << '\n';
  }
  json doc = granula::test::pellet_scene(1e-6, 10);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({bridges(0.0)});
  auto sim = granula::test::build(doc, dir);
  sim->step();
  EXPECT_EQ(observable(*sim, "n_bridges"), 2.0);
  // 1e-15 relative: the bits a formation may leave behind (see above).
  EXPECT_NEAR(observable(*sim, "liquid_in_bridges"), va + vb + vc, 1e-15 * (va + vb + vc));
  EXPECT_NEAR(observable(*sim, "liquid_on_particles"), 0.0, 1e-15 * (va + vb + vc));
  // Had A's liquid entered both bridges (Eq. 22 as printed), the bridges would hold va more.
}

namespace {

constexpr int kBoxSteps = 7000;  // 14 ms: the bed lands and bounces

// A closed box of wet particles poured onto a wet mesh floor: hundreds of
// bridges form and break (bouncing, sliding). The liquid total must stay the
// initial one. 1e-12 relative: each transfer is exact except a rupture's
// additions, which round by at most 2^-53 of the receiver
// (liquid_common/volume_rules.hpp); thousands of events stay far below 1e-12,
// while one lost or doubled bridge (~1e-3 of the total here) would not.
json closed_wet_box(const std::filesystem::path& dir, double wall_film) {
  {
    // Floor: a 6 cm square of 8 x 8 x 2 triangles at z = 0 (wall cells with a film).
    std::ofstream stl(dir / "floor.stl");
    stl << "solid floor\n";
    const int m = 8;
    const double h = 0.06 / m, o = -0.03;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) {
        const double x0 = o + a * h, y0 = o + b * h, x1 = x0 + h, y1 = y0 + h;
        auto tri = [&](double ax, double ay, double bx, double by, double cx, double cy) {
          stl << "facet normal 0 0 1\nouter loop\nvertex " << ax << ' ' << ay << " 0\nvertex " << bx << ' ' << by
              << " 0\nvertex " << cx << ' ' << cy << " 0\nendloop\nendfacet\n";
        };
        tri(x0, y0, x1, y0, x1, y1);
        tri(x0, y0, x1, y1, x0, y1);
      }
    stl << "endsolid floor\n";
  }
  json doc = granula::test::pellet_scene(2e-6, kBoxSteps);
  doc["domain"] = {{"min", {-0.04, -0.04, -0.01}}, {"max", {0.04, 0.04, 0.1}}};
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "mesh"}, {"file", "floor.stl"}, {"material", "pellet"}},
       {{"name", "side"}, {"type", "cylinder"}, {"base", {0, 0, -0.01}}, {"axis", {0, 0, 1}}, {"radius", 0.03},
        {"length", 0.11}, {"side", "inside"}, {"material", "pellet"}},
       {{"name", "lid"}, {"type", "plane"}, {"point", {0, 0, 0.09}}, {"normal", {0, 0, -1}}, {"material", "pellet"}}});
  doc["particles"] = json::array({{{"type", "fill"},
                                   {"species", "p"},
                                   {"count", 300},
                                   {"region", {{"type", "cylinder"}, {"base", {0, 0, 0.003}}, {"axis", {0, 0, 1}},
                                               {"radius", 0.026}, {"length", 0.02}}},
                                   {"velocity", {0, 0, -1.0}}}});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
                                 {{"plugin", "contact.hertz_mindlin"},
                                  {"params", {{"restitution", 0.73}, {"friction", 0.456}, {"rolling_model", "none"}}}},
                                 bridges(1e-9, wall_film)});
  return doc;
}

double total_liquid(granula::kernel::Simulation& sim) {
  return observable(sim, "liquid_on_particles") + observable(sim, "liquid_in_bridges") +
         observable(sim, "liquid_on_walls") + observable(sim, "liquid_lost");
}

}  // namespace

TEST(LiquidBridges, ClosedWetSceneConservesLiquid) {
  const auto dir = granula::test::scratch_dir("box");
  json doc = closed_wet_box(dir, 5e-6);
  auto sim = granula::test::build(doc, dir);
  const double initial = total_liquid(*sim);
  ASSERT_GT(observable(*sim, "liquid_on_walls"), 0.0);
  double most = 0.0;
  for (int s = 0; s < kBoxSteps; ++s) {
    sim->step();
    if (s % 100 != 99) continue;
    const double n = observable(*sim, "n_bridges");
    most = std::max(most, n);
    ASSERT_NEAR(total_liquid(*sim), initial, 1e-12 * initial) << "step " << s;
  }
  EXPECT_EQ(observable(*sim, "liquid_lost"), 0.0);
  EXPECT_GT(most, 100.0);  // hundreds of bridges at once
  EXPECT_GT(observable(*sim, "bridges_ruptured"), 100.0);  // and many broke again
  EXPECT_GT(observable(*sim, "bridges_formed"), observable(*sim, "bridges_ruptured"));
  EXPECT_GT(observable(*sim, "liquid_on_walls"), 0.0);
  EXPECT_EQ(observable(*sim, "liquid_injected"), 0.0);  // no source in this scene
  std::printf("max bridges %g, formed %g, ruptured %g\n", most, observable(*sim, "bridges_formed"),
              observable(*sim, "bridges_ruptured"));
}

TEST(LiquidBridges, DrySceneHasNoRangeAndNoBridges) {
  const auto dir = granula::test::scratch_dir("dry");
  json doc = closed_wet_box(dir, 0.0);
  doc["pipeline"][2] = bridges(0.0, 0.0);
  auto sim = granula::test::build(doc, dir);
  for (int s = 0; s < 500; ++s) sim->step();
  EXPECT_EQ(sim->interaction_range(), 0.0);
  EXPECT_EQ(observable(*sim, "n_bridges"), 0.0);
  EXPECT_EQ(observable(*sim, "mean_film_thickness"), 0.0);
}

TEST(LiquidBridges, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  auto refused = [&](json params, const std::string& pointer) {
    json doc = granula::test::pellet_scene(1e-6, 10);
    doc["pipeline"] = json::array({{{"plugin", "liquid.bridges"}, {"params", params}}});
    try {
      granula::test::build(doc, dir);
      ADD_FAILURE() << "accepted " << params.dump();
    } catch (const granula::kernel::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
    }
  };
  refused({{"contact_angle", 95}}, "/pipeline/0/params/contact_angle");
  refused({{"contact_angle", -1}}, "/pipeline/0/params/contact_angle");
  refused({{"contact_angle", 30}, {"initial_liquid_volume", -1e-9}}, "/pipeline/0/params/initial_liquid_volume");
  refused({{"contact_angle", 30}, {"initial_wall_film_thickness", -1e-6}},
          "/pipeline/0/params/initial_wall_film_thickness");
  refused({{"initial_liquid_volume", 1e-9}}, "/pipeline/0/params");  // contact_angle is required
  refused({{"contact_angle", 30}, {"surface_tension", 0.07}}, "surface_tension");  // unknown key
}

TEST(LiquidBridges, NegativeLiquidFromTheParticleFileIsRefused) {
  const auto dir = granula::test::scratch_dir("csv");
  {
    std::ofstream f(dir / "p.csv");
    f << "x,y,z,radius,liquid_volume\n0,0,0,0.002,1e-10\n0.01,0,0,0.002,-1e-10\n";
  }
  json doc = granula::test::pellet_scene(1e-6, 10);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({bridges(0.0)});
  try {
    granula::test::build(doc, dir);
    ADD_FAILURE() << "accepted a negative liquid volume";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("liquid_volume"), std::string::npos) << what;
    EXPECT_NE(what.find("id 2"), std::string::npos) << what;
  }
}

TEST(LiquidBridges, DescriptorSchemaAndReadme) {
  namespace gt = granula::contact::testing;
  const std::string folder = std::string(GRANULA_SOURCE_DIR) + "/plugins/liquid_bridges";
  const gt::LoadedPlugin plugin = gt::load_plugin(std::string(GRANULA_TEST_PLUGIN_DIR) + "/liquid_bridges.so");
  const granula::Descriptor& d = *plugin.descriptor;
  EXPECT_STREQ(d.id, "liquid.bridges");
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRoleProcess));
  const json schema = json::parse(d.schema_json);
  std::ifstream file(folder + "/schema.json");
  EXPECT_EQ(schema, json::parse(file));
  for (const auto& p : gt::convention_problems(schema)) ADD_FAILURE() << p;
  const json usage = gt::readme_usage(folder + "/README.md");
  ASSERT_TRUE(usage.is_object());
  EXPECT_EQ(usage.at("plugin"), "liquid.bridges");
  EXPECT_TRUE(gt::validate(schema, usage.at("params")).empty());
}
