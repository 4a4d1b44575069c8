// SPDX-License-Identifier: MIT
#pragma once
// Per-contact history (tangential springs, bridge volumes, ...) kept in one
// array per declared field, `width` doubles per slot. A slot is one entry of a
// contact candidate list (the particle-particle neighbour list or the
// particle-wall candidate list). On a list rebuild the owner computes, for each
// new slot, the old slot of the same pair (or -1) and calls remap(); no search
// happens in the step loop.
#include <cstdint>
#include <string>
#include <vector>

#include "granula/views.hpp"

namespace granula::kernel {

struct StateAccess;  // checkpoints: sim/simulation_state.cpp saves and restores every member that lasts between steps

class HistoryStore {
  friend struct StateAccess;

 public:
  struct Field {
    std::string name;
    int width = 0;
    bool antisymmetric = false;  // flips sign when the pair's order is swapped
  };

  // Declares a field (all fields are declared before the first resize).
  PairHistoryId add_field(const std::string& name, int width, bool antisymmetric);
  const std::vector<Field>& fields() const { return fields_; }
  bool empty() const { return fields_.empty(); }

  std::size_t slots() const { return slots_; }
  // Grows capacity (amortized) and sets the slot count; new slots are zero.
  void resize(std::size_t slots);

  // new_to_old[s] = old slot whose history the new slot s takes over, or -1
  // (zero history); swapped[s] != 0 flips antisymmetric fields. swapped may be empty.
  void remap(const std::vector<std::int32_t>& new_to_old, const std::vector<std::uint8_t>& swapped);

  // Zero one slot (the pair left interaction range).
  void clear_slot(std::int32_t slot);

  // Marks which slots were in range at the last step; owners use it to zero
  // slots that dropped out (see clear_inactive()).
  std::uint8_t* active() { return active_.data(); }

  HistoryArrays arrays() { return HistoryArrays{pointers_.data()}; }
  const double* field_data(PairHistoryId field) const { return data_[static_cast<std::size_t>(field.index)].data(); }

 private:
  void refresh_pointers();

  std::vector<Field> fields_;
  std::vector<std::vector<double>> data_;
  std::vector<std::vector<double>> scratch_;
  std::vector<double*> pointers_;
  std::vector<std::uint8_t> active_;
  std::vector<std::uint8_t> active_scratch_;
  std::size_t slots_ = 0;
};

}  // namespace granula::kernel
