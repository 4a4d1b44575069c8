// SPDX-License-Identifier: MIT
// LAMMPS data reader: files in the benchmark generator's format, optional
// sections and each kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "fill_checks.hpp"
#include "generate/lammps_data.hpp"

namespace granula::kernel {
namespace {

using test::contains;

constexpr double kD = 4.2e-3, kRho = 2922.0, kS = 1.1 * kD;

// A box scene written exactly as bench/scenes/gen_scene.py's write_data does
// (same header lines, same number formats): m x m sites per layer, spacing
// 1.1 d, layers 0.75 d apart from z = 0.55 d, odd layers shifted by S/2.
std::string generator_style_scene(int m, int layers, std::size_t& count, double& box_edge) {
  std::string atoms;
  count = 0;
  for (int iz = 0; iz < layers; ++iz) {
    const double shift = iz % 2 ? 1.0 : 0.5;
    const int n = iz % 2 ? m - 1 : m;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        ++count;
        atoms += fmt::format("{} 1 {:.6g} {:.6g} {:.8f} {:.8f} {:.8f}\n", count, kD, kRho, (i + shift) * kS,
                             (j + shift) * kS, 0.55 * kD + iz * 0.75 * kD);
      }
    }
  }
  box_edge = m * kS;
  return fmt::format("box settling scene: {} spheres, L={:.6f} m\n\n{} atoms\n1 atom types\n\n"
                     "{:.6f} {:.6f} xlo xhi\n{:.6f} {:.6f} ylo yhi\n{:.6f} {:.6f} zlo zhi\n\nAtoms\n\n",
                     count, box_edge, count, -0.001, box_edge + 0.001, -0.001, box_edge + 0.001, -0.001, 0.101) +
         atoms;
}

LammpsData parse(const std::string& text, std::int32_t species = 0) {
  std::istringstream in(text);
  return parse_lammps_data(in, "scene.data", LammpsReadOptions{species, std::nullopt});
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ParticleInputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader =
    "three spheres\n\n3 atoms\n2 atom types\n\n-1 1 xlo xhi\n-1 1 ylo yhi\n0 2 zlo zhi\n\n";
const std::string kAtoms =
    "Atoms # sphere\n\n"
    "1 1 0.004 2922 0.0 0.0 0.5\n"
    "5 2 0.002 1000 -0.5 0.25 1.0\n"
    "3 1 0.004 2922 0.5 -0.25 1.5\n";

TEST(LammpsData, ReadsAGeneratorStyleScene) {
  std::size_t count = 0;
  double edge = 0.0;
  const LammpsData d = parse(generator_style_scene(12, 4, count, edge), 2);
  ASSERT_EQ(count, 12u * 12 + 11 * 11 + 12 * 12 + 11 * 11);
  const ParticleRecords& p = d.particles;
  ASSERT_EQ(p.size(), count);
  ASSERT_TRUE(p.consistent());
  EXPECT_EQ(d.title, fmt::format("box settling scene: {} spheres, L={:.6f} m", count, edge));
  EXPECT_EQ(d.atom_types, 1);
  EXPECT_EQ(d.box_min.x, -0.001);
  EXPECT_DOUBLE_EQ(d.box_max.y, std::stod(fmt::format("{:.6f}", edge + 0.001)));
  EXPECT_EQ(d.box_max.z, 0.101);
  // Particle 145 is the first of layer 1: (S, S, 0.55 d + 0.75 d), printed with
  // 8 decimals, so within 5e-9 m of the exact value.
  EXPECT_EQ(p.id[144], 145u);
  EXPECT_NEAR(p.position[144].x, kS, 5e-9);
  EXPECT_NEAR(p.position[144].z, 1.3 * kD, 5e-9);
  EXPECT_EQ(p.radius[144], kD / 2);  // "0.0042" parses to the double nearest 4.2e-3
  EXPECT_EQ(p.species[144], 2);
  EXPECT_EQ(d.type[144], 1);
  EXPECT_EQ(d.density[144], kRho);
  EXPECT_EQ(norm2(p.velocity[144]), 0.0);
}

TEST(LammpsData, ReadsTypesVelocitiesImageFlagsAndMasses) {
  const LammpsData d = parse(kHeader + "Masses\n\n1 1.0\n2 2.0\n\n" +
                             "Atoms # granular\n\n"
                             "1 1 0.004 2922 0.0 0.0 0.5 0 0 0\n"
                             "5 2 0.002 1000 -0.5 0.25 1.0 0 1 0\n"
                             "3 1 0.004 2922 0.5 -0.25 1.5 0 0 0\n"
                             "\nVelocities\n\n"
                             "3 1 2 3 4 5 6\n"
                             "1 -1 0 0\n"
                             "5 0 0 0.5 0 0 0\n");
  const ParticleRecords& p = d.particles;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.id[1], 5u);
  EXPECT_EQ(d.type[1], 2);
  EXPECT_EQ(d.density[1], 1000.0);
  EXPECT_EQ(p.radius[1], 0.001);
  EXPECT_EQ(p.position[1].y, 0.25);
  EXPECT_EQ(p.velocity[2].z, 3.0);  // id 3 is the third atom
  EXPECT_EQ(p.angular_velocity[2].x, 4.0);
  EXPECT_EQ(p.velocity[0].x, -1.0);
  EXPECT_EQ(norm2(p.angular_velocity[0]), 0.0);
  EXPECT_EQ(p.velocity[1].z, 0.5);
}

