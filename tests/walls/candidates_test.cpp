// SPDX-License-Identifier: MIT
// The candidate list: completeness against brute force, the rebuild criterion
// for moving particles and walls, and history across rebuilds and re-sorts.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "walls/wall_set.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

constexpr double kPi = std::numbers::pi;

bool listed(const WallSet& w, std::size_t i, std::int32_t e) {
  const auto& o = w.candidate_offsets();
  const auto& el = w.candidate_elements();
  return std::binary_search(el.begin() + o[i], el.begin() + o[i + 1], e);
}

std::int32_t slot_of(const WallSet& w, std::size_t i, std::int32_t e) {
  const auto& o = w.candidate_offsets();
  const auto& el = w.candidate_elements();
  const auto it = std::lower_bound(el.begin() + o[i], el.begin() + o[i + 1], e);
  return (it != el.begin() + o[i + 1] && *it == e) ? static_cast<std::int32_t>(it - el.begin()) : -1;
}

// Every element within contact range of every particle must be listed: the
// guarantee the skin criterion gives between rebuilds.
void expect_complete(const WallSet& w, const std::vector<Vec3>& x, const std::vector<double>& r, double range) {
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::int32_t e = 0; e < static_cast<std::int32_t>(w.element_count()); ++e) {
      const WallPoint p = w.closest_point(e, x[i]);
      if (p.valid && p.distance - r[i] < range) {
        EXPECT_TRUE(listed(w, i, e)) << "particle " << i << " element " << e;
      }
    }
}

// A scene with one wall of each type; the mesh is the benchmark-like plate.
void scene(WallSet& w, const RigidMotion& plate_motion = {}) {
  w.add_plane("floor", {0, 0, -0.01}, {0, 0, 1}, 0);
  w.add_disc("lid", {0, 0, 0.05}, {0, 0, -1}, 0.1, 0);
  w.add_cylinder("chamber", {0, 0, -0.02}, {0, 0, 1}, 0.12, 0.1, CylinderSide::kInside, 0);
  w.add_mesh("plate", test::ring_disc(0.155, 8), 0, plate_motion);
}

std::vector<Vec3> random_points(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-0.14, 0.14), z(-0.02, 0.06);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = {xy(rng), xy(rng), z(rng)};
  return x;
}

TEST(WallCandidates, ListIsSortedAndMatchesBruteForce) {
  WallSet w;
  scene(w);
  const auto x = random_points(3000, 1);
  const std::vector<double> r(x.size(), 2.1e-3);
  const double range = 2e-4, skin = 1e-3;
  w.update_candidates(x.data(), r.data(), x.size(), range, skin, true);
  const auto& o = w.candidate_offsets();
  const auto& el = w.candidate_elements();
  ASSERT_EQ(o.size(), x.size() + 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_TRUE(std::is_sorted(el.begin() + o[i], el.begin() + o[i + 1]));
    // Exactly the elements with gap < range + skin (cylinder: within the axial margin).
    for (std::int32_t e = 0; e < static_cast<std::int32_t>(w.element_count()); ++e) {
      const WallPoint p = w.closest_point(e, x[i]);
      const bool cyl = w.element_wall(e) == 2;
      const double s = x[i].z + 0.02;
      const bool axial_ok = !cyl || (s >= -(range + skin) && s <= 0.1 + range + skin);
      EXPECT_EQ(listed(w, i, e), axial_ok && p.distance - r[i] < range + skin) << i << " " << e;
    }
  }
}

// Particles drift randomly and the plate turns; after each update the list
// must still hold every element in range.
TEST(WallCandidates, StaysCompleteWhileParticlesAndMeshMove) {
  WallSet w;
  scene(w, RigidMotion::rotation({0.01, 0, 0}, {0, 0.1, 1}, 300.0));
  auto x = random_points(400, 2);
  const std::vector<double> r(x.size(), 2.1e-3);
  std::mt19937 rng(3);
  std::normal_distribution<double> step(0.0, 2e-5);
  const double dt = 2e-5;
  for (int s = 0; s <= 300; ++s) {
    w.set_time(s * dt);
    w.update_candidates(x.data(), r.data(), x.size(), 1e-4, 1e-3, false);
    if (s % 30 == 0) expect_complete(w, x, r, 1e-4);
    for (auto& p : x) p += Vec3{step(rng), step(rng), step(rng)};
  }
  EXPECT_GT(w.candidate_stats().by_displacement, 3u);
}

// Steps until a wall moving at constant speed u has moved more than skin / 2.
int steps_per_rebuild(double u, double dt, double skin) { return static_cast<int>(std::floor(0.5 * skin / (u * dt))) + 1; }

