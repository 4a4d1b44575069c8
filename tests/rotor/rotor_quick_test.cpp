// SPDX-License-Identifier: MIT
// The rotor granulator's quick cases (configs/rotor_granulator/), run as a user
// runs them, through the granula executable: what must hold of the scene
// whatever its details (issue 9): particles stay in the chamber, the liquid
// balance closes, bridges form only once the spray is on, the rotor drives the
// bed in its sense of rotation, and the gas jet from the annular gap lifts the
// particles beside the wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const fs::path kConfigs = fs::path(GRANULA_SOURCE_DIR) / "configs" / "rotor_granulator";
constexpr double kChamberRadius = 0.137, kChamberHeight = 0.4;
constexpr double kSprayStart = 0.1;  // the quick cases' nozzle start (s)

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

// A CSV of numbers with one header row (non-numeric cells read as NaN).
Table read_csv(const fs::path& file) {
  Table t;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.names.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(end != cell.c_str() ? v : std::nan(""));
    }
    t.rows.push_back(row);
  }
  return t;
}

// Runs one quick case into a fresh folder; returns the folder.
fs::path run_case(const std::string& config, const std::string& name) {
  const fs::path out = fs::path(GRANULA_TEST_BINARY_DIR) / "scratch" / name;
  fs::remove_all(out);
  const std::string cmd = std::string(GRANULA_EXECUTABLE) + " run " + (kConfigs / config).string() + " --out " +
                          out.string() + " --threads 2 --quiet";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

// Checks on the final particle state that both cases share.
void expect_bed_in_chamber_driven_and_lifted(const fs::path& out) {
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(summary.at("status"), "completed");
  EXPECT_EQ(summary.at("particles_lost"), 0);
  EXPECT_EQ(summary.at("n_particles"), 8139);
  const Table p = read_csv(out / "particles_final.csv");
  const std::size_t x = p.col("x"), y = p.col("y"), z = p.col("z"), vx = p.col("vx"), vy = p.col("vy"),
                    vz = p.col("vz"), rad = p.col("radius");
  double tangential = 0.0, lift = 0.0;
  int n_gap = 0;
  for (const auto& r : p.rows) {
    const double rho = std::hypot(r[x], r[y]);
    // Inside the chamber: the centre at least a radius from the chamber wall
    // (less 1 % of a radius for the contact overlap), above the rotor, below the lid.
    EXPECT_LE(rho + r[rad], kChamberRadius + 0.01 * r[rad]) << "particle outside the chamber wall";
    EXPECT_GT(r[z], 0.0);
    EXPECT_LT(r[z], kChamberHeight);
    // u_theta = (x v_y - y v_x) / r: positive in the rotor's sense (+z, 300 rpm).
    tangential += (r[x] * r[vy] - r[y] * r[vx]) / std::max(rho, 1e-9);
    // The jet climbs the wall from the 3 mm gap at ~27 m/s: particles within
    // two diameters of the wall and the lowest 3 cm are carried up.
    if (rho > kChamberRadius - 4.0 * r[rad] && r[z] < 0.03) {
      lift += r[vz];
      ++n_gap;
    }
  }
  EXPECT_GT(tangential / static_cast<double>(p.rows.size()), 0.0) << "the bed does not turn with the rotor";
  ASSERT_GT(n_gap, 20) << "no particles beside the gap";
  EXPECT_GT(lift / n_gap, 0.0) << "particles beside the gap do not rise on average (" << n_gap << " of them)";
}

}  // namespace

TEST(RotorQuick, DryCaseKeepsTheBedInTheChamberDrivenAndLifted) {
  const fs::path out = run_case("case_I_dry_quick.json", "rotor_dry");
  expect_bed_in_chamber_driven_and_lifted(out);
  // A dry scene: no liquid plugin loaded, so no liquid columns at all.
  const Table ts = read_csv(out / "timeseries.csv");
  for (const auto& n : ts.names) EXPECT_EQ(n.find("liquid"), std::string::npos) << n;
}

TEST(RotorQuick, WaterCaseConservesLiquidAndBridgesFormOnlyOnceSprayed) {
  const fs::path out = run_case("case_II_water_quick.json", "rotor_water");
  expect_bed_in_chamber_driven_and_lifted(out);
  const Table ts = read_csv(out / "timeseries.csv");
  const std::size_t t = ts.col("time"), bridges = ts.col("n_bridges"), injected = ts.col("liquid_injected"),
                    initial = ts.col("liquid_initial");
  const std::vector<std::size_t> held = {ts.col("liquid_on_particles"), ts.col("liquid_in_bridges"),
                                         ts.col("liquid_on_walls"), ts.col("liquid_in_flight"),
                                         ts.col("liquid_dried"), ts.col("liquid_lost")};
  double last_injected = 0.0, max_bridges = 0.0;
  for (const auto& r : ts.rows) {
    if (r[t] < kSprayStart) {
      EXPECT_EQ(r[bridges], 0.0) << "a bridge at t = " << r[t] << " before the spray starts";
      EXPECT_EQ(r[injected], 0.0);
    }
    double sum = 0.0;
    for (const std::size_t c : held) sum += r[c];
    const double in = r[initial] + r[injected];
    // The balance to 1e-12 relative: sums over 8139 particles and 3266 wall
    // cells round at ~1e-16 each.
    if (in > 0.0) {
      EXPECT_LT(std::fabs(sum - in) / in, 1e-12) << "t = " << r[t];
    }
    last_injected = r[injected];
    max_bridges = std::max(max_bridges, r[bridges]);
  }
  EXPECT_GT(last_injected, 0.0);
  EXPECT_GT(max_bridges, 0.0) << "no bridge formed after the spray started";
}
