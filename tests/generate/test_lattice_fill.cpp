// SPDX-License-Identifier: MIT
// Lattice fills: site counts against closed-form counts, lattice structure,
// bottom-up partial fills, jitter, existing particles, overfill errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fill_checks.hpp"
#include "generate/region_fill.hpp"

namespace granula::kernel {
namespace {

using test::all_inside_box;
using test::all_inside_cylinder;
using test::contains;
using test::no_overlaps;

// r = 0.5, gap = 0.05: a = 1.05 (times the documented 1 + 1e-10, which moves
// sites by < 1e-8 over these sizes: the tolerance of position comparisons).
// Box edges are chosen away from multiples of the lattice steps so that no
// site sits near a limit.
constexpr double kR = 0.5, kA = 1.05;
const Vec3 kLo{0, 0, 0}, kHi{9.9, 7.7, 5.2};

FillSpec lattice_spec(LatticeType type, std::size_t count) {
  FillSpec spec;
  spec.region = BoxRegion{kLo, kHi};
  spec.arrangement = Arrangement::kLattice;
  spec.lattice = type;
  spec.count = count;
  spec.radius_min = spec.radius_max = kR;
  spec.gap = 0.05;
  spec.seed = 5;
  return spec;
}

std::size_t floor_count(double length, double step) { return static_cast<std::size_t>(std::floor(length / step)); }

// Number of sites at distance a (to rounding, 1e-9 a) from site i; fails the
// test if any is closer, which would be an overlap of the a/2 spheres.
int neighbours_at_spacing(const ParticleRecords& p, std::size_t i, double a) {
  int n = 0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    const double d = norm(p.position[j] - p.position[i]);
    EXPECT_GE(d, a * (1 - 1e-12)) << "sites " << i << " and " << j;
    n += d < a * (1 + 1e-9);
  }
  return n;
}

bool interior(const Vec3& c, double margin) {
  for (int k = 0; k < 3; ++k) {
    if (c[k] - kLo[k] < margin || kHi[k] - c[k] < margin) return false;
  }
  return true;
}

TEST(LatticeFill, SimpleCubicBoxSiteCountIsTheProductOfFloors) {
  // Sites keep a/2 from each face and are a apart: floor(L/a) per axis.
  const std::size_t expected = floor_count(9.9, kA) * floor_count(7.7, kA) * floor_count(5.2, kA);  // 9*7*4
  ASSERT_EQ(expected, 252u);
  EXPECT_EQ(lattice_site_count(lattice_spec(LatticeType::kSimpleCubic, 1)), expected);
  const ParticleRecords p = fill_region(lattice_spec(LatticeType::kSimpleCubic, expected));
  EXPECT_EQ(p.size(), expected);
  EXPECT_TRUE(all_inside_box(p, kLo, kHi));
  EXPECT_TRUE(no_overlaps(p));
}

TEST(LatticeFill, HcpBoxSiteCountMatchesTheRowByRowCount) {
  // Closed form for the documented hcp layout (origin a/2 from the min faces):
  // layers a sqrt(2/3) apart from z = a/2; A layers have rows a sqrt(3)/2
  // apart from y = a/2, B layers from y = a/2 + a sqrt(3)/6. Rows start at
  // x = a/2 (A even rows, B odd rows) or x = a (the others). A site fits when
  // it keeps a/2 from the max faces.
  const double dz = kA * std::sqrt(2.0 / 3.0), row = kA * std::sqrt(3.0) / 2.0;
  const auto fit = [](double room, double step) { return room < 0 ? 0 : static_cast<std::size_t>(room / step) + 1; };
  const std::size_t long_row = fit(9.9 - kA, kA), short_row = fit(9.9 - 1.5 * kA, kA);  // 9, 8
  std::size_t expected = 0;
  for (std::size_t layer = 0; layer < fit(5.2 - kA, dz); ++layer) {
    const bool b = layer % 2 == 1;
    const std::size_t rows = fit(7.7 - kA - (b ? kA * std::sqrt(3.0) / 6.0 : 0.0), row);
    for (std::size_t j = 0; j < rows; ++j) expected += ((j % 2 == 1) == b) ? long_row : short_row;
  }
  // Layers A B A B A; A: 8 rows (4 * 9 + 4 * 8 sites), B: 7 rows (3 * 9 + 4 * 8).
  ASSERT_EQ(expected, 3u * 68 + 2u * 59);
  EXPECT_EQ(lattice_site_count(lattice_spec(LatticeType::kHexagonalClosePacked, 1)), expected);
}

TEST(LatticeFill, SimpleCubicInteriorSitesHaveSixNeighboursAtSpacing) {
  const ParticleRecords p = fill_region(lattice_spec(LatticeType::kSimpleCubic, 252));
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!interior(p.position[i], 1.5 * kA)) continue;
    EXPECT_EQ(neighbours_at_spacing(p, i, kA), 6) << "site " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(LatticeFill, HcpInteriorSitesHaveTwelveNeighboursAndLayersRepeatAbab) {
  FillSpec spec = lattice_spec(LatticeType::kHexagonalClosePacked, 0);
  spec.count = lattice_site_count(spec);
  const ParticleRecords p = fill_region(spec);
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!interior(p.position[i], 1.5 * kA)) continue;
    EXPECT_EQ(neighbours_at_spacing(p, i, kA), 12) << "site " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // hcp, not fcc: every site of layer 2 lies straight above one of layer 0
  // (two layer steps, 2 a sqrt(2/3), higher).
  const double dz = kA * std::sqrt(2.0 / 3.0);
  const double z0 = p.position[0].z;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.position[i].z - (z0 + 2 * dz)) > 1e-8) continue;
    bool above = false;
    for (std::size_t j = 0; j < p.size() && !above; ++j) {
      above = norm(p.position[j] - (p.position[i] - Vec3{0, 0, 2 * dz})) < 1e-8;
    }
    EXPECT_TRUE(above) << "site " << i;
  }
}

