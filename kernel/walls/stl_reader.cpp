// SPDX-License-Identifier: MIT
#include "walls/stl_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "core/input_file.hpp"

namespace granula::kernel {
namespace {

constexpr std::size_t kBinaryHeader = 84;  // 80-byte header + uint32 count
constexpr std::size_t kBinaryRecord = 50;  // 12 floats + uint16 attribute

// A token for an error message: printable, short.
std::string shown(std::string_view tok) {
  if (tok.empty()) return "end of file";
  std::string out = "'";
  for (char ch : tok.substr(0, 40)) out += (ch >= 32 && ch < 127) ? ch : '?';
  if (tok.size() > 40) out += "...";
  return out + "'";
}

bool is_space(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v'; }

// Whitespace tokenizer that knows the line of each token.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  int line() const { return token_line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

std::optional<double> to_number(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  if (ec != std::errc() || end != tok.data() + tok.size() || tok.empty()) return std::nullopt;
  return value;
}

void skipped(StlReport* report, const std::string& where) {
  if (!report) return;
  ++report->skipped_degenerate;
  if (report->warnings.size() < StlReport::kMaxWarnings)
    report->warnings.push_back(where + ": degenerate (zero-area) triangle skipped");
}

std::vector<Triangle> parse_ascii(std::string_view text, const std::string& name, double scale,
                                  StlReport* report) {
  Tokens tokens(text);
  auto fail = [&](const std::string& what) -> StlError {
    return StlError(name + ":" + std::to_string(tokens.line()) + ": " + what);
  };
  auto expect = [&](std::string_view word) {
    const std::string_view tok = tokens.next();
    if (tok != word) throw fail("expected '" + std::string(word) + "', found " + shown(tok));
  };
  expect("solid");
  tokens.skip_line();  // the solid's name may contain spaces
  std::vector<Triangle> out;
  int facet = 0;
  for (;;) {
    const std::string_view tok = tokens.next();
    if (tok == "endsolid") break;
    if (tok != "facet") throw fail("expected 'facet' or 'endsolid', found " + shown(tok));
    ++facet;
    const int facet_line = tokens.line();
    expect("normal");
    for (int k = 0; k < 3; ++k) {
      const std::string_view n = tokens.next();
      if (!to_number(n)) throw fail("facet " + std::to_string(facet) + ": expected a number for the normal, found " + shown(n));
    }
    expect("outer");
    expect("loop");
    Triangle t;
    int count = 0;
    std::string_view word = tokens.next();
    for (; word == "vertex"; word = tokens.next()) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view c = tokens.next();
        const auto value = to_number(c);
        if (!value) throw fail("facet " + std::to_string(facet) + ": expected a number for vertex coordinate, found " + shown(c));
        if (!std::isfinite(*value)) throw fail("facet " + std::to_string(facet) + ": vertex coordinate is not finite (" + std::string(c) + ")");
        (k == 0 ? p.x : (k == 1 ? p.y : p.z)) = *value * scale;
      }
      if (count < 3) t.v[static_cast<std::size_t>(count)] = p;
      ++count;
    }
    if (word != "endloop") throw fail("facet " + std::to_string(facet) + ": expected 'vertex' or 'endloop', found " + shown(word));
    if (count != 3)
      throw fail("facet " + std::to_string(facet) + " has " + std::to_string(count) + " vertices, expected 3");
    expect("endfacet");
    if (is_degenerate(t))
      skipped(report, name + ":" + std::to_string(facet_line) + ": facet " + std::to_string(facet));
    else
      out.push_back(t);
  }
  if (facet == 0) throw fail("the solid has no facets");
  if (out.empty()) throw fail("every facet is degenerate (zero area); no triangles left");
  return out;
}

std::uint32_t triangle_count(std::string_view bytes) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);  // little-endian hosts only (x86, arm64)
  return n;
}

