// SPDX-License-Identifier: MIT
#pragma once
// One dry contact, whole: a normal law (Hertz, linear, ...) plus the shared
// tangential spring and rolling resistance. This is the function the plugins'
// batch loops call per contact, and the one a test's two-body integrator calls
// directly, so tests exercise exactly the code the simulation runs.
//
// A normal law is a type with
//   using Coefficients = ...;   // per material pair; has members mu, mu_r
//   static NormalResult normal(const Coefficients&, double delta, double r_eff,
//                              double m_eff, double v_n);
#include <cmath>

#include "contact_common/rolling_resistance.hpp"
#include "contact_common/tangential_spring.hpp"
#include "granula/vec3.hpp"

namespace granula::contact {

// What a normal law returns for one contact.
struct NormalResult {
  double force = 0.0;     // normal force magnitude, repulsive > 0 (after any clipping)
  double elastic = 0.0;   // its elastic part alone (CDT rolling uses it)
  double k_normal = 0.0;  // d(elastic)/d(delta), the tangent stiffness (EPSD uses it)
  double k_t = 0.0;       // tangential spring stiffness now (N/m), > 0
  double eta_t = 0.0;     // tangential damping coefficient now (kg/s)
};

// Model switches fixed for a plugin instance.
struct ContactOptions {
  SpringRotation rotation = SpringRotation::kRotate;
  SlidingRule sliding = SlidingRule::kTotalForce;
  double rolling_damping = 0.0;  // EPSD viscous ratio eta_r
};

// Geometry and kinematics of one contact, as the kernel's batches give them.
struct ContactState {
  Vec3 n;                       // unit normal from i to j (or to the wall)
  double delta = 0.0;           // overlap, > 0
  Vec3 v_rel;                   // velocity of i relative to j at the contact point
  Vec3 w_rel;                   // w_i - w_j (a wall: w_i - w_wall)
  double r_eff = 0.0;           // R* (a wall: r)
  double m_eff = 0.0;           // m* (a wall: m)
  double c_i = 0.0;             // lever arms r - delta/2 of the tangential force
  double c_j = 0.0;
  double r_roll = 0.0;          // radius in the rolling torque (R*, see the plugins)
  double rolling_inertia = 0.0; // I_r, only for EPSD with rolling_damping > 0
};

struct ContactForces {
  Vec3 force;       // on i (j receives -force)
  Vec3 torque_i;
  Vec3 torque_j;
  double normal_force = 0.0;  // signed repulsive magnitude, as the law returned it
  bool sliding = false;
};

// spring: 3 doubles of tangential displacement (m); rolling_spring: 3 doubles
// of EPSD spring torque (N m), used only for kRolling == kEpsd.
template <class Law, RollingModel kRolling>
inline ContactForces evaluate_contact(const typename Law::Coefficients& c, const ContactOptions& o,
                                      const ContactState& s, double dt, double* spring,
                                      double* rolling_spring) {
  const double v_n = dot(s.v_rel, s.n);  // > 0 while approaching
  const NormalResult nr = Law::normal(c, s.delta, s.r_eff, s.m_eff, v_n);
  // |F_n| bounds friction: the force the law applies, so a clipped law gives
  // no friction once the normal force has vanished.
  const double f_n_abs = std::fabs(nr.force);

  Vec3 xi{spring[0], spring[1], spring[2]};
  const Vec3 v_t = s.v_rel - v_n * s.n;
  const TangentialResult t = tangential_force(xi, s.n, v_t, nr.k_t, nr.eta_t, c.mu * f_n_abs, dt,
                                              o.rotation, o.sliding);
  spring[0] = xi.x;
  spring[1] = xi.y;
  spring[2] = xi.z;

  ContactForces out;
  out.force = t.force - nr.force * s.n;
  // The tangential force acts on i at c_i n from its centre, -F_t on j at
  // -c_j n from its centre: both torques are (c n) x F_t.
  const Vec3 n_cross_ft = cross(s.n, t.force);
  out.torque_i = s.c_i * n_cross_ft;
  out.torque_j = s.c_j * n_cross_ft;
  out.normal_force = nr.force;
  out.sliding = t.sliding;

  if constexpr (kRolling == RollingModel::kCdt) {
    const Vec3 m_r = cdt_torque(s.w_rel, s.n, c.mu_r, nr.elastic, s.r_roll);
    out.torque_i += m_r;
    out.torque_j -= m_r;
  } else if constexpr (kRolling == RollingModel::kEpsd) {
    const double k_r = epsd_stiffness(nr.k_normal, c.mu_r, s.r_roll);
    const double c_r =
        o.rolling_damping > 0.0 ? epsd_damping(o.rolling_damping, s.rolling_inertia, k_r) : 0.0;
    Vec3 m_spring{rolling_spring[0], rolling_spring[1], rolling_spring[2]};
    const EpsdResult r = epsd_torque(m_spring, s.w_rel, s.n, k_r, c.mu_r * s.r_roll * f_n_abs,
                                     c_r, dt, o.rotation);
    rolling_spring[0] = m_spring.x;
    rolling_spring[1] = m_spring.y;
    rolling_spring[2] = m_spring.z;
    out.torque_i += r.torque;
    out.torque_j -= r.torque;
  }
  return out;
}

// The same with the rolling model chosen at run time (tests, two-body drivers).
template <class Law>
inline ContactForces evaluate_contact(const typename Law::Coefficients& c, const ContactOptions& o,
                                      RollingModel rolling, const ContactState& s, double dt,
                                      double* spring, double* rolling_spring) {
  switch (rolling) {
    case RollingModel::kCdt:
      return evaluate_contact<Law, RollingModel::kCdt>(c, o, s, dt, spring, rolling_spring);
    case RollingModel::kEpsd:
      return evaluate_contact<Law, RollingModel::kEpsd>(c, o, s, dt, spring, rolling_spring);
    case RollingModel::kNone:
      break;
  }
  return evaluate_contact<Law, RollingModel::kNone>(c, o, s, dt, spring, rolling_spring);
}

}  // namespace granula::contact
