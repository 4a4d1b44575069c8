// SPDX-License-Identifier: MIT
// The built liquid_capillary_willett.so driven through its Plugin interface by
// a stand-in kernel (layer 1): pair and wall batches built by hand, bridge
// volumes set in the history, forces compared with the closed form of Willett
// et al. (2000) written out here in their own variables (half-separation S,
// Derjaguin radius R_W), in long double, independently of
// liquid_common/capillary.hpp.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "liquid_capillary_common/testing/capillary_cases.hpp"

namespace lt = granula::liquid::testing;
using granula::Vec3;
using ld = long double;
using lt::kPi;
using lt::radians;

namespace {

const std::string kLibrary = std::string(GRANULA_TEST_PLUGIN_DIR) + "/liquid_capillary_willett.so";
const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/liquid_capillary_willett";

constexpr ld kPiL = 3.141592653589793238462643383279502884L;

// Both sides evaluate the same rational function without cancellation (a
// dozen operations, ~1e-15 relative); 1e-12 is the bound the project asks for.
constexpr double kRel = 1e-12;

// Willett, Adams, Johnson & Seville (2000), Langmuir 16, 9396, Eqs. 12 and 13:
//   F = 2 pi R_W gamma cos(theta) / (1 + 2.1 S+ + 10.0 S+^2),  S+ = S sqrt(R_W / V),
// S the half-separation (h/2), R_W = 2 r_i r_j / (r_i + r_j) (Derjaguin).
ld willett(ld R_W, ld h, ld V, ld gamma, ld theta) {
  const ld S = h / 2.0L;
  const ld s_plus = S * sqrtl(R_W / V);
  return 2.0L * kPiL * R_W * gamma * cosl(theta) / (1.0L + 2.1L * s_plus + 10.0L * s_plus * s_plus);
}
ld derjaguin_radius(ld r_i, ld r_j) { return 2.0L * r_i * r_j / (r_i + r_j); }
// At a wall, the sphere-plate limit r_j -> infinity: R_W = 2 r.
ld wall_derjaguin_radius(ld r) { return 2.0L * r; }

}  // namespace

class WillettPlugin : public ::testing::Test {
 protected:
  lt::PluginUnderTest plugin_{kLibrary};
  lt::RecordingDeclarations& decl_ = plugin_.decl;
  lt::PluginPtr create(const nlohmann::json& params) { return plugin_.create(params); }
};

TEST_F(WillettPlugin, DescriptorSchemaAndReadme) {
  lt::check_descriptor_schema_and_readme(plugin_, "liquid.capillary_willett", kFolder);
  // Willett has one wall law: no wall_form to choose.
  nlohmann::json q = {{"surface_tension", 0.07}, {"contact_angle", 30}, {"wall_form", "paper"}};
  EXPECT_FALSE(granula::contact::testing::validate(plugin_.schema(), q).empty());
}

TEST_F(WillettPlugin, DeclaresTheBridgeContract) {
  auto p = create(lt::cases()[0].params());
  lt::check_bridge_declarations(decl_);
  EXPECT_EQ(p->interaction_range(), 0.0);
}

TEST_F(WillettPlugin, PairForceIsWillettsClosedFormOverTheGapSweep) {
  for (const lt::Case& c : lt::cases()) {
    auto p = create(c.params());
    const auto entries = lt::sweep(c);
    auto b = lt::make_pair_batch(decl_, entries);
    p->pair_forces(b->ctx, b->pairs);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const ld want =
          willett(derjaguin_radius(c.r_i, c.r_j), entries[k].gap, c.volume, c.gamma, radians(c.theta_degrees));
      lt::expect_added_force(*b, k, entries[k], want, kRel, c.name);
      EXPECT_EQ(granula::norm(b->torque_i[k]) + granula::norm(b->torque_j[k]), 0.0) << "central force: no torque";
    }
  }
}

