// SPDX-License-Identifier: MIT
// Mesh contacts: one contact per touching point on flat meshes wherever the
// sphere sits, convex edges and corners of a cube, concave corners inside it,
// an STL disc against the analytic disc, and history carried across edges.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "walls/wall_set.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

using test::expect_near;
constexpr double kR = 2.1e-3;  // the benchmark's particle radius
// Geometry here is exact up to round-off of O(0.1 m) coordinates: 1e-12 m.
constexpr double kTol = 1e-12;

// Contacts of single spheres at the given centres (each sphere alone).
WallContacts contacts_at(WallSet& walls, const std::vector<Vec3>& centres, double range) {
  const std::vector<Vec3> zero(centres.size());
  const std::vector<double> r(centres.size(), kR);
  WallContacts c;
  walls.update_candidates(centres.data(), r.data(), centres.size(), range, 1e-3, true);
  walls.find_contacts(centres.data(), zero.data(), zero.data(), r.data(), centres.size(), range, c);
  return c;
}

// On a flat mesh a sphere has one contact, equal to the plane's, wherever it
// sits: inside a face, on a shared edge (straight or diagonal), on a vertex
// shared by six triangles, or anywhere at random; with a range so wide (half a
// radius) that many triangles around it are within range too.
void expect_one_flat_contact(WallSet& walls, const std::vector<Vec3>& centres, double range) {
  const WallContacts c = contacts_at(walls, centres, range);
  ASSERT_EQ(c.size(), centres.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    ASSERT_EQ(c.particle[k], static_cast<std::int32_t>(k)) << "sphere " << k << " at " << centres[k].x << ", " << centres[k].y;
    EXPECT_NEAR(c.gap[k], centres[k].z - kR, kTol);
    expect_near(c.normal[k], {0, 0, -1}, kTol);
    expect_near(c.point[k], {centres[k].x, centres[k].y, 0}, kTol);
  }
}

std::vector<Vec3> flat_positions(double h, double z) {
  std::vector<Vec3> x = {
      {5.37 * h, 4.21 * h, z},  // face interior
      {5.0 * h, 4.5 * h, z},    // shared edge along y
      {4.5 * h, 5.0 * h, z},    // shared edge along x
      {5.5 * h, 5.5 * h, z},    // diagonal edge
      {5.0 * h, 5.0 * h, z},    // vertex of six triangles
      {5.0 * h, 5.0 * h + 1e-9, z},  // next to a vertex on an edge
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(2 * h, 8 * h);
  for (int k = 0; k < 300; ++k) x.push_back({u(rng), u(rng), z});
  return x;
}

TEST(MeshContacts, FlatGridOneContactWhereverTheSphereSits) {
  for (const double h : {0.01, 0.001}) {  // triangles larger and smaller than the sphere
    WallSet walls;
    walls.add_mesh("floor", test::flat_grid(10, h), 0);
    expect_one_flat_contact(walls, flat_positions(h, kR - 1e-5), 0.0);         // resting, 10 um overlap
    expect_one_flat_contact(walls, flat_positions(h, kR + 0.3 * kR), 0.5 * kR);  // wide range, not touching
    expect_one_flat_contact(walls, flat_positions(h, 0.5 * kR), 0.0);          // deep overlap
  }
}

TEST(MeshContacts, BenchmarkPlateOneContactLikeTheAnalyticDisc) {
  // The plate as an STL file read back, against the analytic disc it
  // approximates: identical inside the inscribed 48-gon; near the rim they
  // differ by at most the sagitta R (1 - cos(pi / 48)).
  const double R = 0.155;
  const auto dir = test::temp_dir("plate");
  write_stl_ascii(dir / "plate.stl", test::ring_disc(R, 8));
  WallSet mesh, disc;
  mesh.add_mesh("plate", read_stl(dir / "plate.stl"), 0);
  disc.add_disc("plate", {0, 0, 0}, {0, 0, 1}, R, 0);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0), zz(0.5 * kR, kR + 0.2 * kR);
  std::vector<Vec3> inner, rim;
  while (inner.size() < 2000) {
    const Vec3 p{R * u(rng), R * u(rng), zz(rng)};
    const double rho = std::hypot(p.x, p.y);
    if (rho < R * std::cos(std::numbers::pi / 48) - 1e-6) inner.push_back(p);
    else if (rho < R + 0.5 * kR && rim.size() < 300) rim.push_back(p);
  }
  const double range = 0.3 * kR;
  const WallContacts a = contacts_at(mesh, inner, range), b = contacts_at(disc, inner, range);
  ASSERT_EQ(a.size(), inner.size());
  ASSERT_EQ(b.size(), inner.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.particle[k], b.particle[k]);
    EXPECT_NEAR(a.gap[k], b.gap[k], kTol);
    expect_near(a.normal[k], b.normal[k], kTol);
  }
  const double sagitta = R * (1 - std::cos(std::numbers::pi / 48));
  const WallContacts ar = contacts_at(mesh, rim, range), br = contacts_at(disc, rim, range);
  std::vector<int> count(rim.size(), 0);
  for (std::size_t k = 0; k < ar.size(); ++k) ++count[static_cast<std::size_t>(ar.particle[k])];
  std::size_t j = 0;
  for (std::size_t k = 0; k < br.size(); ++k) {
    const auto i = static_cast<std::size_t>(br.particle[k]);
    // The polygon lies inside the circle, so it can only be farther away.
    while (j < ar.size() && static_cast<std::size_t>(ar.particle[j]) < i) ++j;
    if (j < ar.size() && static_cast<std::size_t>(ar.particle[j]) == i) {
      EXPECT_GE(ar.gap[j], br.gap[k] - kTol);
      EXPECT_LE(ar.gap[j], br.gap[k] + sagitta);
    } else {
      EXPECT_GT(br.gap[k] + sagitta, range - 1e-12) << "disc contact without mesh contact, sphere " << i;
    }
  }
  for (std::size_t i = 0; i < rim.size(); ++i) EXPECT_LE(count[i], 1) << "sphere " << i;
}

