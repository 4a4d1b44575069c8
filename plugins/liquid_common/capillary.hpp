// SPDX-License-Identifier: MIT
#pragma once
// Capillary force of a pendular liquid bridge: the paper's Israelachvili form
// (Eqs. 10 to 12, corrected by shared/PHYSICS.md) and two published
// alternatives for comparison (Willett et al. 2000, Rabinovich et al. 2005).
//
// Conventions shared by every law in this file:
// - Sign: each function returns the magnitude of the attractive force, >= 0
//   for a wetting liquid (theta <= pi/2). The force on i is +F n_ij (towards
//   j) and on j is -F n_ij; the paper's Eqs. 10 and 11 carry the minus sign of
//   their normal-force convention instead. For theta > pi/2 the value follows
//   cos(theta) and turns negative (repulsion): it is not clipped.
// - gap: the surface gap h (PHYSICS.md: not the centre distance), in m. It is
//   clamped to h >= 0 inside, so an overlapping pair (gap < 0) gets the
//   contact value; every law here is finite at h = 0, so no minimum gap is
//   needed (the lubrication damper needs one, see lubrication.hpp). NaN gaps
//   are treated as 0.
// - effective_radius: R = r_i r_j / (r_i + r_j) of Eq. 12 for a particle pair;
//   for a particle and a wall, the particle's radius r (PHYSICS.md). Willett
//   and Rabinovich write their laws with the Derjaguin radius
//   2 r_i r_j / (r_i + r_j) = 2 R, which the functions form themselves.
// - bridge_volume V_b in m^3, surface_tension gamma in N/m, contact_angle
//   theta in radians. No liquid (V_b <= 0) or no radius gives 0.
// Pure functions: no allocation, no exceptions.
#include <cmath>
#include <numbers>

