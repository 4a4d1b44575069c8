// SPDX-License-Identifier: MIT
// The built liquid_capillary_israelachvili.so driven through its Plugin
// interface by a stand-in kernel (layer 1): pair and wall batches built by
// hand, bridge volumes set in the history, forces compared with the coating
// paper's Eqs. 10 and 11 (and the sphere-plate option) written out here as
// printed, in long double, independently of liquid_common/capillary.hpp.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <algorithm>
#include <cmath>
#include <cstring>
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

const std::string kLibrary = std::string(GRANULA_TEST_PLUGIN_DIR) + "/liquid_capillary_israelachvili.so";
const std::string kFolder = std::string(GRANULA_SOURCE_DIR) + "/plugins/liquid_capillary_israelachvili";

constexpr ld kPiL = 3.141592653589793238462643383279502884L;

// The plugin evaluates the laws in a rearranged form without cancellation (a
// dozen double operations, ~1e-15 relative); the literal forms below lose
// about log10(1/q) digits in sqrt(1 + q) - 1, with q >= 0.02 over these sweeps,
// which long double (64-bit mantissa) absorbs. 1e-12 relative is the bound the
// project asks for; observed differences are ~1e-15.
constexpr double kRel = 1e-12;

// The Israelachvili shape of Eqs. 10 and 11 as printed, h the surface gap
// (PHYSICS.md): prefactor pi R gamma cos(theta) / (1 + (sqrt(1 + c V/(pi R h^2)) - 1)^-1).
// At h = 0 IEEE arithmetic gives 1/(sqrt(inf) - 1) = 0, the contact value.
ld israelachvili_printed(ld prefactor, ld volume_factor, ld R, ld h, ld V, ld gamma, ld theta) {
  return prefactor * kPiL * R * gamma * cosl(theta) /
         (1.0L + 1.0L / (sqrtl(1.0L + volume_factor * V / (kPiL * R * h * h)) - 1.0L));
}
// Eq. 10 (pairs, R of Eq. 12) and Eq. 11 (walls, R = r).
ld eq10(ld R, ld h, ld V, ld gamma, ld theta) { return israelachvili_printed(4, 2, R, h, V, gamma, theta); }
ld eq11(ld r, ld h, ld V, ld gamma, ld theta) { return israelachvili_printed(8, 2, r, h, V, gamma, theta); }
// Sphere-plate (Israelachvili 2011, Ch. 17; Rabinovich et al. 2005, Langmuir
// 21, 10992): 4 pi r gamma cos(theta) / (1 + h/d), with the immersion depth
// d = h (-1 + sqrt(1 + V/(pi r h^2))), so h/d = 1/(sqrt(1 + V/(pi r h^2)) - 1).
ld sphere_plate(ld r, ld h, ld V, ld gamma, ld theta) {
  const ld h_over_d = 1.0L / (sqrtl(1.0L + V / (kPiL * r * h * h)) - 1.0L);
  return 4.0L * kPiL * r * gamma * cosl(theta) / (1.0L + h_over_d);
}
// Eq. 12, in long double.
ld eq12(ld r_i, ld r_j) { return r_i * r_j / (r_i + r_j); }

}  // namespace

class IsraelachviliPlugin : public ::testing::Test {
 protected:
  lt::PluginUnderTest plugin_{kLibrary};
  lt::RecordingDeclarations& decl_ = plugin_.decl;
  lt::PluginPtr create(const nlohmann::json& params) { return plugin_.create(params); }
};

TEST_F(IsraelachviliPlugin, DescriptorSchemaAndReadme) {
  lt::check_descriptor_schema_and_readme(plugin_, "liquid.capillary_israelachvili", kFolder);
  const nlohmann::json ok = {{"surface_tension", 0.07}, {"contact_angle", 30}};
  nlohmann::json wrong_form = ok;
  wrong_form["wall_form"] = "cylinder";
  EXPECT_FALSE(granula::contact::testing::validate(plugin_.schema(), wrong_form).empty());
  EXPECT_EQ(granula::contact::testing::with_defaults(plugin_.schema(), ok).at("wall_form"), "paper");
}