TEST_F(WillettPlugin, WallForceIsTheSpherePlateLimit) {
  for (const lt::Case& c : lt::cases()) {
    auto p = create(c.params());
    const auto entries = lt::sweep(c);
    auto walls = lt::make_wall_batch(decl_, entries);
    p->wall_forces(walls->ctx, walls->walls);
    // The same gaps against a partner a billion times larger, as a pair: the
    // wall must be that pair's limit (relative difference ~ r_i/r_j = 1e-9).
    std::vector<lt::Entry> huge_partner = entries;
    for (auto& e : huge_partner) e.r_j = 1e9 * e.r_i;
    auto pairs = lt::make_pair_batch(decl_, huge_partner);
    p->pair_forces(pairs->ctx, pairs->pairs);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const ld want =
          willett(wall_derjaguin_radius(c.r_i), entries[k].gap, c.volume, c.gamma, radians(c.theta_degrees));
      lt::expect_added_force(*walls, k, entries[k], want, kRel, std::string(c.name) + " wall");
      EXPECT_NEAR(granula::dot(walls->force[k], entries[k].normal) / granula::dot(pairs->force[k], entries[k].normal),
                  1.0, 3e-9);
      EXPECT_EQ(granula::norm(walls->torque_i[k]), 0.0);
    }
  }
}

TEST_F(WillettPlugin, ContactLimitsAndMinimumGap) {
  const lt::Case c = lt::cases()[3];
  const double theta = radians(c.theta_degrees), r = c.r_i;
  const Vec3 n{0, 0, -1};
  // At contact and in overlap (min_gap = 0): 2 pi R_W gamma cos(theta), which is
  // 4 pi R gamma cos(theta) for a pair (as Eq. 10) and 4 pi r gamma cos(theta)
  // at a wall (the sphere-plate value). The plugin's factor is exactly 1 there:
  // 1e-14 is round-off.
  const std::vector<lt::Entry> touching = {{r, r, 0.0, c.volume, n, {}}, {r, r, -2e-5, c.volume, n, {}}};
  auto p = create(c.params());
  auto pairs = lt::make_pair_batch(decl_, touching);
  p->pair_forces(pairs->ctx, pairs->pairs);
  auto walls = lt::make_wall_batch(decl_, touching);
  p->wall_forces(walls->ctx, walls->walls);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(-pairs->force[k].z / (4 * kPi * (r / 2) * c.gamma * std::cos(theta)), 1.0, 1e-14);
    EXPECT_NEAR(-walls->force[k].z / (4 * kPi * r * c.gamma * std::cos(theta)), 1.0, 1e-14);
  }
  // min_gap caps every gap below it, overlap included.
  const double h_min = 2e-6;
  nlohmann::json q = c.params();
  q["min_gap"] = h_min;
  auto capped = create(q);
  std::vector<lt::Entry> entries;
  for (double gap : {-2e-5, 0.0, 1e-6, h_min, 1e-5, 1e-4}) entries.push_back({r, 1.5 * r, gap, c.volume, n, {}});
  auto b = lt::make_pair_batch(decl_, entries);
  capped->pair_forces(b->ctx, b->pairs);
  auto w = lt::make_wall_batch(decl_, entries);
  capped->wall_forces(w->ctx, w->walls);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double h = std::max(entries[k].gap, h_min);
    lt::expect_added_force(*b, k, entries[k], willett(derjaguin_radius(r, 1.5 * r), h, c.volume, c.gamma, theta), kRel,
                           "pair, min_gap");
    lt::expect_added_force(*w, k, entries[k], willett(wall_derjaguin_radius(r), h, c.volume, c.gamma, theta), kRel,
                           "wall, min_gap");
  }
}

