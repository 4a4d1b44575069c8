// SPDX-License-Identifier: MIT
// liquid.bridges through the real loop: formation below the sum of the films
// (Eq. 13), rupture at the Lian distance (Eq. 15), the lending rule with several
// bridges, volume conservation in a closed wet scene, seeding, bad input, and
// the contact angle from the config's liquids section (params "liquid").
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
#include "liquid_common/testing/liquid_by_name.hpp"
#include "support/scene.hpp"
#include "support/wet_pour.hpp"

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

using granula::test::observable;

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
  doc["run"]["require_contact_law"] = false;  // the bridge process alone, no contact law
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
  doc["run"]["require_contact_law"] = false;  // the bridge process alone, no contact law
  auto sim = granula::test::build(doc, dir);
  sim->step();
  EXPECT_EQ(observable(*sim, "n_bridges"), 2.0);
  // 1e-15 relative: the bits a formation may leave behind (see above).
  EXPECT_NEAR(observable(*sim, "liquid_in_bridges"), va + vb + vc, 1e-15 * (va + vb + vc));
  EXPECT_NEAR(observable(*sim, "liquid_on_particles"), 0.0, 1e-15 * (va + vb + vc));
  // Had A's liquid entered both bridges (Eq. 22 as printed), the bridges would hold va more.
}

