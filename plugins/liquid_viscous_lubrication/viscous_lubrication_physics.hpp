// SPDX-License-Identifier: MIT
#pragma once
// The viscous (lubrication) force of one liquid bridge, whole: the normal and
// tangential dampers of Eqs. 17 and 18 (coating paper; shared/PHYSICS.md),
// each integrated over the step with the chosen damper scheme, and the torques
// of the tangential part. The plugin's batch loops and the tests call this one
// function, so the tests exercise exactly what the simulation runs. The
// coefficients and the schemes themselves live in liquid_common/lubrication.hpp.
#include <cmath>

#include "granula/vec3.hpp"
#include "liquid_common/lubrication.hpp"

namespace granula::viscous {

// Fixed for a plugin instance.
struct ViscousParams {
  double viscosity = 0.0;          // eta, Pa s
  double min_gap_fraction = 0.01;  // h_min = min_gap_fraction * R (PHYSICS.md default 1 %)
  liquid::DamperScheme scheme = liquid::DamperScheme::kExponential;
};

// One bridged contact as the kernel's batches describe it.
struct ViscousContact {
  Vec3 n;                   // unit normal from i to j (or to the wall contact point)
  double gap = 0.0;         // surface gap h (< 0 in overlap)
  Vec3 v_rel;               // velocity of i's surface relative to j's at the contact point
  double r_eff = 0.0;       // R of Eq. 12 (a wall: the particle radius)
  // Mobilities (inverse effective masses), which the loops form without a
  // division from the partners' inverse masses and inertias:
  double normal_mobility = 0.0;      // 1/m* = 1/m_i + 1/m_j (a wall: 1/m_i)
  double tangential_mobility = 0.0;  // 1/m_t of the sliding motion, see tangential_mobility()
  double c_i = 0.0;         // lever arms r + gap/2 of the tangential force (as the contact laws)
  double c_j = 0.0;         // a wall: unused
};

struct ViscousForces {
  Vec3 force;        // on i (the kernel gives j -force)
  Vec3 torque_i;
  Vec3 torque_j;
  double c_n = 0.0;  // Eq. 17 coefficient at this gap, N s/m
  double c_t = 0.0;  // Eq. 18 coefficient at this gap, N s/m
};

// Effective mass of the relative tangential motion of the two contact points.
// A tangential force F on i at c_i n from its centre (and -F on j at -c_j n)
// changes the relative contact-point velocity by
//   dv_t = F dt (1/m_i + c_i^2/I_i + 1/m_j + c_j^2/I_j),
// because the torque c n x F spins each body so that its contact point moves
// with F by (c^2/I) F dt. For two solid spheres touching (c = r, I = 0.4 m r^2)
// each side gives 3.5/m, so m_t = m*/3.5 = (2/7) m*: rotation makes the
// sliding motion 3.5 times lighter than the normal one. Using m_t in the
// stable schemes makes v_t decay exactly (exponential) or monotonically
// (implicit) for a lone bridge, as the normal part does with m*.
// The loops use its inverse, the mobility, from the inverse masses and
// inertias (two divisions per particle, none per mass sum).
inline double tangential_mobility(double inv_m_i, double inv_inertia_i, double c_i, double inv_m_j,
                                  double inv_inertia_j, double c_j) {
  return inv_m_i + c_i * c_i * inv_inertia_i + inv_m_j + c_j * c_j * inv_inertia_j;
}

inline double tangential_mass(double m_i, double inertia_i, double c_i, double m_j, double inertia_j,
                              double c_j) {
  return 1.0 / tangential_mobility(1.0 / m_i, 1.0 / inertia_i, c_i, 1.0 / m_j, 1.0 / inertia_j, c_j);
}

// A wall is a body of infinite mass and inertia: only the particle's terms.
inline double wall_tangential_mobility(double inv_m, double inv_inertia, double c) { return inv_m + c * c * inv_inertia; }

inline double wall_tangential_mass(double m, double inertia, double c) {
  return 1.0 / wall_tangential_mobility(1.0 / m, 1.0 / inertia, c);
}

// The smallest gap the coefficients see: h_min = fraction * R.
inline double min_gap(const ViscousParams& p, double r_eff) { return p.min_gap_fraction * r_eff; }

// Eqs. 17 and 18 with R and h_min = fraction * R; F = -c_eff,n u_n n - c_eff,t v_t
// on i, with u_n = v_rel . n (> 0 approaching) and v_t = v_rel - u_n n, so the
// force opposes i's motion relative to j on approach and on separation alike.
// c_eff follows the scheme (liquid::effective_damping_with_mobility) with 1/m*
// for the normal part and 1/m_t for the tangential part.
inline ViscousForces viscous_force(const ViscousParams& p, const ViscousContact& s, double dt) {
  const double h_min = min_gap(p, s.r_eff);
  ViscousForces out;
  out.c_n = liquid::normal_damping_coefficient(p.viscosity, s.r_eff, s.gap, h_min);
  out.c_t = liquid::tangential_damping_coefficient(p.viscosity, s.r_eff, s.gap, h_min);
  const double u_n = dot(s.v_rel, s.n);
  const Vec3 v_t = s.v_rel - u_n * s.n;
  const double ce_n = liquid::effective_damping_with_mobility(p.scheme, out.c_n, s.normal_mobility, dt);
  const double ce_t = liquid::effective_damping_with_mobility(p.scheme, out.c_t, s.tangential_mobility, dt);
  const Vec3 f_t = -ce_t * v_t;
  out.force = f_t - (ce_n * u_n) * s.n;
  // F_t acts on i at c_i n from its centre and -F_t on j at -c_j n from its
  // centre: both torques are (c n) x F_t, as in contact_common/contact_evaluate.hpp.
  const Vec3 n_cross_ft = cross(s.n, f_t);
  out.torque_i = s.c_i * n_cross_ft;
  out.torque_j = s.c_j * n_cross_ft;
  return out;
}

// Largest step of the explicit scheme for the normal damper at h_min, where c_n
// is largest: 2 m* / c_n(h_min) (derivation in liquid_common/lubrication.hpp).
inline double explicit_normal_step_limit(const ViscousParams& p, double r_eff, double m_normal) {
  const double h_min = min_gap(p, r_eff);
  return liquid::explicit_stability_limit(
      liquid::normal_damping_coefficient(p.viscosity, r_eff, h_min, h_min), m_normal);
}

}  // namespace granula::viscous
