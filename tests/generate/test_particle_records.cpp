// SPDX-License-Identifier: MIT
// The record table's helpers and the deterministic random numbers.
#include <gtest/gtest.h>

#include "generate/deterministic_random.hpp"
#include "generate/particle_records.hpp"

namespace granula::kernel {
namespace {

TEST(ParticleRecords, AddAndAppendMergeFieldsByName) {
  ParticleRecords a;
  a.add(1, 0, {1, 2, 3}, 0.5, {0, 0, 1});
  const std::size_t liquid = a.add_field("liquid_volume");
  EXPECT_EQ(a.add_field("liquid_volume"), liquid);  // adding twice is a lookup
  a.field_values[liquid][0] = 7.0;
  a.add(2, 1, {4, 5, 6}, 0.25);
  ASSERT_TRUE(a.consistent());
  EXPECT_EQ(a.field_values[liquid][1], 0.0);

  ParticleRecords b;
  b.add(10, 2, {0, 0, 0}, 1.0);
  b.field_values[b.add_field("dry_volume")][0] = 3.0;
  a.append(b);
  ASSERT_TRUE(a.consistent());
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.id[2], 10u);
  EXPECT_EQ(a.species[2], 2);
  EXPECT_EQ(a.velocity[0].z, 1.0);
  const auto dry = a.find_field("dry_volume");
  ASSERT_TRUE(dry.has_value());
  EXPECT_EQ(a.field_values[*dry], (std::vector<double>{0.0, 0.0, 3.0}));
  EXPECT_EQ(a.field_values[liquid], (std::vector<double>{7.0, 0.0, 0.0}));
  EXPECT_FALSE(a.find_field("nothing").has_value());
}

TEST(ParticleRecords, NextIdAndDuplicates) {
  ParticleRecords p;
  EXPECT_EQ(p.next_id(), 1u);
  p.add(5, 0, {}, 1.0);
  p.add(3, 0, {}, 1.0);
  EXPECT_EQ(p.next_id(), 6u);
  EXPECT_FALSE(p.find_duplicate_id().has_value());
  p.add(3, 0, {}, 1.0);
  EXPECT_EQ(p.find_duplicate_id(), std::optional<std::size_t>(2));
}

TEST(ParticleRecords, ErrorsFormatSourceAndLine) {
  EXPECT_STREQ(ParticleInputError("a.csv", 4, "bad").what(), "a.csv:4: bad");
  EXPECT_STREQ(ParticleInputError("fill", 0, "bad").what(), "fill: bad");
}

TEST(DeterministicRandom, UniformDoubleIsTheTop53BitsScaled) {
  // From fixed words: all ones gives the largest double below 1, 2^11 the
  // smallest step 2^-53, 0 gives 0; the low 11 bits are dropped. Exact.
  struct Fixed {
    std::uint64_t word;
    std::uint64_t operator()() const { return word; }
  };
  Fixed ones{UINT64_MAX}, step{std::uint64_t{1} << 11}, low{(std::uint64_t{1} << 11) - 1}, half{std::uint64_t{1} << 63};
  EXPECT_EQ(uniform_double(ones), 1.0 - 0x1.0p-53);
  EXPECT_EQ(uniform_double(step), 0x1.0p-53);
  EXPECT_EQ(uniform_double(low), 0.0);
  EXPECT_EQ(uniform_double(half), 0.5);
  EXPECT_EQ(uniform_double(half, 2.0, 4.0), 3.0);
}

TEST(DeterministicRandom, UniformIndexCoversTheRangeEvenly) {
  // 60000 draws in [0, 6): each count is binomial(60000, 1/6), sd ~91; within
  // 6 sd unless the draw is biased.
  Rng rng(3);
  int count[6] = {};
  for (int i = 0; i < 60000; ++i) {
    const std::uint64_t k = uniform_index(rng, 6);
    ASSERT_LT(k, 6u);
    ++count[k];
  }
  for (const int c : count) EXPECT_NEAR(c, 10000, 6 * 91.3);
}

}  // namespace
}  // namespace granula::kernel
