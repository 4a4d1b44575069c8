// SPDX-License-Identifier: MIT
#pragma once
// A head-on binary impact reduced to one body of mass m* (exact for a central
// collision without rotation), integrated with velocity Verlet as the kernel
// and LIGGGHTS do it: the force at step n+1 sees x_{n+1} and the half-step
// velocity v_{n+1/2}. For tests of contact laws without a kernel.
#include <algorithm>
#include <cmath>
#include <functional>

namespace granula::contact::testing {

struct ImpactMeasurement {
  double restitution = 0.0;   // rebound speed / impact speed
  double contact_time = 0.0;  // time with overlap > 0 (s), end interpolated
  double max_overlap = 0.0;   // m
  double max_force = 0.0;     // N
  double max_energy_error = 0.0;  // max |E - E0| / E0 over the contact, if potential is given
  long steps = 0;
};

// normal_force(delta, v_n): repulsive normal force for overlap delta > 0 and
// approach speed v_n (> 0 approaching). potential(delta): elastic energy, or
// an empty function. The impact starts at first touch (delta = 0) with v0.
inline ImpactMeasurement measure_impact(const std::function<double(double, double)>& normal_force,
                                        double m_eff, double v0, double dt,
                                        const std::function<double(double)>& potential = {}) {
  ImpactMeasurement r;
  double delta = 0.0, v = v0, a = 0.0, t = 0.0;
  const double e0 = 0.5 * m_eff * v0 * v0;
  const long max_steps = 100000000;
  for (long n = 0; n < max_steps; ++n) {
    const double v_half = v + 0.5 * dt * a;
    const double delta_new = delta + dt * v_half;
    if (delta_new <= 0.0 && n > 0) {
      r.contact_time = t + dt * delta / (delta - delta_new);
      r.restitution = -v_half / v0;  // no force once apart
      r.steps = n;
      return r;
    }
    delta = delta_new;
    t += dt;
    const double f = normal_force(delta, v_half);
    a = -f / m_eff;
    v = v_half + 0.5 * dt * a;
    r.max_overlap = std::max(r.max_overlap, delta);
    r.max_force = std::max(r.max_force, f);
    if (potential) {
      const double e = 0.5 * m_eff * v * v + potential(delta);
      r.max_energy_error = std::max(r.max_energy_error, std::fabs(e - e0) / e0);
    }
  }
  r.steps = max_steps;
  return r;
}

}  // namespace granula::contact::testing
