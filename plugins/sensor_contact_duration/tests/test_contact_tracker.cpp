// SPDX-License-Identifier: MIT
// contact_tracker.hpp without a kernel: the crossing-time interpolation and
// the life of a dry contact, a wet one (bridge read before or after
// liquid.bridges ran), and a wet pair that touches again inside its bridge.
#include <gtest/gtest.h>

#include "sensor_contact_duration/contact_tracker.hpp"

namespace {

namespace gs = granula::sensor;
using L = gs::ContactRecordLayout;

constexpr double kDt = 1e-3;

}  // namespace

TEST(ContactTracker, CrossingTimeIsLinearWithinTheStepAndClamped) {
  // Gap -2e-6 now, closing at v_n = 4e-3 m/s: it was 0 half a step ago.
  EXPECT_DOUBLE_EQ(gs::crossing_time(1.0, kDt, -2e-6, 0.0, 4e-3), 1.0 - 0.5e-3);
  // Opening (v_n < 0) past a level of 1e-5 by 1e-6 at 2e-3 m/s: 0.5 ms ago.
  EXPECT_DOUBLE_EQ(gs::crossing_time(2.0, kDt, 1.1e-5, 1e-5, -2e-3), 2.0 - 0.5e-3);
  // Never more than a step back, never forward, no NaN at v_n = 0.
  EXPECT_EQ(gs::crossing_time(1.0, kDt, -1.0, 0.0, 1e-3), 1.0 - kDt);
  EXPECT_EQ(gs::crossing_time(1.0, kDt, -1e-6, 0.0, -1e-3), 1.0);
  EXPECT_EQ(gs::crossing_time(1.0, kDt, 0.0, 0.0, 0.0), 1.0);
  EXPECT_EQ(gs::crossing_time(1.0, 0.0, -1e-6, 0.0, 1e-3), 1.0);  // dt 0: step 0
}

TEST(ContactTracker, DryContactEndsWithItsOverlap) {
  double rec[L::kWidth] = {};
  gs::EndedInteraction e;
  // Approach at 1e-3 m/s: apart, then overlapping (0.25 ms after the step before).
  EXPECT_FALSE(gs::track_pair(rec, 1e-7, 1e-3, {}, 0.000, kDt, e));
  EXPECT_EQ(rec[L::kState], 0.0);  // not followed before it touches
  EXPECT_FALSE(gs::track_pair(rec, -7.5e-7, 1e-3, {}, 0.001, kDt, e));
  EXPECT_EQ(rec[L::kState], gs::kSolid);
  EXPECT_DOUBLE_EQ(rec[L::kStart], 0.001 - 0.75e-3);
  EXPECT_FALSE(gs::track_pair(rec, -1e-6, 0.0, {}, 0.002, kDt, e));
  // Rebound at 2e-3 m/s: apart by 1e-6, i.e. since 0.5 ms.
  EXPECT_TRUE(gs::track_pair(rec, 1e-6, -2e-3, {}, 0.003, kDt, e));
  EXPECT_DOUBLE_EQ(e.t_start, 0.00025);
  EXPECT_DOUBLE_EQ(e.t_end_solid, 0.0025);
  EXPECT_EQ(e.t_end_interaction, e.t_end_solid);
  EXPECT_FALSE(e.wet);
  EXPECT_EQ(e.overlaps, 1);
  EXPECT_EQ(e.impact_speed, 1e-3);  // v_n at the first overlapping step
  for (const double v : rec) EXPECT_EQ(v, 0.0);  // let go: the hold ends
}

