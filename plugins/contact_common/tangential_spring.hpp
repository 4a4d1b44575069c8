// SPDX-License-Identifier: MIT
#pragma once
// The incremental, history-carrying tangential spring with Coulomb truncation
// (Cundall & Strack 1979; paper Eq. 7). Shared by every dry contact law: the
// law supplies the current stiffness k_t, damping eta_t and the normal force
// that bounds friction.
#include <cmath>

#include "granula/vec3.hpp"

namespace granula::contact {

// How the spring stored from the last step is carried into the current tangent
// plane (the contact normal turns while the particles roll and orbit).
enum class SpringRotation {
  kRotate,   // project onto the plane, then restore the old length (a rotation)
  kProject,  // project onto the plane only (LIGGGHTS; the spring shrinks)
};

// When the contact slides and what the truncated force is.
enum class SlidingRule {
  // Default: the trial force includes damping, -k_t xi - eta_t v_t (Eq. 7);
  // if it exceeds mu |F_n| it is scaled to the limit and the spring is reset so
  // that the spring alone carries it: k_t xi = -F_t.
  kTotalForce,
  // LIGGGHTS `tangential history`: the test uses the spring force -k_t xi only;
  // sliding forces are the scaled spring force, with no damping while sliding.
  kSpringOnly,
};

// Removes the component of v along the unit vector n.
inline Vec3 tangential_part(const Vec3& v, const Vec3& n) { return v - dot(v, n) * n; }

// The old spring carried into the tangent plane of the current normal n.
inline Vec3 rotate_spring(const Vec3& spring, const Vec3& n, SpringRotation mode) {
  const Vec3 projected = tangential_part(spring, n);
  if (mode == SpringRotation::kProject) return projected;
  const double old_length2 = norm2(spring);
  const double new_length2 = norm2(projected);
  // A spring exactly along the new normal has no direction left to keep: drop it.
  const double scale = new_length2 > 0.0 ? std::sqrt(old_length2 / new_length2) : 0.0;
  return scale * projected;
}

struct TangentialResult {
  Vec3 force;          // on i, at the contact point
  bool sliding = false;
};

// One step of the tangential spring. `spring` (m) is the stored displacement,
// updated in place; v_t is the tangential relative velocity of i to j in the
// current plane; f_limit = mu |F_n| >= 0. Order: rotate the old spring into the
// current plane, then add v_t dt (for kProject the order does not matter,
// since v_t lies in the plane).
inline TangentialResult tangential_force(Vec3& spring, const Vec3& n, const Vec3& v_t, double k_t,
                                         double eta_t, double f_limit, double dt,
                                         SpringRotation rotation, SlidingRule rule) {
  spring = rotate_spring(spring, n, rotation) + dt * v_t;
  const Vec3 f_spring = -k_t * spring;
  const Vec3 f_damped = f_spring - eta_t * v_t;
  const Vec3 trial = rule == SlidingRule::kTotalForce ? f_damped : f_spring;
  const double trial2 = norm2(trial);
  if (trial2 <= f_limit * f_limit) return {f_damped, false};
  // Coulomb limit: keep the trial direction, scale its length to mu |F_n|.
  const Vec3 f = (f_limit / std::sqrt(trial2)) * trial;
  spring = (-1.0 / k_t) * f;
  return {f, true};
}

}  // namespace granula::contact