TEST_F(WillettPlugin, AttractsAlongTheNormalOnlyWhereABridgeExists) {
  const lt::Case c = lt::cases()[0];
  const double theta = radians(c.theta_degrees);
  auto p = create(c.params());
  // i at the origin, j on -y: the normal from i to j is -y, and the force on i
  // must point along it; the kernel gives j the opposite (towards i).
  const Vec3 n{0, -1, 0}, before{0.5, 0.25, -1.0};
  const std::vector<lt::Entry> entries = {{c.r_i, c.r_j, 3e-5, c.volume, n, before},
                                          {c.r_i, c.r_j, 3e-5, 0.0, n, before},
                                          {c.r_i, c.r_j, -1e-6, 0.0, n, before},
                                          {c.r_i, c.r_j, 3e-5, -1e-12, n, before}};
  auto pairs = lt::make_pair_batch(decl_, entries);
  p->pair_forces(pairs->ctx, pairs->pairs);
  // before + F n, to kRel of F plus half an ulp of |before| (~1e-16).
  const double F = static_cast<double>(willett(derjaguin_radius(c.r_i, c.r_j), 3e-5, c.volume, c.gamma, theta));
  EXPECT_GT(F, 0.0);
  EXPECT_NEAR(pairs->force[0].y, before.y - F, kRel * F + 1e-16);
  EXPECT_EQ(pairs->force[0].x, before.x);
  EXPECT_EQ(pairs->force[0].z, before.z);
  for (std::size_t k = 1; k < entries.size(); ++k) {
    EXPECT_EQ(pairs->force[k].x, before.x) << k;
    EXPECT_EQ(pairs->force[k].y, before.y) << k;
    EXPECT_EQ(pairs->force[k].z, before.z) << k;
  }
  auto walls = lt::make_wall_batch(decl_, entries);
  p->wall_forces(walls->ctx, walls->walls);
  const double F_wall = static_cast<double>(willett(wall_derjaguin_radius(c.r_i), 3e-5, c.volume, c.gamma, theta));
  EXPECT_NEAR(walls->force[0].y, before.y - F_wall, kRel * F_wall + 1e-16);
  for (std::size_t k = 1; k < entries.size(); ++k) EXPECT_EQ(walls->force[k].y, before.y) << k;
}

TEST_F(WillettPlugin, ObservableIsTheMeanOverThisStepsBridges) {
  const lt::Case c = lt::cases()[1];
  auto p = create(c.params());
  const double theta = radians(c.theta_degrees), r = c.r_i;
  const Vec3 n{1, 0, 0};
  const std::vector<lt::Entry> pair_entries = {
      {r, r, 0.0, c.volume, n, {}}, {r, r, 1e-5, 0.0, n, {}}, {r, r, 5e-5, c.volume, n, {}}};
  const std::vector<lt::Entry> wall_entries = {{r, 0, 2e-5, c.volume, n, {}}};
  auto pairs = lt::make_pair_batch(decl_, pair_entries);
  auto walls = lt::make_wall_batch(decl_, wall_entries);
  granula::StepContext ctx = pairs->ctx;
  ctx.step = 3;
  p->pair_forces(ctx, pairs->pairs);
  ctx.particles = walls->ctx.particles;
  p->wall_forces(ctx, walls->walls);
  const ld sum = willett(r, 0.0, c.volume, c.gamma, theta) + willett(r, 5e-5, c.volume, c.gamma, theta) +
                 willett(2 * r, 2e-5, c.volume, c.gamma, theta);  // R_W = r for equal spheres, 2r at the wall
  lt::RecordingSink sink;
  p->observe(ctx, sink);
  EXPECT_NEAR(sink.values.at(0) / static_cast<double>(sum / 3), 1.0, kRel);
  ctx.step = 4;  // no force calls this step
  p->observe(ctx, sink);
  EXPECT_EQ(sink.values.at(0), 0.0);
}

TEST_F(WillettPlugin, LiquidByNameAddsTheExplicitForcesAndOneSourceIsRequired) { lt::check_liquid_sources(plugin_); }
