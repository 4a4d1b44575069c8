// SPDX-License-Identifier: MIT
// writer.csv through its built library, and granula/particle_csv.hpp directly.
// Values are parsed back with strtod/strtoull and compared bitwise with the
// input: 17 significant digits round-trip every double (IEEE 754-2008,
// 5.12.2), so exact equality is the tolerance.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "granula/particle_csv.hpp"
#include "writer_fixture.hpp"

namespace {

using writer_test::SyntheticOutput;
namespace fs = std::filesystem;

const writer_test::PluginLibrary& library() {
  static const writer_test::PluginLibrary lib("writer_csv.so");
  return lib;
}

using Table = std::vector<std::vector<std::string>>;

Table read_csv(const fs::path& path) {
  std::istringstream in(writer_test::read_text(path));
  Table rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cols(line);
    for (std::string cell; std::getline(cols, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

double number(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "not a number: " << cell;
  return v;
}

// The column list is the brief's contract, spelled out here rather than taken
// from the implementation.
const std::vector<std::string> kParticleColumns = {
    "id", "species", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "radius", "mass",
    "liquid_volume", "dry_volume", "drag_force_x", "drag_force_y", "drag_force_z"};

void check_particle_table(const fs::path& path, const SyntheticOutput& in) {
  SCOPED_TRACE(path.string());
  const Table rows = read_csv(path);
  ASSERT_EQ(rows.size(), 1 + SyntheticOutput::kParticles);
  EXPECT_EQ(rows[0], kParticleColumns);
  for (std::size_t i = 0; i < SyntheticOutput::kParticles; ++i) {
    const std::vector<std::string>& r = rows[1 + i];
    ASSERT_EQ(r.size(), kParticleColumns.size());
    EXPECT_EQ(std::strtoull(r[0].c_str(), nullptr, 10), in.id_[i]);
    EXPECT_EQ(std::strtol(r[1].c_str(), nullptr, 10), in.species_[i]);
    const std::vector<double> expected = {
        in.position_[i].x, in.position_[i].y, in.position_[i].z, in.velocity_[i].x, in.velocity_[i].y,
        in.velocity_[i].z, in.angular_velocity_[i].x, in.angular_velocity_[i].y, in.angular_velocity_[i].z,
        in.radius_[i], in.mass_[i], in.liquid_[i], in.dry_[i], in.drag_[i].x, in.drag_[i].y, in.drag_[i].z};
    for (std::size_t c = 0; c < expected.size(); ++c) {
      EXPECT_TRUE(writer_test::same_bits(number(r[2 + c]), expected[c]))
          << "particle " << i << " column " << kParticleColumns[2 + c] << ": " << r[2 + c] << " vs " << expected[c];
    }
  }
}

TEST(WriterCsv, ParticleTablesRoundTripExactly) {
  const fs::path out_dir = writer_test::fresh_dir("csv_particles");
  SyntheticOutput frame0;
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create(nlohmann::json::object());
  writer->write(data.context(0, 0.0, 0));
  data.advance();
  writer->write(data.context(1, 0.01, 5000));
  writer->finish(data.context(2, 0.01, 5000, true));  // end state already written: nothing new
  check_particle_table(out_dir / "csv/particles_000000.csv", frame0);
  check_particle_table(out_dir / "csv/particles_000001.csv", data);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out_dir / "csv")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"particles_000000.csv", "particles_000001.csv"})) << "no .tmp left";
}

TEST(WriterCsv, ObservablesSeriesHasAllColumnsByDefaultAndIsCompleteAfterEachRow) {
  const fs::path out_dir = writer_test::fresh_dir("csv_observables_all");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({{"mode", "observables"}});
  const std::vector<double> first = data.observable_values_;
  writer->write(data.context(0, 0.1, 7));
  // Flushed per row: readable while the run goes on.
  EXPECT_EQ(read_csv(out_dir / "observables.csv").size(), 2u);
  data.advance();
  const double t1 = 0.1 + 0.2;
  writer->write(data.context(1, t1, 18446744073709551615ull));
  writer->finish(data.context(2, t1, 18446744073709551615ull, true));

  const Table rows = read_csv(out_dir / "observables.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "time", "mean_speed", "bridge_count", "liquid_on_particles"}));
  EXPECT_EQ(rows[1][0], "7");
  EXPECT_EQ(rows[2][0], "18446744073709551615");  // the full uint64 range
  EXPECT_TRUE(writer_test::same_bits(number(rows[1][1]), 0.1));
  EXPECT_TRUE(writer_test::same_bits(number(rows[2][1]), t1));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(writer_test::same_bits(number(rows[1][2 + k]), first[k])) << k;
    EXPECT_TRUE(writer_test::same_bits(number(rows[2][2 + k]), data.observable_values_[k])) << k;
  }
}

