// SPDX-License-Identifier: MIT
// WallSet: building walls, motion, per-element fields.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "walls/wall_internal.hpp"

namespace granula::kernel {
namespace {

// Relative tolerance under which a motion counts as leaving a surface invariant
// (axis parallel to the normal, centre on the axis).
constexpr double kInvariantTolerance = 1e-9;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Vec3 unit(const Vec3& v, const std::string& wall, const char* what) {
  const double len = norm(v);
  if (!(len > 0.0) || !std::isfinite(len))
    throw std::invalid_argument("wall '" + wall + "': " + what + " must be a non-zero finite vector");
  return v / len;
}

void check_point(const Vec3& p, const std::string& wall, const char* what) {
  if (!finite(p)) throw std::invalid_argument("wall '" + wall + "': " + what + " must be finite");
}

void check_positive(double value, const std::string& wall, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument("wall '" + wall + "': " + what + " must be > 0, got " + std::to_string(value));
}

bool parallel(const Vec3& a, const Vec3& b) { return norm(cross(a, b)) <= kInvariantTolerance; }

}  // namespace

const char* wall_kind_name(WallKind kind) {
  switch (kind) {
    case WallKind::kPlane: return "plane";
    case WallKind::kDisc: return "disc";
    case WallKind::kCylinder: return "cylinder";
    case WallKind::kMesh: return "mesh";
  }
  return "?";
}

WallSet::WallSet() = default;
WallSet::~WallSet() = default;

int WallSet::add_plane(const std::string& name, const Vec3& point, const Vec3& normal, int material,
                       const RigidMotion& motion) {
  auto w = std::make_unique<Wall>();
  w->name = name;
  w->kind = WallKind::kPlane;
  check_point(point, name, "point");
  w->point0 = point;
  w->dir0 = unit(normal, name, "normal");
  w->material = material;
  w->motion = motion;
  // Rotation about any axis along the normal maps the plane onto itself; about
  // another axis the displacement grows without bound away from the axis.
  w->rotation_invariant = parallel(motion.axis(), w->dir0);
  w->rho_max = std::numeric_limits<double>::infinity();
  w->moving_velocity = dot(motion.velocity(), w->dir0) * w->dir0;  // in-plane sliding moves nothing
  return add_wall(std::move(w));
}

int WallSet::add_disc(const std::string& name, const Vec3& center, const Vec3& normal, double radius, int material,
                      const RigidMotion& motion) {
  auto w = std::make_unique<Wall>();
  w->name = name;
  w->kind = WallKind::kDisc;
  check_point(center, name, "center");
  check_positive(radius, name, "radius");
  w->point0 = center;
  w->dir0 = unit(normal, name, "normal");
  w->radius = radius;
  w->material = material;
  w->motion = motion;
  const double off_axis = distance_from_axis(center, motion.axis_point0(), motion.axis());
  w->rotation_invariant = parallel(motion.axis(), w->dir0) && off_axis <= kInvariantTolerance * radius;
  w->rho_max = off_axis + radius;  // triangle inequality: an upper bound
  w->moving_velocity = motion.velocity();
  return add_wall(std::move(w));
}

int WallSet::add_cylinder(const std::string& name, const Vec3& base, const Vec3& axis, double radius, double length,
                          CylinderSide side, int material, const RigidMotion& motion) {
  auto w = std::make_unique<Wall>();
  w->name = name;
  w->kind = WallKind::kCylinder;
  check_point(base, name, "base");
  check_positive(radius, name, "radius");
  check_positive(length, name, "length");
  w->point0 = base;
  w->dir0 = unit(axis, name, "axis");
  w->radius = radius;
  w->length = length;
  w->inside = side == CylinderSide::kInside;
  w->material = material;
  w->motion = motion;
  const Vec3& c = motion.axis_point0();
  const double off_axis = std::max(distance_from_axis(base, c, motion.axis()),
                                   distance_from_axis(base + length * w->dir0, c, motion.axis()));
  w->rotation_invariant = parallel(motion.axis(), w->dir0) && off_axis <= kInvariantTolerance * radius;
  w->rho_max = off_axis + radius;
  w->moving_velocity = motion.velocity();
  return add_wall(std::move(w));
}

int WallSet::add_mesh(const std::string& name, const std::vector<Triangle>& triangles, int material,
                      const RigidMotion& motion) {
  auto w = std::make_unique<Wall>();
  w->name = name;
  w->kind = WallKind::kMesh;
  try {
    w->mesh = std::make_unique<TriangleMesh>(triangles);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("wall '" + name + "': " + e.what());
  }
  w->n_elements = static_cast<std::int32_t>(w->mesh->size());
  w->material = material;
  w->motion = motion;
  w->rotation_invariant = false;  // triangles move even on a symmetric mesh
  w->rho_max = w->mesh->max_distance_from_axis(motion.axis_point0(), motion.axis());
  w->moving_velocity = motion.velocity();
  return add_wall(std::move(w));
}

int WallSet::add_wall(std::unique_ptr<Wall> w) {
  const int index = static_cast<int>(walls_.size());
  w->first_element = static_cast<std::int32_t>(element_wall_.size());
  for (std::int32_t k = 0; k < w->n_elements; ++k) {
    element_wall_.push_back(index);
    element_material_.push_back(w->material);
    double area = 0.0;  // an infinite plane
    if (w->kind == WallKind::kDisc) area = std::numbers::pi * w->radius * w->radius;
    if (w->kind == WallKind::kCylinder) area = 2.0 * std::numbers::pi * w->radius * w->length;
    if (w->kind == WallKind::kMesh) area = w->mesh->area(static_cast<std::size_t>(k));
    element_area_.push_back(area);
  }
  for (std::size_t f = 0; f < fields_.size(); ++f) fields_[f].resize(element_wall_.size(), field_initial_[f]);
  w->pose = w->motion.pose(time_);
  update_lab_geometry(*w);
  walls_.push_back(std::move(w));
  force_rebuild_ = true;  // the element set changed
  return index;
}

const WallSet::Wall& WallSet::wall(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= walls_.size())
    throw std::out_of_range("wall index " + std::to_string(index) + " out of range");
  return *walls_[static_cast<std::size_t>(index)];
}

