// SPDX-License-Identifier: MIT
#pragma once
// Velocity Verlet for translation and rotation of spheres (the integrator is a
// kernel part; another scheme replaces this one function pair):
//   v += dt/2 F/m,  w += dt/2 T/I,  then (first half only) x += dt v.
// Forces use the half-step velocities, as LIGGGHTS' nve/sphere does.
#include <cstddef>

#include "core/particle_store.hpp"
#include "granula/parallel.hpp"

namespace granula::kernel {

// A kick is a few loads and stores per particle: worth a thread only in bulk.
inline int kick_team(int threads, std::size_t n) { return team_size(threads, n, 4 * kMinItemsPerThread); }

// Zeroes forces and torques with the kicks' partition, so that each thread's
// particles stay in its own cache from the zeroing through the scatter to the
// next kick (a serial memset would leave the other threads' lines dirty in
// this core's cache).
inline void zero_forces(ParticleStore& store, int threads) {
  const std::size_t n = store.size();
  Vec3* f = store.force.data();
  Vec3* t = store.torque.data();
  const int team = kick_team(threads, n);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
  for (std::size_t i = 0; i < n; ++i) {
    f[i] = Vec3{};
    t[i] = Vec3{};
  }
}

namespace detail {
template <bool kDrift, bool kProbe>
double half_kick_loop(std::size_t n, double dt, Vec3* x, Vec3* v, Vec3* w, const Vec3* f, const Vec3* t,
                      const double* inv_m, const double* inv_i, int team) {
  const double h = 0.5 * dt;
  double probe = 0.0;
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1) reduction(+ : probe)
  for (std::size_t i = 0; i < n; ++i) {
    v[i] += (h * inv_m[i]) * f[i];
    w[i] += (h * inv_i[i]) * t[i];
    if constexpr (kDrift) x[i] += dt * v[i];
    if constexpr (kProbe && kDrift) probe += (x[i].x + x[i].y) + x[i].z;  // carries v's non-finite values too
    if constexpr (kProbe && !kDrift) probe += ((v[i].x + v[i].y) + (v[i].z + w[i].x)) + (w[i].y + w[i].z);
  }
  return probe;
}
}  // namespace detail

// With `probe`, returns the sum of every updated position component (when
// drifting: x += dt v carries a non-finite velocity into it), else of every
// updated velocity and angular velocity component: finite exactly when each
// of them is, barring an overflow near 1e308. The stability guard reads it
// instead of a pass of its own; without `probe`, 0.
inline double half_kick(ParticleStore& store, double dt, bool drift, int threads, bool probe = false) {
  const std::size_t n = store.size();
  Vec3* x = store.position.data();
  Vec3* v = store.velocity.data();
  Vec3* w = store.angular_velocity.data();
  const Vec3* f = store.force.data();
  const Vec3* t = store.torque.data();
  // Inverses kept by the store (refreshed after any stage that may change mass):
  // a division per particle and half step would cost as much as the rest.
  const double* inv_m = store.inv_mass.data();
  const double* inv_i = store.inv_inertia.data();
  const int team = kick_team(threads, n);
  if (drift)
    return probe ? detail::half_kick_loop<true, true>(n, dt, x, v, w, f, t, inv_m, inv_i, team)
                 : detail::half_kick_loop<true, false>(n, dt, x, v, w, f, t, inv_m, inv_i, team);
  return probe ? detail::half_kick_loop<false, true>(n, dt, x, v, w, f, t, inv_m, inv_i, team)
               : detail::half_kick_loop<false, false>(n, dt, x, v, w, f, t, inv_m, inv_i, team);
}

}  // namespace granula::kernel
