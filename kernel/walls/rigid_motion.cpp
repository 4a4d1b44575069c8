// SPDX-License-Identifier: MIT
#include "walls/rigid_motion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace granula::kernel {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Rotation3 Rotation3::about(const Vec3& axis, double angle) {
  const Eigen::Matrix3d m = Eigen::AngleAxisd(angle, Eigen::Vector3d(axis.x, axis.y, axis.z)).toRotationMatrix();
  Rotation3 r;
  r.r0 = {m(0, 0), m(0, 1), m(0, 2)};
  r.r1 = {m(1, 0), m(1, 1), m(1, 2)};
  r.r2 = {m(2, 0), m(2, 1), m(2, 2)};
  return r;
}

RigidMotion RigidMotion::rotation(const Vec3& axis_point, const Vec3& axis, double rpm) {
  const double len = norm(axis);
  if (!(len > 0.0) || !std::isfinite(len)) throw std::invalid_argument("rotation axis must be a non-zero finite vector");
  if (!finite(axis_point)) throw std::invalid_argument("rotation axis_point must be finite");
  if (!std::isfinite(rpm)) throw std::invalid_argument("rotation rpm must be finite, got " + std::to_string(rpm));
  RigidMotion m;
  m.axis_point_ = axis_point;
  m.axis_ = axis / len;
  m.omega_ = rpm * 2.0 * std::numbers::pi / 60.0;
  return m;
}

RigidMotion RigidMotion::translation(const Vec3& velocity) { return RigidMotion().with_translation(velocity); }

RigidMotion& RigidMotion::with_translation(const Vec3& velocity) {
  if (!finite(velocity)) throw std::invalid_argument("translation velocity must be finite");
  velocity_ = velocity;
  return *this;
}

Pose RigidMotion::pose(double t) const {
  Pose p;
  if (rotates()) {
    // Reduce the angle first so that cos/sin see |angle| <= pi even after hours.
    const double angle = std::remainder(omega_ * t, 2.0 * std::numbers::pi);
    p.rotation = Rotation3::about(axis_, angle);
  }
  // x = R (x0 - c0) + c0 + v t  =>  translation = c0 - R c0 + v t
  p.translation = axis_point_ - p.rotation.apply(axis_point_) + t * velocity_;
  return p;
}

double RigidMotion::rotation_displacement(double t0, double t1, double rho_max) const {
  if (!rotates()) return 0.0;
  return 2.0 * rho_max * std::fabs(std::sin(0.5 * omega_ * (t1 - t0)));
}

double RigidMotion::translation_displacement(double t0, double t1, const Vec3& relevant_velocity) const {
  return norm(relevant_velocity) * std::fabs(t1 - t0);
}

}  // namespace granula::kernel