TEST_F(IsraelachviliPlugin, DeclaresTheBridgeContract) {
  auto p = create(lt::cases()[0].params());
  lt::check_bridge_declarations(decl_);
  EXPECT_EQ(p->interaction_range(), 0.0);
}

TEST_F(IsraelachviliPlugin, PairForceIsEq10OverTheGapSweep) {
  for (const lt::Case& c : lt::cases()) {
    auto p = create(c.params());
    const auto entries = lt::sweep(c);
    auto b = lt::make_pair_batch(decl_, entries);
    p->pair_forces(b->ctx, b->pairs);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const ld want = eq10(eq12(c.r_i, c.r_j), entries[k].gap, c.volume, c.gamma, radians(c.theta_degrees));
      lt::expect_added_force(*b, k, entries[k], want, kRel, c.name);
      EXPECT_EQ(granula::norm(b->torque_i[k]) + granula::norm(b->torque_j[k]), 0.0) << "central force: no torque";
    }
  }
}

TEST_F(IsraelachviliPlugin, WallForceIsEq11OrTheSpherePlateForm) {
  for (const lt::Case& c : lt::cases()) {
    for (const char* form : {"paper", "sphere_plate"}) {
      const bool paper = std::strcmp(form, "paper") == 0;
      nlohmann::json q = c.params();
      if (!paper) q["wall_form"] = form;  // "paper" by default
      auto p = create(q);
      const auto entries = lt::sweep(c);
      auto b = lt::make_wall_batch(decl_, entries);
      p->wall_forces(b->ctx, b->walls);
      const double theta = radians(c.theta_degrees);
      for (std::size_t k = 0; k < entries.size(); ++k) {
        const double h = entries[k].gap, r = entries[k].r_i;  // the particle's radius (PHYSICS.md)
        const ld want = paper ? eq11(r, h, c.volume, c.gamma, theta) : sphere_plate(r, h, c.volume, c.gamma, theta);
        lt::expect_added_force(*b, k, entries[k], want, kRel, std::string(c.name) + " " + form);
        EXPECT_EQ(granula::norm(b->torque_i[k]), 0.0);
      }
    }
  }
}

TEST_F(IsraelachviliPlugin, ContactLimitsAndMinimumGap) {
  const lt::Case c = lt::cases()[0];
  const double theta = radians(c.theta_degrees), r = c.r_i, R = r / 2;
  const Vec3 n{0, 0, 1};
  // At contact and in overlap (min_gap = 0): 4 pi R gamma cos(theta) for a
  // pair, 8 pi r gamma cos(theta) by Eq. 11, 4 pi r gamma cos(theta) sphere-plate.
  // The plugin computes them with a factor of exactly 1: 1e-14 is round-off.
  const std::vector<lt::Entry> touching = {{r, r, 0.0, c.volume, n, {}}, {r, r, -2e-5, c.volume, n, {}}};
  {
    auto p = create(c.params());
    auto pairs = lt::make_pair_batch(decl_, touching);
    p->pair_forces(pairs->ctx, pairs->pairs);
    auto walls = lt::make_wall_batch(decl_, touching);
    p->wall_forces(walls->ctx, walls->walls);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(pairs->force[k].z / (4 * kPi * R * c.gamma * std::cos(theta)), 1.0, 1e-14);
      EXPECT_NEAR(walls->force[k].z / (8 * kPi * r * c.gamma * std::cos(theta)), 1.0, 1e-14);
    }
    nlohmann::json q = c.params();
    q["wall_form"] = "sphere_plate";
    auto plate = create(q);
    auto walls2 = lt::make_wall_batch(decl_, touching);
    plate->wall_forces(walls2->ctx, walls2->walls);
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_NEAR(walls2->force[k].z / (4 * kPi * r * c.gamma * std::cos(theta)), 1.0, 1e-14);
  }
  // min_gap: every gap below it (overlap included) gets the value at min_gap;
  // gaps above it are untouched.
  const double h_min = 5e-6;
  nlohmann::json q = c.params();
  q["min_gap"] = h_min;
  auto p = create(q);
  std::vector<lt::Entry> entries;
  for (double gap : {-2e-5, 0.0, 2e-6, h_min, 1e-5, 4e-5}) entries.push_back({r, r, gap, c.volume, n, {}});
  auto pairs = lt::make_pair_batch(decl_, entries);
  p->pair_forces(pairs->ctx, pairs->pairs);
  auto walls = lt::make_wall_batch(decl_, entries);
  p->wall_forces(walls->ctx, walls->walls);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double h = std::max(entries[k].gap, h_min);
    lt::expect_added_force(*pairs, k, entries[k], eq10(R, h, c.volume, c.gamma, theta), kRel, "pair, min_gap");
    lt::expect_added_force(*walls, k, entries[k], eq11(r, h, c.volume, c.gamma, theta), kRel, "wall, min_gap");
  }
  EXPECT_LT(pairs->force[0].z, 4 * kPi * R * c.gamma * std::cos(theta) * (1 - 1e-3));  // below the contact value
}

