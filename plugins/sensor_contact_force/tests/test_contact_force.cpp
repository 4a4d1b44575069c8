// SPDX-License-Identifier: MIT
// sensor.contact_force: the sum over the batches on hand-made batches, the
// analytic k delta of linear springs through the real loop (pairs, a wall, a
// particle whose contacts cancel, gravity left out), the `every` schedule, a
// wet pour against the kernel's own force totals, and bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "contact_common/testing/descriptor_checks.hpp"
#include "sensor_common/testing/sensor_testing.hpp"
#include "sensor_contact_force/contact_force_sample.hpp"
#include "support/scene.hpp"
#include "support/wet_pour.hpp"

namespace {

using granula::Vec3;
using granula::test::observable;
using nlohmann::json;

constexpr double kRadius = 2.1e-3;
constexpr double kStiffness = 2e5;  // N/m

json sensor(int every) { return {{"plugin", "sensor.contact_force"}, {"params", {{"every", every}}}}; }

json linear_spring() {
  return {{"plugin", "contact.linear_spring_dashpot"},
          {"params", {{"normal_stiffness", kStiffness}, {"restitution", 0.5}, {"friction", 0.3}}}};
}

json gravity() { return {{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}}; }

}  // namespace

TEST(ContactForceSample, SumsEachParticlesContactsThenAverages) {
  // Particle 0 is pushed by 1 and 2 from opposite sides (net zero), 1 also
  // touches a wall, 3 has a batch entry of zero force (in range, no force),
  // 4 has none. Exact arithmetic on small integers: the results are exact.
  const std::int32_t pi[] = {0, 2, 3}, pj[] = {1, 0, 4};
  const Vec3 pf[] = {{-3, 0, 0}, {-3, 0, 0}, {0, 0, 0}};  // on i; j gets the opposite
  granula::PairBatch pairs;
  pairs.size = 3;
  pairs.i = pi;
  pairs.j = pj;
  pairs.force = const_cast<Vec3*>(pf);
  const std::int32_t wp[] = {1};
  const Vec3 wf[] = {{0, 4, 0}};
  granula::WallBatch walls;
  walls.size = 1;
  walls.particle = wp;
  walls.force = const_cast<Vec3*>(wf);
  std::vector<Vec3> sum(5);
  std::vector<std::uint8_t> touched(5);
  const auto s = granula::sensor::sample_contact_forces(pairs, walls, 5, sum.data(), touched.data());
  // F_0 = |(-3,0,0) + (3,0,0)| = 0, F_1 = |(3,0,0) + (0,4,0)| = 5, F_2 = 3, F_3 = F_4 = 0.
  EXPECT_EQ(s.in_contact, 3u);
  EXPECT_EQ(s.mean_all, 8.0 / 5.0);
  EXPECT_EQ(s.mean_in_contact, 8.0 / 3.0);
  EXPECT_EQ(touched[3], 0);
  // Empty batches and no particles: zeros, not NaN.
  const auto none = granula::sensor::sample_contact_forces({}, {}, 0, sum.data(), touched.data());
  EXPECT_EQ(none.mean_all, 0.0);
  EXPECT_EQ(none.mean_in_contact, 0.0);
}

namespace {

// At rest: B - A - E in a row along x with overlap delta each, C pressed into
// the floor (a plane at z = 0) by delta_w, D alone. Linear springs: every
// contact force is k delta (no velocity, so no damping and no friction).
constexpr double kDelta = 1e-5, kDeltaWall = 2e-5;

json resting_scene(const std::filesystem::path& dir, int every, std::uint64_t steps) {
  const double d = 2 * kRadius - kDelta, z = 0.05;
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, z}, {}, {}, kRadius},
                                                     {{-d, 0, z}, {}, {}, kRadius},
                                                     {{d, 0, z}, {}, {}, kRadius},
                                                     {{0.05, 0, kRadius - kDeltaWall}, {}, {}, kRadius},
                                                     {{-0.05, 0, z}, {}, {}, kRadius}});
  json doc = granula::test::pellet_scene(1e-6, steps);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "pellet"}}});
  doc["pipeline"] = json::array({gravity(), linear_spring(), sensor(every)});
  return doc;
}

}  // namespace

TEST(ContactForceSensor, RestingSpringsGiveTheAnalyticMeans) {
  const auto dir = granula::test::scratch_dir("rest");
  auto sim = granula::test::build(resting_scene(dir, 1, 10), dir);
  // F_A = 0 (cancels), F_B = F_E = k delta, F_C = k delta_w, F_D = 0 (no
  // contact); gravity is a body force and not counted. The overlaps come from
  // positions of ~4e-3 m: delta carries an error of ~1 ulp(4e-3) = 9e-19 m,
  // 1e-13 of delta, so 1e-12 relative.
  const double f = kStiffness * kDelta, fw = kStiffness * kDeltaWall;
  EXPECT_NEAR(observable(*sim, "mean_particle_contact_force"), (2 * f + fw) / 5, 1e-12 * fw);
  EXPECT_NEAR(observable(*sim, "mean_particle_contact_force_in_contact"), (2 * f + fw) / 4, 1e-12 * fw);
  EXPECT_EQ(observable(*sim, "particles_in_contact"), 4.0);
}

