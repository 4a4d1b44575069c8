// SPDX-License-Identifier: MIT
#pragma once
// Shared by gas.openfoam's tests: the project's rotor case, a scene holding
// only the plugin, sampling it, scoped environment variables, and the physics
// a rotor-granulator field must show.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "support/scene.hpp"

namespace granula::gas_openfoam::testing {

namespace fs = std::filesystem;

inline fs::path rotor_case() { return fs::path(GRANULA_SOURCE_DIR) / "configs" / "rotor_granulator" / "cfd"; }

// A copy of a case's hashed folders (0/, constant/, system/) at `to`.
inline void copy_case(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const char* d : {"0", "constant", "system"}) fs::copy(from / d, to / d, fs::copy_options::recursive);
}

// A scene with no particles whose pipeline is one gas.openfoam entry.
inline nlohmann::json scene(const nlohmann::json& params) {
  nlohmann::json doc = granula::test::pellet_scene(2e-6, 1);
  doc["domain"] = {{"min", {-0.2, -0.2, -0.05}}, {"max", {0.2, 0.2, 0.45}}};
  doc["pipeline"] = nlohmann::json::array({{{"plugin", "gas.openfoam"}, {"params", params}}});
  return doc;
}

inline const Plugin& gas_plugin(const kernel::Simulation& sim) {
  for (const auto& slot : sim.plugins())
    if (slot.name() == "gas.openfoam") return slot.plugin();
  throw std::runtime_error("no gas.openfoam in the pipeline");
}

inline GasSample sample(const Plugin& gas, const Vec3& x) {
  GasSample s{};
  gas.sample_gas(&x, 1, &s);
  return s;
}

inline void write_text(const fs::path& file, const std::string& text, bool executable = false) {
  {
    std::ofstream out(file);
    out << text;
  }
  using fs::perms;
  if (executable)
    fs::permissions(file, perms::owner_all | perms::group_read | perms::group_exec, fs::perm_options::replace);
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Sets (or with nullopt unsets) an environment variable for the scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// The rotor granulator (PHYSICS.md "Apparatus geometry") as the case builds it.
inline constexpr double kRotorRadius = 0.134, kWallRadius = 0.137;
inline constexpr double kOmega = 300.0 * 2.0 * std::numbers::pi / 60.0;  // rad/s about +z
inline constexpr double kPaperGapSpeed = 27.0;                           // m/s, Section 3.2

// Area-weighted mean axial velocity across the annular gap at height z
// (trapezoid rule in r dr over 61 radii), sampled through the plugin at angle phi.
inline double gap_mean_axial_velocity(const Plugin& gas, double z, double phi) {
  const int n = 60;
  double num = 0.0, den = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r0 = kRotorRadius + (kWallRadius - kRotorRadius) * k / n;
    const double r1 = kRotorRadius + (kWallRadius - kRotorRadius) * (k + 1) / n;
    auto uz = [&](double r) { return sample(gas, {r * std::cos(phi), r * std::sin(phi), z}).velocity.z; };
    num += 0.5 * (uz(r0) * r0 + uz(r1) * r1) * (r1 - r0);
    den += 0.5 * (r0 + r1) * (r1 - r0);
  }
  return num / den;
}

// What any rotor-granulator field of the case must show, sampled through the
// plugin in x, y, z:
//  - the gas leaves the 3 mm gap upwards at about the paper's 27 m/s. The case
//    imposes the plenum's flow (0.0707 m^3/s, 27.7 m/s mean in the gap channel
//    by continuity); what is checked is the exported, interpolated field just
//    above the gap's mouth (26.4 m/s at z = 1 mm on the coarse mesh). 30 %
//    allows for what moves it there: cellPoint interpolation takes the profile
//    towards the walls across the gap's three 1 mm cells (-5 to -9 %), and the
//    mesh (a 2x finer one moves the mean at z = 0 by 1.5 m/s, 6 %). It still
//    fails a jet going down, a flow lost or multiplied by the wedge-to-circle
//    factor (72), or a gap twice as wide (half the speed).
//  - just above the rotor the gas swirls in the rotor's sense (counterclockwise
//    about +z), slower than the disc below it, and the same at every angle.
inline void expect_rotor_field_physics(const Plugin& gas) {
  for (double phi : {0.0, 2.0, 4.5}) {
    const double mean = gap_mean_axial_velocity(gas, 1e-3, phi);
    EXPECT_GT(mean, 0.0) << "phi " << phi;
    EXPECT_NEAR(mean, kPaperGapSpeed, 0.3 * kPaperGapSpeed) << "mean u_z across the gap at z = 1 mm, phi " << phi;
  }
  for (double r : {0.06, 0.10, 0.125}) {
    double first = 0.0;
    for (double phi : {0.0, 1.7, 3.9}) {
      const Vec3 e_theta{-std::sin(phi), std::cos(phi), 0.0};
      const GasSample s = sample(gas, {r * std::cos(phi), r * std::sin(phi), 1e-3});
      const double u_theta = dot(s.velocity, e_theta);
      EXPECT_GT(u_theta, 0.0) << "swirl at r " << r << ", z = 1 mm, phi " << phi;
      EXPECT_LT(u_theta, kOmega * r) << "faster than the rotor at r " << r;
      if (phi == 0.0) first = u_theta;
      EXPECT_NEAR(u_theta, first, 1e-9 * std::fabs(first) + 1e-12) << "not axisymmetric at r " << r;
    }
  }
}

}  // namespace granula::gas_openfoam::testing
