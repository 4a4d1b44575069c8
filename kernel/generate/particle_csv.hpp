// SPDX-License-Identifier: MIT
#pragma once
// Particle CSV files (config entry {"type": "csv", ...}).
//
// The first line that is neither blank nor a '#' comment is the header, naming
// the columns (comma-separated, surrounding spaces ignored, no quoting):
//   x, y, z          required, m
//   id               optional, unsigned integer, unique (else first_id, first_id+1, ...)
//   species          optional, a species name from options.species_names
//                    (else options.default_species)
//   radius           optional, m, > 0 (else options.default_radius; neither: error)
//   vx, vy, vz       optional, m/s, all three or none
//   wx, wy, wz       optional, rad/s, all three or none
//   mass             optional, kg: derived (the kernel computes it from the
//                    species' material density and the radius), so only
//                    checked against options.expected_mass, and ignored
//                    where that is empty (a plugin re-derives mass at set-up)
//   <field>          any name in options.allowed_fields (e.g. liquid_volume),
//                    stored in ParticleRecords::field_values under that name
//   <f>_x,<f>_y,<f>_z  a vec3 field f of options.allowed_vec3_fields, all three
// So granula's own particles_final.csv (granula/particle_csv.hpp) reads back.
// Any other column is an error with a "did you mean". Blank lines and lines
// starting with '#' are skipped everywhere. Numbers are parsed without locale
// (std::from_chars); NaN and infinities are errors.
//
// Errors are ParticleInputError "<file>:<line>: <what was expected>, found <what>".
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "generate/particle_records.hpp"

namespace granula::kernel {

struct CsvReadOptions {
  std::vector<std::string> species_names;   // index in this list = species index
  std::int32_t default_species = 0;         // when the file has no species column
  std::optional<double> default_radius;     // when the file has no radius column (<= 0: none)
  std::vector<std::string> allowed_fields;  // extra columns accepted
  std::vector<std::string> allowed_vec3_fields;  // vec3 fields accepted as <name>_x, _y, _z
  // The mass the kernel gives a particle of that species and radius; a mass
  // column that differs by more than 1e-12 (relative) is an error. Empty: the
  // mass column is ignored.
  std::function<double(std::int32_t species, double radius)> expected_mass;
  std::uint64_t first_id = 1;               // when the file has no id column
};

// Reads `file`; errors name the file as given.
ParticleRecords read_particle_csv(const std::filesystem::path& file, const CsvReadOptions& options);
// Reads from a stream; `source` names it in errors.
ParticleRecords parse_particle_csv(std::istream& in, const std::string& source, const CsvReadOptions& options);

}  // namespace granula::kernel
