// SPDX-License-Identifier: MIT
#pragma once
// Liquid films, bridge formation and rupture, and the volume/mass bookkeeping
// of a coated particle (coating paper, Sections 2.3.1 and 2.4: Eqs. 13, 14,
// 15, 19, 25, 28; corrections from shared/PHYSICS.md). Pure functions, SI
// units, no allocation, no exceptions.
#include <cmath>
#include <numbers>

namespace granula::liquid {

// Volume of a sphere of radius r: (4/3) pi r^3.
inline constexpr double sphere_volume(double radius) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// Radius of a sphere of the given volume: cbrt(3 V / (4 pi)).
inline double sphere_radius(double volume) {
  return std::cbrt(3.0 * volume / (4.0 * std::numbers::pi));
}

// Eq. 28: the dry radius r_i from the dry volume V_dry = V_ini + V_dried
// (Eq. 25). Mechanical contact uses this radius; the film only decides bridges.
inline double dry_radius(double dry_volume) { return sphere_radius(dry_volume); }

// Eq. 19: total particle volume, dry plus liquid.
inline constexpr double particle_volume(double dry_volume, double liquid_volume) {
  return dry_volume + liquid_volume;
}

// Eq. 19 turned into a mass, per PHYSICS.md: the initial core has density
// rho_p, the dried coating V_dry - V_ini its own density (default rho_p, a
// parameter of the coating plugin) and the liquid rho_l.
//   m = rho_p V_ini + rho_coat (V_dry - V_ini) + rho_l V_liq
// dry_volume is the whole dry volume of Eq. 25 (core plus dried coating).
inline constexpr double particle_mass(double initial_volume, double dry_volume, double liquid_volume,
                                      double core_density, double coating_density,
                                      double liquid_density) {
  return core_density * initial_volume + coating_density * (dry_volume - initial_volume) +
         liquid_density * liquid_volume;
}

// Eq. 13: thickness of the liquid layer on a particle,
//   h0 = cbrt(3 (V_liq + V_dry) / (4 pi)) - r_i,
// with V_dry = (4/3) pi r_i^3 (Eq. 28), i.e. h0 = a - r with a^3 = r^3 + 3 V_liq/(4 pi).
// The difference a - r loses about log10(r/h0) digits when the film is thin
// (h0 = 0.1 um on a 2 mm particle: 4 digits), so it is evaluated as
// (a^3 - r^3) / (a^2 + a r + r^2), which has no cancellation.
// No liquid (V_liq <= 0, or NaN) gives 0.
inline double particle_film_thickness(double liquid_volume, double dry_radius_m) {
  if (!(liquid_volume > 0.0)) return 0.0;
  const double r = dry_radius_m;
  const double cube_difference = 3.0 * liquid_volume / (4.0 * std::numbers::pi);  // a^3 - r^3
  const double a = std::cbrt(r * r * r + cube_difference);
  return cube_difference / (a * a + a * r + r * r);
}

// Inverse of Eq. 13: the liquid volume that makes a film of thickness h0 on a
// dry sphere of radius r, (4/3) pi ((r + h0)^3 - r^3) = (4/3) pi h0 (3 r^2 + 3 r h0 + h0^2).
inline constexpr double particle_liquid_volume_for_film(double film_thickness, double dry_radius_m) {
  const double h = film_thickness, r = dry_radius_m;
  return 4.0 / 3.0 * std::numbers::pi * h * (3.0 * r * r + 3.0 * r * h + h * h);
}

// Eq. 14: film thickness on a wall cell (a triangle of the wall mesh),
// h0_w = V_cell / S_cell. A degenerate cell (area <= 0) holds no film.
inline constexpr double wall_film_thickness(double cell_liquid_volume, double cell_area) {
  return cell_area > 0.0 && cell_liquid_volume > 0.0 ? cell_liquid_volume / cell_area : 0.0;
}

// Inverse of Eq. 14: V_cell = h0_w S_cell.
inline constexpr double wall_liquid_volume_for_film(double film_thickness, double cell_area) {
  return film_thickness * cell_area;
}

// Bridge formation (Section 2.3.1): a bridge forms when the surface gap falls
// below the sum of the two film thicknesses, gap < h0_i + h0_j. The gap is the
// surface gap (negative while the solids overlap). Two dry partners
// (h0_i + h0_j = 0) never form a bridge, even in overlap: a bridge needs liquid
// on at least one partner. For a wall, h0_j is the wall cell's Eq. 14 film.
inline constexpr bool bridge_forms(double gap, double film_i, double film_j) {
  const double reach = film_i + film_j;
  return reach > 0.0 && gap < reach;
}

// Eq. 15, Lian, Thornton & Adams (1993), J. Colloid Interface Sci. 161, 138:
// rupture distance h_rup = (1 + 0.5 theta) V_b^(1/3), theta the contact angle
// in radians (PHYSICS.md), V_b the bridge volume. A surface gap, like h in
// Eqs. 10 and 11.
inline double rupture_distance(double bridge_volume, double contact_angle) {
  return (1.0 + 0.5 * contact_angle) * std::cbrt(bridge_volume);
}

// A bridge, once formed, lives until the surface gap exceeds h_rup (it is
// state carried by the pair, PHYSICS.md), including after the solids separate.
inline bool bridge_ruptures(double gap, double bridge_volume, double contact_angle) {
  return gap > rupture_distance(bridge_volume, contact_angle);
}

}  // namespace granula::liquid
