// SPDX-License-Identifier: MIT
#include "core/history_pool.hpp"

namespace granula::kernel {

std::int32_t HistoryPool::acquire() {
  if (!free_.empty()) {
    const std::int32_t s = free_.back();  // released slots are already zero
    free_.pop_back();
    return s;
  }
  const auto s = static_cast<std::int32_t>(store_.slots());
  store_.resize(store_.slots() + 1);  // the field vectors grow geometrically
  return s;
}

void HistoryPool::release(std::int32_t slot) {
  store_.clear_slot(slot);
  free_.push_back(slot);
}

void HistoryPool::compact(const std::vector<std::int32_t>& order, const std::vector<std::uint8_t>& swapped) {
  store_.remap(order, swapped);
  free_.clear();
}

}  // namespace granula::kernel
