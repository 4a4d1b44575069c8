// SPDX-License-Identifier: MIT
#pragma once
// STL reader, ASCII and binary.
//
// Format detection: a file whose first non-blank bytes are "solid" is parsed as
// ASCII; if that parse fails and the file size is exactly 84 + 50 n (n from the
// binary header), it is read as binary instead (binary headers may begin with
// "solid" too), otherwise the ASCII error is reported. Any other file is binary.
//
// Errors throw StlError whose message names the file and the place
// ("plate.stl:12: ..." for ASCII lines, "plate.stl: triangle 7 (byte 434): ..."
// for binary), what was expected and what was found: file not found, empty
// file, truncated binary or a size that does not match the header, non-numeric
// or non-finite (NaN, inf) coordinates, a facet without exactly 3 vertices,
// missing keywords, a file without triangles.
//
// Degenerate (zero-area) triangles are skipped, not refused: CAD exporters
// often emit a few slivers, and a zero-area triangle has no surface to touch.
// Each skipped one is reported in StlReport (when given) so the caller can warn.
// The facet normals in the file are ignored; the vertex order defines a
// triangle's normal, and meshes are two-sided anyway.
#include <array>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "granula/vec3.hpp"

namespace granula::kernel {

struct Triangle {
  std::array<Vec3, 3> v;
};

class StlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StlReport {
  bool binary = false;
  std::size_t skipped_degenerate = 0;
  std::vector<std::string> warnings;  // one per skipped triangle, at most kMaxWarnings
  static constexpr std::size_t kMaxWarnings = 20;
};

// A triangle is degenerate when its height is below this fraction of its
// longest edge (collinear or coincident vertices, up to float rounding).
inline constexpr double kDegenerateRelativeHeight = 1e-10;
bool is_degenerate(const Triangle& t);

// Reads an STL file; coordinates are multiplied by `scale` (> 0).
std::vector<Triangle> read_stl(const std::filesystem::path& file, double scale = 1.0, StlReport* report = nullptr);

// The same on bytes already in memory; `name` is used in messages.
std::vector<Triangle> parse_stl(std::string_view bytes, const std::string& name, double scale = 1.0,
                                StlReport* report = nullptr);

// Writers (tests, tools): ASCII and binary, little-endian floats.
void write_stl_ascii(const std::filesystem::path& file, const std::vector<Triangle>& triangles,
                     const std::string& solid_name = "granula");
void write_stl_binary(const std::filesystem::path& file, const std::vector<Triangle>& triangles,
                      const std::string& header = "granula binary stl");

}  // namespace granula::kernel
