// SPDX-License-Identifier: MIT
#pragma once
// The particle table of an OutputContext as CSV: one header row, one row per
// particle. Used by writer.csv and by the kernel for particles_final.csv, so the
// two can never disagree on columns.
//
// Columns: id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass, then every registered
// scalar field by name, then every vec3 field as <name>_x,<name>_y,<name>_z.
// species is the species index (OutputContext carries no species names).
// Floating-point values are written with 17 significant digits ({:.17g}), which
// round-trips every double exactly through strtod.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "granula/plugin.hpp"

namespace granula {

namespace detail {

// Rows are formatted into memory and written in blocks of about this size: one
// fwrite per block instead of one stdio call per value.
inline constexpr std::size_t kParticleCsvBlock = std::size_t{1} << 20;

inline void particle_csv_flush(std::FILE* file, fmt::memory_buffer& buffer) {
  if (buffer.size() == 0) return;
  if (std::fwrite(buffer.data(), 1, buffer.size(), file) != buffer.size()) {
    throw std::runtime_error(std::string("particle CSV: write failed: ") + std::strerror(errno));
  }
  buffer.clear();
}

inline void particle_csv_require(const void* array, const char* name) {
  if (!array) {
    throw std::invalid_argument(std::string("particle CSV: OutputContext.particles.") + name +
                                " is null but the view holds particles");
  }
}

}  // namespace detail

// The header row's column names, in order.
inline std::vector<std::string> particle_csv_columns(const OutputContext& out) {
  std::vector<std::string> columns = {"id", "species", "x",  "y",  "z",      "vx",  "vy",
                                      "vz", "wx",      "wy", "wz", "radius", "mass"};
  for (std::int32_t f = 0; f < out.n_particle_scalars; ++f) columns.emplace_back(out.particle_scalar_names[f]);
  for (std::int32_t f = 0; f < out.n_particle_vec3; ++f) {
    const std::string name = out.particle_vec3_names[f];
    columns.push_back(name + "_x");
    columns.push_back(name + "_y");
    columns.push_back(name + "_z");
  }
  return columns;
}

// Writes the header and all rows at the file's current position. Throws
// std::runtime_error when a write fails (the caller names the file) and
// std::invalid_argument when the view lacks an array it claims to hold.
inline void write_particle_csv(std::FILE* file, const OutputContext& out) {
  const ParticleView& p = out.particles;
  fmt::memory_buffer buffer;
  auto it = std::back_inserter(buffer);

  const std::vector<std::string> columns = particle_csv_columns(out);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    fmt::format_to(it, "{}{}", c == 0 ? "" : ",", columns[c]);
  }
  fmt::format_to(it, "\n");

  if (p.size > 0) {
    detail::particle_csv_require(p.id, "id");
    detail::particle_csv_require(p.species, "species");
    detail::particle_csv_require(p.position, "position");
    detail::particle_csv_require(p.velocity, "velocity");
    detail::particle_csv_require(p.angular_velocity, "angular_velocity");
    detail::particle_csv_require(p.radius, "radius");
    detail::particle_csv_require(p.mass, "mass");
    if (out.n_particle_scalars > 0) detail::particle_csv_require(p.scalar_fields, "scalar_fields");
    if (out.n_particle_vec3 > 0) detail::particle_csv_require(p.vec3_fields, "vec3_fields");
  }

  for (std::size_t i = 0; i < p.size; ++i) {
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    const Vec3& w = p.angular_velocity[i];
    fmt::format_to(it, "{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}",
                   p.id[i], p.species[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z, p.radius[i], p.mass[i]);
    for (std::int32_t f = 0; f < out.n_particle_scalars; ++f) {
      fmt::format_to(it, ",{:.17g}", p.scalar_fields[f][i]);
    }
    for (std::int32_t f = 0; f < out.n_particle_vec3; ++f) {
      const Vec3& u = p.vec3_fields[f][i];
      fmt::format_to(it, ",{:.17g},{:.17g},{:.17g}", u.x, u.y, u.z);
    }
    fmt::format_to(it, "\n");
    if (buffer.size() >= detail::kParticleCsvBlock) detail::particle_csv_flush(file, buffer);
  }
  detail::particle_csv_flush(file, buffer);
}

}  // namespace granula
