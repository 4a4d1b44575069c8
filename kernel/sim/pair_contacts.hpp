// SPDX-License-Identifier: MIT
#pragma once
// The per-step particle-particle batch: pairs of the neighbour list within the
// interaction range, with their geometry computed once (normal, gap, relative
// velocity at the contact point) and shared by every pair-force plugin; and the
// deterministic scatter of the plugins' per-pair forces onto the particles.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "granula/views.hpp"
#include "neighbor/neighbor_list.hpp"
#include "sim/pair_columns.hpp"
#include "sim/contact_log.hpp"

namespace granula::kernel {

class PairContacts {
 public:
  // record: the kernel's contact_record history field (invalid: no contact log).
  void set_contact_record(PairHistoryId record) { record_ = record; }

  // Pairs whose first value of one of these fields is non-zero stay in the
  // batch whatever their gap (Declarations::hold_pairs).
  void set_hold_fields(std::vector<PairHistoryId> fields) {
    if (fields.size() > static_cast<std::size_t>(Holds::kMax))
      throw std::invalid_argument("the plugins hold pairs by " + std::to_string(fields.size()) +
                                  " history fields; the kernel supports at most " + std::to_string(Holds::kMax));
    hold_fields_ = std::move(fields);
  }

  // Builds the batch from the list: pairs with gap < range, and held pairs.
  // Pairs entering it get a history slot, pairs leaving it give theirs back
  // (zeroed); ended contacts are appended to `ended`.
  void build(NeighborList& list, const ParticleView& p, double range, double time, int threads,
             std::vector<EndedContact>& ended);

  // Outputs zeroed, history pointers current.
  PairBatch batch(NeighborList& list);
  std::size_t size() const { return cols_ ? cols_->size : 0; }

  // Adds the batch's forces and torques onto the particles (deterministic for a
  // given thread count: the same partition as the build).
  void scatter(Vec3* force, Vec3* torque, std::size_t n_particles);

  // After forces: contact-log maxima and totals for the time series.
  void update_records(NeighborList& list);
  struct Totals { std::size_t contacts = 0; double force_sum = 0.0; };
  Totals totals() const;

  // The batch's force outputs (force on i per pair), for per-plugin shares.
  const std::vector<Vec3>& forces() const { return f_; }
  // The batch's geometry of the last build (i, j, gap, ...), or nullptr
  // before the first; read-only (the stability guard scans the gaps).
  const PairColumns* geometry() const { return cols_; }

 private:
  // A pair that entered the batch without a slot: its batch column and list entry.
  struct FreshPair { std::int32_t column, entry; };
  struct ThreadBuffer {
    PairColumns pairs;
    std::vector<EndedContact> ended;
    std::vector<FreshPair> fresh;
    std::vector<std::int32_t> leaving;  // list entries whose slot goes back
    std::vector<std::int32_t> deferred_j;
    std::vector<Vec3> deferred_f, deferred_t;
  };
  std::vector<ThreadBuffer> threads_;
  std::vector<std::size_t> row_begin_, pair_begin_;
  // The batch's geometry: thread 0's columns when one thread built it (no
  // copy), else `merged_`.
  PairColumns merged_;
  const PairColumns* cols_ = nullptr;
  std::vector<Vec3> f_, ti_, tj_;
  // The hold fields' arrays, by value so the build loop keeps them in registers.
  struct Holds {
    static constexpr int kMax = 4;
    int count = 0;
    const double* first[kMax] = {};
    int width[kMax] = {};
    bool any(std::int32_t slot) const {
      for (int h = 0; h < count; ++h)
        if (first[h][static_cast<std::ptrdiff_t>(slot) * width[h]] != 0.0) return true;
      return false;
    }
  };
  Holds holds_of(const HistoryArrays& arrays) const;
  std::vector<PairHistoryId> hold_fields_;
  PairHistoryId record_;
  const std::uint64_t* ids_ = nullptr;
};

}  // namespace granula::kernel
