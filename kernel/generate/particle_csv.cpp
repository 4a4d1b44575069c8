// SPDX-License-Identifier: MIT
#include "generate/particle_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <istream>
#include <unordered_map>

#include <fmt/format.h>

#include "core/input_file.hpp"
#include "generate/text_parse.hpp"

namespace granula::kernel {

namespace {

// "mass" is the column particles_final.csv writes (granula/particle_csv.hpp):
// derived, so it is only checked (CsvReadOptions::expected_mass), never used.
constexpr std::array<const char*, 13> kBuiltinColumns = {"id", "species", "radius", "x",  "y",  "z",   "vx",
                                                         "vy", "vz",      "wx",     "wy", "wz", "mass"};
constexpr std::array<const char*, 3> kVec3Suffixes = {"_x", "_y", "_z"};
// A mass written with 17 digits reads back exactly; this leaves room for a
// file written by other tools with fewer digits (12 significant digits).
constexpr double kMassTolerance = 1e-12;

// Where each known column sits in a row (-1: absent).
struct Layout {
  std::size_t columns = 0;
  int id = -1, species = -1, radius = -1, mass = -1;
  std::array<int, 3> x{-1, -1, -1}, v{-1, -1, -1}, w{-1, -1, -1};
  std::vector<std::pair<int, std::size_t>> fields;  // (column, field index in the records)
  std::vector<std::pair<std::array<int, 3>, std::size_t>> vec3_fields;  // (columns, vec3 field index)
};

class CsvParser {
 public:
  CsvParser(std::istream& in, const std::string& source, const CsvReadOptions& options)
      : in_(in), source_(source), options_(options) {}

  ParticleRecords parse() {
    std::string line;
    if (!next_line(line)) {
      fail(0, "expected a header row naming the columns (x, y, z required), found an empty file");
    }
    header_line_ = line_no_;
    read_header(line);
    while (next_line(line)) read_row(line);
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw ParticleInputError(source_, line, message);
  }

  // Next line that is not blank and not a comment; false at the end.
  bool next_line(std::string& line) {
    while (std::getline(in_, line)) {
      ++line_no_;
      if (line_no_ == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte order mark
      const std::string_view t = text::trim(line);
      if (!t.empty() && t.front() != '#') return true;
    }
    return false;
  }

  std::vector<std::string> known_columns() const {
    std::vector<std::string> known(kBuiltinColumns.begin(), kBuiltinColumns.end());
    known.insert(known.end(), options_.allowed_fields.begin(), options_.allowed_fields.end());
    for (const auto& name : options_.allowed_vec3_fields)
      for (const char* suffix : kVec3Suffixes) known.push_back(name + suffix);
    return known;
  }

  bool is_vec3_column(const std::string& name) const {
    std::string field;
    int component = 0;
    return vec3_column(name, &field, &component);
  }

  // "<field>_x" (_y, _z) of an allowed vec3 field: its name and the component.
  bool vec3_column(const std::string& name, std::string* field, int* component) const {
    if (name.size() < 3) return false;
    for (int k = 0; k < 3; ++k) {
      if (name.compare(name.size() - 2, 2, kVec3Suffixes[static_cast<std::size_t>(k)]) != 0) continue;
      *field = name.substr(0, name.size() - 2);
      *component = k;
      const auto& allowed = options_.allowed_vec3_fields;
      return std::find(allowed.begin(), allowed.end(), *field) != allowed.end();
    }
    return false;
  }

  void read_header(const std::string& line) {
    const auto names = text::split(line, ',');
    layout_.columns = names.size();
    std::unordered_map<std::string, int> seen;
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string name(names[c]);
      if (name.empty()) fail(line_no_, fmt::format("expected a column name in column {}, found an empty name", c + 1));
      if (!seen.emplace(name, static_cast<int>(c)).second) {
        fail(line_no_, fmt::format("column '{}' appears twice (columns {} and {})", name, seen[name] + 1, c + 1));
      }
      assign_column(name, static_cast<int>(c));
    }
    for (int k = 0; k < 3; ++k) {
      if (layout_.x[k] < 0) {
        fail(line_no_, fmt::format("expected required column '{}', found columns: {}", "xyz"[k],
                                   text::join(std::vector<std::string>(names.begin(), names.end()))));
      }
    }
    check_triple(layout_.v, {"vx", "vy", "vz"});
    check_triple(layout_.w, {"wx", "wy", "wz"});
    for (const auto& [columns, field] : layout_.vec3_fields) {
      const std::string& f = out_.vec3_names[field];
      check_triple(columns, {(f + "_x").c_str(), (f + "_y").c_str(), (f + "_z").c_str()});
    }
    if (layout_.radius < 0 && !(options_.default_radius && *options_.default_radius > 0.0)) {
      fail(line_no_, "expected a 'radius' column or a default radius for this entry (the species' radius), "
                     "found neither");
    }
  }

