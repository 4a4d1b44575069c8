// SPDX-License-Identifier: MIT
#pragma once
// The initial particles of a scene as a plain table, before they enter the
// store: one entry per `particles[]` item of the config (a region fill, a CSV
// file, a LAMMPS data file), appended together by the scene builder.
//
// Columns are parallel vectors indexed by particle p. Extra per-particle fields
// (e.g. "liquid_volume" from a CSV column) are stored by name:
// field_values[f][p] is field field_names[f] of particle p.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "granula/vec3.hpp"

namespace granula::kernel {

// Bad input to a generator or reader. what() is "<source>:<line>: <message>"
// (or "<source>: <message>" when no line applies, e.g. an overfilled region).
class ParticleInputError : public std::runtime_error {
 public:
  ParticleInputError(std::string source, std::size_t line, const std::string& message);
  const std::string& source() const { return source_; }
  std::size_t line() const { return line_; }  // 1-based; 0: no line

 private:
  std::string source_;
  std::size_t line_;
};

struct ParticleRecords {
  std::vector<std::uint64_t> id;
  std::vector<std::int32_t> species;
  std::vector<granula::Vec3> position, velocity, angular_velocity;
  std::vector<double> radius;
  std::vector<std::string> field_names;
  std::vector<std::vector<double>> field_values;  // field_values[f][p]
  // Vec3 fields (a CSV's <name>_x, <name>_y, <name>_z columns), likewise.
  std::vector<std::string> vec3_names;
  std::vector<std::vector<Vec3>> vec3_values;  // vec3_values[f][p]
  // The line of each particle in the file it was read from (1-based), so set-up
  // errors can name it; empty for fills. Only the readers fill it: append()
  // leaves it out, since a scene's records come from several files.
  std::vector<std::size_t> line;

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }
  void reserve(std::size_t n);

  // Appends one particle; every extra field of the new particle is 0.
  // Returns its index.
  std::size_t add(std::uint64_t particle_id, std::int32_t particle_species, const Vec3& x, double r,
                  const Vec3& v = {}, const Vec3& w = {});

  // Index of field `name`, adding it (0 for every particle so far) if absent.
  std::size_t add_field(const std::string& name);
  // Index of field `name`, or nullopt.
  std::optional<std::size_t> find_field(const std::string& name) const;
  // The same for vec3 fields.
  std::size_t add_vec3_field(const std::string& name);
  std::optional<std::size_t> find_vec3_field(const std::string& name) const;

  // Appends all of `other`. Fields are matched by name; a field only one side
  // has is 0 for the particles of the other side.
  void append(const ParticleRecords& other);

  // 1 + the largest id (1 when empty): the first id for a fill or a file
  // without ids that is appended next, so that ids stay unique.
  std::uint64_t next_id() const;

  // Index of the first particle whose id an earlier particle already has, or nullopt.
  std::optional<std::size_t> find_duplicate_id() const;

  // True when every column has size() entries.
  bool consistent() const;
};

}  // namespace granula::kernel
