// SPDX-License-Identifier: MIT
#pragma once
// Kernel-side handling of the particle-wall batch: the deterministic scatter of
// the plugins' forces onto the particles, the contact log, and totals for the
// time series. Contacts arrive in particle order (WallSet::find_contacts).
#include <vector>

#include "core/history_store.hpp"
#include "sim/contact_log.hpp"
#include "walls/wall_contacts.hpp"

namespace granula::kernel {

class WallSet;

// Adds every contact's force and torque to its particle. Threads own whole
// particles, so the order of the sums is fixed.
void scatter_wall_forces(const WallContacts& contacts, Vec3* force, Vec3* torque, int threads);

// Starts and ends contact records (gap < 0 starts; gap >= 0 ends) and updates
// their maxima from the plugins' forces.
void track_wall_contacts(const WallContacts& contacts, HistoryStore& history, PairHistoryId record, const WallSet& walls,
                         const std::uint64_t* ids, double time, std::vector<EndedContact>& ended);

struct WallTotals {
  std::size_t contacts = 0;
  double force_sum = 0.0;
};
WallTotals wall_totals(const WallContacts& contacts);

}  // namespace granula::kernel
