// SPDX-License-Identifier: MIT
// The Verlet list against brute force, and history carried across rebuilds
// and re-sorts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "neighbor/neighbor_list.hpp"

using granula::Vec3;
using granula::kernel::NeighborList;

namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
};

Cloud random_cloud(std::size_t n, double box, unsigned seed) {
  std::mt19937_64 rng(seed);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    c.x.push_back({u() * box, u() * box, u() * box});
    c.r.push_back(0.5e-3 + 0.5e-3 * u());
  }
  return c;
}

std::set<std::pair<int, int>> brute_force(const Cloud& c, double pad) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t j = i + 1; j < c.x.size(); ++j) {
      const double cut = c.r[i] + c.r[j] + pad;
      if (granula::norm2(c.x[j] - c.x[i]) < cut * cut) pairs.insert({static_cast<int>(i), static_cast<int>(j)});
    }
  return pairs;
}

std::set<std::pair<int, int>> listed(const NeighborList& list) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) pairs.insert({static_cast<int>(i), list.neighbors()[k]});
  return pairs;
}

// Gives every listed pair a slot and tags it with 1000 i + j + 1.
void tag_every_pair(NeighborList& list, granula::PairHistoryId tag) {
  for (std::size_t k = 0; k < list.size(); ++k) list.ensure_slot(k);
  auto arrays = list.history().arrays();  // valid once the slots are handed out
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k)
      arrays.slot(tag, list.slots()[k])[0] = static_cast<double>(i * 1000 + list.neighbors()[k]) + 1.0;
}

}  // namespace

TEST(NeighborList, MatchesBruteForceForAnyThreadCount) {
  const Cloud c = random_cloud(2000, 0.02, 1);
  for (int threads : {1, 2, 3}) {
    NeighborList list;
    list.configure({0, 0, 0}, {0.02, 0.02, 0.02}, 2e-4);
    list.build(c.x.data(), c.r.data(), c.x.size(), 1e-4, threads);
    EXPECT_EQ(listed(list), brute_force(c, 3e-4)) << threads << " threads";
    // Rows sorted ascending and strictly j > i: the merge that carries history relies on it.
    for (std::size_t i = 0; i < list.rows(); ++i)
      for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
        EXPECT_GT(list.neighbors()[k], static_cast<int>(i));
        if (k > list.offsets()[i]) {
          EXPECT_LT(list.neighbors()[k - 1], list.neighbors()[k]);
        }
      }
  }
}

TEST(NeighborList, RebuildTriggersAtHalfSkin) {
  Cloud c = random_cloud(100, 0.01, 2);
  NeighborList list;
  list.configure({0, 0, 0}, {0.01, 0.01, 0.01}, 1e-3);
  list.build(c.x.data(), c.r.data(), c.x.size(), 0.0, 1);
  EXPECT_FALSE(list.needs_rebuild(c.x.data(), c.x.size(), 0.0, 2));
  c.x[17].x += 0.49e-3;
  EXPECT_FALSE(list.needs_rebuild(c.x.data(), c.x.size(), 0.0, 2));
  c.x[17].x += 0.02e-3;  // now 0.51 mm > skin / 2
  EXPECT_TRUE(list.needs_rebuild(c.x.data(), c.x.size(), 0.0, 2));
  // A larger interaction range uses up skin: at 0.49 mm moved, a growth of
  // 0.01 mm still fits (2 x 0.49 + 0.01 < 1), 0.03 mm does not, and a growth of
  // a whole skin rebuilds with no motion at all.
  c.x[17].x -= 0.02e-3;
  EXPECT_FALSE(list.needs_rebuild(c.x.data(), c.x.size(), 0.01e-3, 2));
  EXPECT_TRUE(list.needs_rebuild(c.x.data(), c.x.size(), 0.03e-3, 2));
  c.x[17].x -= 0.49e-3;
  EXPECT_FALSE(list.needs_rebuild(c.x.data(), c.x.size(), 0.99e-3, 2));
  EXPECT_TRUE(list.needs_rebuild(c.x.data(), c.x.size(), 1e-3, 2));
}

