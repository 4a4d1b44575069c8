// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "core/particle_store.hpp"

using granula::Vec3;
using granula::kernel::ParticleStore;

TEST(ParticleStore, FieldsFollowReorderAndDeletion) {
  ParticleStore s;
  auto liquid = s.add_scalar("liquid_volume", 0.5, "m^3");
  for (int i = 0; i < 5; ++i) s.append(100 + i, 0, 0, Vec3{double(i), 0, 0}, {}, {}, 1e-3, 1.0, 0.4e-6);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(s.scalar(liquid)[i], 0.5);  // initial value of the field
  for (int i = 0; i < 5; ++i) s.scalar(liquid)[i] = 10.0 * i;
  s.reorder({4, 2, 0});  // keep 3 particles, new order
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.id[0], 104u);
  EXPECT_EQ(s.position[1].x, 2.0);
  EXPECT_EQ(s.scalar(liquid)[2], 0.0);
  EXPECT_EQ(s.scalar(liquid)[0], 40.0);
  auto v = s.view();
  EXPECT_EQ(v.scalar(liquid)[1], 20.0);
  EXPECT_EQ(s.next_id(), 105u);
}

// The integrator multiplies by stored inverses: they must follow appends,
// re-sorts and deletions, and a refresh after a mass change (coating growth).
TEST(ParticleStore, InverseMassFollowsTheStoreAndRefreshes) {
  ParticleStore s;
  for (int i = 0; i < 4; ++i) s.append(1 + i, 0, 0, Vec3{}, {}, {}, 1e-3, 1.0 + i, 2.0 + i);
  s.reorder({3, 1});
  ASSERT_EQ(s.inv_mass.size(), 2u);
  EXPECT_EQ(s.inv_mass[0], 1.0 / 4.0);
  EXPECT_EQ(s.inv_inertia[1], 1.0 / 3.0);
  s.mass[1] = 8.0;
  s.inertia[0] = 0.5;
  s.refresh_inverse_mass(2);
  EXPECT_EQ(s.inv_mass[1], 1.0 / 8.0);
  EXPECT_EQ(s.inv_inertia[0], 2.0);
}
