// SPDX-License-Identifier: MIT
// Random sequential addition fills: geometry, radii, determinism, existing
// particles, overfill errors.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstring>
#include <numbers>

#include "fill_checks.hpp"
#include "generate/deterministic_random.hpp"
#include "generate/region_fill.hpp"

namespace granula::kernel {
namespace {

using test::all_inside_box;
using test::all_inside_cylinder;
using test::contains;
using test::no_overlaps;

FillSpec box_spec(std::size_t count, double r, double edge) {
  FillSpec spec;
  spec.region = BoxRegion{{0, 0, 0}, {edge, edge, edge}};
  spec.count = count;
  spec.radius_min = spec.radius_max = r;
  spec.seed = 42;
  return spec;
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

TEST(RandomFill, BoxParticlesInsideApartWithGivenIdsSpeciesVelocity) {
  // 2000 spheres of r = 1 in a 40^3 box: packing fraction 0.13.
  FillSpec spec = box_spec(2000, 1.0, 40.0);
  spec.species = 3;
  spec.first_id = 101;
  spec.velocity = {0.5, -1.0, 2.0};
  const ParticleRecords p = fill_region(spec);
  ASSERT_EQ(p.size(), 2000u);
  ASSERT_TRUE(p.consistent());
  EXPECT_TRUE(all_inside_box(p, {0, 0, 0}, {40, 40, 40}));
  EXPECT_TRUE(no_overlaps(p));
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], 101 + i);
    EXPECT_EQ(p.species[i], 3);
    EXPECT_EQ(p.radius[i], 1.0);
    EXPECT_EQ(p.velocity[i].z, 2.0);
    EXPECT_EQ(norm2(p.angular_velocity[i]), 0.0);
  }
}

TEST(RandomFill, DenseBoxStaysApart) {
  // Packing fraction 0.27, well into the range where a broken grid search
  // would let overlaps through (most tries hit a neighbour), yet safely below
  // where RSA in this small walled box jams (about 0.30).
  const double r = 0.5, edge = 12.0;
  const auto n = static_cast<std::size_t>(0.27 * edge * edge * edge / sphere_volume(r));
  const ParticleRecords p = fill_region(box_spec(n, r, edge));
  ASSERT_EQ(p.size(), n);
  EXPECT_TRUE(all_inside_box(p, {0, 0, 0}, {edge, edge, edge}));
  EXPECT_TRUE(no_overlaps(p));
}

TEST(RandomFill, TiltedCylinderParticlesInsideAndApart) {
  FillSpec spec;
  const Vec3 base{0.1, -0.2, 0.3}, axis{1, 2, 2};  // not unit: the fill normalizes it
  spec.region = CylinderRegion{base, axis, 0.05, 0.12};
  spec.count = 1500;
  spec.radius_min = spec.radius_max = 2.1e-3;
  const ParticleRecords p = fill_region(spec);
  ASSERT_EQ(p.size(), 1500u);
  EXPECT_TRUE(all_inside_cylinder(p, base, axis, 0.05, 0.12));
  EXPECT_TRUE(no_overlaps(p));
}

TEST(RandomFill, UniformRadiusRangeIsRespectedAndUniform) {
  FillSpec spec = box_spec(3000, 0.0, 60.0);
  spec.radius_min = 0.5;
  spec.radius_max = 1.5;
  const ParticleRecords p = fill_region(spec);
  ASSERT_EQ(p.size(), 3000u);
  EXPECT_TRUE(all_inside_box(p, {0, 0, 0}, {60, 60, 60}));
  EXPECT_TRUE(no_overlaps(p));
  double sum = 0.0, lo = 1e9, hi = -1e9;
  for (const double r : p.radius) {
    ASSERT_GE(r, 0.5);
    ASSERT_LE(r, 1.5);
    sum += r;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  // Radii are drawn before placement and every particle is placed, so they are
  // iid uniform on [0.5, 1.5]: mean 1, standard deviation 1/sqrt(12). The
  // sample mean of 3000 is within 5 standard errors (0.0264) unless the
  // distribution is wrong (chance ~6e-7).
  EXPECT_NEAR(sum / 3000.0, 1.0, 5.0 / std::sqrt(12.0 * 3000.0));
  // The extremes of 3000 uniform draws lie within 10/3000 of the ends except
  // with probability ~2 e^-10.
  EXPECT_LT(lo, 0.5 + 10.0 / 3000.0);
  EXPECT_GT(hi, 1.5 - 10.0 / 3000.0);
}

TEST(RandomFill, SameSeedSameBitsOtherSeedOtherPositions) {
  FillSpec spec = box_spec(500, 1.0, 30.0);
  spec.radius_min = 0.8;
  const ParticleRecords a = fill_region(spec), b = fill_region(spec);
  spec.seed = 43;
  const ParticleRecords c = fill_region(spec);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.radius.data(), b.radius.data(), a.size() * sizeof(double)), 0);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += (norm2(a.position[i] - c.position[i]) == 0.0);
  EXPECT_EQ(same, 0u);
}

