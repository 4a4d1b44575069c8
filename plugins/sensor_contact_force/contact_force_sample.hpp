// SPDX-License-Identifier: MIT
#pragma once
// The mean contact force per particle (shared/PHYSICS.md, "Observables the
// paper reports"; docs/observables.md): for each particle i the magnitude of
// the sum of every contact force on it,
//   F_i = | sum over pairs (i, j) of f_ij  -  sum over pairs (j, i) of f_ji
//           + sum over wall contacts of i of f_iw |,                     (1)
// with f the batch's `force` (on the pair's i; j receives -f), which holds what
// every pair-force and wall-force plugin added this step: elastic, damping,
// friction, capillary, viscous. Body forces (gravity, drag) are not contact
// forces and are not in the batches. Then two means:
//   mean_all        = (1/N) sum_i F_i                                    (2)
//   mean_in_contact = (1/N_c) sum_{i in C} F_i,                          (3)
// C the particles with at least one batch entry (contact or bridge) whose
// force is non-zero; N_c = |C|. A particle whose forces cancel is in C with
// F_i = 0. Pure functions on the batches; the caller owns the scratch arrays.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "granula/views.hpp"

namespace granula::sensor {

struct ContactForceSample {
  double mean_all = 0.0;         // N, Eq. (2); 0 without particles
  double mean_in_contact = 0.0;  // N, Eq. (3); 0 without particles in contact
  std::size_t in_contact = 0;    // N_c
};

inline bool is_nonzero(const Vec3& f) { return f.x != 0.0 || f.y != 0.0 || f.z != 0.0; }

// sum and touched hold at least n entries; they are overwritten.
inline ContactForceSample sample_contact_forces(const PairBatch& pairs, const WallBatch& walls, std::size_t n,
                                                Vec3* sum, std::uint8_t* touched) {
  for (std::size_t i = 0; i < n; ++i) {
    sum[i] = Vec3{};
    touched[i] = 0;
  }
  for (std::size_t k = 0; k < pairs.size; ++k) {
    const Vec3 f = pairs.force[k];
    if (!is_nonzero(f)) continue;
    const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
    sum[i] += f;
    sum[j] -= f;
    touched[i] = touched[j] = 1;
  }
  for (std::size_t k = 0; k < walls.size; ++k) {
    const Vec3 f = walls.force[k];
    if (!is_nonzero(f)) continue;
    const auto i = static_cast<std::size_t>(walls.particle[k]);
    sum[i] += f;
    touched[i] = 1;
  }
  ContactForceSample s;
  double all = 0.0, in_contact = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double f = norm(sum[i]);
    all += f;
    if (touched[i]) {
      in_contact += f;
      ++s.in_contact;
    }
  }
  s.mean_all = n > 0 ? all / static_cast<double>(n) : 0.0;
  s.mean_in_contact = s.in_contact > 0 ? in_contact / static_cast<double>(s.in_contact) : 0.0;
  return s;
}

}  // namespace granula::sensor
