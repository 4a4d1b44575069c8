// SPDX-License-Identifier: MIT
#pragma once
// Views of the kernel's store that a plugin receives for one call. They are plain
// structs of pointers into contiguous arrays (structure of arrays), handed out per
// call and never to be kept: the store may grow, shrink or be re-sorted between
// steps. A plugin loops over a whole batch itself, so there is one virtual call
// per batch, never one per pair or particle.
#include <cstddef>
#include <cstdint>

#include "granula/vec3.hpp"

namespace granula {

class SceneQuery;

// Handles to fields the kernel allocated for a plugin (see Declarations).
struct ParticleScalarId { std::int32_t index = -1; bool valid() const { return index >= 0; } };
struct ParticleVec3Id { std::int32_t index = -1; bool valid() const { return index >= 0; } };
struct WallScalarId { std::int32_t index = -1; bool valid() const { return index >= 0; } };
struct PairHistoryId {
  std::int32_t index = -1;
  std::int32_t width = 0;  // doubles per pair
  bool valid() const { return index >= 0; }
};
struct ObservableId { std::int32_t index = -1; bool valid() const { return index >= 0; } };

// All particles, indexed 0..size-1. Index order is the kernel's (it re-sorts for
// locality); `id` is the stable identity.
struct ParticleView {
  std::size_t size = 0;
  const std::uint64_t* id = nullptr;
  const std::int32_t* species = nullptr;
  const std::int32_t* material = nullptr;  // material index of the particle's species
  Vec3* position = nullptr;
  Vec3* velocity = nullptr;
  Vec3* angular_velocity = nullptr;
  Vec3* force = nullptr;   // body forces accumulate here (+=)
  Vec3* torque = nullptr;
  // Radius, mass and inertia may be changed by source and process stages only
  // (coating growth, say), by a plugin that declared
  // Declarations::changes_particle_mass(): the kernel refreshes what it derives
  // from them after those stages. A force stage must not write them.
  double* radius = nullptr;   // mechanical (contact) radius
  double* mass = nullptr;
  double* inertia = nullptr;  // moment of inertia about the centre (sphere: 0.4 m r^2)
  double* const* scalar_fields = nullptr;
  Vec3* const* vec3_fields = nullptr;

  double* scalar(ParticleScalarId f) const { return scalar_fields[f.index]; }
  Vec3* vec3(ParticleVec3Id f) const { return vec3_fields[f.index]; }
};

// Per-pair history lives in one array per declared history field, `width`
// doubles per slot; a pair's slot is stable while the pair stays in the
// neighbour list and its history is carried across list rebuilds and re-sorts.
// A slot whose pair left the interaction range is zeroed by the kernel.
struct HistoryArrays {
  double* const* data = nullptr;  // by PairHistoryId::index
  double* slot(PairHistoryId h, std::int32_t s) const { return data[h.index] + static_cast<std::ptrdiff_t>(s) * h.width; }
};

// Particle-particle pairs within interaction range this step. Geometry is
// computed once by the kernel and shared by every pair-force plugin.
//   normal: unit vector from i to j;  gap = |x_j - x_i| - r_i - r_j (< 0: overlap)
//   v_rel:  velocity of i's surface relative to j's at the contact point, using
//           contact radii c = r + gap/2 along the normal (r - delta/2 in overlap):
//           v_rel = v_i - v_j + w_i x (c_i n) + w_j x (c_j n)
// Outputs accumulate (+=): force is the force on i (j receives -force);
// torque_i and torque_j are the full torques on i and on j.
struct PairBatch {
  std::size_t size = 0;
  const std::int32_t* i = nullptr;
  const std::int32_t* j = nullptr;
  const std::int32_t* slot = nullptr;
  const Vec3* normal = nullptr;
  const double* gap = nullptr;
  const Vec3* v_rel = nullptr;
  Vec3* force = nullptr;
  Vec3* torque_i = nullptr;
  Vec3* torque_j = nullptr;
  HistoryArrays history;
};

// Particle-wall contacts within interaction range this step.
//   normal: unit vector from the particle centre towards the wall contact point
//   gap = distance(centre, wall) - r (< 0: overlap)
//   v_rel: velocity of the particle surface at the contact point minus the wall's
//          velocity there (c = r + gap/2):  v_i + w_i x (c n) - v_wall
// Outputs accumulate (+=) on the particle; the wall is moved kinematically.
struct WallBatch {
  std::size_t size = 0;
  const std::int32_t* particle = nullptr;
  const std::int32_t* element = nullptr;  // global wall element (triangle or primitive)
  const std::int32_t* slot = nullptr;
  const Vec3* normal = nullptr;
  const double* gap = nullptr;
  const Vec3* v_rel = nullptr;
  const Vec3* wall_angular_velocity = nullptr;  // of the wall body (for rolling resistance)
  Vec3* force = nullptr;
  Vec3* torque = nullptr;
  HistoryArrays history;
};

// Wall elements: every triangle of a mesh wall, and each analytic wall (plane,
// disc, cylinder) as one element.
struct WallElementView {
  std::size_t size = 0;
  const std::int32_t* wall = nullptr;      // owning wall index
  const std::int32_t* material = nullptr;  // material index
  const double* area = nullptr;            // m^2 (analytic walls: their finite area, or 0 if unbounded)
  double* const* scalar_fields = nullptr;
  double* scalar(WallScalarId f) const { return scalar_fields[f.index]; }
};

// One wall's current surface for writers, tessellated (analytic walls too).
struct WallSurfaceView {
  const char* name = nullptr;
  const char* kind = nullptr;
  std::int32_t first_element = 0;
  std::int32_t n_elements = 0;
  const Vec3* vertices = nullptr;
  std::int32_t n_vertices = 0;
  const std::int32_t* triangles = nullptr;         // 3 vertex indices per triangle
  const std::int32_t* triangle_element = nullptr;  // global element of each triangle
  std::int32_t n_triangles = 0;
};

// Everything a force or process stage may read besides its batch.
struct StepContext {
  std::uint64_t step = 0;
  double time = 0.0;  // time of the current positions (forces are evaluated at it)
  double dt = 0.0;
  int threads = 1;
  ParticleView particles;
  WallElementView wall_elements;
  bool sample_step = false;  // the kernel is measuring per-plugin shares this step
  const SceneQuery* scene = nullptr;  // spatial queries on the current state (plugin.hpp)
};

}  // namespace granula