// The list must hold every pair within the grown range after moves that the
// skin budget allowed: compare with brute force.
TEST(NeighborList, GrownRangeWithinTheSkinBudgetKeepsEveryPair) {
  Cloud c = random_cloud(400, 0.01, 9);
  NeighborList list;
  const double skin = 5e-4, built = 1e-4;
  list.configure({0, 0, 0}, {0.01, 0.01, 0.01}, skin);
  list.build(c.x.data(), c.r.data(), c.x.size(), built, 1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double grown = built + 0.3 * skin, step = 0.34 * skin / std::sqrt(3.0);  // |d| < 0.34 skin
  for (auto& x : c.x) x += Vec3{u(rng), u(rng), u(rng)} * step;
  // 2 x 0.34 skin + 0.3 skin < skin: within the budget, no rebuild is asked for.
  ASSERT_FALSE(list.needs_rebuild(c.x.data(), c.x.size(), grown, 1));
  const auto& off = list.offsets();
  const auto& nb = list.neighbors();
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t j = i + 1; j < c.x.size(); ++j) {
      if (std::sqrt(norm2(c.x[j] - c.x[i])) - c.r[i] - c.r[j] >= grown) continue;
      EXPECT_TRUE(std::binary_search(nb.begin() + off[i], nb.begin() + off[i + 1], static_cast<std::int32_t>(j)))
          << i << "-" << j;
    }
}

TEST(NeighborList, HistoryFollowsPairsAcrossRebuildAndResort) {
  Cloud c = random_cloud(500, 0.01, 3);
  NeighborList list;
  list.configure({0, 0, 0}, {0.01, 0.01, 0.01}, 5e-4);
  auto spring = list.history().add_field("spring", 3, true);
  auto volume = list.history().add_field("volume", 1, false);
  list.build(c.x.data(), c.r.data(), c.x.size(), 0.0, 1);
  // Give every pair a slot and tag its history with its particle indices.
  for (std::size_t k = 0; k < list.size(); ++k) list.ensure_slot(k);
  auto arrays = list.history().arrays();  // valid once the slots are handed out
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const int j = list.neighbors()[k];
      double* s = arrays.slot(spring, list.slots()[k]);
      s[0] = static_cast<double>(i);
      s[1] = static_cast<double>(j);
      s[2] = 1.0;
      arrays.slot(volume, list.slots()[k])[0] = static_cast<double>(i * 10000 + j);
    }
  const auto before = listed(list);
  // Plain rebuild with unchanged positions: every pair keeps its values.
  list.build(c.x.data(), c.r.data(), c.x.size(), 0.0, 2);
  ASSERT_EQ(listed(list), before);
  arrays = list.history().arrays();
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      ASSERT_GE(list.slots()[k], 0);
      EXPECT_EQ(arrays.slot(spring, list.slots()[k])[0], static_cast<double>(i));
      EXPECT_EQ(arrays.slot(spring, list.slots()[k])[1], static_cast<double>(list.neighbors()[k]));
    }
  // Reverse the particle order: pair (i, j) becomes (n-1-j, n-1-i), swapped,
  // so the antisymmetric spring flips sign and the volume does not.
  const int n = static_cast<int>(c.x.size());
  std::vector<std::int32_t> old_to_new(c.x.size());
  Cloud reversed = c;
  for (int i = 0; i < n; ++i) {
    old_to_new[i] = n - 1 - i;
    reversed.x[n - 1 - i] = c.x[i];
    reversed.r[n - 1 - i] = c.r[i];
  }
  list.remap_particles(old_to_new);
  list.build(reversed.x.data(), reversed.r.data(), reversed.x.size(), 0.0, 1);
  arrays = list.history().arrays();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const int j = list.neighbors()[k];
      const int oi = n - 1 - j, oj = n - 1 - static_cast<int>(i);  // original (oi < oj)
      ASSERT_GE(list.slots()[k], 0);
      const double* s = arrays.slot(spring, list.slots()[k]);
      EXPECT_EQ(s[0], -static_cast<double>(oi));
      EXPECT_EQ(s[1], -static_cast<double>(oj));
      EXPECT_EQ(s[2], -1.0);
      EXPECT_EQ(arrays.slot(volume, list.slots()[k])[0], static_cast<double>(oi * 10000 + oj));
      ++checked;
    }
  EXPECT_EQ(checked, before.size());
  // The re-sort renumbered the slots in the new pair order: entry k has slot k.
  for (std::size_t k = 0; k < list.size(); ++k) EXPECT_EQ(list.slots()[k], static_cast<std::int32_t>(k));
  EXPECT_EQ(list.history().live(), before.size());
}