  void assign_column(const std::string& name, int c) {
    static const std::unordered_map<std::string, std::pair<char, int>> kSlots = {
        {"x", {'x', 0}},  {"y", {'x', 1}},  {"z", {'x', 2}},  {"vx", {'v', 0}}, {"vy", {'v', 1}},
        {"vz", {'v', 2}}, {"wx", {'w', 0}}, {"wy", {'w', 1}}, {"wz", {'w', 2}}};
    if (name == "id") {
      layout_.id = c;
    } else if (name == "species") {
      layout_.species = c;
    } else if (name == "radius") {
      layout_.radius = c;
    } else if (name == "mass") {
      layout_.mass = c;
    } else if (auto it = kSlots.find(name); it != kSlots.end()) {
      auto& triple = it->second.first == 'x' ? layout_.x : (it->second.first == 'v' ? layout_.v : layout_.w);
      triple[static_cast<std::size_t>(it->second.second)] = c;
    } else if (std::find(options_.allowed_fields.begin(), options_.allowed_fields.end(), name) !=
               options_.allowed_fields.end()) {
      layout_.fields.emplace_back(c, out_.add_field(name));
    } else if (is_vec3_column(name)) {
      std::string field;
      int component = 0;
      vec3_column(name, &field, &component);
      const std::size_t f = out_.add_vec3_field(field);
      auto entry = std::find_if(layout_.vec3_fields.begin(), layout_.vec3_fields.end(),
                                [f](const auto& e) { return e.second == f; });
      if (entry == layout_.vec3_fields.end()) entry = layout_.vec3_fields.insert(entry, {{-1, -1, -1}, f});
      entry->first[static_cast<std::size_t>(component)] = c;
    } else {
      const auto known = known_columns();
      const std::string guess = text::closest(name, known);
      fail(line_no_, fmt::format("unknown column '{}': neither the kernel nor a plugin of this pipeline declares a "
                                 "particle field of that name; {}known: {}",
                                 name, guess.empty() ? "" : fmt::format("did you mean '{}'? ", guess),
                                 text::join(known)));
    }
  }

  void check_triple(const std::array<int, 3>& triple, const std::array<std::string, 3>& names) const {
    const int present = (triple[0] >= 0) + (triple[1] >= 0) + (triple[2] >= 0);
    if (present == 0 || present == 3) return;
    std::vector<std::string> found, missing;
    for (std::size_t k = 0; k < 3; ++k) (triple[k] >= 0 ? found : missing).emplace_back(names[k]);
    fail(line_no_, fmt::format("expected columns {}, {}, {} all together or none of them, found {} without {}",
                               names[0], names[1], names[2], text::join(found), text::join(missing)));
  }

  double number(const std::vector<std::string_view>& cells, int c, const char* column) const {
    const std::string_view cell = cells[static_cast<std::size_t>(c)];
    const auto value = text::parse_double(cell);
    if (cell.empty()) fail(line_no_, fmt::format("expected a number in column '{}', found an empty value", column));
    if (!value) fail(line_no_, fmt::format("expected a number in column '{}', found {}", column, text::quote(cell)));
    if (!std::isfinite(*value)) {
      fail(line_no_, fmt::format("expected a finite number in column '{}', found {}", column, text::quote(cell)));
    }
    return *value;
  }

  Vec3 triple(const std::vector<std::string_view>& cells, const std::array<int, 3>& c,
              const std::array<const char*, 3>& names) const {
    return {number(cells, c[0], names[0]), number(cells, c[1], names[1]), number(cells, c[2], names[2])};
  }

