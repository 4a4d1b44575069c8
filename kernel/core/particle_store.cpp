// SPDX-License-Identifier: MIT
#include "core/particle_store.hpp"

#include <algorithm>

#include "granula/parallel.hpp"

namespace granula::kernel {

ParticleScalarId ParticleStore::add_scalar(const std::string& name, double initial, const std::string& unit) {
  const ParticleScalarId existing = find_scalar(name);
  if (existing.valid()) return existing;
  scalars_.push_back({name, unit, initial, std::vector<double>(size(), initial)});
  return ParticleScalarId{static_cast<std::int32_t>(scalars_.size() - 1)};
}

void ParticleStore::set_initial(ParticleScalarId f, double initial) {
  ScalarField& field = scalars_[static_cast<std::size_t>(f.index)];
  field.initial = initial;
  std::fill(field.data.begin(), field.data.end(), initial);
}

ParticleVec3Id ParticleStore::add_vec3(const std::string& name, const std::string& unit) {
  const ParticleVec3Id existing = find_vec3(name);
  if (existing.valid()) return existing;
  vec3s_.push_back({name, unit, std::vector<Vec3>(size())});
  return ParticleVec3Id{static_cast<std::int32_t>(vec3s_.size() - 1)};
}

ParticleScalarId ParticleStore::find_scalar(const std::string& name) const {
  for (std::size_t k = 0; k < scalars_.size(); ++k)
    if (scalars_[k].name == name) return ParticleScalarId{static_cast<std::int32_t>(k)};
  return {};
}

ParticleVec3Id ParticleStore::find_vec3(const std::string& name) const {
  for (std::size_t k = 0; k < vec3s_.size(); ++k)
    if (vec3s_[k].name == name) return ParticleVec3Id{static_cast<std::int32_t>(k)};
  return {};
}

void ParticleStore::reserve(std::size_t n) {
  id.reserve(n); species.reserve(n); material.reserve(n);
  position.reserve(n); velocity.reserve(n); angular_velocity.reserve(n); force.reserve(n); torque.reserve(n);
  radius.reserve(n); mass.reserve(n); inertia.reserve(n); inv_mass.reserve(n); inv_inertia.reserve(n);
  for (auto& f : scalars_) f.data.reserve(n);
  for (auto& f : vec3s_) f.data.reserve(n);
}

std::size_t ParticleStore::append(std::uint64_t pid, std::int32_t species_index, std::int32_t material_index,
                                  const Vec3& pos, const Vec3& vel, const Vec3& omega, double r, double m,
                                  double inertia_value) {
  id.push_back(pid);
  note_id(pid);
  species.push_back(species_index);
  material.push_back(material_index);
  position.push_back(pos);
  velocity.push_back(vel);
  angular_velocity.push_back(omega);
  force.emplace_back();
  torque.emplace_back();
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(inertia_value);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / inertia_value);
  for (auto& f : scalars_) f.data.push_back(f.initial);
  for (auto& f : vec3s_) f.data.emplace_back();
  return id.size() - 1;
}

void ParticleStore::refresh_inverse_mass(int threads) {
  const std::size_t n = size();
  const double* m = mass.data();
  const double* in = inertia.data();
  double* im = inv_mass.data();
  double* ii = inv_inertia.data();
  const int team = team_size(threads, n, 8 * kMinItemsPerThread);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
  for (std::size_t i = 0; i < n; ++i) {
    im[i] = 1.0 / m[i];
    ii[i] = 1.0 / in[i];
  }
}

template <class T>
void ParticleStore::reorder_array(std::vector<T>& a, const std::vector<std::int32_t>& new_to_old, std::vector<T>& scratch) {
  scratch.resize(new_to_old.size());
  for (std::size_t k = 0; k < new_to_old.size(); ++k) scratch[k] = a[static_cast<std::size_t>(new_to_old[k])];
  a.swap(scratch);
}

void ParticleStore::reorder(const std::vector<std::int32_t>& new_to_old) {
  std::vector<double> sd;
  std::vector<Vec3> sv;
  std::vector<std::int32_t> si;
  std::vector<std::uint64_t> su;
  reorder_array(id, new_to_old, su);
  reorder_array(species, new_to_old, si);
  reorder_array(material, new_to_old, si);
  for (auto* a : {&position, &velocity, &angular_velocity, &force, &torque}) reorder_array(*a, new_to_old, sv);
  for (auto* a : {&radius, &mass, &inertia, &inv_mass, &inv_inertia}) reorder_array(*a, new_to_old, sd);
  for (auto& f : scalars_) reorder_array(f.data, new_to_old, sd);
  for (auto& f : vec3s_) reorder_array(f.data, new_to_old, sv);
}

ParticleView ParticleStore::view() {
  scalar_ptrs_.resize(scalars_.size());
  for (std::size_t k = 0; k < scalars_.size(); ++k) scalar_ptrs_[k] = scalars_[k].data.data();
  vec3_ptrs_.resize(vec3s_.size());
  for (std::size_t k = 0; k < vec3s_.size(); ++k) vec3_ptrs_[k] = vec3s_[k].data.data();
  ParticleView v;
  v.size = size();
  v.id = id.data();
  v.species = species.data();
  v.material = material.data();
  v.position = position.data();
  v.velocity = velocity.data();
  v.angular_velocity = angular_velocity.data();
  v.force = force.data();
  v.torque = torque.data();
  v.radius = radius.data();
  v.mass = mass.data();
  v.inertia = inertia.data();
  v.scalar_fields = scalar_ptrs_.data();
  v.vec3_fields = vec3_ptrs_.data();
  return v;
}

}  // namespace granula::kernel