TEST(NeighborList, DeletedParticlesDropTheirPairs) {
  Cloud c = random_cloud(300, 0.008, 4);
  NeighborList list;
  list.configure({0, 0, 0}, {0.008, 0.008, 0.008}, 5e-4);
  auto tag = list.history().add_field("tag", 1, false);
  list.build(c.x.data(), c.r.data(), c.x.size(), 0.0, 1);
  tag_every_pair(list, tag);
  std::size_t pairs_kept = 0;
  // Delete every third particle and compact.
  std::vector<std::int32_t> old_to_new(c.x.size(), -1);
  Cloud kept;
  std::vector<int> original;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (i % 3 == 0) continue;
    old_to_new[i] = static_cast<std::int32_t>(kept.x.size());
    original.push_back(static_cast<int>(i));
    kept.x.push_back(c.x[i]);
    kept.r.push_back(c.r[i]);
  }
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k)
      if (i % 3 != 0 && list.neighbors()[k] % 3 != 0) ++pairs_kept;
  list.remap_particles(old_to_new);
  // The pairs of deleted particles gave their slots up with them.
  EXPECT_EQ(list.history().live(), pairs_kept);
  list.build(kept.x.data(), kept.r.data(), kept.x.size(), 0.0, 1);
  auto arrays = list.history().arrays();
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const int oi = original[i], oj = original[list.neighbors()[k]];
      ASSERT_GE(list.slots()[k], 0);
      EXPECT_EQ(arrays.slot(tag, list.slots()[k])[0], static_cast<double>(oi * 1000 + oj) + 1.0);
    }
}

// Two re-orders before one build (particles left the domain, then the store
// was re-sorted): the second starts from what the first made of the list.
TEST(NeighborList, TwoRemapsBeforeARebuildCompose) {
  Cloud c = random_cloud(300, 0.008, 5);
  NeighborList list;
  list.configure({0, 0, 0}, {0.008, 0.008, 0.008}, 5e-4);
  auto tag = list.history().add_field("tag", 1, false);
  list.build(c.x.data(), c.r.data(), c.x.size(), 0.0, 1);
  tag_every_pair(list, tag);
  // First: drop particle 0 (everyone moves down one). Then: reverse the order.
  const int n = static_cast<int>(c.x.size());
  std::vector<std::int32_t> drop(c.x.size());
  for (int i = 0; i < n; ++i) drop[i] = i - 1;
  list.remap_particles(drop);
  std::vector<std::int32_t> reverse(c.x.size() - 1);
  for (int i = 0; i < n - 1; ++i) reverse[i] = n - 2 - i;
  list.remap_particles(reverse);
  Cloud now;
  std::vector<int> original(c.x.size() - 1);
  for (int i = 1; i < n; ++i) original[n - 1 - i] = i;  // old i -> i-1 -> n-2-(i-1)
  for (int m = 0; m < n - 1; ++m) {
    now.x.push_back(c.x[original[m]]);
    now.r.push_back(c.r[original[m]]);
  }
  list.build(now.x.data(), now.r.data(), now.x.size(), 0.0, 1);
  auto arrays = list.history().arrays();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const int a = original[i], b = original[list.neighbors()[k]];
      ASSERT_GE(list.slots()[k], 0);
      EXPECT_EQ(arrays.slot(tag, list.slots()[k])[0], static_cast<double>(std::min(a, b) * 1000 + std::max(a, b)) + 1.0);
      ++checked;
    }
  EXPECT_GT(checked, 100u);
}

namespace {
std::set<std::pair<int, int>> inner_listed(const NeighborList& list) {
  std::set<std::pair<int, int>> pairs;
  const auto& off = list.inner_offsets();
  for (std::size_t i = 0; i + 1 < off.size(); ++i)
    for (int q = off[i]; q < off[i + 1]; ++q) {
      pairs.insert({static_cast<int>(i), list.inner_neighbors()[q]});
      // The entry it names is the same pair in the Verlet list.
      const int k = list.inner_entries()[q];
      EXPECT_GE(k, list.offsets()[i]);
      EXPECT_LT(k, list.offsets()[i + 1]);
      EXPECT_EQ(list.neighbors()[k], list.inner_neighbors()[q]);
    }
  return pairs;
}
}  // namespace

