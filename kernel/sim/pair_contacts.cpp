// SPDX-License-Identifier: MIT
#include "sim/pair_contacts.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "granula/parallel.hpp"

namespace granula::kernel {

namespace {
// Starts or ends the pair's contact record; an ended contact is logged.
void log_contact(double* rec, bool overlapping, double time, std::uint64_t id_i, std::uint64_t id_j,
                 std::vector<EndedContact>& ended) {
  EndedContact e;
  if (track_contact(rec, overlapping, time, e)) {
    e.i = id_i;
    e.j = static_cast<std::int64_t>(id_j);
    ended.push_back(e);
  }
}
}  // namespace

PairContacts::Holds PairContacts::holds_of(const HistoryArrays& arrays) const {
  Holds h;
  for (const PairHistoryId& f : hold_fields_) {  // at most kMax (set_hold_fields)
    h.first[h.count] = arrays.data[f.index];
    h.width[h.count] = f.width;
    ++h.count;
  }
  return h;
}

void PairContacts::build(NeighborList& list, const ParticleView& p, double range, double time, int threads,
                         std::vector<EndedContact>& ended) {
  const std::size_t n = list.rows();
  // The team, and with it the row partition that scatter() reuses, depends only
  // on the particle count and the thread setting: repeatable.
  threads = team_size(threads, n, kMinItemsPerThread / 8);  // rows hold ~8 pairs each
  threads_.resize(static_cast<std::size_t>(threads));
  row_begin_.assign(static_cast<std::size_t>(threads) + 1, 0);
  pair_begin_.assign(static_cast<std::size_t>(threads) + 1, 0);
  ids_ = p.id;
  // The inner list: every pair that can be in the batch now.
  const auto& off = list.inner_offsets();
  const auto& nb = list.inner_neighbors();
  const std::int32_t* entry_p = list.inner_entries().data();
  HistoryArrays arrays = list.history().arrays();
  std::int32_t* slot_of = list.slots();
  const PairHistoryId record = record_;
  const Holds holds = holds_of(arrays);
  const Vec3* x = p.position;
  const Vec3* v = p.velocity;
  const Vec3* w = p.angular_velocity;
  const double* r = p.radius;
  const std::int32_t* off_p = off.data();
  const std::int32_t* nb_p = nb.data();
  const std::uint64_t* ids = p.id;

  // A pair is in the batch while its gap is below the range, or while a
  // plugin holds it (a liquid bridge up to its rupture distance). Slots are
  // handed out and taken back after the parallel part, in thread order: the
  // pool is not thread-safe, and slot numbers stay repeatable.
#pragma omp parallel num_threads(threads) firstprivate(x, v, w, r, off_p, nb_p, entry_p, ids, slot_of, arrays, record, holds, range, time)
  {
    const int t = omp_get_thread_num();
    ThreadBuffer& b = threads_[static_cast<std::size_t>(t)];
    PairColumns& cols = b.pairs;
    cols.size = 0;
    b.ended.clear();
    b.fresh.clear();
    b.leaving.clear();
    const std::size_t i0 = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
    const std::size_t i1 = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
    row_begin_[static_cast<std::size_t>(t)] = i0;
    // Rows in chunks: room for a whole chunk's pairs is reserved at once, and
    // the output pointers are loaded once per chunk rather than per row.
    constexpr std::size_t kChunkRows = 64;
    for (std::size_t i_chunk = i0; i_chunk < i1; i_chunk += kChunkRows) {
      const std::size_t i_end = std::min(i1, i_chunk + kChunkRows);
      cols.reserve(cols.size + static_cast<std::size_t>(off_p[i_end] - off_p[i_chunk]));
      std::int32_t* out_i = cols.i.get();
      std::int32_t* out_j = cols.j.get();
      std::int32_t* out_slot = cols.slot.get();
      Vec3* out_n = cols.normal.get();
      Vec3* out_v = cols.v_rel.get();
      double* out_gap = cols.gap.get();
      std::size_t c = cols.size;
      for (std::size_t i = i_chunk; i < i_end; ++i) {
        const Vec3 xi = x[i];
        const double ri = r[i];
        for (std::int32_t q = off_p[i]; q < off_p[i + 1]; ++q) {
          const std::int32_t j = nb_p[q];
          const std::int32_t k = entry_p[q];  // the list entry: it keeps the slot
          const Vec3 d = x[j] - xi;
          const double reach = ri + r[j] + range;
          const double dist2 = norm2(d);
          const std::int32_t s = slot_of[k];
          if (dist2 >= reach * reach) {
            // Most entries: out of range and never in the batch. Tested first,
            // so that the rarer paths' calls cost this one no register spills.
            if (s < 0) continue;
            if (!holds.any(s)) [[unlikely]] {
              if (record.valid()) log_contact(arrays.slot(record, s), false, time, ids[i], ids[j], b.ended);
              b.leaving.push_back(k);
              continue;
            }
          }
          const double dist = std::sqrt(dist2);
          const Vec3 nrm = dist > 0.0 ? d / dist : Vec3{0.0, 0.0, 1.0};
          const double gap = dist - ri - r[j];
          const double ci = ri + 0.5 * gap, cj = r[j] + 0.5 * gap;
          out_i[c] = static_cast<std::int32_t>(i);
          out_j[c] = j;
          out_slot[c] = s;
          out_n[c] = nrm;
          out_gap[c] = gap;
          out_v[c] = v[i] - v[j] + cross(w[i], ci * nrm) + cross(w[j], cj * nrm);
          if (s < 0) b.fresh.push_back({static_cast<std::int32_t>(c), k});
          else if (record.valid()) log_contact(arrays.slot(record, s), gap < 0.0, time, ids[i], ids[j], b.ended);
          ++c;
        }
      }
      cols.size = c;
    }
  }
  // Leaving pairs first, so their slots are reused at once by the new ones.
  for (const auto& b : threads_)
    for (const std::int32_t k : b.leaving) list.release_slot(static_cast<std::size_t>(k));
  for (auto& b : threads_)
    for (const FreshPair& f : b.fresh) b.pairs.slot[static_cast<std::size_t>(f.column)] = list.ensure_slot(static_cast<std::size_t>(f.entry));
  if (record_.valid()) {
    arrays = list.history().arrays();  // acquiring may have grown the pool
    for (auto& b : threads_)
      for (const FreshPair& f : b.fresh) {
        const auto c = static_cast<std::size_t>(f.column);
        const std::int32_t i = b.pairs.i[c], j = b.pairs.j[c];
        log_contact(arrays.slot(record_, b.pairs.slot[c]), b.pairs.gap[c] < 0.0, time, ids[i], ids[j], b.ended);
      }
  }
  row_begin_[static_cast<std::size_t>(threads)] = n;
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) {
    pair_begin_[static_cast<std::size_t>(t)] = total;
    total += threads_[static_cast<std::size_t>(t)].pairs.size;
  }
  pair_begin_[static_cast<std::size_t>(threads)] = total;
  f_.resize(total);
  ti_.resize(total);
  tj_.resize(total);
  for (const auto& b : threads_) ended.insert(ended.end(), b.ended.begin(), b.ended.end());
  if (threads == 1) {
    cols_ = &threads_[0].pairs;
    return;
  }
  // Several threads: their blocks, in thread (= row) order, into one batch.
  merged_.size = 0;
  merged_.reserve(total);
  merged_.size = total;
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t) {
    const PairColumns& b = threads_[static_cast<std::size_t>(t)].pairs;
    const std::size_t o = pair_begin_[static_cast<std::size_t>(t)], m = b.size;
    std::copy(b.i.get(), b.i.get() + m, merged_.i.get() + o);
    std::copy(b.j.get(), b.j.get() + m, merged_.j.get() + o);
    std::copy(b.slot.get(), b.slot.get() + m, merged_.slot.get() + o);
    std::copy(b.normal.get(), b.normal.get() + m, merged_.normal.get() + o);
    std::copy(b.v_rel.get(), b.v_rel.get() + m, merged_.v_rel.get() + o);
    std::copy(b.gap.get(), b.gap.get() + m, merged_.gap.get() + o);
  }
  cols_ = &merged_;
}