TEST(WriterCsv, SelectedObservablesInTheGivenOrderEveryKthPlusTheLast) {
  const fs::path out_dir = writer_test::fresh_dir("csv_observables_some");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({{"mode", "observables"},
                                   {"file", "series/liquid.csv"},
                                   {"every", 2},
                                   {"columns", nlohmann::json::array({"liquid_on_particles", "mean_speed"})}});
  std::vector<std::vector<double>> written;
  for (int frame = 0; frame <= 3; ++frame) {
    if (frame != 1) written.push_back(data.observable_values_);
    writer->write(data.context(frame, 0.5 * frame, 100 * frame));
    if (frame < 3) data.advance();
  }
  // The kernel's finish(): next frame number, the end state (= frame 3's).
  writer->finish(data.context(4, 1.5, 300, true));
  const Table rows = read_csv(out_dir / "series/liquid.csv");
  ASSERT_EQ(rows.size(), 4u);  // header, frames 0, 2 and the end state
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "time", "liquid_on_particles", "mean_speed"}));
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[2][0], "200");
  EXPECT_EQ(rows[3][0], "300");
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_TRUE(writer_test::same_bits(number(rows[1 + r][2]), written[r][2])) << r;
    EXPECT_TRUE(writer_test::same_bits(number(rows[1 + r][3]), written[r][0])) << r;
  }
}

// A run that ends between output times: finish() adds the end state.
TEST(WriterCsv, EndStateBetweenOutputTimesIsWritten) {
  const fs::path out_dir = writer_test::fresh_dir("csv_end_state");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto tables = library().create(nlohmann::json::object());
  auto series = library().create({{"mode", "observables"}});
  for (auto* w : {tables.get(), series.get()}) w->write(data.context(0, 0.0, 0));
  data.advance();
  for (auto* w : {tables.get(), series.get()}) w->finish(data.context(1, 0.004, 2, true));
  check_particle_table(out_dir / "csv/particles_000001.csv", data);
  const Table rows = read_csv(out_dir / "observables.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2][0], "2");
  EXPECT_TRUE(writer_test::same_bits(number(rows[2][1]), 0.004));
  EXPECT_TRUE(writer_test::same_bits(number(rows[2][2]), data.observable_values_[0]));
}

TEST(WriterCsv, UnknownObservableIsAnErrorListingTheAvailableNames) {
  const fs::path out_dir = writer_test::fresh_dir("csv_unknown");
  SyntheticOutput data;
  data.set_output_dir(out_dir);
  auto writer = library().create({{"mode", "observables"}, {"columns", nlohmann::json::array({"mean_speed", "bridges"})}});
  try {
    writer->write(data.context(0, 0.0, 0));
    FAIL() << "an unknown observable was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("params/columns/1"), std::string::npos) << what;
    EXPECT_NE(what.find("\"bridges\""), std::string::npos) << what;
    EXPECT_NE(what.find("mean_speed, bridge_count, liquid_on_particles"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out_dir / "observables.csv"));
}

TEST(WriterCsv, ColumnsWithParticlesModeAreRefused) {
  try {
    library().create({{"columns", nlohmann::json::array({"mean_speed"})}});
    FAIL() << "columns were accepted in particles mode";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("params/columns"), std::string::npos) << e.what();
  }
}

TEST(WriterCsv, DescriptorSchemaAndReadme) {
  const granula::Descriptor& d = library().descriptor();
  EXPECT_STREQ(d.id, "writer.csv");
  EXPECT_EQ(d.roles, static_cast<std::uint32_t>(granula::kRoleWriter));
  const nlohmann::json schema = library().schema();
  writer_test::expect_schema_conventions(schema);
  const auto& p = schema.at("properties");
  EXPECT_EQ(p.at("file").at("default"), "observables.csv");
  EXPECT_EQ(p.at("columns").at("default"), nlohmann::json::array());
  EXPECT_EQ(p.at("every").at("default"), 1);
  writer_test::expect_readme_matches(fs::path(GRANULA_SOURCE_DIR) / "plugins/writer_csv/README.md", schema,
                                     "writer.csv");
}

TEST(WriterCsv, SchemaRefusesUnknownKeysAndBadValues) {
  const nlohmann::json schema = library().schema();
  const auto errors = writer_test::schema_errors(schema, {{"colums", nlohmann::json::array({"mean_speed"})}});
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find("colums"), std::string::npos) << errors.front();
  for (const nlohmann::json& bad :
       {nlohmann::json{{"mode", "vtk"}}, nlohmann::json{{"every", 0}}, nlohmann::json{{"file", ""}},
        nlohmann::json{{"file", "../observables.csv"}}, nlohmann::json{{"columns", "mean_speed"}},
        nlohmann::json{{"columns", nlohmann::json::array({"a", "a"})}}, nlohmann::json{{"subdirectory", "/abs"}}}) {
    EXPECT_FALSE(writer_test::schema_errors(schema, bad).empty()) << bad.dump();
  }
}

