// SPDX-License-Identifier: MIT
#include "sim/wall_forces.hpp"

#include <omp.h>

#include <algorithm>

#include "granula/parallel.hpp"
#include "walls/wall_set.hpp"

namespace granula::kernel {

void scatter_wall_forces(const WallContacts& c, Vec3* force, Vec3* torque, int threads) {
  const std::size_t m = c.size();
  if (m == 0) return;
  threads = team_size(threads, m);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // Block boundaries moved forward to the next change of particle, so that no
    // particle's contacts are split between threads.
    auto boundary = [&](int b) {
      std::size_t k = m * static_cast<std::size_t>(b) / static_cast<std::size_t>(nt);
      while (k > 0 && k < m && c.particle[k] == c.particle[k - 1]) ++k;
      return k;
    };
    const std::size_t k0 = boundary(t), k1 = boundary(t + 1);
    for (std::size_t k = k0; k < k1; ++k) {
      force[c.particle[k]] += c.force[k];
      torque[c.particle[k]] += c.torque[k];
    }
  }
}

void track_wall_contacts(const WallContacts& c, HistoryStore& history, PairHistoryId record, const WallSet& walls,
                         const std::uint64_t* ids, double time, std::vector<EndedContact>& ended) {
  if (!record.valid()) return;
  HistoryArrays arrays = history.arrays();
  for (std::size_t k = 0; k < c.size(); ++k) {
    double* rec = arrays.slot(record, c.slot[k]);
    const bool overlapping = c.gap[k] < 0.0;
    EndedContact e;
    if (track_contact(rec, overlapping, time, e)) {
      e.i = ids[c.particle[k]];
      e.j = walls.element_wall(c.element[k]);
      e.wall = true;
      ended.push_back(e);
    }
    if (overlapping) update_contact_maxima(rec, -c.gap[k], -dot(c.force[k], c.normal[k]));
  }
  // Contacts that left the interaction range this step are not in the batch;
  // the wall set lists them with their history still readable.
  for (const EndedWallContact& gone : walls.ended_contacts()) {
    EndedContact e;
    if (track_contact(arrays.slot(record, gone.slot), false, time, e)) {
      e.i = ids[gone.particle];
      e.j = walls.element_wall(gone.element);
      e.wall = true;
      ended.push_back(e);
    }
  }
}

WallTotals wall_totals(const WallContacts& c) {
  WallTotals t;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.gap[k] >= 0.0) continue;
    ++t.contacts;
    t.force_sum += norm(c.force[k]);
  }
  return t;
}

}  // namespace granula::kernel
