// SPDX-License-Identifier: MIT
// Edit distance and "did you mean".
#include <gtest/gtest.h>

#include "config/suggest.hpp"

namespace granula::kernel {
namespace {

TEST(Suggest, EditDistanceKnownValues) {
  // Textbook values: kitten -> sitting is 3 (Levenshtein 1966); a swap of
  // neighbours is one edit in the optimal-string-alignment distance (Damerau 1964).
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("rpm", "rmp"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // OSA, not full Damerau (which gives 2)
}

TEST(Suggest, ClosestFirstAndNothingFarAway) {
  const std::vector<std::string> keys{"friction", "restitution", "rolling_friction", "model"};
  EXPECT_EQ(suggest("fricton", keys), std::vector<std::string>{"friction"});
  EXPECT_TRUE(suggest("xyz", keys).empty());
  EXPECT_TRUE(suggest("dt", {"id"}).empty());  // two edits of two letters is another word
  EXPECT_EQ(did_you_mean({"a", "b"}), "did you mean \"a\" or \"b\"?");
  EXPECT_EQ(did_you_mean({}), "");
}

}  // namespace
}  // namespace granula::kernel
