// SPDX-License-Identifier: MIT
#pragma once
// Linear spring-dashpot normal force (Cundall & Strack 1979) with a damping
// ratio chosen so that the coefficient of restitution is exactly e, and a
// linear tangential spring; the tangential spring, friction and rolling models
// are the shared ones in contact_common/.
//
// Per contact: contact::evaluate_contact<lsd::LinearLaw>(coefficients, options, rolling, state, dt, spring, rolling_spring)
#include <cmath>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/effective_properties.hpp"

namespace granula::lsd {

//   F_n   = k_n delta + gamma_n v_n,  gamma_n = 2 zeta sqrt(m* k_n)
//   k_t   = ratio k_n,                gamma_t = 2 zeta sqrt(m* k_t)
//   zeta  = -ln e / sqrt(ln^2 e + pi^2)
struct LinearCoefficients {
  double k_n = 0.0;     // N/m
  double k_t = 0.0;     // N/m
  double damp_n = 0.0;  // 2 zeta
  double damp_t = 0.0;  // 2 zeta
  double mu = 0.0;
  double mu_r = 0.0;
  double zeta_n = 0.0;  // damping ratio of the normal mode (time step)
  double zeta_t = 0.0;  // of the tangential mode on the sliding mass m*/3.5
};

inline LinearCoefficients linear_coefficients(double normal_stiffness, double tangential_ratio,
                                              double restitution, double friction,
                                              double rolling_friction) {
  const double zeta = contact::linear_damping_ratio(restitution);
  LinearCoefficients c;
  c.k_n = normal_stiffness;
  c.k_t = tangential_ratio * normal_stiffness;
  c.damp_n = 2.0 * zeta;
  c.damp_t = 2.0 * zeta;
  c.mu = friction;
  c.mu_r = rolling_friction;
  c.zeta_n = zeta;
  c.zeta_t = zeta * std::sqrt(contact::kSphereTangentialMassFactor);
  return c;
}

// Not clipped: the exact e needs the contact to last until delta = 0, and the
// dashpot pulls slightly just before (Schwager & Poeschel 2007 discuss it).
struct LinearLaw {
  using Coefficients = LinearCoefficients;
  static contact::NormalResult normal(const LinearCoefficients& c, double delta, double /*r_eff*/,
                                      double m_eff, double v_n) {
    contact::NormalResult r;
    r.elastic = c.k_n * delta;
    r.force = r.elastic + c.damp_n * std::sqrt(m_eff * c.k_n) * v_n;
    r.k_normal = c.k_n;
    r.k_t = c.k_t;
    r.eta_t = c.damp_t * std::sqrt(m_eff * c.k_t);
    return r;
  }
};

struct StepLimits {
  double normal = 0.0;      // s
  double tangential = 0.0;  // s
  double duration = 0.0;    // contact duration pi / omega_d, s
};

inline StepLimits linear_step_limits(const LinearCoefficients& c, double m_eff) {
  const double omega = std::sqrt(c.k_n / m_eff);
  StepLimits l;
  l.normal = contact::explicit_step_limit(omega, c.zeta_n);
  l.tangential = contact::explicit_step_limit(
      std::sqrt(contact::kSphereTangentialMassFactor * c.k_t / m_eff), c.zeta_t);
  l.duration = contact::kPi / (omega * std::sqrt(1.0 - c.zeta_n * c.zeta_n));
  return l;
}

}  // namespace granula::lsd
