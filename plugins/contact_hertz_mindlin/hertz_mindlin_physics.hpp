// SPDX-License-Identifier: MIT
#pragma once
// Hertz normal force with Tsuji or LIGGGHTS damping and the Mindlin no-slip
// tangential stiffness (paper Eqs. 6 to 9). Pure functions; the shared
// tangential spring and rolling models are in contact_common/.
//
// A driver (plugin loop or a test's two-body integrator) builds a
// HertzCoefficients per material pair once, then per contact calls
//   contact::evaluate_contact<hertz::HertzLaw>(coefficients, options, rolling, state, dt, spring, rolling_spring)
#include <cmath>
#include <limits>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/effective_properties.hpp"

namespace granula::hertz {

enum class Damping {
  kTsuji,     // Eq. 8/9 with alpha(e) solved so that e is exact (tsuji_restitution.hpp)
  kLiggghts,  // LIGGGHTS `model hertz`: gamma = -2 sqrt(5/6) beta sqrt(S m*)
};

// Everything one material pair needs per contact, precomputed at setup.
//   a = sqrt(R* delta)
//   k      = kn_factor a             secant stiffness, F_el = k delta = (4/3) E* sqrt(R*) delta^{3/2}
//   eta_n  = damp_n sqrt(m* k)       Tsuji: 2 alpha sqrt(m* (4/3)E* sqrt(R*)) delta^{1/4}
//   k_t    = kt_factor a             Mindlin: 8 G* a
//   eta_t  = damp_t sqrt(m* k_t)    = damp_t sqrt(kt_factor/kn_factor) sqrt(m* k)
//   F_n    = max(F_el + eta_n v_n, min_force)
// k_t/k is a constant of the material pair, so eta_t reuses sqrt(m* k):
// one square root per contact less.
struct HertzCoefficients {
  double kn_factor = 0.0;  // (4/3) E*
  double kt_factor = 0.0;  // 8 G*
  double damp_n = 0.0;
  double damp_t = 0.0;
  double damp_t_per_k = 0.0;  // damp_t sqrt(kt_factor/kn_factor): eta_t = this sqrt(m* k)
  double min_force = 0.0;  // 0: clipped; -inf: the contact may pull
  double mu = 0.0;         // sliding friction
  double mu_r = 0.0;       // rolling friction
  // Damping ratios relative to the tangent stiffness (normal) and to the
  // sliding mass m*/3.5 (tangential): for the time-step limit only.
  double zeta_n = 0.0;
  double zeta_t = 0.0;
};

// damping_parameter: Tsuji's alpha for kTsuji, LIGGGHTS' beta(e) (< 0) for kLiggghts.
inline HertzCoefficients hertz_coefficients(double e_star, double g_star, Damping damping,
                                            double damping_parameter, bool clipped,
                                            double friction, double rolling_friction) {
  HertzCoefficients c;
  c.kn_factor = 4.0 / 3.0 * e_star;
  c.kt_factor = 8.0 * g_star;
  if (damping == Damping::kTsuji) {
    const double alpha = damping_parameter;
    c.damp_n = 2.0 * alpha;  // Eq. 8
    c.damp_t = 2.0 * alpha;  // Eq. 9
    c.zeta_n = alpha / std::sqrt(1.5);
    c.zeta_t = alpha * std::sqrt(contact::kSphereTangentialMassFactor);
  } else {
    // gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*) with S_n = 2 E* a = 1.5 k, so
    // gamma_n = -beta sqrt(5) sqrt(m* k); gamma_t = -2 sqrt(5/6) beta sqrt(k_t m*).
    const double beta = damping_parameter;
    c.damp_n = -std::sqrt(5.0) * beta;
    c.damp_t = -2.0 * std::sqrt(5.0 / 6.0) * beta;
    c.zeta_n = -std::sqrt(5.0 / 6.0) * beta;
    c.zeta_t = -std::sqrt(5.0 / 6.0) * beta * std::sqrt(contact::kSphereTangentialMassFactor);
  }
  c.damp_t_per_k = c.damp_t * std::sqrt(c.kt_factor / c.kn_factor);
  c.min_force = clipped ? 0.0 : -std::numeric_limits<double>::infinity();
  c.mu = friction;
  c.mu_r = rolling_friction;
  return c;
}

struct HertzLaw {
  using Coefficients = HertzCoefficients;
  static contact::NormalResult normal(const HertzCoefficients& c, double delta, double r_eff,
                                      double m_eff, double v_n) {
    const double a = std::sqrt(r_eff * delta);
    const double k = c.kn_factor * a;
    const double elastic = k * delta;  // Eq. 6, Hertz
    const double sqrt_mk = std::sqrt(m_eff * k);
    const double eta_n = c.damp_n * sqrt_mk;
    contact::NormalResult r;
    r.force = std::fmax(elastic + eta_n * v_n, c.min_force);
    r.elastic = elastic;
    r.k_normal = 1.5 * k;  // dF_el/d delta
    r.k_t = c.kt_factor * a;  // Mindlin no-slip
    r.eta_t = c.damp_t_per_k * sqrt_mk;  // = damp_t sqrt(m* k_t)
    return r;
  }
};

// Elastic Hertz impact at normal speed v (Johnson 1985, Sec. 11.4):
// 1/2 m* v^2 = (2/5) k delta_max^{5/2} with k = (4/3) E* sqrt(R*).
inline double hertz_max_overlap(double m_eff, double r_eff, double e_star, double v) {
  return std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
}

// Duration of an elastic Hertz impact: 2 delta_max/v * int_0^1 (1 - x^{5/2})^{-1/2} dx
// = 2 (2/5) B(2/5, 1/2) delta_max / v (= 2.8683 (m*^2/(R* E*^2 v))^{1/5}, Johnson).
inline double hertz_contact_time(double m_eff, double r_eff, double e_star, double v) {
  const double integral = 0.4 * std::tgamma(0.4) * std::sqrt(contact::kPi) / std::tgamma(0.9);
  return 2.0 * integral * hertz_max_overlap(m_eff, r_eff, e_star, v) / v;
}

// Explicit step limits of one contact type at impact speed v, at the stiffest
// moment (delta_max): normal tangent stiffness 1.5 k and Mindlin k_t there,
// the tangential one acting on the sliding mass m*/3.5 of two solid spheres.
struct StepLimits {
  double normal = 0.0;      // s
  double tangential = 0.0;  // s
  double duration = 0.0;    // elastic contact duration, s
};

inline StepLimits hertz_step_limits(const HertzCoefficients& c, double m_eff, double r_eff, double v) {
  const double e_star = 0.75 * c.kn_factor;
  const double a = std::sqrt(r_eff * hertz_max_overlap(m_eff, r_eff, e_star, v));
  const double k_normal = 1.5 * c.kn_factor * a;
  const double k_t = c.kt_factor * a;
  StepLimits l;
  l.normal = contact::explicit_step_limit(std::sqrt(k_normal / m_eff), c.zeta_n);
  l.tangential = contact::explicit_step_limit(
      std::sqrt(contact::kSphereTangentialMassFactor * k_t / m_eff), c.zeta_t);
  l.duration = hertz_contact_time(m_eff, r_eff, e_star, v);
  return l;
}

}  // namespace granula::hertz