namespace granula::liquid {

// The surface gap the laws use: h >= 0 (overlap -> contact value; NaN -> 0).
inline constexpr double capillary_gap(double gap) { return gap > 0.0 ? gap : 0.0; }

// The gap dependence shared by the Israelachvili-type forms,
//   1 / (1 + (sqrt(1 + a/h^2) - 1)^(-1)),
// where a is a squared length set by volume and radius. Since
//   (sqrt(1 + a/h^2) - 1)^(-1) = h (h + sqrt(h^2 + a)) / a,
// it is evaluated as 1 / (1 + h (h + sqrt(h^2 + a)) / a): exact at h = 0
// (value 1, no 0 * inf) and without the cancellation in sqrt(1 + q) - 1 at
// large gaps. Requires a > 0, h >= 0.
inline double israelachvili_gap_factor(double h, double a) {
  return 1.0 / (1.0 + h * (h + std::sqrt(h * h + a)) / a);
}

// (a) Eq. 10, particle-particle (Israelachvili 2011, Intermolecular and
// Surface Forces, 3rd ed., Academic Press, Ch. 17; as printed in the paper):
//   F = 4 pi R gamma cos(theta) / (1 + (sqrt(1 + 2 V_b / (pi R h^2)) - 1)^(-1))
// Contact limit (h = 0): 4 pi R gamma cos(theta).
// Note: the sphere-plate geometry of radius R (Derjaguin) has V_b/(pi R h^2)
// in place of 2 V_b/(pi R h^2) (Rabinovich et al. 2005, Eqs. 5 and 20); the
// paper's form is kept as printed so that its cases can be reproduced. The two
// agree at contact and differ at finite gaps.
inline double israelachvili_pair_force(double gap, double effective_radius, double bridge_volume,
                                       double surface_tension, double contact_angle) {
  if (!(bridge_volume > 0.0) || !(effective_radius > 0.0)) return 0.0;
  const double R = effective_radius;
  const double a = 2.0 * bridge_volume / (std::numbers::pi * R);
  return 4.0 * std::numbers::pi * R * surface_tension * std::cos(contact_angle) *
         israelachvili_gap_factor(capillary_gap(gap), a);
}

// Eq. 11, particle-wall in the paper's form, with R = the particle radius r:
//   F = 8 pi r gamma cos(theta) / (1 + (sqrt(1 + 2 V_b / (pi r h^2)) - 1)^(-1))
// Contact limit: 8 pi r gamma cos(theta), twice the sphere-plate value of
// Israelachvili and Rabinovich (PHYSICS.md). The default, so that the paper
// can be reproduced.
inline double israelachvili_wall_force_paper(double gap, double particle_radius, double bridge_volume,
                                             double surface_tension, double contact_angle) {
  if (!(bridge_volume > 0.0) || !(particle_radius > 0.0)) return 0.0;
  const double r = particle_radius;
  const double a = 2.0 * bridge_volume / (std::numbers::pi * r);
  return 8.0 * std::numbers::pi * r * surface_tension * std::cos(contact_angle) *
         israelachvili_gap_factor(capillary_gap(gap), a);
}

// Option: the sphere-plate form (Israelachvili 2011, Ch. 17; Rabinovich et
// al. 2005, Langmuir 21, 10992, sphere-plate case),
//   F = 4 pi r gamma cos(theta) / (1 + h/d),  d = -h + sqrt(h^2 + V_b/(pi r)),
// d the immersion depth of the sphere in the bridge, from the volume of the
// bridge between a sphere of radius r and a plane, V_b = pi r (2 h d + d^2).
// h/d = (sqrt(1 + V_b/(pi r h^2)) - 1)^(-1), so this is the shape of Eq. 11
// with V_b/(pi r) in place of 2 V_b/(pi r) and half its prefactor.
// Contact limit: 4 pi r gamma cos(theta).
inline double sphere_plate_wall_force(double gap, double particle_radius, double bridge_volume,
                                      double surface_tension, double contact_angle) {
  if (!(bridge_volume > 0.0) || !(particle_radius > 0.0)) return 0.0;
  const double r = particle_radius;
  const double a = bridge_volume / (std::numbers::pi * r);
  return 4.0 * std::numbers::pi * r * surface_tension * std::cos(contact_angle) *
         israelachvili_gap_factor(capillary_gap(gap), a);
}

// Which Israelachvili wall form a plugin uses (config choice).
enum class WallForm {
  kPaper,        // Eq. 11 as printed: 8 pi r gamma cos(theta) at contact (default)
  kSpherePlate,  // Israelachvili / Rabinovich sphere-plate: 4 pi r gamma cos(theta)
};

inline double israelachvili_wall_force(double gap, double particle_radius, double bridge_volume,
                                       double surface_tension, double contact_angle,
                                       WallForm form = WallForm::kPaper) {
  return form == WallForm::kPaper
             ? israelachvili_wall_force_paper(gap, particle_radius, bridge_volume, surface_tension,
                                              contact_angle)
             : sphere_plate_wall_force(gap, particle_radius, bridge_volume, surface_tension,
                                       contact_angle);
}

// (b) Willett, Adams, Johnson & Seville (2000), Langmuir 16, 9396, closed-form
// approximation for two spheres (their Eqs. 12 and 13):
//   F = 2 pi R_W gamma cos(theta) / (1 + 2.1 S+ + 10.0 S+^2),  S+ = S sqrt(R_W / V_b),
// where S is the HALF-separation distance (S = h/2) and R_W the Derjaguin
// radius 2 r_i r_j / (r_i + r_j) = 2 R for unequal spheres (R_W = r for equal
// spheres of radius r; R_W = 2 r for a sphere at a wall, R = r). In terms of
// the full gap this is 1 + 1.05 s + 2.5 s^2 with s = h sqrt(R_W / V_b).
// The volume enters only through S+. Contact limit: 2 pi R_W gamma cos(theta)
// = 4 pi R gamma cos(theta), the same as Eq. 10. Willett et al. fitted it for
// small contact angles; their fuller regression in V_b/R^3 and theta
// (appendix, f1 to f4) is not implemented here.
inline double willett_force(double gap, double effective_radius, double bridge_volume,
                            double surface_tension, double contact_angle) {
  if (!(bridge_volume > 0.0) || !(effective_radius > 0.0)) return 0.0;
  const double r_w = 2.0 * effective_radius;
  const double half_separation = 0.5 * capillary_gap(gap);
  const double s_plus = half_separation * std::sqrt(r_w / bridge_volume);
  return 2.0 * std::numbers::pi * r_w * surface_tension * std::cos(contact_angle) /
         (1.0 + 2.1 * s_plus + 10.0 * s_plus * s_plus);
}

// (c) Rabinovich, Esayanur & Moudgil (2005), Langmuir 21, 10992, two spheres
// with the Derjaguin radius R_D = 2 R (their Eqs. 19, 20 and A3):
//   F = 2 pi R_D gamma cos(theta) / (1 + H/(2 d)) + 2 pi R_D gamma sin(alpha) sin(theta + alpha),
//   d = (H/2) (-1 + sqrt(1 + 2 V_b / (pi R_D H^2))),   immersion distance,
//   alpha^2 = (H/R_D) (-1 + sqrt(1 + 2 V_b / (pi R_D H^2))) = 2 d / R_D,   filling angle.
// With c = 2 V_b/(pi R_D) = V_b/(pi R) the immersion distance is
// d = (c/2) / (H + sqrt(H^2 + c)), finite at H = 0 (d = sqrt(c)/2), and
// H/(2d) = H (H + sqrt(H^2 + c)) / c. The first term is the sphere-plate form
// for a sphere of radius R; the second, the surface-tension force at the
// contact line, matters for large volumes. Contact limit:
// 4 pi R gamma (cos(theta) + sin(alpha0) sin(theta + alpha0)),
// alpha0 = (2 V_b / (pi R_D^3))^(1/4).
inline double rabinovich_force(double gap, double effective_radius, double bridge_volume,
                               double surface_tension, double contact_angle) {
  if (!(bridge_volume > 0.0) || !(effective_radius > 0.0)) return 0.0;
  const double r_d = 2.0 * effective_radius;
  const double h = capillary_gap(gap);
  const double c = bridge_volume / (std::numbers::pi * effective_radius);
  const double root = std::sqrt(h * h + c);
  const double immersion = 0.5 * c / (h + root);
  const double alpha = std::sqrt(2.0 * immersion / r_d);
  const double prefactor = 2.0 * std::numbers::pi * r_d * surface_tension;
  return prefactor * std::cos(contact_angle) / (1.0 + h * (h + root) / c) +
         prefactor * std::sin(alpha) * std::sin(contact_angle + alpha);
}

// The Israelachvili-type forms with their constants folded, for batch loops:
//   F = K R / (1 + h (h + sqrt(h^2 + a)) / a),  a = c V_b / R,
// with K = 4 pi gamma cos(theta) (pair, sphere-plate) or 8 pi gamma cos(theta)
// (paper wall) and c = 2/pi (Eqs. 10, 11) or 1/pi (sphere-plate). Since R a = c V_b,
//   F = K c V_b / (a + h (h + sqrt(h^2 + a))):
// the same value up to rounding, without the cosine and with two divisions
// instead of four. At h = 0 it is K c V_b / a = K R.
struct IsraelachviliForm {
  double volume_factor = 0.0;  // K c, N/m
  double a_per_volume = 0.0;   // c (dimensionless)
  double operator()(double gap, double radius, double bridge_volume) const {
    if (!(bridge_volume > 0.0) || !(radius > 0.0)) return 0.0;
    const double h = capillary_gap(gap);
    const double a = a_per_volume * bridge_volume / radius;
    return volume_factor * bridge_volume / (a + h * (h + std::sqrt(h * h + a)));
  }
};

// Willett's closed form with 2 pi R_W gamma cos(theta) = 4 pi gamma cos(theta) R folded.
struct WillettForm {
  double force_per_radius = 0.0;  // 4 pi gamma cos(theta)
  double operator()(double gap, double effective_radius, double bridge_volume) const {
    if (!(bridge_volume > 0.0) || !(effective_radius > 0.0)) return 0.0;
    const double r_w = 2.0 * effective_radius;
    const double s_plus = 0.5 * capillary_gap(gap) * std::sqrt(r_w / bridge_volume);
    return force_per_radius * effective_radius / (1.0 + 2.1 * s_plus + 10.0 * s_plus * s_plus);
  }
};

// The laws as types, so that a plugin can template its batch loop on the law:
//   template <class Law> void loop(...) {
//     const auto law = Law::prepare(gamma, theta);    // once per batch
//     f = law(gap, R, V);                              // per bridge
//   }
// Every force() has the signature and conventions documented at the top;
// prepare() returns the same law with gamma and theta folded in (equal up to
// rounding), which the batch loops use.
struct IsraelachviliPair {
  static double force(double gap, double effective_radius, double bridge_volume,
                      double surface_tension, double contact_angle) {
    return israelachvili_pair_force(gap, effective_radius, bridge_volume, surface_tension,
                                    contact_angle);
  }
  static IsraelachviliForm prepare(double surface_tension, double contact_angle) {
    return {8.0 * surface_tension * std::cos(contact_angle), 2.0 / std::numbers::pi};
  }
};

struct IsraelachviliWallPaper {  // effective_radius = particle radius
  static double force(double gap, double effective_radius, double bridge_volume,
                      double surface_tension, double contact_angle) {
    return israelachvili_wall_force_paper(gap, effective_radius, bridge_volume, surface_tension,
                                          contact_angle);
  }
  static IsraelachviliForm prepare(double surface_tension, double contact_angle) {
    return {16.0 * surface_tension * std::cos(contact_angle), 2.0 / std::numbers::pi};
  }
};

struct SpherePlateWall {  // effective_radius = particle radius
  static double force(double gap, double effective_radius, double bridge_volume,
                      double surface_tension, double contact_angle) {
    return sphere_plate_wall_force(gap, effective_radius, bridge_volume, surface_tension,
                                   contact_angle);
  }
  static IsraelachviliForm prepare(double surface_tension, double contact_angle) {
    return {4.0 * surface_tension * std::cos(contact_angle), 1.0 / std::numbers::pi};
  }
};

struct Willett2000 {  // pairs and walls (wall: effective_radius = particle radius)
  static double force(double gap, double effective_radius, double bridge_volume,
                      double surface_tension, double contact_angle) {
    return willett_force(gap, effective_radius, bridge_volume, surface_tension, contact_angle);
  }
  static WillettForm prepare(double surface_tension, double contact_angle) {
    return {4.0 * std::numbers::pi * surface_tension * std::cos(contact_angle)};
  }
};

// Rabinovich et al. derived it for two spheres. With effective_radius = r for a
// wall, the first term is exactly the sphere-plate form, but the contact-line
// term then uses the Derjaguin filling angle (half the sphere's own at a
// plane), so wall plugins should prefer SpherePlateWall.
struct Rabinovich2005 {
  static double force(double gap, double effective_radius, double bridge_volume,
                      double surface_tension, double contact_angle) {
    return rabinovich_force(gap, effective_radius, bridge_volume, surface_tension, contact_angle);
  }
  // Not folded (no plugin loops over it yet): the law with its two constants.
  struct Bound {
    double surface_tension, contact_angle;
    double operator()(double gap, double effective_radius, double bridge_volume) const {
      return rabinovich_force(gap, effective_radius, bridge_volume, surface_tension, contact_angle);
    }
  };
  static Bound prepare(double surface_tension, double contact_angle) { return {surface_tension, contact_angle}; }
};

}  // namespace granula::liquid
