// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "core/history_store.hpp"

using granula::kernel::HistoryStore;

TEST(HistoryStore, RemapMovesFlipsAndZeroes) {
  HistoryStore h;
  auto a = h.add_field("a", 2, true);
  auto b = h.add_field("b", 1, false);
  h.resize(3);
  for (int s = 0; s < 3; ++s) {
    h.arrays().slot(a, s)[0] = s + 1;
    h.arrays().slot(a, s)[1] = -(s + 1);
    h.arrays().slot(b, s)[0] = 10 * (s + 1);
    h.active()[s] = 1;
  }
  h.remap({2, -1, 0, 1}, {1, 0, 0, 0});
  ASSERT_EQ(h.slots(), 4u);
  EXPECT_EQ(h.arrays().slot(a, 0)[0], -3.0);  // swapped: antisymmetric flips
  EXPECT_EQ(h.arrays().slot(a, 0)[1], 3.0);
  EXPECT_EQ(h.arrays().slot(b, 0)[0], 30.0);  // symmetric does not
  EXPECT_EQ(h.arrays().slot(a, 1)[0], 0.0);   // new pair: zero history
  EXPECT_EQ(h.active()[1], 0);
  EXPECT_EQ(h.arrays().slot(a, 2)[0], 1.0);
  EXPECT_EQ(h.arrays().slot(b, 3)[0], 20.0);
  h.clear_slot(3);
  EXPECT_EQ(h.arrays().slot(b, 3)[0], 0.0);
}

TEST(HistoryStore, SameNameSameLayoutIsShared) {
  HistoryStore h;
  auto a = h.add_field("spring", 3, true);
  auto b = h.add_field("spring", 3, true);
  EXPECT_EQ(a.index, b.index);
  EXPECT_THROW(h.add_field("spring", 2, true), std::invalid_argument);
}
