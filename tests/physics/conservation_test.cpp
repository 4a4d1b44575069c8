// SPDX-License-Identifier: MIT
// Conservation and reproducibility through the real loop: energy of an elastic
// collision, Newton's third law over a closed system, momentum, and bitwise
// identical repeated runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;

constexpr double kRadius = 2.1e-3;

double kinetic_energy(granula::kernel::Simulation& sim) {
  const auto& s = sim.store();
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    e += 0.5 * s.mass[i] * granula::norm2(s.velocity[i]) + 0.5 * s.inertia[i] * granula::norm2(s.angular_velocity[i]);
  return e;
}

// A cloud of particles with random velocities and no walls or gravity.
json gas_scene(std::uint64_t steps, std::uint64_t seed, double e, double mu) {
  json doc = granula::test::pellet_scene(2e-6, steps);
  doc["run"] = {{"seed", seed}};
  doc["particles"] = json::array(
      {{{"type", "fill"}, {"species", "p"}, {"count", 400}, {"arrangement", "random"},
        {"region", {{"type", "box"}, {"min", {-0.02, -0.02, -0.02}}, {"max", {0.02, 0.02, 0.02}}}}}});
  doc["pipeline"] = json::array({{{"plugin", "contact.hertz_mindlin"},
                                  {"params", {{"restitution", e}, {"friction", mu}, {"rolling_friction", 0.05},
                                              {"rolling_model", "cdt"}}}}});
  return doc;
}

void randomize_velocities(granula::kernel::Simulation& sim) {
  // Converging velocities so that many pairs collide within the run.
  auto& s = sim.store();
  for (std::size_t i = 0; i < s.size(); ++i) s.velocity[i] = -20.0 * s.position[i];
}

}  // namespace

TEST(Conservation, ElasticCollisionConservesEnergy) {
  // Head-on and oblique elastic collisions (e = 1 and mu = 0: sliding friction
  // would dissipate): the kinetic energy after
  // separation equals the energy before to 1e-6 relative. Velocity Verlet is
  // symplectic; with ~2000 steps per contact its energy error is ~1e-8.
  for (double angle_deg : {0.0, 30.0}) {
    const auto dir = granula::test::scratch_dir("elastic");
    const double v = 1.0, phi = angle_deg * M_PI / 180.0;
    // Centres 2r + 0.2 um apart along (cos phi, sin phi); velocities along x.
    const Vec3 half = (kRadius + 1e-7) * Vec3{std::cos(phi), std::sin(phi), 0.0};
    granula::test::write_particles_csv(dir / "p.csv", {{-1.0 * half, {v / 2, 0, 0}, {}, kRadius},
                                                        {half, {-v / 2, 0, 0}, {}, kRadius}});
    json doc = granula::test::pellet_scene(2.5e-8, 6000);
    doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
    doc["pipeline"] = json::array({{{"plugin", "contact.hertz_mindlin"},
                                    {"params", {{"restitution", 1.0}, {"friction", 0.0}, {"rolling_model", "none"}}}}});
    auto sim = granula::test::build(doc, dir);
    const double e0 = kinetic_energy(*sim);
    while (sim->step_index() < 6000) sim->step();
    ASSERT_EQ(sim->take_ended_contacts().size(), 1u);
    EXPECT_NEAR(kinetic_energy(*sim), e0, 1e-6 * e0) << angle_deg;
  }
}

TEST(Conservation, ForcesSumToZeroAndMomentumIsConserved) {
  const auto dir = granula::test::scratch_dir("closed");
  auto sim = granula::test::build(gas_scene(600, 5, 0.5, 0.4), dir, 2);
  randomize_velocities(*sim);
  auto momentum = [&] {
    Vec3 p;
    for (std::size_t i = 0; i < sim->store().size(); ++i) p += sim->store().mass[i] * sim->store().velocity[i];
    return p;
  };
  const Vec3 p0 = momentum();
  double scale = 0.0;
  for (std::size_t i = 0; i < sim->store().size(); ++i) scale += sim->store().mass[i] * granula::norm(sim->store().velocity[i]);
  std::size_t contact_steps = 0;
  while (sim->step_index() < 600) {
    sim->step();
    Vec3 total;
    double magnitude = 0.0;
    for (const Vec3& f : sim->store().force) {
      total += f;
      magnitude += granula::norm(f);
    }
    if (magnitude > 0.0) ++contact_steps;
    // Each pair force enters once with each sign: the sum is round-off only.
    EXPECT_LE(granula::norm(total), 1e-12 * magnitude + 1e-300);
  }
  EXPECT_GT(contact_steps, 100u) << "the scene must actually collide";
  EXPECT_LE(granula::norm(momentum() - p0), 1e-12 * scale);
}

TEST(Conservation, RepeatedRunsAreBitwiseIdentical) {
  for (int threads : {1, 2}) {
    std::vector<Vec3> first;
    for (int run = 0; run < 2; ++run) {
      const auto dir = granula::test::scratch_dir("repeat");
      auto sim = granula::test::build(gas_scene(500, 9, 0.6, 0.5), dir, threads);
      randomize_velocities(*sim);
      while (sim->step_index() < 500) sim->step();
      // Compare in id order (the store may have been re-sorted).
      std::vector<Vec3> x(sim->store().size());
      for (std::size_t i = 0; i < x.size(); ++i) x[sim->store().id[i] - 1] = sim->store().position[i];
      if (run == 0) {
        first = x;
      } else {
        ASSERT_EQ(first.size(), x.size());
        EXPECT_EQ(std::memcmp(first.data(), x.data(), x.size() * sizeof(Vec3)), 0) << threads << " threads";
      }
    }
  }
}
