// SPDX-License-Identifier: MIT
#pragma once
// Mixing rules for two contact partners and restitution-to-damping relations
// that do not depend on the normal force law. Pure functions, SI units.
#include <cmath>
#include <numbers>

namespace granula::contact {

inline constexpr double kPi = std::numbers::pi;

// G = E / (2 (1 + nu)) for an isotropic elastic solid.
inline double shear_modulus(double youngs_modulus, double poisson_ratio) {
  return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
}

// Hertz: 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j (Johnson 1985, Eq. 4.22).
inline double effective_youngs_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / e_i + (1.0 - nu_j * nu_j) / e_j);
}

// Mindlin: 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j (Mindlin 1949; Johnson 1985, Eq. 7.39).
inline double effective_shear_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / ((2.0 - nu_i) / shear_modulus(e_i, nu_i) + (2.0 - nu_j) / shear_modulus(e_j, nu_j));
}

// Reduced value a b / (a + b): R* from the radii, m* from the masses. A wall
// is the limit b -> infinity, so callers pass the particle's own value there.
inline double reduced(double a, double b) { return a * b / (a + b); }

// Damping ratio zeta(e) = -ln e / sqrt(ln^2 e + pi^2) of a linear spring-dashpot
// whose coefficient of restitution is e: exact for a contact that ends when the
// overlap returns to zero (e = exp(-zeta pi / sqrt(1 - zeta^2))).
inline double linear_damping_ratio(double restitution) {
  const double l = std::log(restitution);
  return -l / std::sqrt(l * l + kPi * kPi);
}

// LIGGGHTS' beta(e) = ln e / sqrt(ln^2 e + pi^2) (negative for e < 1), used in
// its Hertz damping gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*).
inline double liggghts_beta(double restitution) { return -linear_damping_ratio(restitution); }

// Largest stable step of an explicit central-difference (velocity Verlet)
// update of a damped oscillator with angular frequency omega and damping ratio
// zeta: dt <= (2/omega) (sqrt(1 + zeta^2) - zeta) (Belytschko, Liu & Moran
// 2000, Sec. 6.3). zeta = 0 gives the familiar 2/omega.
inline double explicit_step_limit(double omega, double zeta) {
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

// Effective inverse mass of the tangential (sliding) motion of two solid
// spheres at their contact point, in units of 1/m*: each sphere adds
// 1/m + r^2/I = 3.5/m with I = 0.4 m r^2. Used for the tangential step limit.
inline constexpr double kSphereTangentialMassFactor = 3.5;

}  // namespace granula::contact