TEST(LatticeFill, BoxLatticeIsCentredInXAndY) {
  const ParticleRecords p = fill_region(lattice_spec(LatticeType::kSimpleCubic, 252));
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const Vec3& c : p.position) {
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  // Equal margins to rounding of lengths ~10 (1e-12).
  EXPECT_NEAR(lo[0] - kLo.x, kHi.x - hi[0], 1e-12);
  EXPECT_NEAR(lo[1] - kLo.y, kHi.y - hi[1], 1e-12);
}

TEST(LatticeFill, PartialFillStacksFullLayersFromTheBottomAndSpreadsTheTopLayer) {
  // 20 x 20 sites per layer; 600 particles = one full layer and half of the next.
  FillSpec spec = lattice_spec(LatticeType::kSimpleCubic, 600);
  spec.region = BoxRegion{{0, 0, 0}, {20 * kA + 0.01, 20 * kA + 0.01, 10.0}};
  const ParticleRecords p = fill_region(spec);
  ASSERT_EQ(p.size(), 600u);
  std::size_t layer0 = 0, layer1 = 0;
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const Vec3& c : p.position) {
    if (std::abs(c.z - kA / 2) < 1e-8) {
      ++layer0;
    } else if (std::abs(c.z - 1.5 * kA) < 1e-8) {
      ++layer1;
      lo[0] = std::min(lo[0], c.x), hi[0] = std::max(hi[0], c.x);
      lo[1] = std::min(lo[1], c.y), hi[1] = std::max(hi[1], c.y);
    }
  }
  EXPECT_EQ(layer0, 400u);
  EXPECT_EQ(layer1, 200u);
  // The half layer is a random subset of the 20 x 20 sites, not the first ten
  // rows: it reaches the outermost rows and columns (each of which a random
  // half misses with probability ~2^-20).
  EXPECT_NEAR(hi[0] - lo[0], 19 * kA, 1e-8);
  EXPECT_NEAR(hi[1] - lo[1], 19 * kA, 1e-8);
}

TEST(LatticeFill, JitteredPolydisperseBoxAndTiltedCylinderStayInsideAndApart) {
  // Full jitter (the largest the guarantee allows) with radii over a range:
  // the worst case for the no-overlap promise.
  FillSpec box = lattice_spec(LatticeType::kSimpleCubic, 0);
  box.radius_min = 0.3;
  box.jitter = 1.0;
  box.gap = 0.2;
  box.count = lattice_site_count(box);
  const ParticleRecords a = fill_region(box);
  EXPECT_TRUE(all_inside_box(a, kLo, kHi));
  EXPECT_TRUE(no_overlaps(a));
  for (const double r : a.radius) {
    EXPECT_GE(r, 0.3);
    EXPECT_LE(r, 0.5);
  }

  FillSpec cyl = box;
  const Vec3 base{1, 2, 3}, axis{-1, 0.5, 2};
  cyl.region = CylinderRegion{base, axis, 4.0, 6.0};
  cyl.lattice = LatticeType::kHexagonalClosePacked;
  cyl.count = lattice_site_count(cyl);
  ASSERT_GT(cyl.count, 100u);
  const ParticleRecords b = fill_region(cyl);
  EXPECT_TRUE(all_inside_cylinder(b, base, axis, 4.0, 6.0));
  EXPECT_TRUE(no_overlaps(b));
}

TEST(LatticeFill, TouchingSpheresInATiltedCylinderNeverOverlapByRounding) {
  // gap = 0: neighbours and faces touch in exact arithmetic, and the tilted
  // frame rounds every coordinate; the exact checks must still pass.
  FillSpec spec = lattice_spec(LatticeType::kHexagonalClosePacked, 0);
  spec.gap = 0.0;
  const Vec3 base{0.3, 0.7, -0.2}, axis{0.3, -0.4, 0.5};
  spec.region = CylinderRegion{base, axis, 5.0, 5.0};
  spec.count = lattice_site_count(spec);
  ASSERT_GT(spec.count, 200u);
  const ParticleRecords p = fill_region(spec);
  EXPECT_TRUE(all_inside_cylinder(p, base, axis, 5.0, 5.0));
  EXPECT_TRUE(no_overlaps(p));
}

