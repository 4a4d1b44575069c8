// SPDX-License-Identifier: MIT
#pragma once
// WallSet's private types, shared by its implementation files only.
#include <memory>
#include <string>
#include <vector>

#include "granula/parallel.hpp"
#include "walls/wall_set.hpp"

namespace granula::kernel {

struct WallSet::Wall {
  std::string name;
  WallKind kind = WallKind::kPlane;
  int material = 0;
  RigidMotion motion;
  std::int32_t first_element = 0;
  std::int32_t n_elements = 1;

  // Body frame (the geometry as given, t = 0). plane: point, normal; disc:
  // centre, normal; cylinder: base, axis.
  Vec3 point0, dir0;
  double radius = 0.0, length = 0.0;
  bool inside = true;
  std::unique_ptr<TriangleMesh> mesh;

  // Lab frame at the current time.
  Pose pose;
  Vec3 point, dir, omega;
  Vec3 axis_point;  // the rotation axis point c(t)
  bool moves = false;

  // Displacement model for the candidate rebuild criterion.
  bool rotation_invariant = false;
  double rho_max = 0.0;     // largest distance of a surface point from the rotation axis
  Vec3 moving_velocity;     // the part of the translation that moves the surface
};

// Particles (or candidate entries) per thread below which a loop uses fewer
// threads: starting a parallel region costs more than the work.
inline constexpr std::size_t kMinParticlesPerThread = 1024;

struct WallSet::ThreadScratch {
  struct Eval {
    std::int32_t slot = 0, element = 0;
    Vec3 point, normal;  // body frame for meshes
    double gap = 0.0;
    TriangleFeature feature = TriangleFeature::kFace;
    bool keep = false;
  };
  std::vector<std::int32_t> elements;  // candidate build: this thread's rows
  std::vector<std::int32_t> query;     // mesh grid query result
  std::vector<std::int32_t> query_scratch;
  WallContacts* out = nullptr;         // find_contacts: the shared output ...
  std::size_t cursor = 0;              // ... and where this thread writes next
  std::vector<EndedWallContact> ended; // contacts that left range this step
  std::vector<Eval> group;             // one particle's candidates of one mesh
};

}  // namespace granula::kernel