namespace {

// A wet contact: the bridge (h_rup = 1e-5 m) exists from before the touch;
// after the rebound at 1e-3 m/s the gap passes h_rup between two steps.
// `after`: the bridge is read after liquid.bridges ran, so at the rupture
// step it reads volume 0; otherwise it still reads the bridge.
gs::EndedInteraction wet_contact(bool after) {
  double rec[L::kWidth] = {};
  gs::EndedInteraction e;
  const gs::BridgeView bridge{1e-12, 1e-5};
  EXPECT_FALSE(gs::track_pair(rec, -5e-7, 1e-3, bridge, 0.001, kDt, e));
  EXPECT_FALSE(gs::track_pair(rec, 2e-7, -1e-3, bridge, 0.002, kDt, e));
  EXPECT_EQ(rec[L::kState], gs::kBridged);
  double gap = 2e-7, t = 0.002;
  while (gap + 1e-6 <= 1e-5) {  // stretching, bridge alive
    gap += 1e-6;
    t += kDt;
    EXPECT_FALSE(gs::track_pair(rec, gap, -1e-3, bridge, t, kDt, e)) << t;
  }
  gap += 1e-6;  // 1.02e-5 > h_rup: passed it 0.2 ms ago
  t += kDt;
  EXPECT_TRUE(gs::track_pair(rec, gap, -1e-3, after ? gs::BridgeView{} : bridge, t, kDt, e));
  EXPECT_NEAR(e.t_end_interaction, t - 0.2e-3, 1e-15);
  for (const double v : rec) EXPECT_EQ(v, 0.0);
  return e;
}

}  // namespace

TEST(ContactTracker, WetContactLastsUntilItsBridgeRupturesInEitherPipelineOrder) {
  const gs::EndedInteraction before = wet_contact(false), after = wet_contact(true);
  EXPECT_TRUE(before.wet);
  EXPECT_DOUBLE_EQ(before.t_start, 0.0005);
  EXPECT_DOUBLE_EQ(before.t_end_solid, 0.0018);
  EXPECT_GT(before.t_end_interaction, before.t_end_solid);
  EXPECT_EQ(before.t_end_interaction, after.t_end_interaction);
  EXPECT_EQ(before.t_end_solid, after.t_end_solid);
}

TEST(ContactTracker, TouchingAgainInsideTheBridgeIsOneInteraction) {
  double rec[L::kWidth] = {};
  gs::EndedInteraction e;
  const gs::BridgeView bridge{1e-12, 1e-5};
  EXPECT_FALSE(gs::track_pair(rec, -1e-7, 1e-3, bridge, 0.001, kDt, e));
  EXPECT_FALSE(gs::track_pair(rec, 1e-7, -1e-3, bridge, 0.002, kDt, e));  // apart, bridged
  EXPECT_FALSE(gs::track_pair(rec, -1e-7, 1e-3, bridge, 0.003, kDt, e));  // touches again
  EXPECT_EQ(rec[L::kState], gs::kTouchingAgain);
  EXPECT_FALSE(gs::track_pair(rec, 1e-7, -1e-3, bridge, 0.004, kDt, e));
  EXPECT_TRUE(gs::track_pair(rec, 2e-5, -1e-3, bridge, 0.005, kDt, e));  // past h_rup
  EXPECT_EQ(e.overlaps, 2);
  EXPECT_DOUBLE_EQ(e.t_end_solid, 0.0019);      // the first overlap's end
  EXPECT_EQ(e.t_end_interaction, 0.005 - kDt);  // clamped to the step
  // A bridge that forms during the overlap makes the contact wet too.
  double rec2[L::kWidth] = {};
  EXPECT_FALSE(gs::track_pair(rec2, -1e-7, 1e-3, {}, 0.001, kDt, e));
  EXPECT_FALSE(gs::track_pair(rec2, -2e-7, 1e-3, bridge, 0.002, kDt, e));
  EXPECT_FALSE(gs::track_pair(rec2, 1e-7, -1e-3, bridge, 0.003, kDt, e));
  EXPECT_TRUE(gs::track_pair(rec2, 1.1e-5, -1e-3, bridge, 0.004, kDt, e));
  EXPECT_TRUE(e.wet);
}
