// SPDX-License-Identifier: MIT
#pragma once
// The geometry columns of a pair batch (structure of arrays) with one shared
// capacity. The batch builder reserves room for a whole neighbour row, then
// writes through plain pointers it keeps in registers: a push_back per column
// and pair would re-load and re-store each vector's end every time, since the
// byte stores to the history's activity flags may alias anything.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "granula/vec3.hpp"

namespace granula::kernel {

struct PairColumns {
  std::size_t size = 0, capacity = 0;
  std::unique_ptr<std::int32_t[]> i, j, slot;
  std::unique_ptr<Vec3[]> normal, v_rel;
  std::unique_ptr<double[]> gap;

  // Room for at least `needed` pairs, keeping the first `size` (amortized growth).
  void reserve(std::size_t needed) {
    if (needed <= capacity) return;
    const std::size_t grown = std::max(needed, capacity + capacity / 2 + 64);
    grow(i, grown);
    grow(j, grown);
    grow(slot, grown);
    grow(normal, grown);
    grow(v_rel, grown);
    grow(gap, grown);
    capacity = grown;
  }

 private:
  template <class T>
  void grow(std::unique_ptr<T[]>& column, std::size_t n) {
    std::unique_ptr<T[]> bigger(new T[n]);
    std::copy(column.get(), column.get() + size, bigger.get());
    column = std::move(bigger);
  }
};

}  // namespace granula::kernel
