// SPDX-License-Identifier: MIT
#pragma once
// The entries of a batch that carry a liquid bridge, listed for the force
// plugins' loops. In a wet batch bridged and free entries are mixed at random,
// so a loop that tests each entry and skips the free ones mispredicts about
// every other test; listing the bridged entries first is one branch-free scan
// (a store and an add per entry), after which the force loop runs over bridges
// only, without a data-dependent branch.
#include <cstddef>
#include <cstdint>

#include "granula/views.hpp"
#include "liquid_bridges/bridge_state.hpp"

namespace granula::liquid {

// Writes the indices k in [begin, end) whose bridge volume is > 0 to `out`, in
// order, and returns how many. `out` must have room for end - begin indices.
inline std::size_t list_bridged(const HistoryArrays& history, PairHistoryId bridge, const std::int32_t* slot,
                                std::size_t begin, std::size_t end, std::int32_t* out) {
  std::size_t n = 0;
  for (std::size_t k = begin; k < end; ++k) {
    out[n] = static_cast<std::int32_t>(k);  // kept only if bridged: n moves on
    n += history.slot(bridge, slot[k])[BridgeLayout::kVolume] > 0.0;
  }
  return n;
}

}  // namespace granula::liquid
