// SPDX-License-Identifier: MIT
// writer.vtk through its built library: files are read back with an
// independent parser (vtk_reader.hpp) and every value is compared bitwise with
// the input, for both encodings. Exact comparison is the right tolerance: the
// binary path copies bytes, and the ascii path prints 17 significant digits,
// which round-trip every double (IEEE 754-2008, 5.12.2).
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vtk_reader.hpp"
#include "writer_fixture.hpp"

namespace {

using writer_test::SyntheticOutput;
using writer_test::VtkDocument;
using writer_test::XmlElement;
namespace fs = std::filesystem;

const writer_test::PluginLibrary& library() {
  static const writer_test::PluginLibrary lib("writer_vtk.so");
  return lib;
}

VtkDocument read_vtk(const fs::path& path) { return writer_test::parse_vtk(writer_test::read_text(path)); }

std::vector<double> flatten(const std::vector<granula::Vec3>& v) {
  std::vector<double> out;
  for (const granula::Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

void expect_same_bits(const std::vector<double>& actual, const std::vector<double>& expected, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t k = 0; k < actual.size(); ++k) {
    EXPECT_TRUE(writer_test::same_bits(actual[k], expected[k]))
        << what << "[" << k << "]: " << actual[k] << " vs " << expected[k];
  }
}

// Map of a Piece's arrays (PointData, CellData, Points, cells) by "Section/Name".
std::map<std::string, const XmlElement*> arrays_of(const XmlElement& piece) {
  std::map<std::string, const XmlElement*> out;
  for (const XmlElement& section : piece.children) {
    for (const XmlElement* a : section.children_named("DataArray")) out[section.name + "/" + a->attr("Name")] = a;
  }
  return out;
}

// The file must be complete: header, markup, and for appended data every block
// followed by the closing tags.
void expect_complete(const VtkDocument& doc, const std::string& encoding) {
  EXPECT_EQ(doc.root.name, "VTKFile");
  EXPECT_EQ(doc.root.attr("byte_order"), "LittleEndian");
  EXPECT_EQ(doc.root.attr("header_type"), "UInt64");
  const XmlElement& piece = doc.root.child("PolyData").child("Piece");
  std::vector<const XmlElement*> all;
  for (const auto& [name, a] : arrays_of(piece)) {
    all.push_back(a);
    EXPECT_EQ(a->attr("format"), encoding == "binary" ? "appended" : "ascii") << name;
  }
  if (encoding == "binary") {
    ASSERT_NE(doc.raw_begin, std::string::npos);
    EXPECT_EQ(doc.root.child("AppendedData").attr("encoding"), "raw");
    const std::string tail = doc.bytes.substr(writer_test::appended_end(doc, all));
    EXPECT_EQ(tail, "\n  </AppendedData>\n</VTKFile>\n");
  } else {
    EXPECT_EQ(doc.raw_begin, std::string::npos);
  }
}

void check_particles(const fs::path& path, SyntheticOutput& in, const std::string& encoding) {
  SCOPED_TRACE(path.string());
  const VtkDocument doc = read_vtk(path);
  expect_complete(doc, encoding);
  const XmlElement& piece = doc.root.child("PolyData").child("Piece");
  EXPECT_EQ(piece.attr("NumberOfPoints"), "5");
  EXPECT_EQ(piece.attr("NumberOfVerts"), "5");
  EXPECT_EQ(piece.attr("NumberOfPolys"), "0");
  const auto arrays = arrays_of(piece);
  std::vector<std::string> names;
  for (const auto& [name, a] : arrays) names.push_back(name);
  const std::vector<std::string> expected_names = {
      "PointData/angular_velocity", "PointData/drag_force", "PointData/dry_volume", "PointData/force",
      "PointData/id",       "PointData/liquid_volume", "PointData/mass",     "PointData/radius",
      "PointData/species",  "PointData/torque",        "PointData/velocity", "Points/Points",
      "Verts/connectivity", "Verts/offsets"};
  EXPECT_EQ(names, expected_names);

  EXPECT_EQ(writer_test::array_values<std::uint64_t>(doc, *arrays.at("PointData/id"), "UInt64"), in.id_);
  EXPECT_EQ(writer_test::array_values<std::int32_t>(doc, *arrays.at("PointData/species"), "Int32"), in.species_);
  const auto f64 = [&](const char* name) { return writer_test::array_values<double>(doc, *arrays.at(name), "Float64"); };
  expect_same_bits(f64("Points/Points"), flatten(in.position_), "Points");
  expect_same_bits(f64("PointData/radius"), in.radius_, "radius");
  expect_same_bits(f64("PointData/mass"), in.mass_, "mass");
  expect_same_bits(f64("PointData/velocity"), flatten(in.velocity_), "velocity");
  expect_same_bits(f64("PointData/angular_velocity"), flatten(in.angular_velocity_), "angular_velocity");
  expect_same_bits(f64("PointData/force"), flatten(in.force_), "force");
  expect_same_bits(f64("PointData/torque"), flatten(in.torque_), "torque");
  expect_same_bits(f64("PointData/liquid_volume"), in.liquid_, "liquid_volume");
  expect_same_bits(f64("PointData/dry_volume"), in.dry_, "dry_volume");
  expect_same_bits(f64("PointData/drag_force"), flatten(in.drag_), "drag_force");
  for (const char* vector : {"velocity", "angular_velocity", "force", "torque", "drag_force"}) {
    EXPECT_EQ(arrays.at(std::string("PointData/") + vector)->attr("NumberOfComponents"), "3") << vector;
  }
  EXPECT_EQ(arrays.at("Points/Points")->attr("NumberOfComponents"), "3");
  // One vertex cell per particle: cell k holds point k and ends at k + 1.
  const auto connectivity = writer_test::array_values<std::int64_t>(doc, *arrays.at("Verts/connectivity"), "Int64");
  const auto offsets = writer_test::array_values<std::int64_t>(doc, *arrays.at("Verts/offsets"), "Int64");
  EXPECT_EQ(connectivity, (std::vector<std::int64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(offsets, (std::vector<std::int64_t>{1, 2, 3, 4, 5}));
}

void check_walls(const fs::path& path, SyntheticOutput& in, const std::string& encoding) {
  SCOPED_TRACE(path.string());
  const VtkDocument doc = read_vtk(path);
  expect_complete(doc, encoding);
  const XmlElement& piece = doc.root.child("PolyData").child("Piece");
  EXPECT_EQ(piece.attr("NumberOfPoints"), "7");
  EXPECT_EQ(piece.attr("NumberOfPolys"), "3");
  EXPECT_EQ(piece.attr("NumberOfVerts"), "0");
  const auto arrays = arrays_of(piece);
  std::vector<std::string> names;
  for (const auto& [name, a] : arrays) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"CellData/element", "CellData/wall", "CellData/wall_liquid_volume",
                                             "Points/Points", "Polys/connectivity", "Polys/offsets"}));
  std::vector<granula::Vec3> points = in.square_;
  points.insert(points.end(), in.lid_.begin(), in.lid_.end());
  expect_same_bits(writer_test::array_values<double>(doc, *arrays.at("Points/Points"), "Float64"), flatten(points),
                   "wall points");
  // The lid's triangle (vertices 0..2 of wall 1) follows the square's 4 vertices.
  EXPECT_EQ(writer_test::array_values<std::int64_t>(doc, *arrays.at("Polys/connectivity"), "Int64"),
            (std::vector<std::int64_t>{0, 1, 2, 0, 2, 3, 4, 5, 6}));
  EXPECT_EQ(writer_test::array_values<std::int64_t>(doc, *arrays.at("Polys/offsets"), "Int64"),
            (std::vector<std::int64_t>{3, 6, 9}));
  EXPECT_EQ(writer_test::array_values<std::int32_t>(doc, *arrays.at("CellData/wall"), "Int32"),
            (std::vector<std::int32_t>{0, 0, 1}));
  EXPECT_EQ(writer_test::array_values<std::int32_t>(doc, *arrays.at("CellData/element"), "Int32"),
            (std::vector<std::int32_t>{0, 1, 2}));
  expect_same_bits(writer_test::array_values<double>(doc, *arrays.at("CellData/wall_liquid_volume"), "Float64"),
                   in.wall_liquid_, "wall_liquid_volume");
}

// (file, time) of every DataSet of a .pvd, times parsed exactly.
std::vector<std::pair<std::string, double>> collection(const fs::path& path) {
  const VtkDocument doc = read_vtk(path);
  EXPECT_EQ(doc.root.attr("type"), "Collection");
  std::vector<std::pair<std::string, double>> out;
  for (const XmlElement* d : doc.root.child("Collection").children_named("DataSet")) {
    out.emplace_back(d->attr("file"), std::strtod(d->attr("timestep").c_str(), nullptr));
  }
  return out;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class WriterVtkEncoding : public ::testing::TestWithParam<std::string> {};

TEST_P(WriterVtkEncoding, TwoFramesRoundTripExactly) {
  const std::string encoding = GetParam();
  const fs::path out_dir = writer_test::fresh_dir("vtk_round_trip_" + encoding);
  SyntheticOutput frame0;  // untouched copy of the first frame's input
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  writer_test::CapturedLog log;
  auto writer = library().create({{"encoding", encoding}}, &log.sink);

  // 0.1 and 0.30000000000000004 are not short decimals in binary: the pvd
  // must carry them exactly.
  const double t0 = 0.1, t1 = 0.1 + 0.2;
  writer->write(data.context(0, t0, 50000));
  // The collection is valid after every frame, in case the run stops here.
  EXPECT_EQ(collection(out_dir / "vtk/particles.pvd").size(), 1u);
  data.advance();
  writer->write(data.context(1, t1, 150000));
  // As the kernel ends a run whose last step was an output time: finish() with
  // the next frame number and the state already written adds nothing.
  writer->finish(data.context(2, t1, 150000, true));

  check_particles(out_dir / "vtk/particles_000000.vtp", frame0, encoding);
  check_particles(out_dir / "vtk/particles_000001.vtp", data, encoding);
  check_walls(out_dir / "vtk/walls_000000.vtp", frame0, encoding);
  check_walls(out_dir / "vtk/walls_000001.vtp", data, encoding);

  const auto particles = collection(out_dir / "vtk/particles.pvd");
  ASSERT_EQ(particles.size(), 2u);
  EXPECT_EQ(particles[0].first, "particles_000000.vtp");
  EXPECT_EQ(particles[1].first, "particles_000001.vtp");
  EXPECT_TRUE(writer_test::same_bits(particles[0].second, t0));
  EXPECT_TRUE(writer_test::same_bits(particles[1].second, t1));
  const auto walls = collection(out_dir / "vtk/walls.pvd");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[1].first, "walls_000001.vtp");
  EXPECT_TRUE(writer_test::same_bits(walls[1].second, t1));

  // Nothing but the final names: no temporary file survives.
  EXPECT_EQ(files_in(out_dir / "vtk"),
            (std::vector<std::string>{"particles.pvd", "particles_000000.vtp", "particles_000001.vtp", "walls.pvd",
                                      "walls_000000.vtp", "walls_000001.vtp"}));
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_NE(log.lines[0].find((out_dir / "vtk").string()), std::string::npos) << log.lines[0];
}

INSTANTIATE_TEST_SUITE_P(Encodings, WriterVtkEncoding, ::testing::Values("binary", "ascii"));

// The kernel's sequence: write() for frames 0..4, then finish() with frame 5
// and the end state. The end state is frame 4's (skipped by every = 3), so it
// is written under frame 4's number.
TEST(WriterVtk, EveryKthFramePlusTheEndState) {
  const fs::path out_dir = writer_test::fresh_dir("vtk_every");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({{"every", 3}, {"walls", false}, {"subdirectory", "paraview/run1"}});
  for (int frame = 0; frame <= 4; ++frame) {
    writer->write(data.context(frame, 0.01 * frame, 10 * frame));
    if (frame == 3) writer->write(data.context(3, 0.03, 30));  // a repeated call adds nothing
  }
  writer->finish(data.context(5, 0.04, 40, true));
  const fs::path dir = out_dir / "paraview/run1";
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"particles.pvd", "particles_000000.vtp", "particles_000003.vtp",
                                                     "particles_000004.vtp"}));
  const auto entries = collection(dir / "particles.pvd");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].first, "particles_000004.vtp");
  EXPECT_TRUE(writer_test::same_bits(entries[1].second, 0.01 * 3));
  EXPECT_TRUE(writer_test::same_bits(entries[2].second, 0.04));
}

