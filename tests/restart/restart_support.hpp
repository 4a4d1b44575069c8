// SPDX-License-Identifier: MIT
#pragma once
// Running the granula executable for the restart tests: in the foreground,
// or as a child process the test kills; reading a run folder's files; the
// two small scenes (a dry bed on a turning disc, a wet bed under the droplet
// nozzle).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/granula_cli.hpp"
#include "support/wet_pour.hpp"

extern char** environ;

namespace granula::restart_test {

namespace fs = std::filesystem;
using nlohmann::json;

using ::granula::test::slurp;

// An empty folder named after the running test and `name`.
inline fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::granula::test::scratch_dir(std::string(info->name()) + "_", name);
}

using Result = ::granula::test::CliResult;

// Runs `granula ARGS` in dir (env: extra "NAME=value" assignments for it).
inline Result run_granula(const std::string& args, const fs::path& dir, const std::string& env = "") {
  return ::granula::test::run_granula(args, dir, {env, true});
}

// Starts `granula ARGS` in dir as a child; stderr into dir/stderr_child.
inline pid_t spawn_granula(const std::string& args, const fs::path& dir) {
  const std::string cmd = "cd " + dir.string() + " && exec " + std::string(GRANULA_EXECUTABLE) + " " + args +
                          " >/dev/null 2>" + (dir / "stderr_child").string();
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) return -1;
  return pid;
}

// The child's exit code, or 128 + signal.
inline int wait_child(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Steps of the checkpoints in out/checkpoints, ascending.
inline std::vector<std::uint64_t> checkpoint_steps(const fs::path& out) {
  std::vector<std::uint64_t> steps;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "checkpoints", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint_", 0) == 0 && n.size() == 11 + 12 + 4 && n.compare(n.size() - 4, 4, ".gck") == 0)
      steps.push_back(std::stoull(n.substr(11, 12)));
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

inline fs::path checkpoint_file(const fs::path& out, std::uint64_t step) {
  char name[64];
  std::snprintf(name, sizeof(name), "checkpoint_%012llu.gck", static_cast<unsigned long long>(step));
  return out / "checkpoints" / name;
}

// Waits until the child has written a checkpoint at or after `step`; false if
// it exited first or 120 s passed.
inline bool wait_for_checkpoint(pid_t pid, const fs::path& out, std::uint64_t step) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
    const auto steps = checkpoint_steps(out);
    if (!steps.empty() && steps.back() >= step) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline std::size_t fields(const std::string& line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

// Every row has the header's columns and the file ends with a newline.
inline void expect_complete_csv(const fs::path& file) {
  const std::string text = slurp(file);
  ASSERT_FALSE(text.empty()) << file;
  EXPECT_EQ(text.back(), '\n') << file << " ends mid-row";
  const auto rows = lines(text);
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_EQ(fields(rows[k]), fields(rows[0])) << file << " row " << k;
}

// timeseries.csv's steps: 0, every, 2 every, ..., and `last` at the end: no
// gap, no duplicate.
inline void expect_steps_without_gap(const fs::path& file, std::uint64_t every, std::uint64_t last) {
  const auto rows = lines(slurp(file));
  ASSERT_GE(rows.size(), 2u) << file;
  std::uint64_t expected = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::uint64_t step = std::stoull(rows[k].substr(0, rows[k].find(',')));
    ASSERT_EQ(step, expected) << file << " row " << k;
    expected = std::min(step + every, last);
    if (step == last) {
      EXPECT_EQ(k + 1, rows.size()) << "rows after the last step";
      return;
    }
  }
  FAIL() << file << " does not reach step " << last;
}

// Files whose bytes an uninterrupted and a continued run must share.
inline void expect_same_outputs(const fs::path& a, const fs::path& b) {
  for (const char* f : {"particles_final.csv", "timeseries.csv", "contacts.csv", "observables.csv", "vtk/particles.pvd"}) {
    ASSERT_TRUE(fs::exists(a / f)) << a / f;
    ASSERT_TRUE(fs::exists(b / f)) << b / f;
    EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f << " differs between " << a << " and " << b;
  }
}

inline constexpr std::uint64_t kOutputEvery = 20;  // steps between timeseries rows
inline constexpr double kDt = 4e-6;

// What both scenes share: 2 threads, a row every 20 steps, checkpoints every
// 100 steps, writer.csv's observables and writer.vtk's frames (their state
// is checkpointed too).
inline json common_scene(std::uint64_t steps) {
  json doc = granula::test::pellet_scene(kDt, steps);
  doc["output"] = {{"interval", kOutputEvery * kDt}};
  doc["run"] = {{"threads", 2}, {"checkpoint", {{"every_steps", 100}, {"keep", 3}}}};
  return doc;
}

// 200 pellets thrown at 1 m/s onto a disc turning at 300 rpm in a cylinder
// (the lowest touch it within 50 steps: wall and pair contacts start and end
// from the first checkpoint on).
inline json dry_scene(std::uint64_t steps) {
  json doc = common_scene(steps);
  doc["domain"] = {{"min", {-0.04, -0.04, -0.01}}, {"max", {0.04, 0.04, 0.1}}};
  doc["walls"] = json::array(
      {{{"name", "rotor"}, {"type", "disc"}, {"center", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"radius", 0.03},
        {"material", "pellet"}, {"motion", {{"rotation", {{"axis_point", {0, 0, 0}}, {"axis", {0, 0, 1}}, {"rpm", 300}}}}}},
       {{"name", "side"}, {"type", "cylinder"}, {"base", {0, 0, -0.005}}, {"axis", {0, 0, 1}}, {"radius", 0.031},
        {"length", 0.1}, {"side", "inside"}, {"material", "pellet"}}});
  doc["particles"] = json::array({{{"type", "fill"}, {"species", "p"}, {"count", 200},
                                   {"region", {{"type", "cylinder"}, {"base", {0, 0, 0.0002}}, {"axis", {0, 0, 1}},
                                               {"radius", 0.024}, {"length", 0.03}}},
                                   {"velocity", {0, 0, -1.0}}}});
  doc["pipeline"] = json::array(
      {{{"plugin", "body.gravity"}},
       {{"plugin", "contact.hertz_mindlin"}, {"params", {{"restitution", 0.73}, {"friction", 0.5}}}},
       {{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "observables.csv"}}}},
       {{"plugin", "writer.vtk"}, {"params", {{"every", 5}}}}});
  return doc;
}

