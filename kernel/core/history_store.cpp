// SPDX-License-Identifier: MIT
#include "core/history_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace granula::kernel {

PairHistoryId HistoryStore::add_field(const std::string& name, int width, bool antisymmetric) {
  if (width <= 0) throw std::invalid_argument("history field '" + name + "' needs a positive width");
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    if (fields_[k].name == name) {
      if (fields_[k].width != width || fields_[k].antisymmetric != antisymmetric)
        throw std::invalid_argument("history field '" + name + "' declared twice with different layouts");
      return PairHistoryId{static_cast<std::int32_t>(k), width};
    }
  }
  fields_.push_back({name, width, antisymmetric});
  data_.emplace_back(slots_ * static_cast<std::size_t>(width), 0.0);
  scratch_.emplace_back();
  refresh_pointers();
  return PairHistoryId{static_cast<std::int32_t>(fields_.size() - 1), width};
}

void HistoryStore::resize(std::size_t slots) {
  for (std::size_t k = 0; k < fields_.size(); ++k) data_[k].resize(slots * fields_[k].width, 0.0);
  active_.resize(slots, 0);
  slots_ = slots;
  refresh_pointers();
}

void HistoryStore::remap(const std::vector<std::int32_t>& new_to_old, const std::vector<std::uint8_t>& swapped) {
  const std::size_t n = new_to_old.size();
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    const std::size_t w = static_cast<std::size_t>(fields_[k].width);
    auto& out = scratch_[k];
    out.assign(n * w, 0.0);
    const auto& in = data_[k];
    const bool flip = fields_[k].antisymmetric;
    for (std::size_t s = 0; s < n; ++s) {
      const std::int32_t o = new_to_old[s];
      if (o < 0) continue;
      const double sign = (flip && !swapped.empty() && swapped[s]) ? -1.0 : 1.0;
      for (std::size_t c = 0; c < w; ++c) out[s * w + c] = sign * in[static_cast<std::size_t>(o) * w + c];
    }
    std::swap(data_[k], out);
  }
  active_scratch_.assign(n, 0);
  for (std::size_t s = 0; s < n; ++s)
    if (new_to_old[s] >= 0) active_scratch_[s] = active_[static_cast<std::size_t>(new_to_old[s])];
  std::swap(active_, active_scratch_);
  slots_ = n;
  refresh_pointers();
}

void HistoryStore::clear_slot(std::int32_t slot) {
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    const std::size_t w = static_cast<std::size_t>(fields_[k].width);
    std::fill_n(data_[k].begin() + static_cast<std::ptrdiff_t>(slot * w), w, 0.0);
  }
}

void HistoryStore::refresh_pointers() {
  pointers_.resize(data_.size());
  for (std::size_t k = 0; k < data_.size(); ++k) pointers_[k] = data_[k].data();
}

}  // namespace granula::kernel
