// SPDX-License-Identifier: MIT
#pragma once
// Builds small simulations for tests from an in-memory config, through the
// same loader, validation and plugins a user's run goes through.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "config/config.hpp"
#include "plugin_host/plugin_registry.hpp"
#include "sim/scene_builder.hpp"
#include "sim/simulation.hpp"

namespace granula::test {

inline kernel::PluginRegistry& registry() {
  static kernel::PluginRegistry r({GRANULA_TEST_PLUGIN_DIR});
  // Test scenes are many and small: keep their set-up reports out of the log.
  spdlog::set_level(spdlog::level::warn);
  return r;
}

// A scratch folder per test case, under the build tree: CTest runs test
// cases of one executable in parallel, so the folder names the case.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string owner = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  const auto dir = std::filesystem::path(GRANULA_TEST_BINARY_DIR) / "scratch" / owner / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct Particle {
  Vec3 x, v, w;
  double radius;
};

// Writes particles as the CSV the "csv" particle source reads.
inline void write_particles_csv(const std::filesystem::path& file, const std::vector<Particle>& ps) {
  std::ofstream out(file);
  out.precision(17);
  out << "x,y,z,vx,vy,vz,wx,wy,wz,radius\n";
  for (const auto& p : ps)
    out << p.x.x << ',' << p.x.y << ',' << p.x.z << ',' << p.v.x << ',' << p.v.y << ',' << p.v.z << ',' << p.w.x << ','
        << p.w.y << ',' << p.w.z << ',' << p.radius << '\n';
}

// The paper's pellet material (Table 3) and one species of 4.2 mm pellets.
inline nlohmann::json pellet_scene(double dt, std::uint64_t steps) {
  return nlohmann::json{
      {"time", {{"dt", dt}, {"steps", steps}}},
      {"domain", {{"min", {-0.1, -0.1, -0.1}}, {"max", {0.1, 0.1, 0.1}}}},
      {"output", {{"interval", 1.0}}},
      {"materials", {{{"name", "pellet"}, {"density", 2922.0}, {"youngs_modulus", 1.68e9}, {"poisson_ratio", 0.25}}}},
      {"species", {{{"name", "p"}, {"material", "pellet"}, {"radius", 2.1e-3}}}},
      {"walls", nlohmann::json::array()},
      {"particles", nlohmann::json::array()},
      {"pipeline", nlohmann::json::array()}};
}

inline std::unique_ptr<kernel::Simulation> build(const nlohmann::json& doc, const std::filesystem::path& dir, int threads = 1) {
  const kernel::LoadedConfig config = kernel::load_config_json(doc, "<test scene>", dir, {}, registry());
  kernel::SceneOptions options;
  options.threads = threads;
  options.progress = false;
  options.output_dir = (dir / "out").string();
  return kernel::build_scene(config, registry(), options);
}

// The current value of a time-series column (core or plugin observable).
inline double observable(kernel::Simulation& sim, const std::string& name) {
  const auto& t = sim.observe();
  for (std::size_t k = 0; k < t.names.size(); ++k)
    if (t.names[k] == name) return t.values[k];
  ADD_FAILURE() << "no observable " << name;
  return 0.0;
}

}  // namespace granula::test
