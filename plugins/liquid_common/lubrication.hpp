// SPDX-License-Identifier: MIT
#pragma once
// Viscous (lubrication) force of a liquid bridge as a damper (coating paper,
// Section 2.3.2, Eqs. 17 and 18; shared/PHYSICS.md), and three ways to
// integrate a damper over a time step, one of which (explicit) is only
// conditionally stable. Pure functions, SI units, no allocation, no exceptions.
//
// Sign: the force is returned on body i for the relative velocity u = v_i - v_j
// (of the contact points, projected on the normal or the tangent plane): it
// opposes u. Both act while the bridge exists, on approach and on separation.
#include <cmath>
#include <numbers>

#include "granula/vec3.hpp"

namespace granula::liquid {

// The paper sets a minimum gap for the viscous force (surface roughness) but
// gives no value (PHYSICS.md). Default: 1 % of the effective radius.
inline constexpr double kDefaultMinGapFraction = 0.01;
inline constexpr double default_min_gap(double effective_radius) {
  return kDefaultMinGapFraction * effective_radius;
}

// The gap the lubrication laws see: max(h, h_min). Overlap (h < 0) and NaN
// give h_min, so the coefficients stay finite.
inline constexpr double lubrication_gap(double gap, double min_gap) {
  return gap > min_gap ? gap : min_gap;
}

// Eq. 17, Reynolds lubrication between two spheres (Adams & Perchard 1985;
// Lian, Thornton & Adams 1998, Chem. Eng. Sci. 53, 3381):
//   F_n = -c_n u_n,  c_n = 6 pi eta R^2 / max(h, h_min),
// R from Eq. 12; for a wall R = the particle radius, which is also Brenner's
// (1961) asymptote for a sphere approaching a plane, so one form serves both.
inline constexpr double normal_damping_coefficient(double viscosity, double effective_radius,
                                                   double gap, double min_gap) {
  return 6.0 * std::numbers::pi * viscosity * effective_radius * effective_radius /
         lubrication_gap(gap, min_gap);
}

// Eq. 18 (Popov 2010, Contact Mechanics and Friction, Springer):
//   F_t = -c_t u_t,  c_t = 2 pi eta R ln(1 + R / (2 max(h, h_min))).
// The paper's form is kept for walls too (R = particle radius). For a sphere
// sliding parallel to a plane, Goldman, Cox & Brenner (1967), Chem. Eng. Sci.
// 22, 637, give the asymptote F = 6 pi eta r u (8/15) ln(r/h) = (16/5) pi eta
// r u ln(r/h): 1.6 times the paper's 2 pi eta r u ln(r/(2h)) at small gaps.
// log1p keeps the coefficient accurate when R/(2h) is small (log1p_large below).
// ln(1 + z) for z >= 0: log1p where z is small; for z >= 2 (h <= R/4, nearly
// every bridge) 1 + z rounds by at most 2^-53 relative, an absolute error of
// 2^-53 in a logarithm >= ln 3 > 1, so log(1 + z) is as accurate as log1p (a
// few ulp) and costs about half as much in glibc.
inline double log1p_large(double z) { return z >= 2.0 ? std::log(1.0 + z) : std::log1p(z); }

inline double tangential_damping_coefficient(double viscosity, double effective_radius, double gap,
                                             double min_gap) {
  const double h = lubrication_gap(gap, min_gap);
  return 2.0 * std::numbers::pi * viscosity * effective_radius *
         log1p_large(effective_radius / (2.0 * h));
}

// --- Integrating a damper over one step -------------------------------------
// One degree of freedom: relative velocity u, reduced mass m*, damper c:
//   m* du/dt = -c u   =>   u(t + dt) = u(t) exp(-c dt / m*).
// The kernel applies a force F held over the step: u_{n+1} = u_n + F dt / m*.
// Each scheme below is a choice of F, written as F = -c_eff u_n with an
// effective coefficient c_eff, so that u_{n+1} = g u_n, g = 1 - c_eff dt / m*.
// With x = c dt / m*:
// - explicit:    c_eff = c,                    g = 1 - x.
//   |g| < 1 needs -1 < 1 - x, i.e. x < 2, i.e. dt < 2 m*/c. Beyond it g < -1:
//   u flips sign and grows by |g| every step (the damper pumps energy in).
// - implicit (backward Euler, F evaluated with u_{n+1}: u_{n+1} = u_n - x u_{n+1}):
//                 c_eff = c / (1 + x),          g = 1 / (1 + x) in (0, 1]
//   for every dt > 0: always decays, never overshoots (L-stable), but decays
//   too slowly compared with exp(-x) (first-order accurate).
// - exponential (the exact solution over the step):
//                 c_eff = m* (1 - exp(-x)) / dt, g = exp(-x) in (0, 1]:
//   exact for the 1-DOF damper, stable for every dt, and never removes more
//   than the whole relative momentum (|F dt| <= m* |u|).
// All three agree to first order in x (c_eff -> c as dt -> 0). In a full
// simulation other forces act too, so "exact" holds only for the damper part.
// A non-positive dt, m* or c falls back to the explicit coefficient c (the
// dt -> 0 limit of all three), and so does x = 0 (m* = +inf, or underflow).

// The explicit update is stable for dt < 2 m* / c (derivation above).
inline constexpr double explicit_stability_limit(double damping, double reduced_mass) {
  return 2.0 * reduced_mass / damping;
}

enum class DamperScheme { kExplicit, kImplicit, kExponential };

// Each scheme is written once, with the mobility 1/m* (1/m_i + 1/m_j for a
// pair, plus the rotational terms for the tangential motion,
// viscous_lubrication_physics.hpp), which a batch loop forms without a
// division; x = c dt / m* = c dt mobility. Mobility 0 is m* = +inf.
inline constexpr double implicit_coefficient_with_mobility(double damping, double mobility, double dt) {
  if (!(dt > 0.0) || !(mobility > 0.0) || !(damping > 0.0)) return damping;
  return damping / (1.0 + damping * dt * mobility);
}

// m* (1 - exp(-x)) / dt = -expm1(-x) / (dt mobility), accurate for small x.
inline double exponential_coefficient_with_mobility(double damping, double mobility, double dt) {
  if (!(dt > 0.0) || !(mobility > 0.0) || !(damping > 0.0)) return damping;
  const double x = damping * dt * mobility;
  if (!(x > 0.0)) return damping;  // underflow: the dt -> 0 limit
  // Small x, the case of nearly every bridge not at its minimum gap: the
  // series m* (1 - e^-x) / dt = c (1 - x/2 + x^2/6 - x^3/24 + ...), whose
  // first omitted term is below x^4/120 < 1e-18 relative for x < 1e-4,
  // costs no library call.
  if (x < 1e-4) return damping * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x / 24.0)));
  // x = +inf (c = inf) gives m*/dt: the whole relative momentum in one step.
  return -std::expm1(-x) / (dt * mobility);
}