// granula/particle_csv.hpp on its own, as the kernel uses it.
TEST(ParticleCsv, ColumnsHeaderOnlyForNoParticlesAndNullArraysRefused) {
  SyntheticOutput data;
  granula::OutputContext out = data.context(0, 0.0, 0);
  EXPECT_EQ(granula::particle_csv_columns(out), kParticleColumns);

  const fs::path dir = writer_test::fresh_dir("particle_csv");
  out.particles.size = 0;
  out.particles.mass = nullptr;  // not read when there are no rows
  std::FILE* file = std::fopen((dir / "empty.csv").c_str(), "wb");
  ASSERT_NE(file, nullptr);
  granula::write_particle_csv(file, out);
  std::fclose(file);
  EXPECT_EQ(writer_test::read_text(dir / "empty.csv"),
            "id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass,liquid_volume,dry_volume,drag_force_x,drag_force_y,"
            "drag_force_z\n");

  out.particles.size = SyntheticOutput::kParticles;
  file = std::fopen((dir / "null.csv").c_str(), "wb");
  ASSERT_NE(file, nullptr);
  EXPECT_THROW(granula::write_particle_csv(file, out), std::invalid_argument);
  std::fclose(file);
}

// More rows than one 1 MiB block: the blocks must join without a lost or
// doubled byte.
TEST(ParticleCsv, ManyRowsSpanSeveralBlocks) {
  constexpr std::size_t kN = 20000;  // about 6 MB of text
  SyntheticOutput data;
  std::vector<std::uint64_t> id(kN);
  std::vector<std::int32_t> species(kN);
  std::vector<granula::Vec3> x(kN);
  std::vector<double> r(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    id[i] = i;
    species[i] = static_cast<std::int32_t>(i % 3);
    x[i] = {1.0 / (1.0 + static_cast<double>(i)), -static_cast<double>(i) / 3.0, 1e-5 * static_cast<double>(i)};
    r[i] = 1e-3 + 1e-9 * static_cast<double>(i);
  }
  double* scalars[2] = {r.data(), r.data()};
  granula::Vec3* vec3s[1] = {x.data()};
  granula::OutputContext out = data.context(0, 0.0, 0);
  out.particles = {kN, id.data(), species.data(), species.data(), x.data(), x.data(), x.data(), x.data(),
                   x.data(), r.data(), r.data(), r.data(), scalars, vec3s};
  const fs::path dir = writer_test::fresh_dir("particle_csv_many");
  std::FILE* file = std::fopen((dir / "many.csv").c_str(), "wb");
  ASSERT_NE(file, nullptr);
  granula::write_particle_csv(file, out);
  std::fclose(file);
  ASSERT_GT(fs::file_size(dir / "many.csv"), std::uintmax_t{2} << 20);
  const Table rows = read_csv(dir / "many.csv");
  ASSERT_EQ(rows.size(), kN + 1);
  for (std::size_t i = 0; i < kN; i += 997) {
    ASSERT_EQ(rows[1 + i].size(), kParticleColumns.size()) << i;
    EXPECT_EQ(rows[1 + i][0], std::to_string(i));
    EXPECT_TRUE(writer_test::same_bits(number(rows[1 + i][2]), x[i].x)) << i;
    EXPECT_TRUE(writer_test::same_bits(number(rows[1 + i][11]), r[i])) << i;
    EXPECT_TRUE(writer_test::same_bits(number(rows[1 + i][17]), x[i].z)) << i;
  }
  EXPECT_EQ(rows.back()[0], std::to_string(kN - 1));
}

}  // namespace
