// SPDX-License-Identifier: MIT
#pragma once
// Drying of the liquid film and growth of the dry coating (coating paper,
// Section 2.4, Eqs. 19, 24-29; corrections from shared/PHYSICS.md). Pure
// functions, SI units, no allocation, no exceptions. The paper: "CFD-DEM
// Simulation of a Coating Process in a Fluidized Bed Rotor Granulator" (2020),
// shared/seed/coating-paper-model.md.
//
// Volumes, mass and radius reuse liquid_common (film.hpp); the exact
// arithmetic helpers come from liquid_common (volume_rules.hpp).
#include <algorithm>
#include <cmath>

#include "liquid_common/film.hpp"
#include "liquid_common/volume_rules.hpp"

namespace granula::coating {

// Eq. 24: the liquid volume a drying rate phi_R (liquid mass per time per
// particle, kg/s) takes from a particle's film in one step, phi_R dt / rho_l.
inline constexpr double particle_drying_request(double drying_rate, double dt, double liquid_density) {
  return drying_rate * dt / liquid_density;
}

// Eq. 29 for a wall cell, with the rate given per unit area (kg/(s m^2)):
// phi_w S_cell dt / rho_l. A flux per area makes the drying of a wall film
// independent of how finely the wall is meshed (a rate per cell would dry a
// film on small cells faster than the same film on large ones). A cell of
// zero area (an unbounded analytic wall) holds no film and dries none.
inline constexpr double wall_drying_request(double drying_flux, double cell_area, double dt,
                                            double liquid_density) {
  return cell_area > 0.0 ? drying_flux * cell_area * dt / liquid_density : 0.0;
}

// Eq. 24, clipped so that the film never goes negative: the volume that dries
// this step is min(requested, liquid). The result r is also chosen so that the
// two updates liquid -= r and dried_so_far += r move exactly the same amount
// (no liquid created or destroyed by rounding) whenever doubles allow it:
//  - r == requested when both updates are exact as they are (the usual case);
//  - otherwise r is requested rounded down to a multiple of the power of two
//    q = max(ulp(liquid), ulp(dried_so_far)); then liquid - r is exact (a
//    multiple of ulp(liquid) in [0, liquid]) and dried_so_far + r is exact
//    unless the sum enters a higher binade than dried_so_far's. The rate
//    loses less than q per step (2^-52 of the larger volume).
//  - the clip (requested >= liquid) dries all of it: liquid - liquid == 0.
// The remaining roundings of dried_so_far (one per power of two it crosses,
// one at the clip, and requests below q) are each at most half an ulp of the
// sum, so a film drying from V0 to zero keeps liquid + dried within
// 1.5 * 2^-52 * V0 of V0 (the series over the binades is geometric).
// Requests below half an ulp of the liquid dry nothing, as they would in any
// floating-point update.
inline double dried_this_step(double liquid, double dried_so_far, double requested) {
  if (!(liquid > 0.0) || !(requested > 0.0)) return 0.0;
  if (requested >= liquid) return liquid;
  const bool liquid_exact = liquid - (liquid - requested) == requested;
  if (liquid_exact && liquid::two_sum_error(dried_so_far, requested) == 0.0) return requested;
  const double q = std::max(liquid::ulp_of(liquid), liquid::ulp_of(dried_so_far));
  const double on_grid = liquid::round_down_to_quantum(requested, q);
  if (on_grid > 0.0) return on_grid;
  // Below the grid: take what the liquid side can give exactly. Either
  // requested >= liquid / 2 and liquid - requested is exact (Sterbenz), or the
  // remaining film is >= liquid / 2 and liquid - remaining is computed without
  // rounding (Sterbenz); if the remaining film rounded down, step it up one
  // ulp so that r <= requested.
  double remaining = liquid - requested;
  if (liquid - remaining > requested) remaining = std::nextafter(remaining, liquid);
  return liquid - remaining;
}

// Eq. 26: the dry coating volume that the dried liquid leaves behind, alpha
// times the dried liquid volume (alpha, the loading coefficient, in [0, 1]).
inline constexpr double coating_growth(double loading_coefficient, double dried_liquid) {
  return loading_coefficient * dried_liquid;
}

// One particle's coating state (the fields of bridge_state.hpp).
struct FilmState {
  double liquid = 0.0;        // free film V_liq (m^3)
  double liquid_dried = 0.0;  // cumulative liquid dried from this film (m^3)
  double dried_volume = 0.0;  // V_dry,i, dry coating formed (m^3), Eq. 26
};

// One step of Eqs. 24 and 26 on a film. Returns the liquid volume dried.
inline double dry_film(FilmState& s, double requested, double loading_coefficient) {
  const double r = dried_this_step(s.liquid, s.liquid_dried, requested);
  if (r > 0.0) {
    s.liquid -= r;
    s.liquid_dried += r;
    s.dried_volume += coating_growth(loading_coefficient, r);
  }
  return r;
}

// Radius, mass and moment of inertia of a coated particle.
struct CoatedBody {
  double radius = 0.0;
  double mass = 0.0;
  double inertia = 0.0;
};

// Eq. 28: r = cbrt(3 (V_ini + V_dry) / (4 pi)), the dry radius (Eq. 25 gives
// the dry volume V_ini + V_dry). Eq. 19 as a mass (PHYSICS.md):
//   m = rho_p V_ini + rho_coat V_dry + rho_l V_liq  (V_liq: the free film only).
// Inertia: a solid sphere of that mass and radius, 0.4 m r^2 (the film is
// counted as if spread through the sphere; as a thin shell it would add
// (2/3 - 2/5) m_liq r^2, about 0.7 m_liq/m of I: below 1 % for the paper's
// 20 um film on a 4.2 mm pellet).
inline double inertia_of_sphere(double mass, double radius) { return 0.4 * mass * radius * radius; }

inline CoatedBody coated_body(double initial_volume, double dried_volume, double liquid_volume,
                              double core_density, double coating_density, double liquid_density) {
  CoatedBody b;
  b.radius = liquid::dry_radius(initial_volume + dried_volume);
  b.mass = liquid::particle_mass(initial_volume, initial_volume + dried_volume, liquid_volume, core_density,
                                 coating_density, liquid_density);
  b.inertia = inertia_of_sphere(b.mass, b.radius);
  return b;
}

// Dry-layer thickness r - r_ini = cbrt(r_ini^3 + 3 V_dry / (4 pi)) - r_ini:
// the same shell geometry as the film of Eq. 13, evaluated by liquid_common
// without cancellation.
inline double dry_layer_thickness(double initial_volume, double dried_volume) {
  return liquid::particle_film_thickness(dried_volume, liquid::sphere_radius(initial_volume));
}

}  // namespace granula::coating