TEST(LatticeFill, JitterMovesSitesByAtMostItsBound) {
  // All sites, so that both fills use the same sites (in a partial top layer
  // the random subset would differ, since jitter draws come before it).
  FillSpec spec = lattice_spec(LatticeType::kHexagonalClosePacked, 0);
  spec.count = lattice_site_count(spec);
  const ParticleRecords still = fill_region(spec);
  spec.jitter = 0.5;
  const ParticleRecords moved = fill_region(spec);
  ASSERT_EQ(still.size(), moved.size());
  std::size_t unmoved = 0;
  for (std::size_t i = 0; i < still.size(); ++i) {
    const double d = norm(moved.position[i] - still.position[i]);
    EXPECT_LE(d, 0.5 * 0.05 * kR) << "particle " << i;  // jitter * gap * r_max
    unmoved += d == 0.0;
  }
  EXPECT_EQ(unmoved, 0u);
}

TEST(LatticeFill, SameSeedSameBitsOtherSeedOtherPositions) {
  FillSpec spec = lattice_spec(LatticeType::kHexagonalClosePacked, 250);
  spec.jitter = 1.0;
  spec.radius_min = 0.4;
  const ParticleRecords a = fill_region(spec), b = fill_region(spec);
  spec.seed = 6;
  const ParticleRecords c = fill_region(spec);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.radius.data(), b.radius.data(), a.size() * sizeof(double)), 0);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a.position[i].x == c.position[i].x;
  EXPECT_LT(same, 5u);
}

TEST(LatticeFill, CylinderSiteCountIsLatticePointsInTheDiscTimesLayers) {
  // Simple cubic sites in a cylinder: the points (i a, j a) with
  // i^2 + j^2 <= ((R - a/2) / a)^2, in floor(L / a) layers, whatever the axis.
  // R = 6.3: ((6.3 - 0.525) / 1.05)^2 = 30.25, not an integer.
  const double radius = 6.3, length = 4.4;
  std::size_t disc = 0;
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) disc += i * i + j * j <= 30.25;
  }
  const std::size_t expected = disc * floor_count(length, kA);
  FillSpec spec = lattice_spec(LatticeType::kSimpleCubic, 1);
  spec.region = CylinderRegion{{0, 0, 0}, {0, 0, 1}, radius, length};
  EXPECT_EQ(lattice_site_count(spec), expected);
  spec.region = CylinderRegion{{1, -1, 2}, {1, 1, 1}, radius, length};
  EXPECT_EQ(lattice_site_count(spec), expected);
}

TEST(LatticeFill, SkipsSitesNearExistingParticles) {
  FillSpec spec = lattice_spec(LatticeType::kSimpleCubic, 252);
  spec.jitter = 0.5;
  const ParticleRecords all_sites = fill_region(lattice_spec(LatticeType::kSimpleCubic, 252));
  ParticleRecords existing;
  existing.add(1, 0, {5.0, 3.9, 2.6}, 1.7);
  existing.add(2, 0, {0.2, 0.2, 0.2}, 0.3);
  // Free sites: those whose sphere, even jittered by its bound, keeps clear:
  // |site - c| >= r_e + r + jitter gap r.
  std::size_t free_sites = 0;
  for (const Vec3& s : all_sites.position) {
    bool clear = true;
    for (std::size_t e = 0; e < existing.size(); ++e) {
      clear = clear && norm(s - existing.position[e]) >= existing.radius[e] + kR + 0.5 * 0.05 * kR;
    }
    free_sites += clear;
  }
  ASSERT_LT(free_sites, 252u);
  spec.count = free_sites;
  const ParticleRecords p = fill_region(spec, {existing.position, existing.radius});
  EXPECT_EQ(p.size(), free_sites);
  EXPECT_TRUE(test::no_overlaps_with(existing, p));
  spec.count = free_sites + 1;
  try {
    fill_region(spec, {existing.position, existing.radius});
    FAIL() << "expected an overfill error";
  } catch (const ParticleInputError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "only " + std::to_string(free_sites) + " of " + std::to_string(free_sites + 1) +
                                   " particles fit"))
        << what;
    EXPECT_TRUE(contains(what, std::to_string(free_sites) + " free sites of 252")) << what;
    // Box 9.9 x 7.7 x 5.2.
    EXPECT_TRUE(contains(what, "box region volume 396.396 m3")) << what;
    EXPECT_TRUE(contains(what, "(or a smaller lattice gap)")) << what;
  }
}

}  // namespace
}  // namespace granula::kernel
