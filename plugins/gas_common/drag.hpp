// SPDX-License-Identifier: MIT
#pragma once
// Drag and pressure-gradient force on a sphere in a gas, as pure functions
// (SI units, no allocation, no exceptions). Equation numbers are those of the
// coating paper (shared/seed/coating-paper-model.md, Section 2.2), corrected as
// shared/PHYSICS.md says:
//
//   Re   = |u_rel| rho_g d / eta                                  (Eq. 4)
//   C_D  = 24 / Re                         Re <= 0.25             (Table 1)
//        = 24 (1 + 0.15 Re^0.687) / Re     0.25 < Re <= 1000      (Schiller & Naumann 1935)
//        = 0.44                            Re > 1000
//   F_D  = 0.5 C_D rho_g A |u_rel| u_rel,  A = pi r^2,  u_rel = u_gas - v_p
//                                          (Eq. 3 as printed is garbled; PHYSICS.md)
//   F_p  = -V_p grad p,                    V_p = 4/3 pi r^3      (Eq. 3)
//
// Table 1 is kept as printed: at Re = 0.25 the laminar and transition rows
// differ by the factor 1 + 0.15 * 0.25^0.687 = 1.0579 (a 5.8 % jump in C_D and
// in the force); at Re = 1000 they differ by 0.4 % (0.4384 vs 0.44).
//
// C_D diverges like 24/Re for a slow particle, while the force stays finite.
// The code therefore works with C_D Re (24 in the Stokes limit) and writes the
// drag as F_D = k u_rel with the drag factor
//   k = 0.5 (C_D Re) (eta / (rho_g d |u_rel|)) rho_g pi r^2 |u_rel| = (pi/4) (C_D Re) eta r,
// which is exact for every Re, finite at u_rel = 0 and gives Stokes'
// 6 pi eta r u_rel for C_D Re = 24. For a particle of mass m the drag is a
// relaxation rate beta = k / m (1/s), F_D = m beta u_rel; for a sphere of
// density rho_p, beta = 3 (C_D Re) eta / (16 rho_p r^2) (1 / tau_Stokes in the
// laminar row, tau_Stokes = 2 rho_p r^2 / (9 eta)).
#include <cmath>
#include <string_view>

#include "granula/vec3.hpp"

namespace granula::gas {

inline constexpr double kPi = 3.14159265358979323846;

// The drag correlation. Only Table 1 exists now; a second one (Di Felice's
// voidage correction, say) needs the local voidage, which the scene does not
// provide yet.
enum class DragCorrelation : int {
  kSchillerNaumann = 0,  // Table 1 with its 0.25 and 1000 switches
};

inline constexpr const char* correlation_name(DragCorrelation c) {
  switch (c) {
    case DragCorrelation::kSchillerNaumann:
      return "schiller_naumann";
  }
  return "?";
}

// The config name of a correlation (the schema's enum); false if unknown.
inline bool parse_drag_correlation(std::string_view name, DragCorrelation* out) {
  if (name == "schiller_naumann") {
    if (out) *out = DragCorrelation::kSchillerNaumann;
    return true;
  }
  return false;
}

// Table 1's row limits.
inline constexpr double kLaminarLimit = 0.25;
inline constexpr double kTurbulentLimit = 1000.0;

// Eq. 4: the particle Reynolds number, with d = 2 r the particle diameter.
inline double reynolds_number(double u_rel_magnitude, double diameter, double gas_density, double gas_viscosity) {
  return u_rel_magnitude * gas_density * diameter / gas_viscosity;
}

// Table 1 as C_D Re: 24, 24 (1 + 0.15 Re^0.687), 0.44 Re.
inline double schiller_naumann_cd_re(double re) {
  if (re <= kLaminarLimit) return 24.0;
  if (re <= kTurbulentLimit) return 24.0 * (1.0 + 0.15 * std::pow(re, 0.687));
  return 0.44 * re;
}

// C_D Re of a correlation (finite for Re -> 0).
inline double drag_coefficient_times_re(DragCorrelation c, double re) {
  switch (c) {
    case DragCorrelation::kSchillerNaumann:
      return schiller_naumann_cd_re(re);
  }
  return schiller_naumann_cd_re(re);
}

// C_D itself (Table 1); +infinity at Re = 0.
inline double drag_coefficient(DragCorrelation c, double re) {
  return re > 0.0 ? drag_coefficient_times_re(c, re) / re : HUGE_VAL;
}

// The drag factor k (kg/s) with F_D = k u_rel: k = (pi/4) (C_D Re) eta r
// (derivation in the header comment).
inline double drag_factor(double u_rel_magnitude, double radius, double gas_density, double gas_viscosity,
                          DragCorrelation c = DragCorrelation::kSchillerNaumann) {
  const double re = reynolds_number(u_rel_magnitude, 2.0 * radius, gas_density, gas_viscosity);
  return 0.25 * kPi * drag_coefficient_times_re(c, re) * gas_viscosity * radius;
}

// F_D = 0.5 C_D rho_g pi r^2 |u_rel| u_rel (Eq. 3 as corrected), u_rel = u_gas - v_p.
inline Vec3 drag_force(const Vec3& u_rel, double radius, double gas_density, double gas_viscosity,
                       DragCorrelation c = DragCorrelation::kSchillerNaumann) {
  return drag_factor(norm(u_rel), radius, gas_density, gas_viscosity, c) * u_rel;
}

// The drag as a relaxation rate beta (1/s) of a sphere of density rho_p:
// F_D = m beta u_rel, beta = k / m = 3 (C_D Re) eta / (16 rho_p r^2). An
// integrator can treat the drag implicitly with it, e.g.
//   v_new = (v + dt (g + beta u_gas)) / (1 + dt beta)
// (beta frozen over the step: backward Euler in the velocity, stable for any dt).
inline double drag_rate(double u_rel_magnitude, double radius, double particle_density, double gas_density,
                        double gas_viscosity, DragCorrelation c = DragCorrelation::kSchillerNaumann) {
  const double re = reynolds_number(u_rel_magnitude, 2.0 * radius, gas_density, gas_viscosity);
  return 3.0 * drag_coefficient_times_re(c, re) * gas_viscosity / (16.0 * particle_density * radius * radius);
}

// Stokes' relaxation time tau = 2 rho_p r^2 / (9 eta) = 1 / beta in the laminar row.
inline double stokes_relaxation_time(double radius, double particle_density, double gas_viscosity) {
  return 2.0 * particle_density * radius * radius / (9.0 * gas_viscosity);
}

inline double sphere_volume(double radius) { return 4.0 / 3.0 * kPi * radius * radius * radius; }

// F_p = -V_p grad p (Eq. 3), grad p in Pa/m.
inline Vec3 pressure_gradient_force(double volume, const Vec3& pressure_gradient) {
  return -volume * pressure_gradient;
}

}  // namespace granula::gas