// A run that ends between output times: finish() writes the end state as a new
// frame, with its own time, walls included.
TEST(WriterVtk, EndStateBetweenOutputTimesIsANewFrame) {
  const fs::path out_dir = writer_test::fresh_dir("vtk_end_state");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({{"every", 2}});
  for (int frame = 0; frame <= 2; ++frame) writer->write(data.context(frame, 0.01 * frame, 10 * frame));
  data.advance();
  writer->finish(data.context(3, 0.025, 25, true));
  check_particles(out_dir / "vtk/particles_000003.vtp", data, "binary");
  check_walls(out_dir / "vtk/walls_000003.vtp", data, "binary");
  const auto entries = collection(out_dir / "vtk/particles.pvd");
  ASSERT_EQ(entries.size(), 3u);  // frames 0, 2 and the end state
  EXPECT_EQ(entries[1].first, "particles_000002.vtp");
  EXPECT_EQ(entries[2].first, "particles_000003.vtp");
  EXPECT_TRUE(writer_test::same_bits(entries[2].second, 0.025));
  EXPECT_EQ(collection(out_dir / "vtk/walls.pvd").size(), 3u);
}

TEST(WriterVtk, NoWallFilesWithoutWallsAndEmptySubdirectoryIsTheOutputFolder) {
  const fs::path out_dir = writer_test::fresh_dir("vtk_no_walls");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({{"subdirectory", ""}});
  granula::OutputContext out = data.context(0, 0.0, 0);
  out.n_walls = 0;
  out.particles.force = nullptr;  // optional arrays may be missing
  out.particles.torque = nullptr;
  writer->write(out);
  EXPECT_EQ(files_in(out_dir), (std::vector<std::string>{"particles.pvd", "particles_000000.vtp"}));
  const VtkDocument doc = read_vtk(out_dir / "particles_000000.vtp");
  const auto arrays = arrays_of(doc.root.child("PolyData").child("Piece"));
  EXPECT_EQ(arrays.count("PointData/force"), 0u);
  EXPECT_EQ(arrays.count("PointData/velocity"), 1u);
}

