// SPDX-License-Identifier: MIT
#pragma once
// The bench material (4.2 mm ceramic pellets, shared/bench/README.md) and
// a head-on impact driven through the plugin's own per-contact function.
#include <cmath>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/effective_properties.hpp"
#include "contact_common/testing/two_body_impact.hpp"
#include "hertz_mindlin_physics.hpp"

namespace granula::hertz::testing {

struct Material {
  double youngs_modulus = 1.68e9;
  double poisson_ratio = 0.25;
  double density = 2922.0;
  double radius = 2.1e-3;
  double mass() const { return density * 4.0 / 3.0 * contact::kPi * radius * radius * radius; }
};

struct Partners {
  double e_star, g_star, r_eff, m_eff;
};

// Two equal spheres, or a sphere on a wall of the same material.
inline Partners partners(const Material& m, bool wall) {
  const double e = contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
  const double g = contact::effective_shear_modulus(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
  return wall ? Partners{e, g, m.radius, m.mass()} : Partners{e, g, 0.5 * m.radius, 0.5 * m.mass()};
}

// Normal force of evaluate_contact<HertzLaw> for a head-on contact.
inline double head_on_force(const HertzCoefficients& c, const Partners& p, double delta, double v_n, double dt) {
  contact::ContactState s;
  s.n = Vec3{0, 0, 1};
  s.delta = delta;
  s.v_rel = Vec3{0, 0, v_n};
  s.r_eff = s.r_roll = p.r_eff;
  s.m_eff = p.m_eff;
  double spring[3] = {}, rolling[3] = {};
  const auto f = contact::evaluate_contact<HertzLaw, contact::RollingModel::kNone>(c, {}, s, dt, spring, rolling);
  return -f.force.z;  // force on i is -F_n n
}

inline contact::testing::ImpactMeasurement impact(const HertzCoefficients& c, const Partners& p, double v0,
                                                  double dt) {
  return contact::testing::measure_impact(
      [&](double delta, double v_n) { return head_on_force(c, p, delta, v_n, dt); }, p.m_eff, v0, dt);
}

}  // namespace granula::hertz::testing
