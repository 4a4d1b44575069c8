// SPDX-License-Identifier: MIT
#include "generate/lammps_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <istream>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "core/input_file.hpp"
#include "generate/text_parse.hpp"

namespace granula::kernel {

namespace {

// Rows reserved up front at most (more grow as they are read).
constexpr std::size_t kMaxReserve = std::size_t{1} << 16;

struct Line {
  std::string_view content;  // before any '#', trimmed
  std::string_view comment;  // after the first '#', trimmed
};

class LammpsParser {
 public:
  LammpsParser(std::istream& in, const std::string& source, const LammpsReadOptions& options)
      : in_(in), source_(source), options_(options) {}

  LammpsData parse() {
    if (!std::getline(in_, raw_)) fail(0, "expected a LAMMPS data file (a title line, then the header), found an empty file");
    ++line_no_;
    out_.title = std::string(text::trim(raw_));
    std::optional<Line> line = read_header();
    while (line) {
      const std::string keyword(line->content);
      const std::size_t keyword_line = line_no_;
      if (keyword == "Atoms") {
        read_atoms(*line);
      } else if (keyword == "Velocities") {
        read_velocities(keyword_line);
      } else if (keyword == "Masses") {
        skip_rows("Masses", keyword_line, static_cast<std::size_t>(out_.atom_types));
      } else {
        fail(line_no_, fmt::format("unsupported section {}; granula reads Atoms and Velocities (and skips Masses)",
                                   text::quote(keyword)));
      }
      line = next_line();
    }
    if (atoms_ > 0 && !seen_atoms_) {
      fail(line_no_, fmt::format("expected an Atoms section for the {} atoms of the header (line {}), found none",
                                 atoms_, atoms_line_));
    }
    if (options_.first_id && !out_.particles.empty()) {
      auto& ids = out_.particles.id;
      const std::uint64_t smallest = *std::min_element(ids.begin(), ids.end());
      for (auto& id : ids) id = id - smallest + *options_.first_id;  // unsigned wrap-around cancels out
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw ParticleInputError(source_, line, message);
  }

  // Next line with content (comments and blank lines skipped).
  std::optional<Line> next_line() {
    while (std::getline(in_, raw_)) {
      ++line_no_;
      const std::string_view all(raw_);
      const std::size_t hash = all.find('#');
      Line line{text::trim(all.substr(0, hash)), hash == std::string_view::npos ? std::string_view{}
                                                                               : text::trim(all.substr(hash + 1))};
      if (!line.content.empty()) return line;
    }
    return std::nullopt;
  }

  static bool starts_with_letter(std::string_view s) {
    return !s.empty() && std::isalpha(static_cast<unsigned char>(s.front()));
  }

  double number(std::string_view token, const char* what) const {
    const auto value = text::parse_double(token);
    if (!value) fail(line_no_, fmt::format("expected a number for {}, found {}", what, text::quote(token)));
    if (!std::isfinite(*value)) {
      fail(line_no_, fmt::format("expected a finite number for {}, found {}", what, text::quote(token)));
    }
    return *value;
  }

  std::int64_t integer(std::string_view token, const char* what) const {
    const auto value = text::parse_int(token);
    if (!value) fail(line_no_, fmt::format("expected an integer for {}, found {}", what, text::quote(token)));
    return *value;
  }

  // Header lines up to the first section keyword, which is returned.
  std::optional<Line> read_header() {
    bool bounds[3] = {false, false, false};
    for (;;) {
      std::optional<Line> line = next_line();
      if (!line || starts_with_letter(line->content)) {
        for (int k = 0; k < 3; ++k) {
          if (!bounds[k] && atoms_ > 0) {
            fail(line_no_, fmt::format("expected the box bounds line '<lo> <hi> {0}lo {0}hi' in the header, found none",
                                       "xyz"[k]));
          }
        }
        if (atoms_ > 0 && out_.atom_types <= 0) {
          fail(line_no_, "expected an 'N atom types' header line, found none");
        }
        return line;
      }
      const auto t = text::split_whitespace(line->content);
      if (t.size() == 2 && t[1] == "atoms") {
        const std::int64_t n = integer(t[0], "the atom count");
        if (n < 0) fail(line_no_, fmt::format("expected an atom count >= 0, found {}", n));
        atoms_ = static_cast<std::size_t>(n);
        atoms_line_ = line_no_;
      } else if (t.size() == 3 && t[1] == "atom" && t[2] == "types") {
        out_.atom_types = integer(t[0], "the number of atom types");
        if (out_.atom_types < 1) fail(line_no_, fmt::format("expected at least 1 atom type, found {}", out_.atom_types));
      } else if (t.size() == 4 && t[2].size() == 3 && t[3].size() == 3 && t[2].substr(1) == "lo" &&
                 t[3].substr(1) == "hi" && t[2][0] == t[3][0] && t[2][0] >= 'x' && t[2][0] <= 'z') {
        const int k = t[2][0] - 'x';
        const double lo = number(t[0], "the lower box bound");
        const double hi = number(t[1], "the upper box bound");
        if (!(hi > lo)) fail(line_no_, fmt::format("expected {0}hi > {0}lo, found {1} and {2}", t[2][0], lo, hi));
        (k == 0 ? out_.box_min.x : k == 1 ? out_.box_min.y : out_.box_min.z) = lo;
        (k == 0 ? out_.box_max.x : k == 1 ? out_.box_max.y : out_.box_max.z) = hi;
        bounds[k] = true;
      } else if (t.size() == 6 && t[3] == "xy") {
        fail(line_no_, "expected an orthogonal box, found triclinic tilt factors (xy xz yz), which granula does not read");
      } else if (const auto n = text::parse_int(t[0]); n && *n == 0) {
        // "0 bonds", "0 extra bond per atom", ...: nothing to read.
      } else {
        fail(line_no_, fmt::format("unsupported header line {}; granula reads 'N atoms', 'N atom types' and the "
                                   "box bounds (other counts must be 0)",
                                   text::quote(line->content)));
      }
    }
  }

  // Next data row of a section of `expected` rows, split into tokens.
  std::vector<std::string_view> row(const char* section, std::size_t keyword_line, std::size_t index,
                                    std::size_t expected) {
    const std::optional<Line> line = next_line();
    if (!line || starts_with_letter(line->content)) {
      fail(line ? line_no_ : 0,
           fmt::format("expected {} rows in the {} section (line {}), found {}{}", expected, section, keyword_line,
                       index, line ? fmt::format(" before {}", text::quote(line->content)) : " before the end of the file"));
    }
    return text::split_whitespace(line->content);
  }

  void skip_rows(const char* section, std::size_t keyword_line, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) row(section, keyword_line, i, n);
  }