inline double effective_damping_with_mobility(DamperScheme scheme, double damping, double mobility, double dt) {
  switch (scheme) {
    case DamperScheme::kExplicit: return damping;
    case DamperScheme::kImplicit: return implicit_coefficient_with_mobility(damping, mobility, dt);
    case DamperScheme::kExponential: return exponential_coefficient_with_mobility(damping, mobility, dt);
  }
  return damping;
}

// The same schemes with the reduced mass m*, as the derivations above have
// them. A non-positive (or NaN) m* maps to mobility 0, so it falls back to c.
inline constexpr double mobility_of(double reduced_mass) { return reduced_mass > 0.0 ? 1.0 / reduced_mass : 0.0; }

struct ExplicitDamper {
  static constexpr double effective_coefficient(double damping, double /*reduced_mass*/,
                                                double /*dt*/) {
    return damping;
  }
  static constexpr double force(double damping, double velocity, double reduced_mass, double dt) {
    return -effective_coefficient(damping, reduced_mass, dt) * velocity;
  }
  static constexpr Vec3 force(double damping, const Vec3& velocity, double reduced_mass, double dt) {
    return -effective_coefficient(damping, reduced_mass, dt) * velocity;
  }
};

struct ImplicitDamper {
  static constexpr double effective_coefficient(double damping, double reduced_mass, double dt) {
    return implicit_coefficient_with_mobility(damping, mobility_of(reduced_mass), dt);
  }
  static constexpr double force(double damping, double velocity, double reduced_mass, double dt) {
    return -effective_coefficient(damping, reduced_mass, dt) * velocity;
  }
  static constexpr Vec3 force(double damping, const Vec3& velocity, double reduced_mass, double dt) {
    return -effective_coefficient(damping, reduced_mass, dt) * velocity;
  }
};

struct ExponentialDamper {
  static double effective_coefficient(double damping, double reduced_mass, double dt) {
    return exponential_coefficient_with_mobility(damping, mobility_of(reduced_mass), dt);
  }
  static double force(double damping, double velocity, double reduced_mass, double dt) {
    return -effective_coefficient(damping, reduced_mass, dt) * velocity;
  }
  static Vec3 force(double damping, const Vec3& velocity, double reduced_mass, double dt) {
    return -effective_coefficient(damping, reduced_mass, dt) * velocity;
  }
};

// Run-time choice of scheme (for a plugin that reads it from its config).
inline double effective_damping(DamperScheme scheme, double damping, double reduced_mass, double dt) {
  return effective_damping_with_mobility(scheme, damping, mobility_of(reduced_mass), dt);
}

// Free-function forms of the three schemes, F = -c_eff u.
inline constexpr double explicit_damper_force(double damping, double velocity, double reduced_mass,
                                              double dt) {
  return ExplicitDamper::force(damping, velocity, reduced_mass, dt);
}
inline constexpr double implicit_damper_force(double damping, double velocity, double reduced_mass,
                                              double dt) {
  return ImplicitDamper::force(damping, velocity, reduced_mass, dt);
}
inline double exponential_damper_force(double damping, double velocity, double reduced_mass,
                                       double dt) {
  return ExponentialDamper::force(damping, velocity, reduced_mass, dt);
}

}  // namespace granula::liquid
