// SPDX-License-Identifier: MIT
// gas_common/rz_grid.hpp and rz_field.hpp: the file reader's refusals, bilinear
// interpolation, the rotation into x, y, z, the axis, and clamping.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "gas_common/rz_field.hpp"
#include "gas_common/rz_grid.hpp"
#include "rz_test_files.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
namespace gas = granula::gas;
using gas::RzValues;
using gas::testing::write_text;

// A bilinear field, each component its own a + b r + c z + d r z.
RzValues bilinear(double r, double z) {
  return {1.0 + 2.0 * r - 3.0 * z + 5.0 * r * z, -0.5 + 7.0 * r + 1.5 * z - 4.0 * r * z,
          3.0 - r + 0.25 * z + 9.0 * r * z, 100.0 - 40.0 * r + 20.0 * z + 300.0 * r * z,
          -11.0 + 6.0 * r - 70.0 * z + 80.0 * r * z};
}

// Expects read(file) to throw naming the file, `line` and the text `what`.
void expect_refused(const std::filesystem::path& file, std::size_t line, const std::string& what) {
  try {
    gas::RzGrid::read(file.string());
    ADD_FAILURE() << "accepted " << file;
  } catch (const gas::RzGridError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.line(), line) << message;
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(message.rfind(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ", 0), 0u)
        << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

const std::string kHeader = std::string(gas::kRzHeader) + "\n";

}  // namespace

TEST(RzGrid, ReadsCommentsHeaderAndATensorGrid) {
  const auto dir = granula::test::scratch_dir("read");
  const std::vector<double> r{0.0, 0.02, 0.05}, z{-0.01, 0.0, 0.1, 0.25};
  gas::testing::write_rz_field(dir / "f.csv", r, z, bilinear, "# exported by a test\n# case_hash: 3fa9c0de\n");
  const gas::RzGrid g = gas::RzGrid::read((dir / "f.csv").string());
  ASSERT_EQ(g.nr(), 3u);
  ASSERT_EQ(g.nz(), 4u);
  EXPECT_EQ(g.r(), r);
  EXPECT_EQ(g.z(), z);
  EXPECT_EQ(g.case_hash(), "3fa9c0de");
  ASSERT_EQ(g.comments().size(), 2u);
  EXPECT_EQ(g.comments()[0], " exported by a test");
  // Values as written (17 digits round-trip exactly); on the r = 0 row the
  // radial and swirl components and dp_dr are taken as 0 (e_r is undefined).
  const RzValues v = g.at(1, 2), w = bilinear(0.02, 0.1);
  EXPECT_EQ(v.u_r, w.u_r);
  EXPECT_EQ(v.u_theta, w.u_theta);
  EXPECT_EQ(v.u_z, w.u_z);
  EXPECT_EQ(v.dp_dr, w.dp_dr);
  EXPECT_EQ(v.dp_dz, w.dp_dz);
  const RzValues axis = g.at(0, 3);
  EXPECT_EQ(axis.u_r, 0.0);
  EXPECT_EQ(axis.u_theta, 0.0);
  EXPECT_EQ(axis.dp_dr, 0.0);
  EXPECT_EQ(axis.u_z, bilinear(0.0, 0.25).u_z);
  EXPECT_EQ(axis.dp_dz, bilinear(0.0, 0.25).dp_dz);
}

TEST(RzGrid, AcceptsWindowsLineEndsSpacesAndTrailingEmptyLines) {
  const auto dir = granula::test::scratch_dir("lenient");
  write_text(dir / "f.csv",
             "r, z, u_r, u_theta, u_z, dp_dr, dp_dz\r\n0,0,0,0,1,0,2\r\n1, 0,0,0,1,0,2\r\n"
             "0,1,0,0,1,0,2\r\n+1,1,0,0,1e0,0,2\r\n\r\n\n");
  const gas::RzGrid g = gas::RzGrid::read((dir / "f.csv").string());
  EXPECT_EQ(g.nr(), 2u);
  EXPECT_EQ(g.nz(), 2u);
  EXPECT_EQ(g.at(1, 1).u_z, 1.0);
}

TEST(RzGrid, RefusesBadFilesNamingFileAndLine) {
  const auto dir = granula::test::scratch_dir("refusals");
  const std::string rows = "0,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n0,1,1,2,3,4,5\n0.1,1,1,2,3,4,5\n";
  auto refused = [&](const std::string& name, const std::string& text, std::size_t line, const std::string& what) {
    write_text(dir / name, text);
    expect_refused(dir / name, line, what);
  };
  // Missing column (header on line 2, after one comment).
  refused("missing_column.csv", "# meta\nr,z,u_r,u_z,dp_dr,dp_dz\n" + rows, 2,
          "expected the header line 'r,z,u_r,u_theta,u_z,dp_dr,dp_dz', found 'r,z,u_r,u_z,dp_dr,dp_dz' (missing column "
          "'u_theta')");
  refused("unknown_column.csv", "r,z,u_r,u_theta,u_z,p,dp_dz\n" + rows, 1,
          "missing column 'dp_dr'; unknown column 'p'");
  refused("order.csv", "z,r,u_r,u_theta,u_z,dp_dr,dp_dz\n" + rows, 1, "(columns in another order or repeated)");
  refused("no_header.csv", rows, 1, "found the data row '0,0,1,2,3,4,5' (the header line is missing)");
  refused("empty.csv", "# only a comment\n", 2, "found the end of the file");
  refused("header_only.csv", kHeader, 2, "expected data rows after the header, found the end of the file");
  // Malformed rows.
  refused("short_row.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,3,4\n", 3,
          "expected 7 comma-separated numbers (r,z,u_r,u_theta,u_z,dp_dr,dp_dz), found 6 fields");
  refused("long_row.csv", kHeader + "0,0,1,2,3,4,5,6\n", 2, "found 8 fields");
  refused("text.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,abc,4,5\n", 3,
          "column 'u_z': expected a number, found 'abc'");
  refused("empty_field.csv", kHeader + "0,0,1,,3,4,5\n", 2, "column 'u_theta': expected a number, found ''");
  refused("trailing_text.csv", kHeader + "0,0,1,2,3,4,5x\n", 2, "column 'dp_dz': expected a number, found '5x'");
  refused("nan.csv", kHeader + "0,0,1,2,3,nan,5\n", 2, "column 'dp_dr': expected a finite number, found 'nan'");
  refused("inf.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,inf,2,3,4,5\n", 3,
          "column 'u_r': expected a finite number, found 'inf'");
  refused("negative_r.csv", kHeader + "-0.1,0,1,2,3,4,5\n", 2,
          "column 'r': expected a distance from the axis >= 0, found -0.1");
  // Non-monotonic r: within the first row, and a later row off the grid's r.
  refused("r_down.csv", kHeader + "0,0,1,2,3,4,5\n0.2,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n", 4,
          "expected r > 0.2 (r increases strictly along a row of the grid, at z = 0), found r = 0.1");
  refused("r_repeat.csv", kHeader + "0,0,1,2,3,4,5\n0,0,1,2,3,4,5\n", 3, "expected r > 0");
  refused("r_off_grid.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n0,1,1,2,3,4,5\n0.15,1,1,2,3,4,5\n", 5,
          "expected r = 0.1 (point 2 of 2 of the grid's rows; r varies fastest), found r = 0.15");
  refused("row_start.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n0.05,1,1,2,3,4,5\n", 4,
          "expected r = 0 (a new row of the grid, at z = 1, starts at the first r), found r = 0.05");
  // Non-monotonic z: the second row below the first, the third not above the second,
  // a point of a row off its z.
  refused("z_down.csv", kHeader + "0,1,1,2,3,4,5\n0.1,1,1,2,3,4,5\n0,0.5,1,2,3,4,5\n", 4,
          "expected z = 1 (the same row) or z > 1 (the next row; z increases strictly), found z = 0.5");
  refused("z_repeat.csv", kHeader + rows + "0,1,1,2,3,4,5\n0.1,1,1,2,3,4,5\n", 6,
          "expected z > 1 (row 2 of the grid is complete with 2 points; z increases strictly), found z = 1");
  refused("z_off_row.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n0,1,1,2,3,4,5\n0.1,2,1,2,3,4,5\n", 5,
          "expected z = 1 (point 2 of 2 of the row at that z), found z = 2");
  // Truncated: the last row is short (reported at the end of the file).
  refused("truncated.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n0.2,0,1,2,3,4,5\n0,1,1,2,3,4,5\n", 6,
          "expected 3 points in the last row of the grid (z = 1), found the end of the file after 1 (truncated file?)");
  refused("one_row.csv", kHeader + "0,0,1,2,3,4,5\n0.1,0,1,2,3,4,5\n", 4,
          "expected at least 2 rows of the grid (distinct z)");
  refused("one_column.csv", kHeader + "0,0,1,2,3,4,5\n0,1,1,2,3,4,5\n", 3, "expected at least 2 points (distinct r)");
  // Empty and comment lines inside the data.
  refused("blank_inside.csv", kHeader + "0,0,1,2,3,4,5\n\n0.1,0,1,2,3,4,5\n", 3,
          "expected a data row, found an empty line");
  refused("comment_inside.csv", kHeader + "0,0,1,2,3,4,5\n# late\n", 3,
          "found a comment line (comments may only precede the header)");
  // No file at all.
  expect_refused(dir / "absent.csv", 0, "cannot open the gas-field file");
}

TEST(RzGrid, BilinearInterpolationIsExactForABilinearField) {
  // Non-uniform r and z, a uniform grid, and cells whose widths differ 10^4
  // times (the bucket table's scan): a bilinear field is reproduced to
  // round-off (1e-12 absolute on values of order 100) anywhere inside, and
  // exactly at the nodes.
  const std::vector<std::vector<double>> r_sets{{0.01, 0.03, 0.04, 0.08, 0.135},
                                                {0.0, 0.025, 0.05, 0.075, 0.1},
                                                {0.02, 0.02001, 0.0201, 0.021, 0.1, 0.1001, 0.2}};
  const std::vector<std::vector<double>> z_sets{
      {-0.02, 0.0, 0.05, 0.07, 0.3}, {0.0, 0.1, 0.2, 0.3}, {0.0, 1e-5, 1e-4, 0.3, 0.30001, 0.5}};
  for (int k = 0; k < 3; ++k) {
    const auto& r = r_sets[k];
    const auto& z = z_sets[k];
    std::vector<RzValues> values;
    for (double zj : z)
      for (double ri : r) values.push_back(bilinear(ri, zj));
    const gas::RzGrid g(r, z, values);
    // Sample points: a 41 x 41 lattice plus points inside every cell.
    std::vector<double> rs, zs;
    for (int a = 0; a <= 40; ++a) rs.push_back(r.front() + (r.back() - r.front()) * a / 40.0);
    for (int b = 0; b <= 40; ++b) zs.push_back(z.front() + (z.back() - z.front()) * b / 40.0);
    for (std::size_t i = 0; i + 1 < r.size(); ++i) rs.push_back(r[i] + 0.37 * (r[i + 1] - r[i]));
    for (std::size_t j = 0; j + 1 < z.size(); ++j) zs.push_back(z[j] + 0.61 * (z[j + 1] - z[j]));
    for (const double rho : rs)
      for (const double zz : zs) {
        RzValues v;
        ASSERT_TRUE(g.interpolate(rho, zz, &v));
        const RzValues w = bilinear(rho, zz);
        EXPECT_NEAR(v.u_z, w.u_z, 1e-12);
        EXPECT_NEAR(v.dp_dz, w.dp_dz, 1e-12);
        // Grid 2 starts on the axis, whose radial parts are 0, not bilinear(0, z).
        if (k == 1 && rho < r[1]) continue;
        EXPECT_NEAR(v.u_r, w.u_r, 1e-12);
        EXPECT_NEAR(v.u_theta, w.u_theta, 1e-12);
        EXPECT_NEAR(v.dp_dr, w.dp_dr, 1e-12);
      }
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < z.size(); ++j) {
        RzValues v;
        g.interpolate(r[i], z[j], &v);
        EXPECT_EQ(v.u_z, g.at(i, j).u_z);
        EXPECT_EQ(v.u_theta, g.at(i, j).u_theta);
        EXPECT_EQ(v.dp_dz, g.at(i, j).dp_dz);
      }
  }
}

TEST(RzGrid, RotatesIntoXYZAboutTheAxis) {
  // A pure swirl u_theta = 2 m/s: the velocity is perpendicular to the radius
  // and to the axis, of magnitude 2, and counterclockwise about +axis
  // (radius x velocity along +axis). Checked for the z axis and for a tilted,
  // offset axis. 1e-14: round-off of the rotation.
  // The first node lies off the axis, so u_theta is 2 everywhere from rho = 0.01 on.
  const std::vector<double> r{0.01, 0.1, 0.2}, z{-1.0, 0.0, 1.0};
  std::vector<RzValues> swirl(9, RzValues{0.0, 2.0, 0.0, 0.0, 0.0});
  const gas::RzGrid g(r, z, swirl);
  {
    const auto frame = gas::AxisFrame::make({}, {0.0, 0.0, 1.0});
    Vec3 u, gp;
    ASSERT_TRUE(gas::sample_axisymmetric(g, frame, {0.0, 0.1, 0.3}, &u, &gp));  // on +y
    EXPECT_NEAR(u.x, -2.0, 1e-14);                                              // e_theta = z x y = -x
    EXPECT_NEAR(u.y, 0.0, 1e-14);
    EXPECT_NEAR(u.z, 0.0, 1e-14);
  }
  const Vec3 origin{0.3, -0.2, 1.0};
  const auto frame = gas::AxisFrame::make(origin, {1.0, 1.0, 0.5});
  EXPECT_NEAR(granula::norm(frame.axis), 1.0, 1e-15);
  for (const Vec3 x : {Vec3{0.35, -0.1, 1.05}, Vec3{0.2, -0.3, 1.1}, Vec3{0.4, -0.25, 0.9}}) {
    Vec3 u, gp;
    ASSERT_TRUE(gas::sample_axisymmetric(g, frame, x, &u, &gp));
    const Vec3 d = x - origin;
    const Vec3 radial = d - granula::dot(d, frame.axis) * frame.axis;
    EXPECT_NEAR(granula::dot(u, radial), 0.0, 1e-14);
    EXPECT_NEAR(granula::dot(u, frame.axis), 0.0, 1e-14);
    EXPECT_NEAR(granula::norm(u), 2.0, 1e-14);
    EXPECT_GT(granula::dot(granula::cross(radial, u), frame.axis), 0.0);  // counterclockwise
  }
  // u_r along the outward radius, u_z along the axis, grad p likewise.
  const gas::RzGrid g2(r, z, std::vector<RzValues>(9, RzValues{1.5, 0.0, -3.0, 40.0, 7.0}));
  const Vec3 x{0.35, -0.1, 1.05};
  Vec3 u, gp;
  gas::sample_axisymmetric(g2, frame, x, &u, &gp);
  const Vec3 d = x - origin;
  const Vec3 radial = d - granula::dot(d, frame.axis) * frame.axis;
  const Vec3 e_r = radial / granula::norm(radial);
  const Vec3 u_expected = 1.5 * e_r - 3.0 * frame.axis, gp_expected = 40.0 * e_r + 7.0 * frame.axis;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(u[c], u_expected[c], 1e-14);
    EXPECT_NEAR(gp[c], gp_expected[c], 1e-13);
  }
}