// 100 wet pellets on a floor mesh under the droplet nozzle: bridges,
// capillary and viscous forces, droplets in flight at every checkpoint.
inline json wet_scene(const fs::path& dir, std::uint64_t steps) {
  json doc = common_scene(steps);
  granula::test::write_square_floor(dir / "floor.stl");
  doc["domain"] = {{"min", {-0.04, -0.04, -0.01}}, {"max", {0.04, 0.04, 0.1}}};
  doc["liquids"] = json::array(
      {{{"name", "water"}, {"density", 1000}, {"surface_tension", 0.07575}, {"viscosity", 0.00101}, {"contact_angle", 28.65}}});
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "mesh"}, {"file", "floor.stl"}, {"material", "pellet"}},
       {{"name", "side"}, {"type", "cylinder"}, {"base", {0, 0, -0.01}}, {"axis", {0, 0, 1}}, {"radius", 0.03},
        {"length", 0.11}, {"side", "inside"}, {"material", "pellet"}}});
  doc["particles"] = json::array({{{"type", "fill"}, {"species", "p"}, {"count", 100},
                                   {"region", {{"type", "cylinder"}, {"base", {0, 0, 0.0002}}, {"axis", {0, 0, 1}},
                                               {"radius", 0.02}, {"length", 0.015}}},
                                   {"velocity", {0, 0, -1.0}}}});
  doc["pipeline"] = json::array(
      {{{"plugin", "body.gravity"}},
       {{"plugin", "contact.hertz_mindlin"}, {"params", {{"restitution", 0.73}, {"friction", 0.5}}}},
       {{"plugin", "liquid.bridges"}, {"params", {{"liquid", "water"}, {"initial_liquid_volume", 1e-9}}}},
       {{"plugin", "liquid.capillary_israelachvili"}, {"params", {{"liquid", "water"}}}},
       {{"plugin", "liquid.viscous_lubrication"}, {"params", {{"liquid", "water"}}}},
       {{"plugin", "source.droplet_nozzle"},
        {"params", {{"position", {0, 0, 0.04}}, {"axis", {0, 0, -1}}, {"cone_angle", 40.0}, {"droplet_diameter", 2e-4},
                    {"speed", 20.0}, {"droplet_rate", 4e5}, {"seed", 7}, {"liquid", "water"}, {"drag", false},
                    {"pressure_gradient", false}}}},
       {{"plugin", "sensor.contact_duration"}},
       {{"plugin", "writer.csv"}, {"params", {{"mode", "observables"}, {"file", "observables.csv"}}}},
       {{"plugin", "writer.vtk"}, {"params", {{"every", 5}}}}});
  return doc;
}

inline void write_config(const fs::path& dir, const json& doc) { std::ofstream(dir / "scene.json") << doc.dump(2); }

}  // namespace granula::restart_test