  void read_row(const std::string& line) {
    const auto cells = text::split(line, ',');
    if (cells.size() != layout_.columns) {
      fail(line_no_, fmt::format("expected {} columns (as in the header on line {}), found {}", layout_.columns,
                                 header_line_, cells.size()));
    }
    std::uint64_t id = options_.first_id + out_.size();
    if (layout_.id >= 0) {
      const std::string_view cell = cells[static_cast<std::size_t>(layout_.id)];
      const auto value = text::parse_uint(cell);
      if (!value) {
        fail(line_no_, fmt::format("expected a non-negative integer in column 'id', found {}", text::quote(cell)));
      }
      id = *value;
    }
    if (const auto [it, fresh] = id_lines_.emplace(id, line_no_); !fresh) {
      fail(line_no_, fmt::format("duplicate id {} (first on line {})", id, it->second));
    }
    std::int32_t species = options_.default_species;
    if (layout_.species >= 0) species = species_index(cells[static_cast<std::size_t>(layout_.species)]);
    double radius = options_.default_radius.value_or(0.0);
    if (layout_.radius >= 0) {
      radius = number(cells, layout_.radius, "radius");
      if (!(radius > 0.0)) fail(line_no_, fmt::format("expected a radius > 0, found {}", radius));
    }
    const Vec3 x = triple(cells, layout_.x, {"x", "y", "z"});
    const Vec3 v = layout_.v[0] >= 0 ? triple(cells, layout_.v, {"vx", "vy", "vz"}) : Vec3{};
    const Vec3 w = layout_.w[0] >= 0 ? triple(cells, layout_.w, {"wx", "wy", "wz"}) : Vec3{};
    if (layout_.mass >= 0 && options_.expected_mass) check_mass(number(cells, layout_.mass, "mass"), species, radius);
    const std::size_t p = out_.add(id, species, x, radius, v, w);
    out_.line.push_back(line_no_);
    for (const auto& [column, field] : layout_.fields) {
      out_.field_values[field][p] = number(cells, column, out_.field_names[field].c_str());
    }
    for (const auto& [columns, field] : layout_.vec3_fields) {
      const std::string& f = out_.vec3_names[field];
      out_.vec3_values[field][p] = triple(cells, columns, {(f + "_x").c_str(), (f + "_y").c_str(), (f + "_z").c_str()});
    }
  }

  // The kernel derives mass from the species' material and the radius; a file
  // whose masses disagree was written with another density, or by a pipeline
  // whose plugins change mass (coating) and that this one lacks.
  void check_mass(double mass, std::int32_t species, double radius) const {
    const double expected = options_.expected_mass(species, radius);
    if (std::abs(mass - expected) <= kMassTolerance * expected) return;
    fail(line_no_, fmt::format("column 'mass' is {:.17g} kg, but the species' material density and the radius give "
                               "{:.17g} kg (relative difference {:.3g}): the file was written with another density, "
                               "or by a pipeline with a plugin that changes mass; drop the column to take the "
                               "kernel's mass",
                               mass, expected, std::abs(mass - expected) / expected));
  }

  std::int32_t species_index(std::string_view cell) const {
    const auto& names = options_.species_names;
    for (std::size_t s = 0; s < names.size(); ++s) {
      if (names[s] == cell) return static_cast<std::int32_t>(s);
    }
    const std::string guess = text::closest(cell, names);
    fail(line_no_, fmt::format("unknown species {}; {}known: {}", text::quote(cell),
                               guess.empty() ? "" : fmt::format("did you mean '{}'? ", guess),
                               names.empty() ? "(none)" : text::join(names)));
  }

  std::istream& in_;
  const std::string& source_;
  const CsvReadOptions& options_;
  std::size_t line_no_ = 0;
  std::size_t header_line_ = 0;
  Layout layout_;
  ParticleRecords out_;
  std::unordered_map<std::uint64_t, std::size_t> id_lines_;
};

}  // namespace

ParticleRecords parse_particle_csv(std::istream& in, const std::string& source, const CsvReadOptions& options) {
  return CsvParser(in, source, options).parse();
}

ParticleRecords read_particle_csv(const std::filesystem::path& file, const CsvReadOptions& options) {
  if (const std::string why = input_file_problem(file, "a particle CSV file"); !why.empty())
    throw ParticleInputError(file.string(), 0, why);
  std::ifstream in(file);
  return parse_particle_csv(in, file.string(), options);
}

}  // namespace granula::kernel