  void read_atoms(const Line& keyword) {
    const std::size_t keyword_line = line_no_;
    if (seen_atoms_) fail(line_no_, "expected one Atoms section, found a second one");
    seen_atoms_ = true;
    if (!keyword.comment.empty() && keyword.comment != "sphere" && keyword.comment != "granular") {
      fail(line_no_, fmt::format("expected atom style sphere or granular (id type diameter density x y z), found "
                                 "atom style {}",
                                 text::quote(keyword.comment)));
    }
    // The header's count is only a claim until the rows are there: reserving
    // it whole let a count like 42949672963 allocate hundreds of GB before
    // the missing rows were noticed (found by tests/fuzz, lammps_data).
    const std::size_t reserve = std::min<std::size_t>(atoms_, kMaxReserve);
    out_.particles.reserve(reserve);
    out_.type.reserve(reserve);
    out_.density.reserve(reserve);
    index_of_.reserve(reserve);
    for (std::size_t i = 0; i < atoms_; ++i) {
      const auto t = row("Atoms", keyword_line, i, atoms_);
      if (t.size() != 7 && t.size() != 10) {
        fail(line_no_, fmt::format("expected 7 values (id type diameter density x y z) or 10 (with image flags), "
                                   "found {}",
                                   t.size()));
      }
      const std::int64_t id = integer(t[0], "the atom id");
      if (id < 1) fail(line_no_, fmt::format("expected an atom id >= 1, found {}", id));
      const std::int64_t type = integer(t[1], "the atom type");
      if (type < 1 || type > out_.atom_types) {
        fail(line_no_, fmt::format("expected an atom type in 1..{} (the header's atom types), found {}",
                                   out_.atom_types, type));
      }
      const double diameter = number(t[2], "the diameter");
      if (!(diameter > 0.0)) fail(line_no_, fmt::format("expected a diameter > 0, found {}", diameter));
      const double density = number(t[3], "the density");
      if (!(density > 0.0)) fail(line_no_, fmt::format("expected a density > 0, found {}", density));
      const Vec3 x{number(t[4], "x"), number(t[5], "y"), number(t[6], "z")};
      for (int k = 0; k < 3; ++k) {
        if (x[k] < out_.box_min[k] || x[k] > out_.box_max[k]) {
          fail(line_no_, fmt::format("expected the atom inside the box, found {} = {} outside [{}, {}]", "xyz"[k],
                                     x[k], out_.box_min[k], out_.box_max[k]));
        }
      }
      const auto uid = static_cast<std::uint64_t>(id);
      if (const auto [it, fresh] = index_of_.emplace(uid, Seen{out_.particles.size(), line_no_}); !fresh) {
        fail(line_no_, fmt::format("duplicate atom id {} (first on line {})", id, it->second.line));
      }
      out_.particles.add(uid, options_.species, x, diameter / 2.0);
      out_.particles.line.push_back(line_no_);
      out_.type.push_back(static_cast<std::int32_t>(type));
      out_.density.push_back(density);
    }
  }