namespace {

// The shared wet pour (tests/support/wet_pour.hpp) with contact, gravity and
// liquid.bridges: hundreds of bridges form and break. The liquid total must
// stay the initial one. 1e-12 relative: each transfer is exact except a
// rupture's additions, which round by at most 2^-53 of the receiver
// (liquid_common/volume_rules.hpp); thousands of events stay far below 1e-12,
// while one lost or doubled bridge (~1e-3 of the total here) would not.
json closed_wet_box(const std::filesystem::path& dir, double wall_film) {
  json doc = granula::test::wet_pour_scene(dir);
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
  for (int s = 0; s < granula::test::kWetPourSteps; ++s) {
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

TEST(LiquidBridges, AWallBridgeSurvivesACrossingOfAConcaveMeshEdge) {
  // A wet pellet held by gravity in a shallow V trough of two triangles (a
  // 4 degree valley, like two cells of the rotor granulator's polygonal
  // chamber wall seen from inside) slides across the valley line. Its bridge
  // to the first triangle must live on until it ruptures, whatever the mesh
  // contact rules do with the second triangle's contact: no liquid may be
  // lost (the kernel once dropped a held contact there, and its liquid).
  const auto dir = granula::test::scratch_dir("valley");
  const double slope = std::tan(2.0 * std::numbers::pi / 180.0);
  {
    std::ofstream stl(dir / "trough.stl");
    auto vertex = [&](double x, double y) { stl << "vertex " << x << ' ' << y << ' ' << slope * std::fabs(x) << "\n"; };
    stl << "solid trough\n";
    for (const double side : {-1.0, 1.0}) {
      stl << "facet normal 0 0 1\nouter loop\n";
      vertex(0.0, -0.02);
      vertex(side * 0.03, -0.02);
      vertex(0.0, 0.02);
      stl << "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\n";
      vertex(side * 0.03, -0.02);
      vertex(side * 0.03, 0.02);
      vertex(0.0, 0.02);
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid trough\n";
  }
  // On the -x face, 5 mm from the valley, sliding towards +x at 0.2 m/s.
  const double x0 = -0.005;
  granula::test::write_particles_csv(dir / "p.csv", {{{x0, 0.0, slope * 0.005 + kRadius / std::cos(std::atan(slope))},
                                                      {0.2, 0.0, 0.0}, {}, kRadius}});
  json doc = granula::test::pellet_scene(2e-6, 40000);
  doc["domain"] = {{"min", {-0.04, -0.03, -0.01}}, {"max", {0.04, 0.03, 0.05}}};
  doc["walls"] = json::array({{{"name", "trough"}, {"type", "mesh"}, {"file", "trough.stl"}, {"material", "pellet"}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
                                 {{"plugin", "contact.hertz_mindlin"}, {"params", {{"restitution", 0.73}, {"friction", 0.0}}}},
                                 bridges(2e-10)});
  auto sim = granula::test::build(doc, dir);
  double max_x = x0;
  for (int s = 0; s < 40000; ++s) {
    sim->step();
    max_x = std::max(max_x, sim->store().position[0].x);
    ASSERT_EQ(observable(*sim, "liquid_lost"), 0.0) << "step " << s << ", x = " << sim->store().position[0].x;
  }
  EXPECT_GT(max_x, 0.002) << "the pellet never crossed the valley";
  EXPECT_GT(observable(*sim, "bridges_formed"), 0.0);
}

TEST(LiquidBridges, DrySceneHasNoRangeAndNoBridges) {
  const auto dir = granula::test::scratch_dir("dry");
  json doc = closed_wet_box(dir, 0.0);
  doc["pipeline"][2] = bridges(0.0, 0.0);
  auto sim = granula::test::build(doc, dir);
  for (int s = 0; s < 500; ++s) sim->step();
  EXPECT_EQ(sim->interaction_ranges().list, 0.0);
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
  refused({{"contact_angle", 30}, {"surface_tension", 0.07}}, "surface_tension");  // unknown key
}

namespace {

namespace lt = granula::liquid::testing;

// Two wet pellets 1 um apart (their films form a bridge at once), the second
// leaving at 1 m/s: the bridge ruptures at h_rup = (1 + theta/2) V_b^(1/3)
// (Eq. 15), ~0.73 mm, within the 1000 steps. `params`: liquid.bridges' own.
json separating_pair(const std::filesystem::path& dir, const json& params) {
  const double gap = 1e-6, x = kRadius + 0.5 * gap;
  granula::test::write_particles_csv(dir / "p.csv",
                                     {{{-x, 0, 0}, {}, {}, kRadius}, {{x, 0, 0}, {1.0, 0, 0}, {}, kRadius}});
  json doc = granula::test::pellet_scene(1e-6, 1000);
  doc["liquids"] = lt::liquids_with_water();
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({{{"plugin", "liquid.bridges"}, {"params", params}}});
  doc["run"]["require_contact_law"] = false;  // the bridge process alone, no contact law
  return doc;
}

std::vector<double> separating_pair_trace(const std::string& name, const json& params) {
  const auto dir = granula::test::scratch_dir(name);
  auto sim = granula::test::build(separating_pair(dir, params), dir);
  std::vector<double> trace = lt::run_trace(*sim, 1000);
  EXPECT_EQ(observable(*sim, "bridges_formed"), 1.0) << name;
  EXPECT_EQ(observable(*sim, "bridges_ruptured"), 1.0) << name << ": the contact angle must have mattered";
  return trace;
}

}  // namespace

TEST(LiquidBridges, LiquidByNameGivesTheExplicitContactAngleBitForBit) {
  const json liquid = {{"liquid", "water"}, {"initial_liquid_volume", 1e-10}};
  const json explicit_params = {{"contact_angle", lt::kWaterContactAngle}, {"initial_liquid_volume", 1e-10}};
  const std::vector<double> by_name = separating_pair_trace("by_name", liquid);
  lt::expect_bitwise_equal(by_name, separating_pair_trace("explicit", explicit_params));
  // The comparison sees the angle: another one ruptures the bridge elsewhere.
  json other = explicit_params;
  other["contact_angle"] = 0.0;
  EXPECT_NE(by_name, separating_pair_trace("other_angle", other));
}

TEST(LiquidBridges, ContactAngleFromBothSourcesOrNeitherIsRefused) {
  const auto dir = granula::test::scratch_dir("sources");
  lt::expect_refused(separating_pair(dir, {{"liquid", "water"}, {"contact_angle", 28.65}}), dir,
                     {"/pipeline/0/params", "liquid.bridges", "give either liquid or contact_angle, not both"});
  lt::expect_refused(separating_pair(dir, {{"initial_liquid_volume", 1e-10}}), dir,
                     {"/pipeline/0/params", "liquid.bridges", "give liquid", "or contact_angle; found neither"});
}

TEST(LiquidBridges, AnUnknownLiquidIsRefusedAtItsPointer) {
  const auto dir = granula::test::scratch_dir("unknown");
  lt::expect_refused(separating_pair(dir, {{"liquid", "watr"}}), dir,
                     {"/pipeline/0/params/liquid", "unknown liquid \"watr\"", "did you mean \"water\""});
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
  doc["run"]["require_contact_law"] = false;  // the bridge process alone, no contact law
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
