// SPDX-License-Identifier: MIT
#pragma once
// The life of one particle-particle contact as sensor.contact_duration follows
// it, one call per step while the pair is in the batch (shared/PHYSICS.md:
// the paper's longer wet contact times come from the bridge surviving the
// rebound; docs/observables.md gives both readings):
//
//   free --(gap < 0)--> solid --(gap >= 0, no bridge)--> ended (dry)
//                         |
//                         +--(gap >= 0, bridge alive)--> bridged <--(gap >= 0)-- touching again
//                                                          |  \--(gap < 0)------^
//                                                          +--(bridge ruptures)--> ended (wet)
//
//   t_start            the first overlap (gap < 0)
//   t_end_solid        the end of that first overlap (gap >= 0 again)
//   t_end_interaction  dry: t_end_solid; wet: the rupture of the bridge
//                      (gap > h_rup, Eq. 15, the rule liquid.bridges applies)
//   impact_speed       v_n = v_rel . n at the first overlapping step: the
//                      normal approach speed at first touch (for the
//                      capillary number Ca = eta v / gamma, Eq. 16)
// A pair that touches again while its bridge holds stays one interaction; the
// extra overlaps are counted, not timed (`overlaps` counts the first one too).
//
// Event times are interpolated within the step: the kernel drifts positions
// with the half-step velocity that the batch's v_rel holds, so between two
// steps the gap changes at the rate -v_n (v_n = v_rel . n > 0 approaching;
// exact for a head-on pair, second order otherwise), and the level L is
// crossed at t + (gap - L) / v_n, clamped to the step [t - dt, t].
//
// The record is the pair's own history (Layout); its first value is non-zero
// while the pair is followed, which is what holds the pair in the batch
// (Declarations::hold_pairs) until its end is seen.
#include <algorithm>
#include <cstdint>

namespace granula::sensor {

struct ContactRecordLayout {
  static constexpr int kState = 0;     // State; non-zero holds the pair
  static constexpr int kStart = 1;     // s, first overlap
  static constexpr int kEndSolid = 2;  // s, end of the first overlap
  static constexpr int kWet = 3;       // 1 once a bridge was seen during the interaction
  static constexpr int kOverlaps = 4;  // overlaps in this interaction
  static constexpr int kRupture = 5;   // m, the bridge's rupture distance as last seen
  static constexpr int kImpact = 6;    // m/s, v_n at the first overlapping step
  static constexpr int kWidth = 7;
};

enum ContactState : int { kFree = 0, kSolid = 1, kBridged = 2, kTouchingAgain = 3 };

struct EndedInteraction {
  double t_start = 0.0, t_end_solid = 0.0, t_end_interaction = 0.0;
  double impact_speed = 0.0;  // m/s
  bool wet = false;
  int overlaps = 0;
};

// The time in [t - dt, t] at which the gap crossed `level`, from its value
// now and its rate -v_n over the step; t itself if the rate does not fit.
inline double crossing_time(double t, double dt, double gap, double level, double v_n) {
  double back = (gap - level) / (-v_n);  // time since the crossing
  if (!(back >= 0.0)) back = 0.0;        // wrong sign, or NaN (v_n = 0)
  return t - std::min(back, dt);
}

// The bridge of the pair as liquid.bridges keeps it (bridge_state.hpp).
struct BridgeView {
  double volume = 0.0;            // m^3, > 0 while it exists
  double rupture_distance = 0.0;  // m
};

// One step of one pair. `dt` is the step to interpolate over (0 at step 0:
// contacts present at the start begin then). Returns true when the
// interaction ended this step; `ended` is then filled and `rec` zeroed.
//
// The bridge may be read before or after liquid.bridges ran this step
// (pipeline order). Before: a bridge with gap > h_rup ruptures this step, so it
// counts as gone. After: a ruptured bridge reads volume 0. Either order gives
// the same step and the same interpolated time.
inline bool track_pair(double* rec, double gap, double v_n, BridgeView bridge, double t, double dt,
                       EndedInteraction& ended) {
  using L = ContactRecordLayout;
  const int state = static_cast<int>(rec[L::kState]);
  if (state == kFree) {
    if (!(gap < 0.0)) return false;
    rec[L::kState] = kSolid;
    rec[L::kStart] = crossing_time(t, dt, gap, 0.0, v_n);
    rec[L::kEndSolid] = 0.0;
    rec[L::kWet] = bridge.volume > 0.0 ? 1.0 : 0.0;
    rec[L::kOverlaps] = 1.0;
    rec[L::kRupture] = bridge.volume > 0.0 ? bridge.rupture_distance : 0.0;
    rec[L::kImpact] = v_n;
    return false;
  }
  if (bridge.volume > 0.0) {
    rec[L::kWet] = 1.0;
    rec[L::kRupture] = bridge.rupture_distance;
  }
  const bool alive = bridge.volume > 0.0 && !(gap > bridge.rupture_distance);
  const auto finish = [&](double t_end_interaction) {
    ended.t_start = rec[L::kStart];
    ended.t_end_solid = rec[L::kEndSolid];
    ended.t_end_interaction = std::max(t_end_interaction, ended.t_end_solid);
    ended.impact_speed = rec[L::kImpact];
    ended.wet = rec[L::kWet] != 0.0;
    ended.overlaps = static_cast<int>(rec[L::kOverlaps]);
    for (int c = 0; c < L::kWidth; ++c) rec[c] = 0.0;
    return true;
  };
  // Where a bridge that was seen is gone now: its rupture, interpolated at the
  // rupture distance it had (t itself if the gap never passed it).
  const auto rupture_time = [&] {
    const double h = rec[L::kRupture];
    return rec[L::kWet] != 0.0 && h > 0.0 && gap > h ? crossing_time(t, dt, gap, h, v_n) : t;
  };
  switch (state) {
    case kSolid:
      if (gap < 0.0) return false;
      rec[L::kEndSolid] = crossing_time(t, dt, gap, 0.0, v_n);
      if (alive) {
        rec[L::kState] = kBridged;
        return false;
      }
      return finish(rec[L::kWet] != 0.0 ? rupture_time() : rec[L::kEndSolid]);
    case kTouchingAgain:
      if (gap < 0.0) return false;
      rec[L::kState] = kBridged;
      [[fallthrough]];
    case kBridged:
      if (!alive) return finish(rupture_time());
      if (gap < 0.0) {
        rec[L::kState] = kTouchingAgain;
        rec[L::kOverlaps] += 1.0;
      }
      return false;
    default:  // not a state this code writes: let the pair go
      for (int c = 0; c < L::kWidth; ++c) rec[c] = 0.0;
      return false;
  }
}

}  // namespace granula::sensor
