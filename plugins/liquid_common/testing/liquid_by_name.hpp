// SPDX-License-Identifier: MIT
#pragma once
// Shared by the wet plugins' tests of params "liquid" (liquid_common/
// liquid_params.hpp): the config's liquids section with the paper's water, the
// state of a run as one array of numbers, so that a run with "liquid" and one
// with the explicit params can be compared bit for bit, and the message with
// which the loader refuses a scene.
// Needs tests/support/scene.hpp (include dir tests/).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/scene.hpp"

namespace granula::liquid::testing {

// The paper's water (Tables 3 and 4), the values the tests' explicit params use.
inline constexpr double kWaterDensity = 1000.0;          // kg/m^3
inline constexpr double kWaterSurfaceTension = 0.07575;  // N/m
inline constexpr double kWaterViscosity = 1.01e-3;       // Pa s
inline constexpr double kWaterContactAngle = 28.65;      // degree

// The config's top-level liquids section, with water alone.
inline nlohmann::json liquids_with_water() {
  return nlohmann::json::array({{{"name", "water"},
                                 {"density", kWaterDensity},
                                 {"surface_tension", kWaterSurfaceTension},
                                 {"viscosity", kWaterViscosity},
                                 {"contact_angle", kWaterContactAngle}}});
}

// The state now, in store order: every particle's core fields and plugin
// fields, every wall cell's fields, and every time-series column.
// `skip`: observables left out (one that only one of two compared runs reports).
inline std::vector<double> snapshot(kernel::Simulation& sim, const std::vector<std::string>& skip = {}) {
  std::vector<double> s;
  auto& p = sim.store();
  s.push_back(static_cast<double>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.push_back(static_cast<double>(p.id[i]));
    for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]})
      s.insert(s.end(), {v->x, v->y, v->z});
    s.insert(s.end(), {p.radius[i], p.mass[i], p.inertia[i]});
  }
  for (const auto& f : p.scalar_fields()) s.insert(s.end(), f.data.begin(), f.data.end());
  auto& walls = sim.walls();
  const std::size_t cells = walls.element_view().size;
  for (std::size_t f = 0; f < walls.scalar_field_names().size(); ++f) {
    const double* v = walls.scalar_field(static_cast<int>(f));
    s.insert(s.end(), v, v + cells);
  }
  const auto& table = sim.observe();
  for (std::size_t k = 0; k < table.values.size(); ++k)
    if (std::find(skip.begin(), skip.end(), table.names[k]) == skip.end()) s.push_back(table.values[k]);
  return s;
}

// The snapshots after each of `steps` steps, one after the other.
inline std::vector<double> run_trace(kernel::Simulation& sim, std::uint64_t steps,
                                     const std::vector<std::string>& skip = {}) {
  std::vector<double> trace = snapshot(sim, skip);
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    const std::vector<double> s = snapshot(sim, skip);
    trace.insert(trace.end(), s.begin(), s.end());
  }
  return trace;
}

// Bit for bit (NaN included), naming the first value that differs.
inline void expect_bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(&a[k], &b[k], sizeof(double)) != 0) {
      ADD_FAILURE() << "value " << k << " of " << a.size() << " differs: " << a[k] << " vs " << b[k];
      return;
    }
}

// The message with which loading or building the scene fails; a test failure
// and "" if it does not.
inline std::string refusal(const nlohmann::json& doc, const std::filesystem::path& dir) {
  try {
    granula::test::build(doc, dir);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << doc.dump();
  return {};
}

// `doc` is refused with a message that contains each of `fragments`.
inline void expect_refused(const nlohmann::json& doc, const std::filesystem::path& dir,
                           const std::vector<std::string>& fragments) {
  const std::string what = refusal(doc, dir);
  for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "no \"" << f << "\" in: " << what;
}

}  // namespace granula::liquid::testing
