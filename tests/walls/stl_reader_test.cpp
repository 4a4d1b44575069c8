// SPDX-License-Identifier: MIT
// STL reader: ASCII and binary files written here, and every malformed case,
// whose error must name the file and the place.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "walls/stl_reader.hpp"
#include "walls_test_util.hpp"

namespace granula::kernel {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

// Raw binary STL, written byte by byte here (independent of write_stl_binary).
std::string binary_stl(const std::string& header, const std::vector<std::array<float, 9>>& tris) {
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(80, header.size()));
  const auto n = static_cast<std::uint32_t>(tris.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 1};
    out.append(reinterpret_cast<const char*>(normal), 12);
    out.append(reinterpret_cast<const char*>(t.data()), 36);
    out.append(2, '\0');
  }
  return out;
}

const char* kAscii =
    "solid two triangles\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 1 0 0\n"
    "      vertex 1 1 0\n"
    "      vertex +0.0 1e0 2.5E-1\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid two triangles\n";

// Expects read_stl to throw an StlError whose message contains every piece.
void expect_error(const fs::path& file, const std::vector<std::string>& pieces, double scale = 1.0) {
  try {
    read_stl(file, scale);
    ADD_FAILURE() << "no error for " << file;
  } catch (const StlError& e) {
    const std::string what = e.what();
    for (const auto& p : pieces) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

TEST(StlReader, AsciiWithScale) {
  const auto dir = test::temp_dir("stl_ascii");
  write_text(dir / "a.stl", kAscii);
  StlReport report;
  const auto tris = read_stl(dir / "a.stl", 0.001, &report);
  ASSERT_EQ(tris.size(), 2u);
  EXPECT_FALSE(report.binary);
  EXPECT_EQ(tris[0].v[1].x, 0.001);
  EXPECT_EQ(tris[1].v[2].y, 0.001);
  EXPECT_DOUBLE_EQ(tris[1].v[2].z, 0.25e-3);
}

TEST(StlReader, BinaryIncludingHeaderThatStartsWithSolid) {
  const auto dir = test::temp_dir("stl_binary");
  const std::vector<std::array<float, 9>> tris = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0.5f}};
  for (const std::string header : {"binary from some exporter", "solid plate exported by a CAD tool"}) {
    write_text(dir / "b.stl", binary_stl(header, tris));
    StlReport report;
    const auto got = read_stl(dir / "b.stl", 2.0, &report);
    EXPECT_TRUE(report.binary) << header;
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[1].v[2].z, 1.0);  // 0.5f * 2 is exact
    EXPECT_EQ(got[1].v[1].y, 2.0);
  }
}

TEST(StlReader, WritersRoundTrip) {
  const auto dir = test::temp_dir("stl_roundtrip");
  const auto disc = test::ring_disc(0.155, 8);
  write_stl_ascii(dir / "a.stl", disc);
  write_stl_binary(dir / "b.stl", disc);
  const auto a = read_stl(dir / "a.stl"), b = read_stl(dir / "b.stl");
  ASSERT_EQ(a.size(), disc.size());
  ASSERT_EQ(b.size(), disc.size());
  for (std::size_t k = 0; k < disc.size(); ++k)
    for (int v = 0; v < 3; ++v) {
      EXPECT_EQ(a[k].v[v].x, disc[k].v[v].x);  // 17 digits: exact
      // Binary holds floats: relative rounding 2^-24.
      EXPECT_NEAR(b[k].v[v].y, disc[k].v[v].y, 0.155 * 6e-8);
    }
}