TEST_F(IsraelachviliPlugin, AttractsAlongTheNormalOnlyWhereABridgeExists) {
  const lt::Case c = lt::cases()[1];
  const double theta = radians(c.theta_degrees);
  auto p = create(c.params());
  // i at the origin, j on +x: the normal from i to j is +x; the force on i must
  // point to +x (towards j); the kernel gives j the opposite (towards i).
  const Vec3 n{1, 0, 0}, before{0.5, 0.25, -1.0};
  const std::vector<lt::Entry> entries = {{c.r_i, c.r_j, 1e-5, c.volume, n, before},
                                          {c.r_i, c.r_j, 1e-5, 0.0, n, before},      // no bridge
                                          {c.r_i, c.r_j, -1e-6, 0.0, n, before},     // dry contact
                                          {c.r_i, c.r_j, 1e-5, -1e-12, n, before}};  // not a bridge either
  auto pairs = lt::make_pair_batch(decl_, entries);
  p->pair_forces(pairs->ctx, pairs->pairs);
  // Added to what the batch held: before + F n, to kRel of F plus the rounding
  // of the sum (half an ulp of |before|, ~1e-16).
  const double F = static_cast<double>(eq10(eq12(c.r_i, c.r_j), 1e-5, c.volume, c.gamma, theta));
  EXPECT_GT(F, 0.0);
  EXPECT_NEAR(pairs->force[0].x, before.x + F, kRel * F + 1e-16);
  EXPECT_EQ(pairs->force[0].y, before.y);
  EXPECT_EQ(pairs->force[0].z, before.z);
  for (std::size_t k = 1; k < entries.size(); ++k) {
    EXPECT_EQ(pairs->force[k].x, before.x) << k;
    EXPECT_EQ(pairs->force[k].y, before.y) << k;
    EXPECT_EQ(pairs->force[k].z, before.z) << k;
  }
  // At a wall the normal points from the particle to the wall: pulled towards it.
  auto walls = lt::make_wall_batch(decl_, entries);
  p->wall_forces(walls->ctx, walls->walls);
  const double F_wall = static_cast<double>(eq11(c.r_i, 1e-5, c.volume, c.gamma, theta));
  EXPECT_NEAR(walls->force[0].x, before.x + F_wall, kRel * F_wall + 1e-16);
  for (std::size_t k = 1; k < entries.size(); ++k) EXPECT_EQ(walls->force[k].x, before.x) << k;
  // theta = 90 degrees: cos(theta) = 0, no force (to the round-off of cos(pi/2)).
  nlohmann::json q = c.params();
  q["contact_angle"] = 90;
  auto right_angle = create(q);
  auto right = lt::make_pair_batch(decl_, entries);
  right_angle->pair_forces(right->ctx, right->pairs);
  EXPECT_LT(std::fabs(right->force[0].x - before.x), 1e-15 * 4 * kPi * c.r_i * c.gamma);
}