TEST(LammpsData, FirstIdShiftsIdsKeepingTheirDifferences) {
  // File ids 1, 5, 3; first_id 101 shifts them by 100.
  std::istringstream in(kHeader + kAtoms);
  const LammpsData d = parse_lammps_data(in, "scene.data", LammpsReadOptions{0, 101});
  EXPECT_EQ(d.particles.id, (std::vector<std::uint64_t>{101, 105, 103}));
  EXPECT_EQ(parse(kHeader + kAtoms).particles.id, (std::vector<std::uint64_t>{1, 5, 3}));
}

TEST(LammpsData, ZeroCountsAndCommentsInTheHeaderAreFine) {
  const LammpsData d =
      parse("title\n3 atoms # three\n0 bonds\n2 atom types\n0 extra bond per atom\n-1 1 xlo xhi\n-1 1 ylo yhi\n"
            "0 2 zlo zhi\n" + kAtoms);
  EXPECT_EQ(d.particles.size(), 3u);
}

TEST(LammpsData, HeaderProblemsNameTheLine) {
  EXPECT_EQ(error_of(""), "scene.data: expected a LAMMPS data file (a title line, then the header), found an empty file");
  EXPECT_EQ(error_of("t\n3 atoms\n2 atom types\n-1 1 xlo xhi\n0 2 zlo zhi\n" + kAtoms),
            "scene.data:6: expected the box bounds line '<lo> <hi> ylo yhi' in the header, found none");
  EXPECT_EQ(error_of("t\n3 atoms\n-1 1 xlo xhi\n-1 1 ylo yhi\n0 2 zlo zhi\n" + kAtoms),
            "scene.data:6: expected an 'N atom types' header line, found none");
  EXPECT_EQ(error_of("t\n3 atoms\n2 atom types\n1 -1 xlo xhi\n"), "scene.data:4: expected xhi > xlo, found 1 and -1");
  EXPECT_EQ(error_of("t\n3 atoms\n2 atom types\n-1 1 xlo xhi\n-1 1 ylo yhi\n0 2 zlo zhi\n0 0 0 xy xz yz\n"),
            "scene.data:7: expected an orthogonal box, found triclinic tilt factors (xy xz yz), which granula does not read");
  EXPECT_EQ(error_of("t\n3 atoms\n4 bonds\n"),
            "scene.data:3: unsupported header line '4 bonds'; granula reads 'N atoms', 'N atom types' and the box "
            "bounds (other counts must be 0)");
  EXPECT_EQ(error_of("t\nthree atoms\n"), "scene.data:2: unsupported section 'three atoms'; granula reads Atoms and "
                                          "Velocities (and skips Masses)");
  EXPECT_EQ(error_of(kHeader), "scene.data:9: expected an Atoms section for the 3 atoms of the header (line 3), found none");
}

