// SPDX-License-Identifier: MIT
// Particle CSV reader: good files and each kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fill_checks.hpp"
#include "generate/particle_csv.hpp"

namespace granula::kernel {
namespace {

using test::contains;

CsvReadOptions options() {
  CsvReadOptions o;
  o.species_names = {"pellet", "droplet"};
  o.default_species = 0;
  o.default_radius = 2.1e-3;
  o.allowed_fields = {"liquid_volume", "dry_volume"};
  return o;
}

ParticleRecords parse(const std::string& text, const CsvReadOptions& o = options()) {
  std::istringstream in(text);
  return parse_particle_csv(in, "particles.csv", o);
}

// The error message for a bad file ("no error" if it parses).
std::string error_of(const std::string& text, const CsvReadOptions& o = options()) {
  try {
    parse(text, o);
  } catch (const ParticleInputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParticleCsv, ReadsEveryKindOfColumn) {
  const ParticleRecords p = parse(
      "# exported by hand\n"
      "\n"
      "id, species, x, y, z, radius, vx, vy, vz, wx, wy, wz, liquid_volume\r\n"
      "7, droplet, 0.1, -0.2, 3e-2, 1.5e-3, 1, 2, 3, 4, 5, 6, 1e-9\r\n"
      "# a comment between rows\n"
      "   \n"
      "3,pellet,+1,2,3,0.002,0,0,-1,0,0,0,0\n");
  ASSERT_EQ(p.size(), 2u);
  ASSERT_TRUE(p.consistent());
  EXPECT_EQ(p.id[0], 7u);
  EXPECT_EQ(p.species[0], 1);
  EXPECT_EQ(p.position[0].x, 0.1);
  EXPECT_EQ(p.position[0].y, -0.2);
  EXPECT_EQ(p.position[0].z, 3e-2);
  EXPECT_EQ(p.radius[0], 1.5e-3);
  EXPECT_EQ(p.velocity[0].y, 2.0);
  EXPECT_EQ(p.angular_velocity[0].z, 6.0);
  ASSERT_EQ(p.field_names, std::vector<std::string>{"liquid_volume"});
  EXPECT_EQ(p.field_values[0][0], 1e-9);
  EXPECT_EQ(p.id[1], 3u);
  EXPECT_EQ(p.species[1], 0);
  EXPECT_EQ(p.position[1].x, 1.0);
  EXPECT_EQ(p.velocity[1].z, -1.0);
  EXPECT_EQ(p.field_values[0][1], 0.0);
}

TEST(ParticleCsv, MinimalFileTakesTheDefaults) {
  CsvReadOptions o = options();
  o.default_species = 1;
  o.first_id = 50;
  const ParticleRecords p = parse("z,y,x\n1,2,3\n4,5,6\n", o);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.position[0].x, 3.0);  // columns in any order
  EXPECT_EQ(p.position[0].z, 1.0);
  EXPECT_EQ(p.id[0], 50u);
  EXPECT_EQ(p.id[1], 51u);
  EXPECT_EQ(p.species[1], 1);
  EXPECT_EQ(p.radius[1], 2.1e-3);
  EXPECT_EQ(norm2(p.velocity[1]), 0.0);
  EXPECT_TRUE(p.field_names.empty());
}

// granula's own output (particles_final.csv, granula/particle_csv.hpp): every
// column it writes reads back; the derived mass is checked, not taken.
TEST(ParticleCsv, ReadsGranulasOwnOutputColumns) {
  CsvReadOptions o = options();
  o.allowed_vec3_fields = {"film_normal"};
  const std::string header =
      "id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,mass,liquid_volume,film_normal_x,film_normal_y,film_normal_z\n";
  const ParticleRecords p = parse(header + "7,droplet,1,2,3,4,5,6,7,8,9,0.001,0.5,1e-9,0.25,-0.5,1\n", o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.id[0], 7u);
  EXPECT_EQ(p.species[0], 1);
  EXPECT_EQ(p.radius[0], 0.001);
  EXPECT_EQ(p.angular_velocity[0].z, 9.0);
  ASSERT_EQ(p.field_names, std::vector<std::string>{"liquid_volume"});
  EXPECT_EQ(p.field_values[0][0], 1e-9);
  ASSERT_EQ(p.vec3_names, std::vector<std::string>{"film_normal"});
  EXPECT_EQ(p.vec3_values[0][0].x, 0.25);
  EXPECT_EQ(p.vec3_values[0][0].y, -0.5);
  EXPECT_EQ(p.vec3_values[0][0].z, 1.0);
  EXPECT_EQ(p.line, std::vector<std::size_t>{2});

  // The mass must be the kernel's (density x volume) where that is known.
  o.expected_mass = [](std::int32_t, double r) { return 1000.0 * r; };
  EXPECT_EQ(parse(header + "7,droplet,1,2,3,4,5,6,7,8,9,0.001,1,1e-9,0,0,1\n", o).size(), 1u);
  const std::string e = error_of(header + "# a comment\n7,droplet,1,2,3,4,5,6,7,8,9,0.001,1.5,1e-9,0,0,1\n", o);
  EXPECT_TRUE(contains(e, "particles.csv:3: column 'mass' is 1.5 kg, but the species' material density and the radius "
                          "give 1 kg (relative difference 0.5)"))
      << e;
  // A vec3 field needs all three columns; one no plugin declares is unknown.
  EXPECT_TRUE(contains(error_of("x,y,z,film_normal_x,film_normal_y\n0,0,0,1,2\n", o),
                       "expected columns film_normal_x, film_normal_y, film_normal_z all together or none of them"));
  EXPECT_TRUE(contains(error_of("x,y,z,spin_x\n0,0,0,1\n", o), "unknown column 'spin_x'"));
}

TEST(ParticleCsv, HeaderOnlyGivesNoParticles) { EXPECT_EQ(parse("x,y,z\n").size(), 0u); }

TEST(ParticleCsv, UnknownColumnSuggestsTheClosestKnownName) {
  const std::string e = error_of("x,y,z,liqid_volume\n0,0,0,1\n");
  EXPECT_TRUE(contains(e, "particles.csv:1: unknown column 'liqid_volume': neither the kernel nor a plugin of this "
                         "pipeline declares a particle field of that name; did you mean 'liquid_volume'? known: "))
      << e;
  EXPECT_TRUE(contains(e, "radius")) << e;
  EXPECT_TRUE(contains(e, "dry_volume")) << e;
  // Far from every name: no suggestion.
  EXPECT_FALSE(contains(error_of("x,y,z,temperature\n"), "did you mean"));
}

TEST(ParticleCsv, HeaderProblemsNameTheHeaderLine) {
  EXPECT_TRUE(contains(error_of("# c\nx,y,id\n"), "particles.csv:2: expected required column 'z', found columns: x, y, id"));
  EXPECT_TRUE(contains(error_of("x,y,z,x\n"), "particles.csv:1: column 'x' appears twice (columns 1 and 4)"));
  EXPECT_TRUE(contains(error_of("x,,y,z\n"), "particles.csv:1: expected a column name in column 2"));
  EXPECT_TRUE(contains(error_of("x,y,z,vx,vz\n"),
                       "particles.csv:1: expected columns vx, vy, vz all together or none of them, found vx, vz without vy"));
  EXPECT_TRUE(contains(error_of("x,y,z,wz\n"), "found wz without wx, wy"));
  CsvReadOptions no_radius = options();
  no_radius.default_radius.reset();
  EXPECT_TRUE(contains(error_of("x,y,z\n1,2,3\n", no_radius),
                       "particles.csv:1: expected a 'radius' column or a default radius"));
  EXPECT_EQ(parse("x,y,z,radius\n1,2,3,0.1\n", no_radius).radius[0], 0.1);
  no_radius.default_radius = 0.0;  // "none", as a polydisperse species passes it
  EXPECT_TRUE(contains(error_of("x,y,z\n1,2,3\n", no_radius), "expected a 'radius' column or a default radius"));
  EXPECT_TRUE(contains(error_of("# only a comment\n\n"), "particles.csv: expected a header row"));
}

TEST(ParticleCsv, BadValuesNameTheLineAndColumn) {
  const std::string head = "id,species,x,y,z,radius,liquid_volume\n";
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,0.001,0\n2,pellet,0,abc,0,0.001,0\n"),
            "particles.csv:3: expected a number in column 'y', found 'abc'");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,0.001,0\n\n# gap\n2,pellet,0,0,0,0.001\n"),
            "particles.csv:5: expected 7 columns (as in the header on line 1), found 6");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,nan,0.001,0\n"),
            "particles.csv:2: expected a finite number in column 'z', found 'nan'");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,0.001,inf\n"),
            "particles.csv:2: expected a finite number in column 'liquid_volume', found 'inf'");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,0,0\n"), "particles.csv:2: expected a radius > 0, found 0");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,-0.002,0\n"), "particles.csv:2: expected a radius > 0, found -0.002");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,,0.001,0\n"),
            "particles.csv:2: expected a number in column 'z', found an empty value");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,0.001,0\n4,pellet,0,0,0,0.001,0\n1,pellet,1,1,1,0.001,0\n"),
            "particles.csv:4: duplicate id 1 (first on line 2)");
  EXPECT_EQ(error_of(head + "1.5,pellet,0,0,0,0.001,0\n"),
            "particles.csv:2: expected a non-negative integer in column 'id', found '1.5'");
  EXPECT_EQ(error_of(head + "-3,pellet,0,0,0,0.001,0\n"),
            "particles.csv:2: expected a non-negative integer in column 'id', found '-3'");
  EXPECT_EQ(error_of(head + "1,pelet,0,0,0,0.001,0\n"),
            "particles.csv:2: unknown species 'pelet'; did you mean 'pellet'? known: pellet, droplet");
  EXPECT_EQ(error_of(head + "1,0.5,0,0,0,0.001,0\n"),
            "particles.csv:2: unknown species '0.5'; known: pellet, droplet");
  EXPECT_EQ(error_of(head + "1,pellet,0,0,0,1mm,0\n"),
            "particles.csv:2: expected a number in column 'radius', found '1mm'");
}

TEST(ParticleCsv, ReadsAFileAndNamesItInErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "granula_generate_csv_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.csv", bad = dir / "bad.csv";
  std::ofstream(good) << "x,y,z,radius\n0,0,0,0.5\n1,1,1,0.25\n";
  std::ofstream(bad) << "x,y,z\n0,0\n";
  const ParticleRecords p = read_particle_csv(good, options());
  EXPECT_EQ(p.size(), 2u);
  EXPECT_EQ(p.radius[1], 0.25);
  try {
    read_particle_csv(bad, options());
    FAIL() << "expected an error";
  } catch (const ParticleInputError& e) {
    EXPECT_EQ(e.source(), bad.string());
    EXPECT_EQ(e.line(), 2u);
    EXPECT_TRUE(contains(e.what(), bad.string() + ":2: expected 3 columns")) << e.what();
  }
  try {
    read_particle_csv(dir / "missing.csv", options());
    FAIL() << "expected an error";
  } catch (const ParticleInputError& e) {
    EXPECT_TRUE(contains(e.what(), "missing.csv: no such file (expected a particle CSV file)")) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace granula::kernel
