// SPDX-License-Identifier: MIT
// gas.openfoam with OpenFOAM (label "openfoam"; scripts/test_openfoam.sh
// installs Debian's package and runs these): the project's rotor case run end
// to end through the plugin into a fresh cache, its physics, agreement with
// the committed export, and a second set-up served from the cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "case_cache.hpp"
#include "gas_common/rz_grid.hpp"
#include "openfoam_testing.hpp"

namespace {

namespace fs = std::filesystem;
namespace of = granula::gas_openfoam;
namespace oft = granula::gas_openfoam::testing;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(GasOpenFoamRun, TheRotorCaseEndToEndThenFromTheCache) {
  if (of::find_executable("simpleFoam", std::getenv("PATH")).empty()) {
    if (std::getenv("GRANULA_REQUIRE_OPENFOAM")) FAIL() << "simpleFoam is not on PATH (Debian package 'openfoam')";
    GTEST_SKIP() << "OpenFOAM is not installed (Debian package 'openfoam'); scripts/test_openfoam.sh installs it";
  }
  const auto dir = granula::test::scratch_dir("rotor");
  const fs::path field = dir / "cache" / "rotor_gas_field.csv";
  const nlohmann::json params = {{"case", oft::rotor_case().string()}, {"field_file", field.string()}};

  auto t0 = std::chrono::steady_clock::now();
  {
    auto sim = granula::test::build(oft::scene(params), dir);
    const double run_s = seconds_since(t0);
    ASSERT_TRUE(fs::exists(field));
    const std::string log = oft::read_text(field.string() + ".log");
    EXPECT_NE(log.find("run_case.sh: wrote " + field.string()), std::string::npos) << log;
    EXPECT_NE(log.find(" iterations, "), std::string::npos) << "no convergence summary from export_grid.py:\n" << log;
    std::printf("[ gas.openfoam ] case run and exported in %.1f s; mean u_z across the gap at z = 1 mm: %.2f m/s\n%s",
                run_s, oft::gap_mean_axial_velocity(oft::gas_plugin(*sim), 1e-3, 0.0), log.c_str());
    oft::expect_rotor_field_physics(oft::gas_plugin(*sim));
  }

  const auto fresh = granula::gas::RzGrid::read(field.string());
  EXPECT_EQ(fresh.case_hash(), of::case_hash(oft::rotor_case()));
  // The committed export was made from the same case: the fresh run gives the
  // same field up to the solver's convergence (residuals 1e-5 relative) and
  // round-off across machines. 0.05 m/s is 0.2 % of the gap jet.
  const auto committed = granula::gas::RzGrid::read((oft::rotor_case() / "rotor_gas_field.csv").string());
  ASSERT_EQ(fresh.nr(), committed.nr());
  ASSERT_EQ(fresh.nz(), committed.nz());
  double worst_u = 0.0, worst_dp = 0.0;
  for (std::size_t j = 0; j < fresh.nz(); ++j)
    for (std::size_t i = 0; i < fresh.nr(); ++i) {
      const auto &a = fresh.at(i, j), &b = committed.at(i, j);
      worst_u =
          std::max({worst_u, std::fabs(a.u_r - b.u_r), std::fabs(a.u_theta - b.u_theta), std::fabs(a.u_z - b.u_z)});
      worst_dp = std::max({worst_dp, std::fabs(a.dp_dr - b.dp_dr), std::fabs(a.dp_dz - b.dp_dz)});
    }
  std::printf("[ gas.openfoam ] fresh vs committed field: %.3g m/s, %.3g Pa/m at most\n", worst_u, worst_dp);
  EXPECT_LT(worst_u, 0.05) << "m/s; the committed rotor_gas_field.csv is not what this case gives";
  EXPECT_LT(worst_dp, 20.0) << "Pa/m (the gradient reaches 4.4e3 Pa/m near the gap)";

  // A second set-up reads the cache: nothing is rerun or rewritten.
  const auto field_time = fs::last_write_time(field);
  const auto log_time = fs::last_write_time(field.string() + ".log");
  t0 = std::chrono::steady_clock::now();
  {
    auto sim = granula::test::build(oft::scene(params), dir);
    oft::expect_rotor_field_physics(oft::gas_plugin(*sim));
  }
  EXPECT_LT(seconds_since(t0), 5.0) << "the second set-up took as long as a run";
  EXPECT_EQ(fs::last_write_time(field), field_time);
  EXPECT_EQ(fs::last_write_time(field.string() + ".log"), log_time);
}