TEST(WallCandidates, PlaneMovingAlongItsNormalTriggersRebuilds) {
  WallSet w;
  const double u = 0.013, dt = 1e-3, skin = 1e-3;  // 38.5 steps per skin/2: no ties
  w.add_plane("piston", {0, 0, 0}, {0, 0, 1}, 0, RigidMotion::translation({0, 0, u}));
  const std::vector<Vec3> x = {{0, 0, 0.005}};
  const std::vector<double> r = {0.002};
  std::vector<int> rebuilt_at;
  for (int s = 0; s <= 200; ++s) {
    w.set_time(s * dt);
    if (w.update_candidates(x.data(), r.data(), 1, 0.0, skin, false)) rebuilt_at.push_back(s);
  }
  // The first build at step 0, then every k steps, with k from u t > skin / 2.
  const int k = steps_per_rebuild(u, dt, skin);
  ASSERT_GE(rebuilt_at.size(), 3u);
  for (std::size_t j = 0; j < rebuilt_at.size(); ++j) EXPECT_EQ(rebuilt_at[j], static_cast<int>(j) * k);
  EXPECT_EQ(w.rebuild_count(), rebuilt_at.size());
}

TEST(WallCandidates, InvariantMotionsDoNotTriggerRebuilds) {
  WallSet w;
  // A disc and a cylinder turning about their own axes, a plane sliding within
  // itself and one turning about its normal: their surfaces do not move.
  w.add_disc("rotor", {0, 0, 0}, {0, 0, 1}, 0.134, 0, RigidMotion::rotation({0, 0, -1}, {0, 0, 2}, 300.0));
  w.add_cylinder("drum", {0, 0, 0}, {0, 0, 1}, 0.137, 0.4, CylinderSide::kInside, 0,
                 RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, -50.0));
  w.add_plane("belt", {0, 0, -0.1}, {0, 0, 1}, 0, RigidMotion::translation({1.0, 0.5, 0}));
  w.add_plane("turntable", {0, 0, 0.3}, {0, 0, -1}, 0, RigidMotion::rotation({0.2, 0.1, 0}, {0, 0, 1}, 100.0));
  const auto x = random_points(200, 4);
  const std::vector<double> r(x.size(), 2.1e-3);
  for (int s = 0; s < 2000; ++s) {
    w.set_time(s * 2e-6);
    w.update_candidates(x.data(), r.data(), x.size(), 0.0, 1.05e-3, false);
  }
  EXPECT_EQ(w.rebuild_count(), 1u);
}

TEST(WallCandidates, OffAxisDiscAndRotatingMeshTriggerRebuilds) {
  // The rotating-plate benchmark's STL disc: R = 0.155 m at 300 rpm, skin
  // 1.05 mm, dt 2e-6 s. A rim point moves the chord 2 R sin(omega t / 2), which
  // exceeds skin / 2 after t* = (2 / omega) asin(skin / (4 R)); the rim bounds
  // the whole mesh, so every ceil(t* / dt) steps there is a rebuild.
  const double omega = 300.0 * 2 * kPi / 60, R = 0.155, skin = 1.05e-3, dt = 2e-6;
  WallSet w;
  w.add_mesh("plate", test::ring_disc(R, 8), 0, RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 300.0));
  const std::vector<Vec3> x = {{0.05, 0, 0.002}};
  const std::vector<double> r = {2.1e-3};
  const int steps = 2000;
  for (int s = 0; s <= steps; ++s) {
    w.set_time(s * dt);
    w.update_candidates(x.data(), r.data(), 1, 0.0, skin, false);
  }
  const int k = static_cast<int>(std::floor(2.0 / omega * std::asin(skin / (4 * R)) / dt)) + 1;
  EXPECT_EQ(w.candidate_stats().by_displacement, static_cast<std::size_t>(steps / k));
  // An analytic disc turning about an axis off its centre moves too.
  WallSet off;
  off.add_disc("wobble", {0.01, 0, 0}, {0, 0, 1}, 0.1, 0, RigidMotion::rotation({0, 0, 0}, {0, 0, 1}, 300.0));
  for (int s = 0; s <= steps; ++s) {
    off.set_time(s * dt);
    off.update_candidates(x.data(), r.data(), 1, 0.0, skin, false);
  }
  EXPECT_GT(off.rebuild_count(), 1u);
}

TEST(WallCandidates, ParticleMotionRadiusGrowthAndRangeGrowthTrigger) {
  WallSet w;
  w.add_plane("floor", {0, 0, 0}, {0, 0, 1}, 0);
  std::vector<Vec3> x = {{0, 0, 0.01}, {0.1, 0, 0.01}};
  std::vector<double> r = {0.002, 0.002};
  const double skin = 1e-3;
  w.update_candidates(x.data(), r.data(), 2, 0.0, skin, false);
  x[1].x += 0.49e-3;  // sideways, still below skin / 2
  EXPECT_FALSE(w.update_candidates(x.data(), r.data(), 2, 0.0, skin, false));
  x[1].x += 0.02e-3;
  EXPECT_TRUE(w.update_candidates(x.data(), r.data(), 2, 0.0, skin, false));
  r[0] += 0.6e-3;  // a growing coating counts like a displacement
  EXPECT_TRUE(w.update_candidates(x.data(), r.data(), 2, 0.0, skin, false));
  EXPECT_FALSE(w.update_candidates(x.data(), r.data(), 2, 0.4e-3, skin, false));
  EXPECT_TRUE(w.update_candidates(x.data(), r.data(), 2, 0.6e-3, skin, false));
  EXPECT_TRUE(w.update_candidates(x.data(), r.data(), 2, 0.6e-3, skin, true));  // forced
  EXPECT_EQ(w.candidate_stats().forced, 2u);
  EXPECT_EQ(w.candidate_stats().by_displacement, 3u);
}