TEST(RandomFill, FirstParticleFollowsTheDocumentedDraws) {
  // The fill's documented recipe, redone here from the raw engine words: a
  // fixed radius takes no draw; the first try in an empty box always succeeds
  // and is lo + (hi - lo) * (word >> 11) 2^-53 per coordinate, with lo = min + r.
  // This pins the number stream, so a change (or a std distribution sneaking
  // in) shows up as a failure here, on every platform.
  const FillSpec spec = box_spec(1, 1.0, 10.0);
  std::mt19937_64 engine(spec.seed);
  double expected[3];
  for (double& e : expected) e = 1.0 + (9.0 - 1.0) * (static_cast<double>(engine() >> 11) * 0x1.0p-53);
  const ParticleRecords p = fill_region(spec);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.position[0].x, expected[0]);
  EXPECT_EQ(p.position[0].y, expected[1]);
  EXPECT_EQ(p.position[0].z, expected[2]);
}

TEST(RandomFill, EngineIsTheStandardMersenneTwister) {
  // C++ [rand.predef]: the 10000th output of a default-constructed
  // mt19937_64 is 9981545732273789042.
  Rng rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
}

TEST(RandomFill, AvoidsEarlierFillsAndALargeExistingSphere) {
  FillSpec first = box_spec(800, 1.0, 30.0);
  const ParticleRecords a = fill_region(first);
  // A sphere of radius 8 in the middle: larger than a grid cell many times
  // over, so it exercises the grid's list of large spheres.
  ParticleRecords earlier = a;
  earlier.add(9999, 0, {15, 15, 15}, 8.0);
  FillSpec second = box_spec(800, 0.7, 30.0);
  second.seed = 7;
  const ParticleRecords b = fill_region(second, {earlier.position, earlier.radius});
  ASSERT_EQ(b.size(), 800u);
  EXPECT_TRUE(all_inside_box(b, {0, 0, 0}, {30, 30, 30}));
  EXPECT_TRUE(test::no_overlaps_with(earlier, b));
}

TEST(RandomFill, ExistingParticlesOutsideTheRegionAreHarmless) {
  ParticleRecords outside;
  outside.add(1, 0, {-5, -5, -5}, 1.0);
  outside.add(2, 0, {100, 0, 0}, 50.0);
  const ParticleRecords p = fill_region(box_spec(200, 1.0, 20.0), {outside.position, outside.radius});
  ASSERT_EQ(p.size(), 200u);
  EXPECT_TRUE(test::no_overlaps_with(outside, p));
}

TEST(RandomFill, OverfillSaysHowManyFitVolumeAndPackingFraction) {
  // Packing fraction 0.5 requested: random sequential addition jams near 0.38.
  const double r = 1.0, edge = 10.0;
  FillSpec spec = box_spec(0, r, edge);
  spec.count = static_cast<std::size_t>(0.5 * edge * edge * edge / sphere_volume(r));  // 119
  spec.max_attempts = 2000;
  spec.where = "scene.json: /particles/2";
  try {
    fill_region(spec);
    FAIL() << "expected an overfill error";
  } catch (const ParticleInputError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "scene.json: /particles/2")) << what;
    EXPECT_TRUE(contains(what, "of 119 particles fit")) << what;
    EXPECT_TRUE(contains(what, "volume 1000 m3")) << what;
    EXPECT_TRUE(contains(what, "packing fraction 0.4985")) << what;  // 119 * 4.18879 / 1000
    EXPECT_TRUE(contains(what, "bigger region or fewer particles")) << what;
  }
}

TEST(RandomFill, SphereLargerThanRegionIsAnOverfill) {
  FillSpec spec = box_spec(1, 2.0, 3.0);
  EXPECT_THROW(fill_region(spec), ParticleInputError);
}

TEST(RandomFill, BadSpecsAreRefusedNamingTheEntry) {
  const auto message = [](FillSpec spec) {
    spec.where = "cfg.json: /particles/0";
    try {
      fill_region(spec);
    } catch (const ParticleInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  FillSpec spec = box_spec(10, 0.0, 10.0);
  EXPECT_TRUE(contains(message(spec), "cfg.json: /particles/0: expected a radius > 0, found 0"));
  spec = box_spec(10, 1.0, 10.0);
  spec.radius_max = 0.5;
  EXPECT_TRUE(contains(message(spec), "max >= min"));
  spec = box_spec(10, 1.0, 10.0);
  spec.region = BoxRegion{{0, 0, 0}, {1, -1, 1}};
  EXPECT_TRUE(contains(message(spec), "max[1] = -1"));
  spec.region = CylinderRegion{{0, 0, 0}, {0, 0, 0}, 1.0, 1.0};
  EXPECT_TRUE(contains(message(spec), "axis must not be the zero vector"));
  spec.region = CylinderRegion{{0, 0, 0}, {0, 0, 1}, -1.0, 1.0};
  EXPECT_TRUE(contains(message(spec), "expected radius > 0, found -1"));
}

TEST(RandomFill, HundredThousandParticlesQuickly) {
  // The brief asks for 100k particles "well under a second" (packing fraction
  // 0.25 here; about 0.4 s of CPU on the development machine). The bound is on
  // CPU time, so other jobs on a shared machine do not count: 2 s for an
  // optimized build (5x the measured time, for slower machines), 20 s for a
  // debug or sanitizer build (measured 3 s with ASan). Both times are printed.
  const double r = 1.0;
  const double edge = std::cbrt(100000 * sphere_volume(r) / 0.25);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const ParticleRecords p = fill_region(box_spec(100000, r, edge));
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(p.size(), 100000u);
  std::printf("100000 particles at packing fraction 0.25: %.3f s CPU, %.3f s wall\n", cpu, wall);
#ifdef NDEBUG
  EXPECT_LT(cpu, 2.0);
#else
  EXPECT_LT(cpu, 20.0);
#endif
}

}  // namespace
}  // namespace granula::kernel
