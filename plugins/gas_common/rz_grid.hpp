// SPDX-License-Identifier: MIT
#pragma once
// A steady axisymmetric gas field on a rectilinear (r, z) grid: the file reader
// and the bilinear interpolation in (r, z). Rotation into x, y, z and the
// clamping counter are in rz_field.hpp. Used by gas.rz_grid and by the
// OpenFOAM export's plugin; the file format is documented in
// plugins/gas_rz_grid/README.md:
//
//   # free metadata lines (optional; "# case_hash: <hex>" is recognised)
//   r,z,u_r,u_theta,u_z,dp_dr,dp_dz
//   <nr x nz rows of 7 numbers, SI (m, m/s, Pa/m), r fastest (ascending), then z (ascending)>
//
// The reader refuses anything else with an RzGridError whose message reads
// "<file>:<line>: expected ..., found ...".
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace granula::gas {

inline constexpr const char* kRzHeader = "r,z,u_r,u_theta,u_z,dp_dr,dp_dz";
inline constexpr int kRzColumnCount = 7;
inline constexpr const char* kRzColumns[kRzColumnCount] = {"r", "z", "u_r", "u_theta", "u_z", "dp_dr", "dp_dz"};

// Grid coordinates of two rows are the same when they differ by at most this
// much relative to the coordinate's magnitude or the grid spacing (exporters
// may round the same coordinate differently in its last digits).
inline constexpr double kCoordinateTolerance = 1e-9;

// A problem with a gas-field file: the message names the file and line.
class RzGridError : public std::runtime_error {
 public:
  RzGridError(const std::string& file, std::size_t line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(file), line_(line) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  // 1-based; 0: the file as a whole

 private:
  // "<file>:<line>: <what>" by appending: g++ 12 reports a false -Wrestrict
  // (GCC bug 105651) for the operator+ chain once inlined with line = 0.
  static std::string format(const std::string& file, std::size_t line, const std::string& what) {
    std::string text = file;
    if (line > 0) {
      text += ':';
      text += std::to_string(line);
    }
    text += ": ";
    text += what;
    return text;
  }

  std::string file_;
  std::size_t line_;
};

// The field's cylindrical components at one (r, z).
struct RzValues {
  double u_r = 0.0, u_theta = 0.0, u_z = 0.0;  // m/s
  double dp_dr = 0.0, dp_dz = 0.0;             // Pa/m
};

namespace detail {

inline std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

inline std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

inline std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// A whole field as a number (locale-independent); false if it is not one.
inline bool parse_number(std::string_view s, double* out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && end == s.data() + s.size();
}

// One grid direction: strictly increasing nodes. The cell holding a value is
// found in O(1) on any spacing: a uniform table of 4 buckets per cell gives
// the cell at each bucket's left edge, and a short scan from there (one step
// or none unless the cells' sizes vary by far more than 4x) finds the cell.
class GridAxis {
 public:
  GridAxis() = default;
  explicit GridAxis(std::vector<double> nodes) : x_(std::move(nodes)) {
    const std::size_t cells = x_.size() - 1;
    const std::size_t buckets = 4 * cells;
    inv_bucket_ = static_cast<double>(buckets) / (x_.back() - x_.front());
    first_cell_.resize(buckets);
    std::size_t i = 0;
    for (std::size_t b = 0; b < buckets; ++b) {
      const double left = x_.front() + static_cast<double>(b) / inv_bucket_;
      while (i + 1 < cells && left >= x_[i + 1]) ++i;
      first_cell_[b] = static_cast<std::uint32_t>(i);
    }
    inv_width_.resize(cells);
    for (std::size_t c = 0; c < cells; ++c) inv_width_[c] = 1.0 / (x_[c + 1] - x_[c]);
  }
  const std::vector<double>& nodes() const { return x_; }
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }

  // The cell [x_i, x_i+1] holding v (front <= v <= back) and the fraction t of v in it.
  std::size_t cell(double v, double* t) const {
    const std::size_t last = x_.size() - 2;
    const double f = (v - x_.front()) * inv_bucket_;
    const std::size_t b = f > 0.0 ? std::min(static_cast<std::size_t>(f), first_cell_.size() - 1) : 0;
    std::size_t i = first_cell_[b];
    while (i < last && v >= x_[i + 1]) ++i;
    while (i > 0 && v < x_[i]) --i;  // round-off at a bucket's edge
    // A node's value exactly: t = 0 at x_i (i <= last), t = 1 at the last node.
    *t = v >= x_.back() ? 1.0 : (v - x_[i]) * inv_width_[i];
    return i;
  }

 private:
  std::vector<double> x_;
  std::vector<std::uint32_t> first_cell_;  // by bucket
  std::vector<double> inv_width_;          // 1 / (x_i+1 - x_i), by cell
  double inv_bucket_ = 0.0;
};

}  // namespace detail

class RzGrid {
 public:
  // Reads a gas-field file (format above); throws RzGridError.
  static RzGrid read(const std::string& file) {
    // std::ifstream opens a folder and then reads nothing: say what it is.
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
      throw RzGridError(file, 0, std::string("is a folder, expected the gas-field CSV file (header ") + kRzHeader + ")");
    std::ifstream in(file);
    if (!in)
      throw RzGridError(
          file, 0,
          std::string("cannot open the gas-field file (expected a CSV file with the header ") + kRzHeader + ")");
    return parse(in, file);
  }

  // The same from a stream; `name` stands for the file in messages.
  static RzGrid parse(std::istream& in, const std::string& name);

  // A grid from values already in order: values[iz * nr + ir]. r and z must
  // increase strictly, r[0] >= 0, with at least 2 nodes each; throws
  // std::invalid_argument otherwise.
  RzGrid(std::vector<double> r, std::vector<double> z, std::vector<RzValues> values,
         std::vector<std::string> comments = {})
      : comments_(std::move(comments)), values_(std::move(values)) {
    auto check = [](const std::vector<double>& x, const char* what) {
      if (x.size() < 2) throw std::invalid_argument(std::string("RzGrid: expected at least 2 ") + what + " nodes");
      for (std::size_t i = 0; i + 1 < x.size(); ++i)
        if (!(x[i + 1] > x[i]) || !std::isfinite(x[i + 1]) || !std::isfinite(x[i]))
          throw std::invalid_argument(std::string("RzGrid: ") + what + " nodes must be finite and increase strictly");
    };
    check(r, "r");
    check(z, "z");
    if (r.front() < 0.0) throw std::invalid_argument("RzGrid: r nodes must be >= 0");
    if (values_.size() != r.size() * z.size()) throw std::invalid_argument("RzGrid: expected nr x nz values");
    // On the axis e_r is undefined: the radial and swirl components and the
    // radial pressure gradient of an r = 0 row are taken as 0.
    if (r.front() == 0.0)
      for (std::size_t iz = 0; iz < z.size(); ++iz) {
        RzValues& v = values_[iz * r.size()];
        v.u_r = v.u_theta = v.dp_dr = 0.0;
      }
    r_ = detail::GridAxis(std::move(r));
    z_ = detail::GridAxis(std::move(z));
    for (const auto& c : comments_) {
      const std::string_view line = detail::trim(c);
      constexpr std::string_view key = "case_hash:";
      if (line.substr(0, key.size()) == key) case_hash_ = std::string(detail::trim(line.substr(key.size())));
    }
  }

  std::size_t nr() const { return r_.nodes().size(); }
  std::size_t nz() const { return z_.nodes().size(); }
  const std::vector<double>& r() const { return r_.nodes(); }
  const std::vector<double>& z() const { return z_.nodes(); }
  const RzValues& at(std::size_t ir, std::size_t iz) const { return values_[iz * nr() + ir]; }
  // The leading comment lines, without their '#'.
  const std::vector<std::string>& comments() const { return comments_; }
  // The value of a "# case_hash: <hex>" line, or empty.
  const std::string& case_hash() const { return case_hash_; }

  // Bilinear interpolation at (rho, z), rho >= 0 being the distance from the
  // axis. The cell is found in O(1) (GridAxis). The field's domain is 0 <= rho <= r_max, z_min <= z <= z_max: a point
  // beyond r_max or outside z is clamped to the grid's edge and the function
  // returns false. Between the axis and a first node r_0 > 0 the axis fills
  // the gap (axisymmetry, no clamping): u_r, u_theta and dp_dr fall linearly
  // to 0 on the axis, u_z and dp_dz keep their r_0 values.
  bool interpolate(double rho, double z, RzValues* out) const {
    bool inside = true;
    if (!(z >= z_.front())) {  // also NaN
      z = z_.front();
      inside = false;
    } else if (z > z_.back()) {
      z = z_.back();
      inside = false;
    }
    double radial_scale = 1.0;
    if (rho > r_.back()) {
      rho = r_.back();
      inside = false;
    } else if (!(rho >= r_.front())) {
      if (rho >= 0.0) {
        radial_scale = rho / r_.front();
      } else {
        inside = false;  // NaN (or a negative distance, which no caller passes)
      }
      rho = r_.front();
    }
    double t = 0.0, s = 0.0;
    const std::size_t i = r_.cell(rho, &t);
    const std::size_t j = z_.cell(z, &s);
    const RzValues& a = at(i, j);
    const RzValues& b = at(i + 1, j);
    const RzValues& c = at(i, j + 1);
    const RzValues& d = at(i + 1, j + 1);
    const double w00 = (1.0 - t) * (1.0 - s), w10 = t * (1.0 - s), w01 = (1.0 - t) * s, w11 = t * s;
    auto mix = [&](double RzValues::*f) { return w00 * (a.*f) + w10 * (b.*f) + w01 * (c.*f) + w11 * (d.*f); };
    out->u_r = radial_scale * mix(&RzValues::u_r);
    out->u_theta = radial_scale * mix(&RzValues::u_theta);
    out->u_z = mix(&RzValues::u_z);
    out->dp_dr = radial_scale * mix(&RzValues::dp_dr);
    out->dp_dz = mix(&RzValues::dp_dz);
    return inside;
  }

 private:
  std::vector<std::string> comments_;
  std::string case_hash_;
  detail::GridAxis r_, z_;
  std::vector<RzValues> values_;
};

inline RzGrid RzGrid::parse(std::istream& in, const std::string& name) {
  using detail::number_text;
  std::vector<std::string> comments;
  std::string line;
  std::size_t line_no = 0;
  // Comments, then the header.
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line.front() == '#') {
      comments.push_back(line.substr(1));
      continue;
    }
    const auto fields = detail::split_commas(line);
    std::vector<std::string> missing, unknown;
    for (const char* c : kRzColumns)
      if (std::find(fields.begin(), fields.end(), std::string_view(c)) == fields.end()) missing.emplace_back(c);
    for (const auto& f : fields)
      if (std::find_if(std::begin(kRzColumns), std::end(kRzColumns), [&](const char* c) { return f == c; }) ==
          std::end(kRzColumns))
        unknown.emplace_back(f);
    bool exact = fields.size() == static_cast<std::size_t>(kRzColumnCount);
    for (int k = 0; exact && k < kRzColumnCount; ++k) exact = fields[k] == kRzColumns[k];
    if (exact) {
      have_header = true;
      break;
    }
    double probe = 0.0;
    std::string why;
    if (line.empty() || detail::trim(line).empty()) {
      why = "an empty line";
    } else if (!fields.empty() && detail::parse_number(fields.front(), &probe)) {
      why = "the data row '" + line + "' (the header line is missing)";
    } else {
      why = "'" + line + "'";
      std::string detail_text;
      auto list = [](const std::vector<std::string>& names) {
        std::string s;
        for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
        return s;
      };
      if (!missing.empty())
        detail_text += "missing column" + std::string(missing.size() > 1 ? "s " : " ") + list(missing);
      if (!unknown.empty())
        detail_text += (detail_text.empty() ? "" : "; ") + std::string("unknown column") +
                       (unknown.size() > 1 ? "s " : " ") + list(unknown);
      if (detail_text.empty()) detail_text = "columns in another order or repeated";
      why += " (" + detail_text + ")";
    }
    throw RzGridError(name, line_no, std::string("expected the header line '") + kRzHeader + "', found " + why);
  }
  if (!have_header)
    throw RzGridError(name, line_no + 1,
                      std::string("expected the header line '") + kRzHeader + "', found the end of the file");

  // Data rows: r fastest, then z.
  std::vector<double> r_nodes, z_nodes;
  std::vector<RzValues> values;
  std::size_t nr = 0;      // known once the first z row is complete
  std::size_t in_row = 0;  // points read of the current z row
  double last_dz = 0.0;    // the latest z spacing (for the tolerance)
  std::size_t blank_line = 0;
  auto same = [](double a, double b, double scale) {
    return std::fabs(a - b) <= kCoordinateTolerance * std::max({std::fabs(a), std::fabs(b), scale});
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (detail::trim(line).empty()) {
      if (blank_line == 0) blank_line = line_no;  // fine at the end of the file only
      continue;
    }
    if (blank_line != 0)
      throw RzGridError(name, blank_line,
                        "expected a data row, found an empty line (empty lines may only end the file)");
    if (line.front() == '#')
      throw RzGridError(name, line_no,
                        "expected a data row, found a comment line (comments may only precede the header)");
    const auto fields = detail::split_commas(line);
    if (fields.size() != static_cast<std::size_t>(kRzColumnCount))
      throw RzGridError(name, line_no,
                        std::string("expected 7 comma-separated numbers (") + kRzHeader + "), found " +
                            std::to_string(fields.size()) + " field" + (fields.size() == 1 ? "" : "s"));
    double v[kRzColumnCount];
    for (int k = 0; k < kRzColumnCount; ++k) {
      if (!detail::parse_number(fields[k], &v[k]))
        throw RzGridError(
            name, line_no,
            std::string("column '") + kRzColumns[k] + "': expected a number, found '" + std::string(fields[k]) + "'");
      if (!std::isfinite(v[k]))
        throw RzGridError(name, line_no,
                          std::string("column '") + kRzColumns[k] + "': expected a finite number, found '" +
                              std::string(fields[k]) + "'");
    }
    const double r = v[0], z = v[1];
    if (r < 0.0)
      throw RzGridError(name, line_no, "column 'r': expected a distance from the axis >= 0, found " + number_text(r));
    if (z_nodes.empty()) {
      z_nodes.push_back(z);
      r_nodes.push_back(r);
      in_row = 1;
    } else if (nr == 0) {
      // Still in the first z row: r increases until z advances.
      if (same(z, z_nodes.back(), 0.0)) {
        if (!(r > r_nodes.back()))
          throw RzGridError(name, line_no,
                            "expected r > " + number_text(r_nodes.back()) +
                                " (r increases strictly along a row of the grid, at z = " +
                                number_text(z_nodes.back()) + "), found r = " + number_text(r));
        r_nodes.push_back(r);
        ++in_row;
      } else {
        if (!(z > z_nodes.back()))
          throw RzGridError(name, line_no,
                            "expected z = " + number_text(z_nodes.back()) + " (the same row) or z > " +
                                number_text(z_nodes.back()) +
                                " (the next row; z increases strictly), found z = " + number_text(z));
        nr = r_nodes.size();
        if (nr < 2)
          throw RzGridError(name, line_no,
                            "expected at least 2 points (distinct r) in the first row of the grid, found 1");
        if (!same(r, r_nodes.front(), r_nodes.back() - r_nodes.front()))
          throw RzGridError(name, line_no,
                            "expected r = " + number_text(r_nodes.front()) + " (a new row of the grid, at z = " +
                                number_text(z) + ", starts at the first r), found r = " + number_text(r));
        last_dz = z - z_nodes.back();
        z_nodes.push_back(z);
        in_row = 1;
      }
    } else {
      const double r_span = r_nodes.back() - r_nodes.front();
      if (in_row == nr) {  // a new z row
        if (!(z > z_nodes.back()) || same(z, z_nodes.back(), last_dz))
          throw RzGridError(name, line_no,
                            "expected z > " + number_text(z_nodes.back()) + " (row " + std::to_string(z_nodes.size()) +
                                " of the grid is complete with " + std::to_string(nr) +
                                " points; z increases strictly), found z = " + number_text(z));
        last_dz = z - z_nodes.back();
        z_nodes.push_back(z);
        in_row = 0;
      } else if (!same(z, z_nodes.back(), last_dz)) {
        throw RzGridError(name, line_no,
                          "expected z = " + number_text(z_nodes.back()) + " (point " + std::to_string(in_row + 1) +
                              " of " + std::to_string(nr) + " of the row at that z), found z = " + number_text(z));
      }
      if (!same(r, r_nodes[in_row], r_span))
        throw RzGridError(name, line_no,
                          "expected r = " + number_text(r_nodes[in_row]) + " (point " + std::to_string(in_row + 1) +
                              " of " + std::to_string(nr) +
                              " of the grid's rows; r varies fastest), found r = " + number_text(r));
      ++in_row;
    }
    values.push_back({v[2], v[3], v[4], v[5], v[6]});
  }
  const std::size_t end_line = blank_line != 0 ? blank_line : line_no + 1;
  if (values.empty())
    throw RzGridError(name, end_line, "expected data rows after the header, found the end of the file");
  if (nr == 0)
    throw RzGridError(name, end_line,
                      "expected at least 2 rows of the grid (distinct z), found the end of the file after 1 (z = " +
                          number_text(z_nodes.front()) + ")");
  if (in_row != nr)
    throw RzGridError(name, end_line,
                      "expected " + std::to_string(nr) +
                          " points in the last row of the grid (z = " + number_text(z_nodes.back()) +
                          "), found the end of the file after " + std::to_string(in_row) + " (truncated file?)");
  return RzGrid(std::move(r_nodes), std::move(z_nodes), std::move(values), std::move(comments));
}

}  // namespace granula::gas
