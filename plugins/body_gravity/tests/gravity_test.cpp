// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "gravity_physics.hpp"
#include "support/scene.hpp"

using granula::Vec3;
using nlohmann::json;

TEST(Gravity, ForceIsMassTimesG) {
  const Vec3 f = granula::gravity::force(2.5, {0.0, 1.0, -9.81});
  EXPECT_EQ(f.x, 0.0);
  EXPECT_EQ(f.y, 2.5);
  EXPECT_EQ(f.z, -2.5 * 9.81);
}

TEST(Gravity, FreeFallFollowsTheParabolaThroughTheKernelLoop) {
  // Velocity Verlet integrates a constant force exactly, so after n steps
  // z = z0 + v0 t + g t^2 / 2 and v = v0 + g t up to round-off (1e-12 relative).
  const auto dir = granula::test::scratch_dir("free_fall");
  const Vec3 x0{0.01, -0.02, 0.05}, v0{0.3, 0.0, 1.0};
  const Vec3 g{0.5, 0.0, -9.81};
  granula::test::write_particles_csv(dir / "p.csv", {{x0, v0, {}, 2.1e-3}});
  json doc = granula::test::pellet_scene(1e-4, 500);
  doc["domain"] = {{"min", {-1, -1, -1}}, {"max", {1, 1, 1}}};
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {g.x, g.y, g.z}}}}}});
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 500) sim->step();
  const double t = sim->time();
  const Vec3 x = sim->store().position[0], v = sim->store().velocity[0];
  const Vec3 x_exact = x0 + t * v0 + 0.5 * t * t * g;
  const Vec3 v_exact = v0 + t * g;
  EXPECT_NEAR(x.x, x_exact.x, 1e-12);
  EXPECT_NEAR(x.z, x_exact.z, 1e-12);
  EXPECT_NEAR(v.x, v_exact.x, 1e-12);
  EXPECT_NEAR(v.z, v_exact.z, 1e-12);
  EXPECT_DOUBLE_EQ(t, 0.05);
}
