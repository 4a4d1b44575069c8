// SPDX-License-Identifier: MIT
#pragma once
// Prescribed rigid motion of a wall: an optional steady rotation about an axis
// and an optional constant translation, combined as
//   x(t) = R(t) (x0 - c0) + c0 + v t,   R(t) = rotation by omega t about `axis`,
// so the axis point moves with the translation: c(t) = c0 + v t. Positive rpm
// turns counter-clockwise looking against the axis (right-hand rule). Poses are
// evaluated at absolute times, never accumulated, so walls do not drift.
#include "granula/vec3.hpp"

namespace granula::kernel {

// A 3x3 rotation stored by rows.
struct Rotation3 {
  Vec3 r0{1, 0, 0}, r1{0, 1, 0}, r2{0, 0, 1};

  Vec3 apply(const Vec3& v) const { return {dot(r0, v), dot(r1, v), dot(r2, v)}; }
  Vec3 apply_transpose(const Vec3& v) const { return v.x * r0 + v.y * r1 + v.z * r2; }
  // Rotation by `angle` (rad) about the unit vector `axis`, right-handed.
  static Rotation3 about(const Vec3& axis, double angle);
};

// Body frame (the wall as given in the config, t = 0) to lab frame.
struct Pose {
  Rotation3 rotation;
  Vec3 translation;

  Vec3 to_lab(const Vec3& body) const { return rotation.apply(body) + translation; }
  Vec3 to_body(const Vec3& lab) const { return rotation.apply_transpose(lab - translation); }
  Vec3 direction_to_lab(const Vec3& body) const { return rotation.apply(body); }
  Vec3 direction_to_body(const Vec3& lab) const { return rotation.apply_transpose(lab); }
};

class RigidMotion {
 public:
  RigidMotion() = default;  // at rest

  // Throws std::invalid_argument for a zero or non-finite axis or rpm.
  static RigidMotion rotation(const Vec3& axis_point, const Vec3& axis, double rpm);
  static RigidMotion translation(const Vec3& velocity);
  // Adds a constant translation to this motion (rotation and translation combine).
  RigidMotion& with_translation(const Vec3& velocity);

  bool rotates() const { return omega_ != 0.0; }
  bool translates() const { return norm2(velocity_) > 0.0; }
  bool moves() const { return rotates() || translates(); }
  double angular_speed() const { return omega_; }  // rad/s, signed about axis()
  const Vec3& axis() const { return axis_; }
  const Vec3& axis_point0() const { return axis_point_; }
  const Vec3& velocity() const { return velocity_; }
  Vec3 angular_velocity() const { return omega_ * axis_; }

  Pose pose(double t) const;
  Vec3 axis_point(double t) const { return axis_point_ + t * velocity_; }
  // Velocity of the wall body at lab point p at time t: omega x (p - c(t)) + v.
  Vec3 surface_velocity(const Vec3& p, double t) const {
    return cross(angular_velocity(), p - axis_point(t)) + velocity_;
  }
  // Upper bound on how far any body point within `rho_max` of the rotation axis
  // moves between t0 and t1: the chord 2 rho |sin(omega dt / 2)| plus |v| dt
  // (pass the translation part separately when only some of it matters).
  double rotation_displacement(double t0, double t1, double rho_max) const;
  double translation_displacement(double t0, double t1, const Vec3& relevant_velocity) const;

 private:
  Vec3 axis_point_;
  Vec3 axis_{0, 0, 1};
  double omega_ = 0.0;  // rad/s
  Vec3 velocity_;
};

// Distance of point p from the line through `point` along unit `axis`.
inline double distance_from_axis(const Vec3& p, const Vec3& point, const Vec3& axis) {
  const Vec3 rel = p - point;
  return norm(rel - dot(rel, axis) * axis);
}

}  // namespace granula::kernel