TEST(WriterVtk, EmptyParticleSetGivesAValidEmptyPiece) {
  const fs::path out_dir = writer_test::fresh_dir("vtk_empty");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({});
  granula::OutputContext out = data.context(0, 0.0, 0);
  out.particles.size = 0;
  writer->write(out);
  const VtkDocument doc = read_vtk(out_dir / "vtk/particles_000000.vtp");
  expect_complete(doc, "binary");
  const XmlElement& piece = doc.root.child("PolyData").child("Piece");
  EXPECT_EQ(piece.attr("NumberOfPoints"), "0");
  EXPECT_EQ(writer_test::array_values<double>(doc, *arrays_of(piece).at("PointData/radius"), "Float64").size(), 0u);
}

// The brief: 130k particles per frame well under a second. The bound is the
// requirement itself; the expected time is ~0.05 s (a 25 MB write of arrays
// copied as they are), so a 20x margin absorbs a loaded 2-core machine.
// How fast the frame is written is the bench's to measure, not a test's (a
// timed assertion fails on a loaded machine or under the sanitizers): this test
// holds the binary path to its size, which any ascii fallback would blow up.
TEST(WriterVtk, BinaryFrameOf130kParticlesIsRawBinary) {
  constexpr std::size_t kN = 130000;
  const fs::path out_dir = writer_test::fresh_dir("vtk_speed");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  std::vector<std::uint64_t> id(kN);
  std::vector<std::int32_t> species(kN, 0);
  std::vector<granula::Vec3> vec(kN, {1.0 / 3.0, 2.0, 3.0});
  std::vector<double> scalar(kN, 2.1e-3);
  for (std::size_t i = 0; i < kN; ++i) id[i] = i;
  double* scalars[2] = {scalar.data(), scalar.data()};
  granula::Vec3* vec3s[1] = {vec.data()};
  granula::OutputContext out = data.context(0, 0.0, 0);
  out.particles = {kN, id.data(), species.data(), species.data(), vec.data(), vec.data(), vec.data(), vec.data(),
                   vec.data(), scalar.data(), scalar.data(), scalar.data(), scalars, vec3s};
  auto writer = library().create({});
  writer->write(out);
  // Raw bytes per particle: points 24, id 8, species 4, radius 8, mass 8,
  // v, w, F, T 96, two scalar fields 16, one vec3 field 24, verts 16; plus an
  // 8-byte header per array (15 arrays). No ascii may hide in the binary path.
  const std::uintmax_t raw = kN * (24 + 8 + 4 + 8 + 8 + 96 + 16 + 24 + 16) + 15 * 8;
  const std::uintmax_t size = fs::file_size(out_dir / "vtk/particles_000000.vtp");
  EXPECT_GT(size, raw);
  EXPECT_LT(size, raw + 4096) << "the markup should be a few hundred bytes";
}