PairBatch PairContacts::batch(NeighborList& list) {
  const std::size_t m = size();
  // Each thread zeroes the outputs of the pairs it built: the force plugins'
  // loops split the batch about the same way, so the lines each thread writes
  // next are already in its own cache, not dirty in another core's.
  const int threads = static_cast<int>(threads_.size());
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t begin = pair_begin_[t], count = pair_begin_[t + 1] - begin;
    // Not with no pairs: the columns may then be empty, and memset of a null
    // pointer is undefined even for 0 bytes (UBSan, scripts/test_sanitizers.sh).
    if (count > 0) {
      std::memset(static_cast<void*>(f_.data() + begin), 0, count * sizeof(Vec3));
      std::memset(static_cast<void*>(ti_.data() + begin), 0, count * sizeof(Vec3));
      std::memset(static_cast<void*>(tj_.data() + begin), 0, count * sizeof(Vec3));
    }
  }
  PairBatch b;
  b.size = m;
  if (m > 0) {
    b.i = cols_->i.get();
    b.j = cols_->j.get();
    b.slot = cols_->slot.get();
    b.normal = cols_->normal.get();
    b.gap = cols_->gap.get();
    b.v_rel = cols_->v_rel.get();
  }
  b.force = f_.data();
  b.torque_i = ti_.data();
  b.torque_j = tj_.data();
  b.history = list.history().arrays();
  return b;
}