TEST(MeshContacts, CubeFromOutsideEdgesAndCornersGiveOneContact) {
  const double s = 0.02, d = kR - 1e-5;
  WallSet walls;
  walls.add_mesh("cube", test::cube(s), 0);
  const double e = d / std::sqrt(2.0), c = d / std::sqrt(3.0);
  const std::vector<Vec3> centres = {
      {0.5 * s, -e, -e},         // convex edge along x
      {-c, -c, -c},              // corner
      {s / 3, s / 2, -d},        // bottom face
      {s + e, s / 2, s + e},     // top-right edge
  };
  const WallContacts k = contacts_at(walls, centres, 0.0);
  ASSERT_EQ(k.size(), 4u);
  const Vec3 normal[] = {Vec3{0, 1, 1} / std::sqrt(2.0), Vec3{1, 1, 1} / std::sqrt(3.0), {0, 0, 1},
                         Vec3{-1, 0, -1} / std::sqrt(2.0)};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(k.particle[i], static_cast<std::int32_t>(i));
    EXPECT_NEAR(k.gap[i], d - kR, kTol);
    expect_near(k.normal[i], normal[i], kTol);
  }
}

TEST(MeshContacts, ConcaveCornersInsideACubeGiveOneContactPerFace) {
  const double s = 0.02, a = kR - 1e-5;
  WallSet walls;
  walls.add_mesh("box", test::cube(s), 0);
  // Floor-wall edge: two faces; three-face corner: three (each face's contact
  // lies on its quad's diagonal, reported by two triangles and merged).
  const WallContacts k = contacts_at(walls, {{0.5 * s, a, a}, {a, a, a}}, 0.0);
  int per[2] = {0, 0};
  for (std::size_t i = 0; i < k.size(); ++i) {
    ++per[k.particle[i]];
    EXPECT_NEAR(k.gap[i], a - kR, kTol);
  }
  EXPECT_EQ(per[0], 2);
  EXPECT_EQ(per[1], 3);
}

TEST(MeshContacts, HistoryFollowsASphereRollingAcrossTriangles) {
  WallSet walls;
  walls.add_mesh("floor", test::flat_grid(10, 0.005), 0);
  const PairHistoryId h = walls.history().add_field("spring", 1, false);
  std::vector<Vec3> x = {{0.011, 0.0123, kR - 1e-5}};
  const std::vector<Vec3> zero(1);
  const std::vector<double> r = {kR};
  WallContacts c;
  std::int32_t last_element = -1;
  int changes = 0;
  for (int step = 0; step < 400; ++step) {
    walls.update_candidates(x.data(), r.data(), 1, 0.0, 1e-3, false);
    walls.find_contacts(x.data(), zero.data(), zero.data(), r.data(), 1, 0.0, c);
    ASSERT_EQ(c.size(), 1u) << "step " << step;
    EXPECT_TRUE(walls.ended_contacts().empty()) << "step " << step;  // moving on is not ending
    double* spring = walls.history().arrays().slot(h, c.slot[0]);
    if (step > 0) {
      EXPECT_EQ(spring[0], step - 1.0) << "history lost at step " << step;
    }
    spring[0] = step;  // what a plugin would accumulate
    if (c.element[0] != last_element) ++changes, last_element = c.element[0];
    x[0] += Vec3{6e-5, 4e-5, 0};
  }
  EXPECT_GT(changes, 8);  // it did cross many triangles
}

}  // namespace
}  // namespace granula::kernel