TEST(StlReader, DegenerateTrianglesAreSkippedAndReported) {
  const auto dir = test::temp_dir("stl_degenerate");
  const std::vector<std::array<float, 9>> tris = {
      {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 1, 1, 2, 2, 2} /* collinear */, {3, 3, 3, 3, 3, 3, 3, 3, 3}};
  write_text(dir / "d.stl", binary_stl("x", tris));
  StlReport report;
  EXPECT_EQ(read_stl(dir / "d.stl", 1.0, &report).size(), 1u);
  EXPECT_EQ(report.skipped_degenerate, 2u);
  ASSERT_EQ(report.warnings.size(), 2u);
  EXPECT_NE(report.warnings[0].find("triangle 2"), std::string::npos) << report.warnings[0];
  // Only degenerate triangles: an error.
  write_text(dir / "all.stl", binary_stl("x", {tris[1]}));
  expect_error(dir / "all.stl", {"all.stl", "degenerate"});
}

TEST(StlReader, ErrorsNameFileAndPlace) {
  const auto dir = test::temp_dir("stl_errors");
  const std::string good = kAscii;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expect_error(dir / "missing.stl", {"missing.stl", "no such file (expected an STL file)"});
  write_text(dir / "empty.stl", "");
  expect_error(dir / "empty.stl", {"empty.stl", "empty"});

  write_text(dir / "word.stl", replace("vertex 1 1 0", "vertex 1 abc 0"));
  expect_error(dir / "word.stl", {"word.stl:12:", "facet 2", "number", "'abc'"});
  write_text(dir / "nan.stl", replace("vertex 1 1 0", "vertex 1 nan 0"));
  expect_error(dir / "nan.stl", {"nan.stl:12:", "not finite"});
  write_text(dir / "inf.stl", replace("vertex 1 0 0\n      vertex 0 1 0", "vertex 1 0 0\n      vertex 0 inf 0"));
  expect_error(dir / "inf.stl", {"inf.stl:6:", "not finite"});
  write_text(dir / "four.stl", replace("vertex 0 1 0\n", "vertex 0 1 0\n      vertex 2 2 0\n"));
  expect_error(dir / "four.stl", {"four.stl:8:", "facet 1 has 4 vertices, expected 3"});
  write_text(dir / "two.stl", replace("      vertex 0 1 0\n", ""));
  expect_error(dir / "two.stl", {"two.stl:6:", "facet 1 has 2 vertices, expected 3"});
  write_text(dir / "noend.stl", good.substr(0, good.find("endsolid")));
  expect_error(dir / "noend.stl", {"noend.stl:16:", "expected 'facet' or 'endsolid'", "end of file"});
  write_text(dir / "typo.stl", replace("outer loop", "outer lop"));
  expect_error(dir / "typo.stl", {"typo.stl:3:", "expected 'loop'", "'lop'"});
  write_text(dir / "nofacets.stl", "solid nothing\nendsolid nothing\n");
  expect_error(dir / "nofacets.stl", {"nofacets.stl:2:", "no facets"});
  write_text(dir / "a.stl", good);
  expect_error(dir / "a.stl", {"a.stl", "scale"}, -1.0);

  // Binary: truncated in triangle 2, too long, header shorter than 84 bytes,
  // and a non-finite coordinate in triangle 2.
  const std::vector<std::array<float, 9>> tris = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};
  const std::string bin = binary_stl("solid but binary", tris);
  write_text(dir / "cut.stl", bin.substr(0, bin.size() - 10));
  expect_error(dir / "cut.stl", {"cut.stl", "truncated", "2 triangles", "triangle 2 (byte 134)"});
  write_text(dir / "long.stl", bin + "xx");
  expect_error(dir / "long.stl", {"long.stl", "size mismatch", "186 bytes"});
  write_text(dir / "short.stl", bin.substr(0, 40));
  expect_error(dir / "short.stl", {"short.stl", "truncated", "40 bytes"});
  auto bad = tris;
  bad[1][4] = std::numeric_limits<float>::quiet_NaN();
  write_text(dir / "binnan.stl", binary_stl("x", bad));
  expect_error(dir / "binnan.stl", {"binnan.stl", "triangle 2 (byte 134)", "vertex 2", "not finite"});
}

}  // namespace
}  // namespace granula::kernel
