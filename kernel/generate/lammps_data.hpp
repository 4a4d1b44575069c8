// SPDX-License-Identifier: MIT
#pragma once
// LAMMPS / LIGGGHTS data files ("read_data") of atom style sphere or granular,
// as written by the benchmark scene generator (bench/scenes/gen_scene.py):
//
//   <title line>
//   8139 atoms
//   1 atom types
//   -0.16 0.16 xlo xhi        (likewise ylo yhi, zlo zhi)
//   Atoms  [# sphere]
//   <id type diameter density x y z [ix iy iz]>   one row per atom
//   Velocities                 (optional)
//   <id vx vy vz [wx wy wz]>   one row per atom
//
// '#' starts a comment. Other header counts must be 0 (bonds, angles, ...),
// a "Masses" section is skipped, triclinic boxes and other sections are
// refused. Atoms must lie inside the box bounds (as LAMMPS requires for a
// non-periodic box); image flags are ignored.
//
// Radius = diameter / 2. Every atom gets species options.species; the atom
// type and density are returned per particle so the caller can map types and
// check densities against the species' material.
// Errors are ParticleInputError "<file>:<line>: <expected>, found <what>".
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "generate/particle_records.hpp"

namespace granula::kernel {

struct LammpsReadOptions {
  std::int32_t species = 0;
  // Unset: particle ids are the file's atom ids. Set: they are shifted by a
  // constant so the smallest becomes first_id (pass ParticleRecords::next_id()
  // to stay clear of earlier entries); differences between ids, and so the
  // match with another code's ids, are kept. A file with ids 1..N read first
  // (first_id = 1) keeps its ids exactly.
  std::optional<std::uint64_t> first_id;
};

struct LammpsData {
  ParticleRecords particles;       // in file order, ids from the file (see first_id)
  std::vector<std::int32_t> type;  // LAMMPS atom type per particle (1-based, as in the file)
  std::vector<double> density;     // kg/m3 per particle
  std::int64_t atom_types = 0;
  Vec3 box_min, box_max;
  std::string title;
};

LammpsData read_lammps_data(const std::filesystem::path& file, const LammpsReadOptions& options = {});
LammpsData parse_lammps_data(std::istream& in, const std::string& source, const LammpsReadOptions& options = {});

}  // namespace granula::kernel