TEST_F(IsraelachviliPlugin, ObservableIsTheMeanOverThisStepsBridges) {
  const lt::Case c = lt::cases()[0];
  auto p = create(c.params());
  const double theta = radians(c.theta_degrees), r = c.r_i, R = r / 2;
  const Vec3 n{0, 1, 0};
  const std::vector<lt::Entry> pair_entries = {{r, r, 0.0, c.volume, n, {}},
                                               {r, r, 1e-5, 0.0, n, {}},
                                               {r, r, 3e-5, c.volume, n, {}},
                                               {r, r, 6e-5, 2 * c.volume, n, {}}};
  const std::vector<lt::Entry> wall_entries = {{r, 0, 2e-5, c.volume, n, {}}, {r, 0, 1e-5, 0.0, n, {}}};
  auto pairs = lt::make_pair_batch(decl_, pair_entries);
  auto walls = lt::make_wall_batch(decl_, wall_entries);
  granula::StepContext ctx = pairs->ctx;
  ctx.step = 7;
  p->pair_forces(ctx, pairs->pairs);
  ctx.particles = walls->ctx.particles;
  p->wall_forces(ctx, walls->walls);
  ld sum_pairs = 0;
  for (const auto& e : pair_entries)
    if (e.volume > 0) sum_pairs += eq10(R, e.gap, e.volume, c.gamma, theta);
  const ld sum_walls = eq11(r, 2e-5, c.volume, c.gamma, theta);
  lt::RecordingSink sink;
  p->observe(ctx, sink);
  EXPECT_NEAR(sink.values.at(0) / static_cast<double>((sum_pairs + sum_walls) / 4), 1.0, kRel);
  // A step without force calls (the kernel skips empty batches) has no bridges.
  ctx.step = 8;
  p->observe(ctx, sink);
  EXPECT_EQ(sink.values.at(0), 0.0);
  // Only pairs at step 9: the walls' sums of step 7 are not counted.
  ctx.step = 9;
  ctx.particles = pairs->ctx.particles;
  p->pair_forces(ctx, pairs->pairs);
  p->observe(ctx, sink);
  EXPECT_NEAR(sink.values.at(0) / static_cast<double>(sum_pairs / 3), 1.0, kRel);
  // A batch without any bridge: no force added, mean 0.
  const std::vector<lt::Entry> dry_entries(5, lt::Entry{r, r, 1e-5, 0.0, n, {}});
  auto dry = lt::make_pair_batch(decl_, dry_entries);
  ctx.step = 10;
  ctx.particles = dry->ctx.particles;
  p->pair_forces(ctx, dry->pairs);
  for (const Vec3& f : dry->force) EXPECT_EQ(granula::norm(f), 0.0);
  p->observe(ctx, sink);
  EXPECT_EQ(sink.values.at(0), 0.0);
}

TEST_F(IsraelachviliPlugin, ThreadsChangeNeitherTheForcesNorTheRepeatability) {
  const lt::Case c = lt::cases()[2];
  std::vector<lt::Entry> entries;
  const double h_rup = lt::rupture_distance(c.volume, radians(c.theta_degrees));
  for (std::size_t k = 0; k < 6000; ++k)  // enough for a team of 4 (512 entries a thread)
    entries.push_back({c.r_i,
                       c.r_j,
                       h_rup * static_cast<double>(k % 101) / 100.0 - 1e-6,
                       k % 7 == 0 ? 0.0 : c.volume * (1.0 + 0.001 * static_cast<double>(k % 13)),
                       lt::unit_vector(k),
                       {}});
  auto p = create(c.params());
  double means[3] = {};
  std::vector<Vec3> forces[3];
  const int threads[3] = {1, 4, 4};
  for (int run = 0; run < 3; ++run) {
    auto b = lt::make_pair_batch(decl_, entries);
    b->ctx.threads = threads[run];
    b->ctx.step = static_cast<std::uint64_t>(run);
    p->pair_forces(b->ctx, b->pairs);
    lt::RecordingSink sink;
    p->observe(b->ctx, sink);
    means[run] = sink.values.at(0);
    forces[run] = b->force;
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    EXPECT_EQ(forces[0][k].x, forces[1][k].x);  // each entry is one evaluation, whoever runs it
    EXPECT_EQ(forces[0][k].y, forces[1][k].y);
    EXPECT_EQ(forces[0][k].z, forces[1][k].z);
  }
  EXPECT_GT(means[0], 0.0);
  EXPECT_NEAR(means[1] / means[0], 1.0, 1e-13);  // the same sum in another grouping
  EXPECT_EQ(means[1], means[2]);                 // bitwise for a fixed thread count
}

TEST_F(IsraelachviliPlugin, LiquidByNameAddsTheExplicitForcesAndOneSourceIsRequired) { lt::check_liquid_sources(plugin_); }