TEST(RzGrid, OnTheAxisOnlyAxialComponentsRemain) {
  // At rho = 0 e_r is undefined: u_r, u_theta and dp_dr are taken as 0. A grid
  // whose first node lies off the axis (r_0 = 0.02, as a cell-centre export)
  // is filled towards the axis by axisymmetry: radial parts fall linearly to 0,
  // axial parts keep their r_0 values; this is inside the field, not clamped.
  const std::vector<double> r{0.02, 0.1}, z{0.0, 1.0};
  const gas::RzGrid g(r, z, std::vector<RzValues>(4, RzValues{1.0, 2.0, 3.0, 4.0, 5.0}));
  const auto frame = gas::AxisFrame::make({}, {0.0, 0.0, 1.0});
  Vec3 u, gp;
  EXPECT_TRUE(gas::sample_axisymmetric(g, frame, {0.0, 0.0, 0.5}, &u, &gp));
  EXPECT_EQ(u.x, 0.0);
  EXPECT_EQ(u.y, 0.0);
  EXPECT_EQ(u.z, 3.0);
  EXPECT_EQ(gp.x, 0.0);
  EXPECT_EQ(gp.z, 5.0);
  RzValues v;
  EXPECT_TRUE(g.interpolate(0.005, 0.5, &v));  // a quarter of the way to r_0
  EXPECT_DOUBLE_EQ(v.u_r, 0.25);
  EXPECT_DOUBLE_EQ(v.u_theta, 0.5);
  EXPECT_DOUBLE_EQ(v.dp_dr, 1.0);
  EXPECT_EQ(v.u_z, 3.0);
  EXPECT_EQ(v.dp_dz, 5.0);
}

