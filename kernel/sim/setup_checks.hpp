// SPDX-License-Identifier: MIT
#pragma once
// Set-ups that cannot be meant (issue 11, item 5), refused while the scene is
// built, so `granula check` and `granula run` refuse them alike
// (docs/config.md, "Set-up checks"):
//   - a particle entry with particles outside the domain (named, not dropped),
//     with a mass or moment of inertia that is zero or not finite, or a
//     particle file with no particle in a scene no source plugin fills;
//   - particles that can meet (two or more, or a source plugin) and no contact
//     law: no plugin with the pair-force role (/run/require_contact_law);
//   - pairs, or particles and walls, overlapping at the start by more than
//     /run/initial_overlap_limit of the (smaller) radius.
// Each is a SceneError naming the config's JSON pointer and, for particles
// read from a file, the file and line.
#include <cstddef>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "generate/particle_records.hpp"

namespace granula::kernel {

class Simulation;
struct MaterialTable;

// The particle store indexes particles with 32-bit signed integers.
inline constexpr std::size_t kMaxParticles = 2147483647;

// Where the particles of the scene came from, by store index (as added).
struct ParticleOrigin {
  std::size_t entry = 0;  // index in /particles
  std::size_t line = 0;   // line in the entry's file, 0 for a fill
};

// What the entry checks need to know of the scene.
struct EntryContext {
  const LoadedConfig* config = nullptr;
  const MaterialTable* table = nullptr;
  Vec3 domain_min, domain_max;
  bool has_source = false;  // a source plugin may insert particles later
};

// Checks one /particles entry as read (its records' positions, masses, count).
void check_particle_entry(const EntryContext& c, std::size_t entry, const ParticleRecords& records);

// "/particles/2 (p.csv line 7)" or "/particles/0 (a fill)".
std::string describe_origin(const LoadedConfig& config, const ParticleOrigin& origin);

// The whole scene, once its particles are in the store and its plugins have
// declared themselves (before their set-up).
void check_scene(const LoadedConfig& config, Simulation& sim, const std::vector<ParticleOrigin>& origins);

}  // namespace granula::kernel
