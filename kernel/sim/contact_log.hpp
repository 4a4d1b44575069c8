// SPDX-License-Identifier: MIT
#pragma once
// Records every contact from its first overlap to its end, for contacts.csv.
// The record lives in the pair's (or wall contact's) history slot, so it follows
// the contact across list rebuilds and re-sorts like any other history.
#include <cstdint>
#include <vector>

namespace granula::kernel {

// Layout of the kernel's "contact_record" history field.
struct ContactRecordLayout {
  static constexpr int kInContact = 0;  // 1 while overlapping
  static constexpr int kStart = 1;      // time the overlap began
  static constexpr int kMaxOverlap = 2;
  static constexpr int kMaxNormalForce = 3;
  static constexpr int kWidth = 4;
};

struct EndedContact {
  std::uint64_t i = 0;      // particle id
  std::int64_t j = 0;       // particle id, or wall index for a wall contact
  bool wall = false;
  double t_start = 0.0, t_end = 0.0, max_overlap = 0.0, max_normal_force = 0.0;
};

// Starts, updates and ends a record in place; returns true when a contact ended.
inline bool track_contact(double* rec, bool overlapping, double time, EndedContact& ended) {
  if (overlapping) {
    if (rec[ContactRecordLayout::kInContact] == 0.0) {
      rec[ContactRecordLayout::kInContact] = 1.0;
      rec[ContactRecordLayout::kStart] = time;
      rec[ContactRecordLayout::kMaxOverlap] = 0.0;
      rec[ContactRecordLayout::kMaxNormalForce] = 0.0;
    }
    return false;
  }
  if (rec[ContactRecordLayout::kInContact] == 0.0) return false;
  ended.t_start = rec[ContactRecordLayout::kStart];
  ended.t_end = time;
  ended.max_overlap = rec[ContactRecordLayout::kMaxOverlap];
  ended.max_normal_force = rec[ContactRecordLayout::kMaxNormalForce];
  rec[ContactRecordLayout::kInContact] = 0.0;
  return true;
}

inline void update_contact_maxima(double* rec, double overlap, double normal_force) {
  if (overlap > rec[ContactRecordLayout::kMaxOverlap]) rec[ContactRecordLayout::kMaxOverlap] = overlap;
  if (normal_force > rec[ContactRecordLayout::kMaxNormalForce]) rec[ContactRecordLayout::kMaxNormalForce] = normal_force;
}

}  // namespace granula::kernel