TEST(ContactForceSensor, SamplesEveryKStepsAndReportsTheLastSample) {
  const auto dir = granula::test::scratch_dir("every");
  auto sim = granula::test::build(resting_scene(dir, 5, 20), dir);
  const double at0 = observable(*sim, "mean_particle_contact_force");
  // The springs push the particles apart: the force changes every step, but
  // the sensor reports the step-0 sample until step 5.
  for (int s = 1; s <= 4; ++s) {
    sim->step();
    EXPECT_EQ(observable(*sim, "mean_particle_contact_force"), at0) << "step " << s;
  }
  sim->step();
  EXPECT_NE(observable(*sim, "mean_particle_contact_force"), at0);
}

TEST(ContactForceSensor, WetPourMatchesTheKernelsForceTotalsLessGravity) {
  // 300 wet pellets poured onto a wet floor: Hertz-Mindlin, capillary bridges,
  // gravity. After each step the store's force is contact + m g, so the
  // sensor's mean must equal the mean of |force_i - m_i g| computed here. The
  // two sum the same terms in different orders; contacts of ~1e-2 N summing
  // to ~1e-3 N lose ~1e-13 relative: 1e-9 relative leaves room, while a
  // missing term (a capillary force is ~1e-4 N) would be off by far more.
  const auto dir = granula::test::scratch_dir("pour");
  json doc = granula::test::wet_pour_scene(dir);
  doc["liquids"] = json::array({{{"name", "water"},
                                 {"density", 1000},
                                 {"surface_tension", 0.07575},
                                 {"viscosity", 1.01e-3},
                                 {"contact_angle", 28.65}}});
  doc["pipeline"] =
      json::array({gravity(),
                   {{"plugin", "contact.hertz_mindlin"},
                    {"params", {{"restitution", 0.73}, {"friction", 0.456}, {"rolling_model", "none"}}}},
                   {{"plugin", "liquid.bridges"}, {"params", {{"liquid", "water"}, {"initial_liquid_volume", 1e-9}}}},
                   {{"plugin", "liquid.capillary_israelachvili"}, {"params", {{"liquid", "water"}}}},
                   sensor(1)});
  auto sim = granula::test::build(doc, dir);
  double most_in_contact = 0.0;
  for (int s = 1; s <= 2000; ++s) {
    sim->step();
    if (s % 250 != 0) continue;
    const auto& st = sim->store();
    const Vec3 g{0, 0, -9.81};
    double all = 0.0, in_contact = 0.0;
    std::size_t n_contact = 0;
    for (std::size_t i = 0; i < st.size(); ++i) {
      const double f = granula::norm(st.force[i] - st.mass[i] * g);
      all += f;
      // A particle without contact force has force == m g bitwise (nothing else was added).
      if (f != 0.0) {
        in_contact += f;
        ++n_contact;
      }
    }
    const double n = static_cast<double>(st.size());
    EXPECT_NEAR(observable(*sim, "mean_particle_contact_force"), all / n, 1e-9 * all / n) << "step " << s;
    // A particle in contact whose forces cancel exactly is not told apart
    // here; with real contacts that does not happen, so the counts agree.
    EXPECT_EQ(observable(*sim, "particles_in_contact"), static_cast<double>(n_contact)) << "step " << s;
    if (n_contact > 0) {
      EXPECT_NEAR(observable(*sim, "mean_particle_contact_force_in_contact"), in_contact / n_contact,
                  1e-9 * in_contact / n_contact);
    }
    most_in_contact = std::max(most_in_contact, static_cast<double>(n_contact));
  }
  EXPECT_GT(most_in_contact, 100.0);  // the bed has landed: a real test of the sums
  EXPECT_GT(observable(*sim, "n_bridges"), 50.0);
}

TEST(ContactForceSensor, BadInputNamesTheJsonPath) {
  namespace st = granula::sensor::testing;
  const auto dir = granula::test::scratch_dir("bad");
  st::expect_refused({{"plugin", "sensor.contact_force"}, {"params", {{"every", 0}}}}, dir,
                     {"/pipeline/0/params/every"});
  st::expect_refused({{"plugin", "sensor.contact_force"}, {"params", {{"every", 2.5}}}}, dir,
                     {"/pipeline/0/params/every"});
  st::expect_refused({{"plugin", "sensor.contact_force"}, {"params", {{"evry", 10}}}}, dir,
                     {"/pipeline/0/params/evry", "every"});
}

TEST(ContactForceSensor, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("sensor_contact_force", "sensor.contact_force",
                                                                 granula::kRoleProcess);
}