std::vector<Triangle> parse_binary(std::string_view bytes, const std::string& name, double scale,
                                   StlReport* report) {
  if (bytes.size() < kBinaryHeader)
    throw StlError(name + ": truncated binary STL: " + std::to_string(bytes.size()) +
                   " bytes, expected at least 84 (80-byte header and triangle count)");
  const std::uint64_t n = triangle_count(bytes);
  const std::uint64_t expected = kBinaryHeader + kBinaryRecord * n;
  if (bytes.size() < expected) {
    const std::uint64_t complete = (bytes.size() - kBinaryHeader) / kBinaryRecord;
    throw StlError(name + ": truncated binary STL: header says " + std::to_string(n) + " triangles (" +
                   std::to_string(expected) + " bytes), file has " + std::to_string(bytes.size()) +
                   " bytes; triangle " + std::to_string(complete + 1) + " (byte " +
                   std::to_string(kBinaryHeader + kBinaryRecord * complete) + ") is incomplete");
  }
  if (bytes.size() > expected)
    throw StlError(name + ": binary STL size mismatch: header says " + std::to_string(n) + " triangles (" +
                   std::to_string(expected) + " bytes), file has " + std::to_string(bytes.size()) + " bytes");
  if (n == 0) throw StlError(name + ": binary STL with 0 triangles");
  std::vector<Triangle> out;
  out.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::size_t offset = kBinaryHeader + kBinaryRecord * k;
    float f[12];
    std::memcpy(f, bytes.data() + offset, sizeof f);
    const std::string where = name + ": triangle " + std::to_string(k + 1) + " (byte " + std::to_string(offset) + ")";
    Triangle t;
    for (int v = 0; v < 3; ++v) {
      const float* c = f + 3 + 3 * v;  // f[0..2] is the ignored facet normal
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(c[i])) throw StlError(where + ": vertex " + std::to_string(v + 1) + " coordinate is not finite (" + std::to_string(c[i]) + ")");
      t.v[static_cast<std::size_t>(v)] = Vec3{c[0] * scale, c[1] * scale, c[2] * scale};
    }
    if (is_degenerate(t))
      skipped(report, where);
    else
      out.push_back(t);
  }
  if (out.empty()) throw StlError(name + ": every triangle is degenerate (zero area); no triangles left");
  return out;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  return bytes.substr(i, 5) == "solid" && (i + 5 == bytes.size() || is_space(bytes[i + 5]));
}

bool looks_binary(std::string_view bytes) {
  return std::any_of(bytes.begin(), bytes.end(), [](char ch) {
    const auto u = static_cast<unsigned char>(ch);
    return u < 32 && !is_space(ch);
  });
}

bool binary_size_matches(std::string_view bytes) {
  return bytes.size() >= kBinaryHeader &&
         bytes.size() == kBinaryHeader + kBinaryRecord * static_cast<std::uint64_t>(triangle_count(bytes));
}

}  // namespace

bool is_degenerate(const Triangle& t) {
  const Vec3 e0 = t.v[1] - t.v[0], e1 = t.v[2] - t.v[1], e2 = t.v[0] - t.v[2];
  const double longest2 = std::max({norm2(e0), norm2(e1), norm2(e2)});
  // |e0 x e2| = longest * height; compare height with the longest edge.
  const double twice_area = norm(cross(e0, e2));
  return longest2 == 0.0 || twice_area <= kDegenerateRelativeHeight * longest2;
}

std::vector<Triangle> parse_stl(std::string_view bytes, const std::string& name, double scale, StlReport* report) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw StlError(name + ": scale must be a positive finite number, got " + std::to_string(scale));
  if (bytes.empty()) throw StlError(name + ": empty file (0 bytes), expected an ASCII or binary STL");
  if (report) *report = StlReport{};
  if (starts_with_solid(bytes)) {
    try {
      return parse_ascii(bytes, name, scale, report);
    } catch (const StlError&) {
      // A binary header may start with "solid": fall back when the bytes say binary.
      if (!binary_size_matches(bytes) && !looks_binary(bytes)) throw;
      if (report) *report = StlReport{};
    }
  }
  if (report) report->binary = true;
  return parse_binary(bytes, name, scale, report);
}

std::vector<Triangle> read_stl(const std::filesystem::path& file, double scale, StlReport* report) {
  if (const std::string why = input_file_problem(file, "an STL file"); !why.empty())
    throw StlError(file.string() + ": " + why);
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_stl(bytes, file.string(), scale, report);
}

void write_stl_ascii(const std::filesystem::path& file, const std::vector<Triangle>& triangles,
                     const std::string& solid_name) {
  std::ofstream out(file);
  if (!out) throw StlError(file.string() + ": cannot be opened for writing");
  out.precision(17);
  out << "solid " << solid_name << "\n";
  for (const Triangle& t : triangles) {
    Vec3 n = cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
    const double len = norm(n);
    if (len > 0.0) n = n / len;
    out << "  facet normal " << n.x << ' ' << n.y << ' ' << n.z << "\n    outer loop\n";
    for (const Vec3& p : t.v) out << "      vertex " << p.x << ' ' << p.y << ' ' << p.z << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << solid_name << "\n";
}

void write_stl_binary(const std::filesystem::path& file, const std::vector<Triangle>& triangles,
                      const std::string& header) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw StlError(file.string() + ": cannot be opened for writing");
  char head[80] = {};
  std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), sizeof head));
  out.write(head, sizeof head);
  const auto n = static_cast<std::uint32_t>(triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const Triangle& t : triangles) {
    Vec3 nn = cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
    const double len = norm(nn);
    if (len > 0.0) nn = nn / len;
    float f[12] = {float(nn.x), float(nn.y), float(nn.z)};
    for (int v = 0; v < 3; ++v)
      for (int i = 0; i < 3; ++i) f[3 + 3 * v + i] = static_cast<float>(t.v[static_cast<std::size_t>(v)][i]);
    out.write(reinterpret_cast<const char*>(f), sizeof f);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

}  // namespace granula::kernel