TEST(RzGrid, ClampsOutsideTheGridAndCountsIt) {
  const std::vector<double> r{0.0, 0.1, 0.2}, z{0.0, 0.5, 1.0};
  std::vector<RzValues> values;
  for (double zj : z)
    for (double ri : r) values.push_back(bilinear(ri, zj));
  const gas::RzGasField field(gas::RzGrid(r, z, values), gas::AxisFrame::make({}, {0.0, 0.0, 1.0}), 1.18, 1.7894e-5);
  // Inside (3), below z (1), above z (1), beyond r_max (1), beyond both (1).
  const std::vector<Vec3> x{{0.05, 0.0, 0.2}, {0.0, 0.0, 0.0}, {0.2, 0.0, 1.0}, {0.1, 0.0, -0.3},
                            {0.1, 0.0, 1.2},  {0.3, 0.0, 0.5}, {0.0, -0.5, 2.0}};
  std::vector<granula::GasSample> out(x.size());
  field.sample(x.data(), x.size(), out.data());
  EXPECT_EQ(field.clamped(), 4u);
  EXPECT_EQ(out[0].density, 1.18);
  EXPECT_EQ(out[0].viscosity, 1.7894e-5);
  // Clamped values are the edge's: (0.1, z = 0), (0.1, z = 1), (0.2, 0.5), (0.2, 1).
  EXPECT_NEAR(out[3].velocity.z, bilinear(0.1, 0.0).u_z, 1e-12);
  EXPECT_NEAR(out[4].velocity.z, bilinear(0.1, 1.0).u_z, 1e-12);
  EXPECT_NEAR(out[5].velocity.x, bilinear(0.2, 0.5).u_r, 1e-12);  // e_r = +x there
  EXPECT_NEAR(out[5].pressure_gradient.z, bilinear(0.2, 0.5).dp_dz, 1e-12);
  EXPECT_NEAR(out[6].velocity.z, bilinear(0.2, 1.0).u_z, 1e-12);
  // Thread-safe: two threads sampling at once add every count.
  std::thread a([&] {
    std::vector<granula::GasSample> o(x.size());
    for (int k = 0; k < 1000; ++k) field.sample(x.data(), x.size(), o.data());
  });
  std::thread b([&] {
    std::vector<granula::GasSample> o(x.size());
    for (int k = 0; k < 1000; ++k) field.sample(x.data(), x.size(), o.data());
  });
  a.join();
  b.join();
  EXPECT_EQ(field.clamped(), 4u + 2u * 1000u * 4u);
}