TEST(LammpsData, AtomRowProblemsNameTheLine) {
  const auto atoms = [](const std::string& rows) { return kHeader + "Atoms\n\n" + rows; };
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 0 0.5\n2 1 0.004 2922 0 0 1\n")),
            "scene.data: expected 3 rows in the Atoms section (line 10), found 2 before the end of the file");
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 0 0.5\n2 1 0.004 2922 0 0 1\n\nVelocities\n\n1 0 0 0\n")),
            "scene.data:15: expected 3 rows in the Atoms section (line 10), found 2 before 'Velocities'");
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 0\n")),
            "scene.data:12: expected 7 values (id type diameter density x y z) or 10 (with image flags), found 6");
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 zero 0.5\n")), "scene.data:12: expected a number for y, found 'zero'");
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 0 nan\n")), "scene.data:12: expected a finite number for z, found 'nan'");
  EXPECT_EQ(error_of(atoms("1 3 0.004 2922 0 0 0.5\n")),
            "scene.data:12: expected an atom type in 1..2 (the header's atom types), found 3");
  EXPECT_EQ(error_of(atoms("1 1.5 0.004 2922 0 0 0.5\n")), "scene.data:12: expected an integer for the atom type, found '1.5'");
  EXPECT_EQ(error_of(atoms("0 1 0.004 2922 0 0 0.5\n")), "scene.data:12: expected an atom id >= 1, found 0");
  EXPECT_EQ(error_of(atoms("1 1 0 2922 0 0 0.5\n")), "scene.data:12: expected a diameter > 0, found 0");
  EXPECT_EQ(error_of(atoms("1 1 0.004 -1 0 0 0.5\n")), "scene.data:12: expected a density > 0, found -1");
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 0 2.5\n")),
            "scene.data:12: expected the atom inside the box, found z = 2.5 outside [0, 2]");
  EXPECT_EQ(error_of(atoms("1 1 0.004 2922 0 0 0.5\n2 1 0.004 2922 0 0 1\n1 1 0.004 2922 0 0 1.5\n")),
            "scene.data:14: duplicate atom id 1 (first on line 12)");
  EXPECT_EQ(error_of(kHeader + "Atoms # atomic\n\n1 1 0 0 0\n"),
            "scene.data:10: expected atom style sphere or granular (id type diameter density x y z), found atom style "
            "'atomic'");
  EXPECT_EQ(error_of(kHeader + kAtoms + "\nBonds\n\n1 1 1 2\n"),
            "scene.data:16: unsupported section 'Bonds'; granula reads Atoms and Velocities (and skips Masses)");
  EXPECT_EQ(error_of(kHeader + kAtoms + "\nAtoms\n\n"), "scene.data:16: expected one Atoms section, found a second one");
}

TEST(LammpsData, VelocityRowProblemsNameTheLine) {
  const auto velocities = [](const std::string& rows) { return kHeader + kAtoms + "\nVelocities\n\n" + rows; };
  EXPECT_EQ(error_of(velocities("1 0 0 0\n5 0 0 0\n4 0 0 0\n")),
            "scene.data:20: expected the id of an atom, found id 4, which no atom has");
  EXPECT_EQ(error_of(velocities("1 0 0 0\n5 0 0 0\n1 0 0 0\n")),
            "scene.data:20: duplicate velocity for atom 1 (first on line 18)");
  EXPECT_EQ(error_of(velocities("1 0 0 0\n5 0 0\n")),
            "scene.data:19: expected 4 values (id vx vy vz) or 7 (id vx vy vz wx wy wz), found 3");
  EXPECT_EQ(error_of(velocities("1 0 0 0\n5 0 x 0\n")), "scene.data:19: expected a number for vy, found 'x'");
  EXPECT_EQ(error_of(velocities("1 0 0 0\n")),
            "scene.data: expected 3 rows in the Velocities section (line 16), found 1 before the end of the file");
  EXPECT_EQ(error_of(kHeader + "Velocities\n\n1 0 0 0\n"),
            "scene.data:10: expected the Atoms section before the Velocities section");
}

TEST(LammpsData, ReadsAFileAndNamesItInErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "granula_generate_lammps_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.data", bad = dir / "bad.data";
  std::ofstream(good) << kHeader << kAtoms;
  std::ofstream(bad) << kHeader << "Atoms\n\n1 1 0.004 2922 0 0\n";
  EXPECT_EQ(read_lammps_data(good).particles.size(), 3u);
  try {
    read_lammps_data(bad);
    FAIL() << "expected an error";
  } catch (const ParticleInputError& e) {
    EXPECT_EQ(e.source(), bad.string());
    EXPECT_EQ(e.line(), 12u);  // title, 8 header lines, "Atoms", blank, row
  }
  try {
    read_lammps_data(dir / "missing.data");
    FAIL() << "expected an error";
  } catch (const ParticleInputError& e) {
    EXPECT_TRUE(contains(e.what(), "missing.data: no such file (expected a LAMMPS data file)")) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace granula::kernel
