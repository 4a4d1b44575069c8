// SPDX-License-Identifier: MIT
#pragma once
// The droplet phase of the spray (Section 2.4 of the paper; shared/PHYSICS.md,
// "Droplets") as pure functions: where a droplet leaves the nozzle for, and how
// it moves in the gas. No contact forces act on droplets: they fly until they
// touch a particle or a wall, where their volume joins that film (Eqs. 20, 21).
//
// Emission. The nozzle ("virtual factory" of the paper) at tip x_0 with unit
// axis a sends droplet j at speed U in a direction drawn uniformly over the
// solid angle of a full cone of angle 2 alpha (the paper: 60 degrees, 35 m/s):
//   cos(theta) uniform in [cos(alpha), 1],  phi uniform in [0, 2 pi),
//   direction = cos(theta) a + sin(theta) (cos(phi) e_1 + sin(phi) e_2),
// e_1, e_2 an orthonormal pair perpendicular to a. The two uniforms of droplet
// j come from a counter-based generator keyed by (seed, j), so a droplet's
// direction depends on nothing but its number: runs are reproducible for any
// thread count, step size or restart.
//
// Motion. Gravity g, the pressure-gradient acceleration -grad p / rho_l and
// the drag of the gas-field's velocity u act on a droplet of density rho_l:
//   dv/dt = g - grad p / rho_l + beta (u - v),   beta = F_drag / (m |u - v|)
// (beta from gas_common/drag.hpp: Table 1 drag, Eqs. 3, 4). One step of dt
// treats the drag implicitly, with beta and u from the start of the step:
//   v' = (v + dt (a + beta u)) / (1 + dt beta),   x' = x + dt (v + v') / 2,
// stable for any dt (a droplet's drag time 1/beta is milliseconds, far above
// the DEM step, but finer sprays have shorter ones). Without drag the update is
// exact for constant acceleration (a parabola).
#include <cmath>
#include <cstdint>
#include <numbers>

#include "granula/vec3.hpp"

namespace granula::droplets {

// SplitMix64 (Steele, Lea and Flood 2014): a well-mixed 64-bit hash of a
// counter, the standard seeding generator of the xoshiro family.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in [0, 1) from 53 bits of the hash of (seed, counter).
inline double uniform01(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t h = splitmix64(splitmix64(seed) ^ counter);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

struct ConeFrame {
  Vec3 axis, e1, e2;  // orthonormal
  double cos_half_angle = 1.0;
};

inline ConeFrame make_cone(const Vec3& axis, double full_angle_deg) {
  ConeFrame c;
  c.axis = axis / norm(axis);
  // The coordinate axis least aligned with a gives a well-conditioned e_1.
  const Vec3 ref = (std::fabs(c.axis.x) <= std::fabs(c.axis.y) && std::fabs(c.axis.x) <= std::fabs(c.axis.z))
                       ? Vec3{1, 0, 0}
                   : (std::fabs(c.axis.y) <= std::fabs(c.axis.z)) ? Vec3{0, 1, 0}
                                                                  : Vec3{0, 0, 1};
  c.e1 = cross(c.axis, ref);
  c.e1 = c.e1 / norm(c.e1);
  c.e2 = cross(c.axis, c.e1);
  c.cos_half_angle = std::cos(0.5 * full_angle_deg * std::numbers::pi / 180.0);
  return c;
}

// The direction of droplet j: uniform over the cone's solid angle.
inline Vec3 cone_direction(const ConeFrame& c, std::uint64_t seed, std::uint64_t j) {
  const double u1 = uniform01(seed, 2 * j), u2 = uniform01(seed, 2 * j + 1);
  const double cos_t = 1.0 - u1 * (1.0 - c.cos_half_angle);
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const double phi = 2.0 * std::numbers::pi * u2;
  return cos_t * c.axis + sin_t * (std::cos(phi) * c.e1 + std::sin(phi) * c.e2);
}

struct DropletState {
  Vec3 x, v;
};

// One step of dt under acceleration `a` (gravity and pressure gradient) and
// drag towards gas velocity u at rate beta (1/s; 0 without drag).
inline DropletState advance(const DropletState& s, const Vec3& a, const Vec3& u, double beta, double dt) {
  const Vec3 v1 = (s.v + dt * (a + beta * u)) / (1.0 + dt * beta);
  return {s.x + (0.5 * dt) * (s.v + v1), v1};
}

}  // namespace granula::droplets
