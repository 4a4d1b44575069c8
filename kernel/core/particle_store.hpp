// SPDX-License-Identifier: MIT
#pragma once
// The particle store: one contiguous array per field (structure of arrays),
// indexed 0..size-1. Plugins' per-particle fields are registered by name and
// live beside the core fields. Insertion appends; deletion and spatial re-sorts
// permute every array at once, and the caller remaps whatever holds indices
// (neighbour list, wall candidates) with the same mapping.
#include <cstdint>
#include <string>
#include <vector>

#include "granula/vec3.hpp"
#include "granula/views.hpp"

namespace granula::kernel {

struct StateAccess;  // checkpoints: sim/simulation_state.cpp saves and restores every member that lasts between steps

class ParticleStore {
  friend struct StateAccess;

 public:
  struct ScalarField {
    std::string name;
    std::string unit;
    double initial = 0.0;
    std::vector<double> data;
  };
  struct Vec3Field {
    std::string name;
    std::string unit;
    std::vector<Vec3> data;
  };

  std::size_t size() const { return id.size(); }

  // Registers a field (or returns the existing one of that name).
  ParticleScalarId add_scalar(const std::string& name, double initial, const std::string& unit);
  // Sets a field's initial value (for particles appended from now on) and
  // every current value to it.
  void set_initial(ParticleScalarId f, double initial);
  ParticleVec3Id add_vec3(const std::string& name, const std::string& unit);
  ParticleScalarId find_scalar(const std::string& name) const;
  ParticleVec3Id find_vec3(const std::string& name) const;
  const std::vector<ScalarField>& scalar_fields() const { return scalars_; }
  const std::vector<Vec3Field>& vec3_fields() const { return vec3s_; }
  std::vector<double>& scalar(ParticleScalarId f) { return scalars_[f.index].data; }
  std::vector<Vec3>& vec3(ParticleVec3Id f) { return vec3s_[f.index].data; }

  // Appends one particle (fields at their initial values); returns its index.
  std::size_t append(std::uint64_t pid, std::int32_t species_index, std::int32_t material_index, const Vec3& pos,
                     const Vec3& vel, const Vec3& omega, double r, double m, double inertia_value);
  void reserve(std::size_t n);

  // Reorders every array: new index k holds old particle new_to_old[k].
  // Entries may be omitted (deletion); new_to_old.size() is the new size.
  void reorder(const std::vector<std::int32_t>& new_to_old);

  // Recomputes inv_mass and inv_inertia from mass and inertia (after a stage
  // that may have changed them: sources and processes).
  void refresh_inverse_mass(int threads);

  // View for plugins; pointers valid until the next append/reorder.
  ParticleView view();

  std::uint64_t next_id() const { return next_id_; }
  void note_id(std::uint64_t pid) { if (pid >= next_id_) next_id_ = pid + 1; }

  // Core fields (public: the kernel's loops read and write them directly).
  std::vector<std::uint64_t> id;
  std::vector<std::int32_t> species;
  std::vector<std::int32_t> material;
  std::vector<Vec3> position, velocity, angular_velocity, force, torque;
  std::vector<double> radius, mass, inertia;
  // Derived, kernel-only: the integrator multiplies instead of dividing twice
  // per particle and half step.
  std::vector<double> inv_mass, inv_inertia;

 private:
  template <class T>
  static void reorder_array(std::vector<T>& a, const std::vector<std::int32_t>& new_to_old, std::vector<T>& scratch);

  std::vector<ScalarField> scalars_;
  std::vector<Vec3Field> vec3s_;
  std::vector<double*> scalar_ptrs_;
  std::vector<Vec3*> vec3_ptrs_;
  std::uint64_t next_id_ = 1;
};

}  // namespace granula::kernel