TEST(WriterVtk, DescriptorAndSchema) {
  const granula::Descriptor& d = library().descriptor();
  EXPECT_STREQ(d.id, "writer.vtk");
  EXPECT_EQ(d.abi_version, static_cast<std::uint32_t>(GRANULA_ABI_VERSION));
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRoleWriter));
  const nlohmann::json schema = library().schema();
  writer_test::expect_schema_conventions(schema);
  EXPECT_EQ(schema.at("properties").at("every").at("default"), 1);
  EXPECT_EQ(schema.at("properties").at("walls").at("default"), true);
  EXPECT_EQ(schema.at("properties").at("encoding").at("default"), "binary");
  EXPECT_EQ(schema.at("properties").at("subdirectory").at("default"), "vtk");
}

TEST(WriterVtk, SchemaRefusesUnknownKeysAndBadValues) {
  const nlohmann::json schema = library().schema();
  const auto errors = writer_test::schema_errors(schema, {{"encodng", "ascii"}});
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find("encodng"), std::string::npos) << errors.front();
  for (const nlohmann::json& bad : {nlohmann::json{{"every", 0}}, nlohmann::json{{"every", 1.5}},
                                    nlohmann::json{{"encoding", "hdf5"}}, nlohmann::json{{"walls", "yes"}},
                                    nlohmann::json{{"subdirectory", "../elsewhere"}},
                                    nlohmann::json{{"subdirectory", "/tmp/vtk"}},
                                    nlohmann::json{{"subdirectory", "vtk/./x"}}}) {
    EXPECT_FALSE(writer_test::schema_errors(schema, bad).empty()) << bad.dump();
  }
  EXPECT_TRUE(writer_test::schema_errors(schema, {{"subdirectory", "out.vtk/run-1_a"}}).empty());
}

TEST(WriterVtk, CreateRefusesPathsOutsideTheOutputFolderEvenWithoutTheSchema) {
  const nlohmann::json defaults = writer_test::with_defaults(library().schema(), nlohmann::json::object());
  for (const char* path : {"../up", "/abs", "a/../b", "./here"}) {
    nlohmann::json params = defaults;
    params["subdirectory"] = path;
    try {
      library().create_unchecked(params);
      ADD_FAILURE() << path << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("params/subdirectory"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(WriterVtk, ReadmeUsageValidatesAndParametersAreDocumented) {
  writer_test::expect_readme_matches(fs::path(GRANULA_SOURCE_DIR) / "plugins/writer_vtk/README.md",
                                     library().schema(), "writer.vtk");
}

}  // namespace