  void read_velocities(std::size_t keyword_line) {
    if (!seen_atoms_) fail(line_no_, "expected the Atoms section before the Velocities section");
    if (seen_velocities_) fail(line_no_, "expected one Velocities section, found a second one");
    seen_velocities_ = true;
    std::vector<std::size_t> velocity_line(atoms_, 0);
    for (std::size_t i = 0; i < atoms_; ++i) {
      const auto t = row("Velocities", keyword_line, i, atoms_);
      if (t.size() != 4 && t.size() != 7) {
        fail(line_no_, fmt::format("expected 4 values (id vx vy vz) or 7 (id vx vy vz wx wy wz), found {}", t.size()));
      }
      const std::int64_t id = integer(t[0], "the atom id");
      const auto it = id < 1 ? index_of_.end() : index_of_.find(static_cast<std::uint64_t>(id));
      if (it == index_of_.end()) fail(line_no_, fmt::format("expected the id of an atom, found id {}, which no atom has", id));
      const std::size_t p = it->second.index;
      if (velocity_line[p] != 0) {
        fail(line_no_, fmt::format("duplicate velocity for atom {} (first on line {})", id, velocity_line[p]));
      }
      velocity_line[p] = line_no_;
      out_.particles.velocity[p] = {number(t[1], "vx"), number(t[2], "vy"), number(t[3], "vz")};
      if (t.size() == 7) out_.particles.angular_velocity[p] = {number(t[4], "wx"), number(t[5], "wy"), number(t[6], "wz")};
    }
  }

  struct Seen {
    std::size_t index;
    std::size_t line;
  };

  std::istream& in_;
  const std::string& source_;
  const LammpsReadOptions& options_;
  std::string raw_;
  std::size_t line_no_ = 0;
  std::size_t atoms_ = 0;
  std::size_t atoms_line_ = 0;
  bool seen_atoms_ = false, seen_velocities_ = false;
  std::unordered_map<std::uint64_t, Seen> index_of_;
  LammpsData out_;
};

}  // namespace

LammpsData parse_lammps_data(std::istream& in, const std::string& source, const LammpsReadOptions& options) {
  return LammpsParser(in, source, options).parse();
}

LammpsData read_lammps_data(const std::filesystem::path& file, const LammpsReadOptions& options) {
  if (const std::string why = input_file_problem(file, "a LAMMPS data file"); !why.empty())
    throw ParticleInputError(file.string(), 0, why);
  std::ifstream in(file);
  return parse_lammps_data(in, file.string(), options);
}

}  // namespace granula::kernel
