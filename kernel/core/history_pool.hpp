// SPDX-License-Identifier: MIT
#pragma once
// History slots handed out on demand: the particle-particle contact history.
//
// Most neighbour-list entries are pairs that never touch (5.6 entries per
// particle against 1.7 contacts in a settled bed), so keeping history per
// entry stores and copies mostly zeros. Here a pair gets a slot when it enters
// the batch and gives it back when it leaves; a list entry only records which
// slot is its pair's (NeighborList). Slots are indices into the field arrays
// of a HistoryStore, so plugins read them exactly as before
// (HistoryArrays::slot). A rebuild of the list moves no history at all; a
// re-sort renumbers the live slots in the new pair order (compact()), which
// keeps the batch's history reads close to sequential.
#include <cstdint>
#include <string>
#include <vector>

#include "core/history_store.hpp"

namespace granula::kernel {

struct StateAccess;  // checkpoints: sim/simulation_state.cpp saves and restores every member that lasts between steps

class HistoryPool {
  friend struct StateAccess;

 public:
  PairHistoryId add_field(const std::string& name, int width, bool antisymmetric) {
    return store_.add_field(name, width, antisymmetric);
  }
  const std::vector<HistoryStore::Field>& fields() const { return store_.fields(); }
  // Pointers stay valid until the next acquire() or compact().
  HistoryArrays arrays() { return store_.arrays(); }

  // A zeroed slot. Not thread-safe: the kernel calls it from one thread, in a
  // fixed order, so slot numbers are repeatable.
  std::int32_t acquire();
  // Zeroes the slot and makes it available again.
  void release(std::int32_t slot);

  std::size_t live() const { return store_.slots() - free_.size(); }
  std::size_t capacity() const { return store_.slots(); }

  // Renumbers the live slots: new slot s takes the history of old slot
  // order[s], sign-flipped in antisymmetric fields where swapped[s] != 0.
  // Slots not in `order` are dropped; the pool then has no free slots.
  void compact(const std::vector<std::int32_t>& order, const std::vector<std::uint8_t>& swapped);

 private:
  HistoryStore store_;
  std::vector<std::int32_t> free_;
};

}  // namespace granula::kernel
