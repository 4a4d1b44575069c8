// SPDX-License-Identifier: MIT
#pragma once
// The kernel's SceneQuery (SDK, plugin.hpp): free spheres tested against the
// particles through the neighbour list's cell grid, and against the walls.
#include "core/particle_store.hpp"
#include "granula/plugin.hpp"
#include "neighbor/neighbor_list.hpp"
#include "walls/wall_set.hpp"

namespace granula::kernel {

class KernelSceneQuery final : public SceneQuery {
 public:
  KernelSceneQuery(const ParticleStore& store, const NeighborList& neighbors, const WallSet& walls)
      : store_(store), neighbors_(neighbors), walls_(walls) {}

  void touching_particles(const Vec3* x, const double* r, std::size_t n, std::int32_t* particle) const override;
  void touching_wall_elements(const Vec3* x, const double* r, std::size_t n, std::int32_t* element) const override {
    walls_.touching_elements(x, r, n, element);
  }

 private:
  const ParticleStore& store_;
  const NeighborList& neighbors_;
  const WallSet& walls_;
};

}  // namespace granula::kernel