// Writes a recognisable value into a pair's history, as a plugin would.
void put(WallSet& w, std::int32_t slot, double value) {
  double* h = w.history().arrays().slot(PairHistoryId{0, 3}, slot);
  h[0] = value, h[1] = -value, h[2] = 2 * value;
}
double get(WallSet& w, std::int32_t slot) {
  const double* h = w.history().arrays().slot(PairHistoryId{0, 3}, slot);
  EXPECT_EQ(h[1], -h[0]);
  EXPECT_EQ(h[2], 2 * h[0]);
  return h[0];
}

TEST(WallHistory, SurvivesRebuildsThatChangeTheList) {
  WallSet w;
  w.add_plane("floor", {0, 0, 0}, {0, 0, 1}, 0);
  w.add_plane("side", {0.1, 0, 0}, {-1, 0, 0}, 0);
  w.history().add_field("spring", 3, false);
  std::vector<Vec3> x = {{0.05, 0, 0.0019}, {0.02, 0, 0.0018}};
  const std::vector<double> r = {0.002, 0.002};
  w.update_candidates(x.data(), r.data(), 2, 0.0, 1e-3, true);
  WallContacts c;
  w.find_contacts(x.data(), x.data(), x.data(), r.data(), 2, 0.0, c);
  ASSERT_EQ(c.size(), 2u);
  put(w, slot_of(w, 0, 0), 7.0);
  put(w, slot_of(w, 1, 0), 9.0);
  // Particle 0 slides next to the side wall: a rebuild inserts the pair (0, side)
  // before (1, floor), shifting its slot; both floor histories must follow.
  x[0].x = 0.0975;
  ASSERT_TRUE(w.update_candidates(x.data(), r.data(), 2, 0.0, 1e-3, false));
  ASSERT_TRUE(listed(w, 0, 1));
  EXPECT_EQ(get(w, slot_of(w, 0, 0)), 7.0);
  EXPECT_EQ(get(w, slot_of(w, 1, 0)), 9.0);
  EXPECT_EQ(get(w, slot_of(w, 0, 1)), 0.0);
}

TEST(WallHistory, FollowsParticlesThroughResortInsertAndDelete) {
  WallSet w;
  w.add_plane("floor", {0, 0, 0}, {0, 0, 1}, 0);
  w.history().add_field("spring", 3, false);
  std::vector<Vec3> x = {{0, 0, 0.0019}, {1, 0, 0.0018}, {2, 0, 0.0017}};
  std::vector<double> r(3, 0.002);
  w.update_candidates(x.data(), r.data(), 3, 0.0, 1e-3, true);
  WallContacts c;
  w.find_contacts(x.data(), x.data(), x.data(), r.data(), 3, 0.0, c);
  for (std::size_t i = 0; i < 3; ++i) put(w, slot_of(w, i, 0), 10.0 + static_cast<double>(i));
  // Re-sort (old 0 -> 2, old 2 -> 0), delete old 1, insert a new particle at 1.
  w.remap_particles({2, -1, 0}, 3);
  EXPECT_THROW(w.find_contacts(x.data(), x.data(), x.data(), r.data(), 3, 0.0, c), std::logic_error);
  x = {{2, 0, 0.0017}, {5, 0, 0.0015}, {0, 0, 0.0019}};
  EXPECT_TRUE(w.update_candidates(x.data(), r.data(), 3, 0.0, 1e-3, false));
  EXPECT_EQ(get(w, slot_of(w, 0, 0)), 12.0);
  EXPECT_EQ(get(w, slot_of(w, 1, 0)), 0.0);
  EXPECT_EQ(get(w, slot_of(w, 2, 0)), 10.0);
  // Two remaps before one rebuild compose: swap twice is the identity.
  w.remap_particles({1, 0, 2}, 3);
  w.remap_particles({1, 0, 2}, 3);
  w.update_candidates(x.data(), r.data(), 3, 0.0, 1e-3, false);
  EXPECT_EQ(get(w, slot_of(w, 0, 0)), 12.0);
  EXPECT_EQ(get(w, slot_of(w, 2, 0)), 10.0);
  EXPECT_THROW(w.remap_particles({0, 1}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace granula::kernel