void PairContacts::scatter(Vec3* force, Vec3* torque, std::size_t /*n_particles*/) {
  const int threads = static_cast<int>(threads_.size());
  // Each thread owns the particle rows it built: the i side and any j inside
  // its own rows are added directly; j outside them are deferred and added by
  // the owning thread after a barrier, in thread order, so the sum's order is
  // fixed for a given thread count.
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    ThreadBuffer& b = threads_[static_cast<std::size_t>(t)];
    b.deferred_j.clear(); b.deferred_f.clear(); b.deferred_t.clear();
    const std::int32_t lo = static_cast<std::int32_t>(row_begin_[static_cast<std::size_t>(t)]);
    const std::int32_t hi = static_cast<std::int32_t>(row_begin_[static_cast<std::size_t>(t) + 1]);
    const std::int32_t* pi = cols_->i.get();
    const std::int32_t* pj = cols_->j.get();
    for (std::size_t k = pair_begin_[static_cast<std::size_t>(t)]; k < pair_begin_[static_cast<std::size_t>(t) + 1]; ++k) {
      const std::int32_t i = pi[k], j = pj[k];
      force[i] += f_[k];
      torque[i] += ti_[k];
      if (j >= lo && j < hi) {
        force[j] -= f_[k];
        torque[j] += tj_[k];
      } else {
        b.deferred_j.push_back(j);
        b.deferred_f.push_back(-f_[k]);
        b.deferred_t.push_back(tj_[k]);
      }
    }
#pragma omp barrier
    for (int s = 0; s < threads; ++s) {
      const ThreadBuffer& d = threads_[static_cast<std::size_t>(s)];
      for (std::size_t q = 0; q < d.deferred_j.size(); ++q) {
        const std::int32_t j = d.deferred_j[q];
        if (j >= lo && j < hi) {
          force[j] += d.deferred_f[q];
          torque[j] += d.deferred_t[q];
        }
      }
    }
  }
}

void PairContacts::update_records(NeighborList& list) {
  if (!record_.valid()) return;
  HistoryArrays arrays = list.history().arrays();
  const std::size_t m = size();
  for (std::size_t k = 0; k < m; ++k) {
    const double gap = cols_->gap[k];
    if (gap >= 0.0) continue;
    update_contact_maxima(arrays.slot(record_, cols_->slot[k]), -gap, -dot(f_[k], cols_->normal[k]));
  }
}

PairContacts::Totals PairContacts::totals() const {
  Totals t;
  for (std::size_t k = 0; k < size(); ++k) {
    if (cols_->gap[k] >= 0.0) continue;
    ++t.contacts;
    t.force_sum += norm(f_[k]);
  }
  return t;
}

}  // namespace granula::kernel