const std::string& WallSet::name(int w) const { return wall(w).name; }
WallKind WallSet::kind(int w) const { return wall(w).kind; }
const RigidMotion& WallSet::motion(int w) const { return wall(w).motion; }
std::int32_t WallSet::first_element(int w) const { return wall(w).first_element; }
std::int32_t WallSet::element_count(int w) const { return wall(w).n_elements; }
const TriangleMesh* WallSet::mesh(int w) const { return wall(w).mesh.get(); }
const Pose& WallSet::pose(int w) const { return wall(w).pose; }
Vec3 WallSet::angular_velocity(int w) const { return wall(w).omega; }
Vec3 WallSet::surface_velocity(int w, const Vec3& p) const { return wall(w).motion.surface_velocity(p, time_); }

void WallSet::set_time(double t) {
  time_ = t;
  for (auto& w : walls_) {
    if (!w->motion.moves()) continue;
    w->pose = w->motion.pose(t);
    update_lab_geometry(*w);
  }
}

void WallSet::update_lab_geometry(Wall& w) const {
  w.point = w.pose.to_lab(w.point0);
  w.dir = w.pose.direction_to_lab(w.dir0);
  w.omega = w.motion.angular_velocity();
  w.axis_point = w.motion.axis_point(time_);
  w.moves = w.motion.moves();
}

WallPoint WallSet::closest_point(std::int32_t element, const Vec3& x, TriangleFeature* feature) const {
  const Wall& w = wall(element_wall(element));
  if (feature) *feature = TriangleFeature::kFace;
  switch (w.kind) {
    case WallKind::kPlane: return plane_point(x, w.point, w.dir);
    case WallKind::kDisc: return disc_point(x, w.point, w.dir, w.radius);
    case WallKind::kCylinder: return cylinder_point(x, w.point, w.dir, w.radius, w.length, w.inside);
    case WallKind::kMesh: break;
  }
  WallPoint b = w.mesh->closest(static_cast<std::size_t>(element - w.first_element), w.pose.to_body(x), feature);
  b.point = w.pose.to_lab(b.point);
  b.normal = w.pose.direction_to_lab(b.normal);
  return b;
}

double WallSet::surface_displacement(int index, double t0, double t1) const {
  const Wall& w = wall(index);
  double d = w.motion.translation_displacement(t0, t1, w.moving_velocity);
  if (w.motion.rotates() && !w.rotation_invariant && t1 != t0) {
    if (std::isinf(w.rho_max)) return std::numeric_limits<double>::infinity();
    d += w.motion.rotation_displacement(t0, t1, w.rho_max);
  }
  return d;
}

int WallSet::add_scalar_field(const std::string& field, double initial) {
  const int existing = find_scalar_field(field);
  if (existing >= 0) return existing;
  field_names_.push_back(field);
  field_initial_.push_back(initial);
  fields_.emplace_back(element_wall_.size(), initial);
  return static_cast<int>(fields_.size() - 1);
}

int WallSet::find_scalar_field(const std::string& field) const {
  const auto it = std::find(field_names_.begin(), field_names_.end(), field);
  return it == field_names_.end() ? -1 : static_cast<int>(it - field_names_.begin());
}

WallElementView WallSet::element_view() {
  field_pointers_.resize(fields_.size());
  for (std::size_t f = 0; f < fields_.size(); ++f) field_pointers_[f] = fields_[f].data();
  WallElementView v;
  v.size = element_wall_.size();
  v.wall = element_wall_.data();
  v.material = element_material_.data();
  v.area = element_area_.data();
  v.scalar_fields = field_pointers_.data();
  return v;
}

}  // namespace granula::kernel