// The inner list is exactly the pairs within batch range + inner skin (plus
// pairs holding a slot), for any thread count.
TEST(NeighborList, InnerListIsThePairsWithinItsSkin) {
  const Cloud c = random_cloud(2000, 0.02, 11);
  const double skin = 4e-4, inner = 1e-4, batch = 2e-5;
  for (int threads : {1, 2, 3}) {
    NeighborList list;
    list.configure({0, 0, 0}, {0.02, 0.02, 0.02}, skin, inner);
    list.build(c.x.data(), c.r.data(), c.x.size(), 1e-4, threads, batch);
    EXPECT_EQ(inner_listed(list), brute_force(c, batch + inner)) << threads << " threads";
  }
  // A pair with a slot is in the inner list however far apart.
  NeighborList list;
  list.configure({0, 0, 0}, {0.02, 0.02, 0.02}, skin, inner);
  list.build(c.x.data(), c.r.data(), c.x.size(), 1e-4, 1, batch);
  const auto near = brute_force(c, batch + inner);
  std::size_t far_entry = list.size();
  for (std::size_t i = 0; i < list.rows() && far_entry == list.size(); ++i)
    for (int k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k)
      if (!near.count({static_cast<int>(i), list.neighbors()[k]})) {
        far_entry = static_cast<std::size_t>(k);
        break;
      }
  ASSERT_LT(far_entry, list.size());
  list.ensure_slot(far_entry);
  list.build_inner(c.x.data(), c.r.data(), batch, 1);
  EXPECT_EQ(inner_listed(list).size(), near.size() + 1);
}

// Moves within the inner skin's budget keep every pair within the batch range
// in the inner list; the check asks for a new inner list (and only that) past
// it, and for a new Verlet list once that one could no longer give a
// complete inner list.
TEST(NeighborList, InnerListCheckKeepsEveryPairInRange) {
  Cloud c = random_cloud(600, 0.01, 12);
  const double skin = 5e-4, inner = 1e-4, batch = 1e-5;
  NeighborList list;
  list.configure({0, 0, 0}, {0.01, 0.01, 0.01}, skin, inner);
  list.build(c.x.data(), c.r.data(), c.x.size(), batch, 1, batch);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double step = 0.45 * inner / std::sqrt(3.0);  // |d| < 0.45 inner: 2 d < inner
  for (auto& x : c.x) x += Vec3{u(rng), u(rng), u(rng)} * step;
  auto need = list.check(c.x.data(), c.x.size(), batch, batch, 1);
  ASSERT_FALSE(need.inner);
  ASSERT_FALSE(need.list);
  const auto in_inner = inner_listed(list);
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t j = i + 1; j < c.x.size(); ++j)
      if (std::sqrt(norm2(c.x[j] - c.x[i])) - c.r[i] - c.r[j] < batch) {
        EXPECT_TRUE(in_inner.count({static_cast<int>(i), static_cast<int>(j)})) << i << "-" << j;
      }
  // One particle past half the inner skin: a new inner list, the Verlet list stays.
  c.x[5].x += 0.8 * inner;  // its x moved by at least 0.54 inner, at most 1.06
  need = list.check(c.x.data(), c.x.size(), batch, batch, 1);
  EXPECT_TRUE(need.inner);
  EXPECT_FALSE(need.list);
  list.build_inner(c.x.data(), c.r.data(), batch, 1);
  std::set<std::pair<int, int>> want;  // within its reach, among the Verlet list's pairs
  const auto verlet = listed(list);
  for (const auto& p : brute_force(c, batch + inner)) {
    if (verlet.count(p)) want.insert(p);
  }
  EXPECT_EQ(inner_listed(list), want);
  // Moved so far since the Verlet build that a new inner list could miss
  // pairs (2 d > skin - inner skin): both are rebuilt.
  c.x[5].x += 0.5 * (skin - inner);
  need = list.check(c.x.data(), c.x.size(), batch, batch, 1);
  EXPECT_TRUE(need.inner);
  EXPECT_TRUE(need.list);
}
