// SPDX-License-Identifier: MIT
// The kernel's SceneQuery (what plugins get as StepContext::scene): free
// spheres against the particles through the neighbour grid, and against walls.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "support/scene.hpp"
#include "support/wet_pour.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;

// The particle a sphere touches, by brute force over the whole store.
std::int32_t brute_force(const granula::kernel::ParticleStore& s, const Vec3& x, double r) {
  std::int32_t best = -1;
  double best_gap = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double gap = std::sqrt(granula::norm2(s.position[j] - x)) - s.radius[j] - r;
    if (gap <= 0.0 && (best < 0 || gap < best_gap)) {
      best = static_cast<std::int32_t>(j);
      best_gap = gap;
    }
  }
  return best;
}

}  // namespace

TEST(SceneQuery, FindsTheTouchedParticleAsABruteForceSearchDoes) {
  // 300 pellets falling onto the wet-pour floor: after 1500 steps they have
  // moved since their last binning (up to half the skin), some have been
  // re-sorted. 20,000 random query spheres of radius 0.1 mm in the pellets'
  // region must get exactly the brute-force answer (smallest gap, gap <= 0).
  const auto dir = granula::test::scratch_dir("particles");
  json doc = granula::test::wet_pour_scene(dir);
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
                                 {{"plugin", "contact.hertz_mindlin"}, {"params", {{"restitution", 0.73}, {"friction", 0.4}}}}});
  auto sim = granula::test::build(doc, dir);
  for (int k = 0; k < 1500; ++k) sim->step();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.028, 0.028), uz(0.0, 0.03);
  const std::size_t n = 20000;
  std::vector<Vec3> x(n);
  std::vector<double> r(n, 1e-4);
  for (auto& p : x) p = {ux(rng), ux(rng), uz(rng)};
  std::vector<std::int32_t> hit(n);
  sim->scene_query().touching_particles(x.data(), r.data(), n, hit.data());
  std::size_t hits = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(hit[k], brute_force(sim->store(), x[k], r[k])) << "query " << k;
    hits += hit[k] >= 0;
  }
  EXPECT_GT(hits, 1000u);  // the bed is dense enough for many hits
  // A sphere exactly touching (gap 0) counts; one 1 nm off does not.
  const auto& s = sim->store();
  const Vec3 c = s.position[5];
  const double touch = s.radius[5] + 1e-4;
  std::vector<Vec3> edge = {c + Vec3{touch, 0, 0}, c + Vec3{touch + 1e-9, 0, 0}};
  std::vector<std::int32_t> edge_hit(2);
  sim->scene_query().touching_particles(edge.data(), r.data(), 2, edge_hit.data());
  EXPECT_EQ(edge_hit[0], brute_force(s, edge[0], 1e-4));
  EXPECT_GE(edge_hit[0], 0);
  EXPECT_EQ(edge_hit[1], brute_force(s, edge[1], 1e-4));
}

TEST(SceneQuery, FindsTheTouchedWallElement) {
  // The wet-pour walls: a mesh floor of 128 triangles at z = 0 (elements
  // 0..127), a cylinder of radius 0.03 (element 128) and a lid plane at
  // z = 0.09 (element 129). Spheres of radius 1 mm.
  const auto dir = granula::test::scratch_dir("walls");
  json doc = granula::test::wet_pour_scene(dir);
  doc["particles"] = json::array();
  doc["pipeline"] = json::array();
  auto sim = granula::test::build(doc, dir);
  const double r = 1e-3;
  std::vector<Vec3> x = {{0.001, 0.002, 0.5e-3},    // on the floor
                         {0.0, 0.0, 0.05},           // in the middle: nothing
                         {0.0295, 0.0, 0.05},        // at the side wall
                         {0.0, 0.0, 0.0895},         // under the lid
                         {0.0, 0.0, 1.001e-3}};      // just above the floor
  std::vector<double> rs(x.size(), r);
  std::vector<std::int32_t> e(x.size());
  sim->scene_query().touching_wall_elements(x.data(), rs.data(), x.size(), e.data());
  auto& walls = sim->walls();
  ASSERT_GE(e[0], 0);
  EXPECT_EQ(walls.element_wall(e[0]), 0);  // a floor triangle ...
  EXPECT_LE(walls.closest_point(e[0], x[0]).distance, r);  // ... that the sphere really touches
  EXPECT_EQ(e[1], -1);
  EXPECT_EQ(e[2], walls.first_element(1));
  EXPECT_EQ(e[3], walls.first_element(2));
  EXPECT_EQ(e[4], -1);
}
