// SPDX-License-Identifier: MIT
#pragma once
// The particle table of an OutputContext as CSV: one header row, one row per
// particle. Used by writer.csv and by the kernel for particles_final.csv, so the
// two can never disagree on columns.
//
// Columns: id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass, then every registered
// scalar field by name, then every vec3 field as <name>_x,<name>_y,<name>_z.
// species is the species' name (its index where OutputContext has no names).
// Floating-point values are written with 17 significant digits (as printf's or
// fmt's %.17g / {:.17g}), which round-trips every double exactly through strtod.
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "granula/plugin.hpp"

namespace granula {

namespace detail {

// Rows are formatted into one block and written with one fwrite per block.
inline constexpr std::size_t kParticleCsvBlock = std::size_t{1} << 20;
// Longest text of one value: a %.17g double ("-1.2345678901234567e-308") is
// 24 characters, a uint64 20; plus the separator.
inline constexpr std::size_t kParticleCsvMaxValue = 32;

// Exactly printf("%.17g"): std::to_chars where the library has the floating
// point overloads (about 5x faster than printf or fmt), snprintf otherwise.
inline char* particle_csv_double(char* p, double v) {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  return std::to_chars(p, p + kParticleCsvMaxValue, v, std::chars_format::general, 17).ptr;
#else
  return p + std::snprintf(p, kParticleCsvMaxValue, "%.17g", v);
#endif
}

template <class Int>
inline char* particle_csv_int(char* p, Int v) {
  return std::to_chars(p, p + kParticleCsvMaxValue, v).ptr;
}

inline void particle_csv_write(std::FILE* file, const char* data, std::size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file) != size) {
    throw std::runtime_error(std::string("particle CSV: write failed: ") + std::strerror(errno));
  }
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
  const std::vector<std::string> columns = particle_csv_columns(out);
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) header += ',';
    header += columns[c];
  }
  header += '\n';
  detail::particle_csv_write(file, header.data(), header.size());
  if (p.size == 0) return;

  detail::particle_csv_require(p.id, "id");
  detail::particle_csv_require(p.species, "species");
  detail::particle_csv_require(p.position, "position");
  detail::particle_csv_require(p.velocity, "velocity");
  detail::particle_csv_require(p.angular_velocity, "angular_velocity");
  detail::particle_csv_require(p.radius, "radius");
  detail::particle_csv_require(p.mass, "mass");
  if (out.n_particle_scalars > 0) detail::particle_csv_require(p.scalar_fields, "scalar_fields");
  if (out.n_particle_vec3 > 0) detail::particle_csv_require(p.vec3_fields, "vec3_fields");

  const std::size_t max_row = columns.size() * detail::kParticleCsvMaxValue + 1;
  std::vector<char> block(detail::kParticleCsvBlock + max_row);
  char* const begin = block.data();
  char* q = begin;
  const auto vec3 = [&q](const Vec3& v) {
    for (int k = 0; k < 3; ++k) {
      *q++ = ',';
      q = detail::particle_csv_double(q, v[k]);
    }
  };
  // The species column holds the species' name (what the particle CSV reader
  // takes back), or its index where the context carries no names.
  const auto species_cell = [&out](char* at, std::int32_t s) {
    if (out.species_names && s >= 0 && s < out.n_species) {
      const std::size_t len = std::strlen(out.species_names[s]);
      if (len < detail::kParticleCsvMaxValue) {
        std::memcpy(at, out.species_names[s], len);
        return at + len;
      }
    }
    return detail::particle_csv_int(at, s);
  };
  for (std::size_t i = 0; i < p.size; ++i) {
    q = detail::particle_csv_int(q, p.id[i]);
    *q++ = ',';
    q = species_cell(q, p.species[i]);
    vec3(p.position[i]);
    vec3(p.velocity[i]);
    vec3(p.angular_velocity[i]);
    *q++ = ',';
    q = detail::particle_csv_double(q, p.radius[i]);
    *q++ = ',';
    q = detail::particle_csv_double(q, p.mass[i]);
    for (std::int32_t f = 0; f < out.n_particle_scalars; ++f) {
      *q++ = ',';
      q = detail::particle_csv_double(q, p.scalar_fields[f][i]);
    }
    for (std::int32_t f = 0; f < out.n_particle_vec3; ++f) vec3(p.vec3_fields[f][i]);
    *q++ = '\n';
    if (static_cast<std::size_t>(q - begin) >= detail::kParticleCsvBlock) {
      detail::particle_csv_write(file, begin, static_cast<std::size_t>(q - begin));
      q = begin;
    }
  }
  detail::particle_csv_write(file, begin, static_cast<std::size_t>(q - begin));
}

}  // namespace granula
