// SPDX-License-Identifier: MIT
// Continuing runs through the granula executable (docs/checkpoints.md):
//   - a run killed with SIGKILL at a random moment (seeded; the seed is
//     printed) and continued from its newest checkpoint ends bitwise identical
//     to an uninterrupted run: particles_final.csv (full precision),
//     timeseries.csv (no gap, no duplicate row), contacts.csv and the writers'
//     files; on a dry bed over a turning disc and on a wet bed under the
//     droplet nozzle (droplets in flight, bridges, the sensor's .part file);
//   - SIGTERM: exit 4, summary "interrupted", whole CSV rows, a checkpoint
//     that continues;
//   - corrupted and truncated checkpoints are refused by name and the
//     previous valid one is used; none valid, or another config: an error.
// A continued run is compared with a run made uninterrupted to the same
// length: a restart may extend /time/steps, so the interrupted run is started
// long and both are given the same end.
#include <gtest/gtest.h>

#include <random>

#include "restart/restart_support.hpp"

namespace {

using namespace granula::restart_test;

enum class Scene { kDry, kWet };

json scene_of(Scene s, const fs::path& dir, std::uint64_t steps) {
  return s == Scene::kDry ? dry_scene(steps) : wet_scene(dir, steps);
}

std::uint64_t seed_from_env_or_random() {
  if (const char* s = std::getenv("GRANULA_RESTART_TEST_SEED")) return std::strtoull(s, nullptr, 10);
  return std::random_device{}();
}

void kill_and_continue(Scene scene) {
  const std::uint64_t seed = seed_from_env_or_random();
  std::mt19937_64 rng(seed);
  const std::uint64_t wait_for = 100 * std::uniform_int_distribution<std::uint64_t>(2, 8)(rng);
  const int delay_ms = std::uniform_int_distribution<int>(0, 40)(rng);
  std::cout << "seed " << seed << " (rerun with GRANULA_RESTART_TEST_SEED=" << seed << "): SIGKILL " << delay_ms
            << " ms after the checkpoint at step " << wait_for << "\n";

  const fs::path dir = scratch(scene == Scene::kDry ? "dry" : "wet");
  write_config(dir, scene_of(scene, dir, 1000000));
  const pid_t pid = spawn_granula("run scene.json --out killed --quiet", dir);
  ASSERT_GT(pid, 0);
  const bool reached = wait_for_checkpoint(pid, dir / "killed", wait_for);
  if (!reached) {
    kill(pid, SIGKILL);
    wait_child(pid);
    FAIL() << "the run ended or stalled before its checkpoint at step " << wait_for << ": "
           << slurp(dir / "stderr_child");
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  ASSERT_EQ(wait_child(pid), 128 + SIGKILL);
  const auto steps = checkpoint_steps(dir / "killed");
  ASSERT_FALSE(steps.empty());
  std::cout << "killed with checkpoints at steps";
  for (auto s : steps) std::cout << ' ' << s;
  std::cout << "\n";
  // The same end for both runs: 300 steps past the newest checkpoint, not a
  // multiple of the output interval (the last row is the end's).
  const std::uint64_t end = steps.back() + 310;
  const std::string length = " --set /time/steps=" + std::to_string(end);

  const Result cont = run_granula("run scene.json --restart killed --quiet" + length, dir);
  ASSERT_EQ(cont.exit_code, 0) << cont.err;
  const Result ref = run_granula("run scene.json --out reference --quiet" + length, dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  expect_same_outputs(dir / "reference", dir / "killed");
  if (scene == Scene::kWet) {
    EXPECT_TRUE(slurp(dir / "reference" / "contact_durations.csv") == slurp(dir / "killed" / "contact_durations.csv"));
  }
  expect_steps_without_gap(dir / "killed" / "timeseries.csv", kOutputEvery, end);
  expect_complete_csv(dir / "killed" / "contacts.csv");
  const json summary = json::parse(slurp(dir / "killed" / "summary.json"));
  EXPECT_EQ(summary.at("status"), "completed");
  EXPECT_EQ(summary.at("steps"), end);
  EXPECT_EQ(summary.at("restarted_from").at("step"), steps.back());
  if (scene == Scene::kWet) {
    // The checkpoint really carried droplets in flight and bridges.
    const auto rows = lines(slurp(dir / "reference" / "timeseries.csv"));
    EXPECT_NE(rows.at(0).find("n_droplets"), std::string::npos);
  }
}

}  // namespace

TEST(Restart, DryRunKilledAndContinuedEndsBitwiseIdentical) { kill_and_continue(Scene::kDry); }

TEST(Restart, WetRunWithNozzleKilledAndContinuedEndsBitwiseIdentical) { kill_and_continue(Scene::kWet); }

TEST(Restart, SigtermLeavesAnInterruptedRunThatContinues) {
  const fs::path dir = scratch("term");
  write_config(dir, dry_scene(1000000));
  const pid_t pid = spawn_granula("run scene.json --out run --quiet", dir);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_checkpoint(pid, dir / "run", 300)) << slurp(dir / "stderr_child");
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  ASSERT_EQ(wait_child(pid), 4) << slurp(dir / "stderr_child");
  const std::string err = slurp(dir / "stderr_child");
  EXPECT_NE(err.find("interrupted by SIGTERM"), std::string::npos) << err;
  EXPECT_NE(err.find("granula run scene.json --restart run"), std::string::npos) << err;

  const json summary = json::parse(slurp(dir / "run" / "summary.json"));
  EXPECT_EQ(summary.at("status"), "interrupted");
  EXPECT_EQ(summary.at("signal"), "SIGTERM");
  const std::uint64_t stopped = summary.at("steps").get<std::uint64_t>();
  EXPECT_GE(stopped, 300u);
  // The checkpoint is the state the run stopped in.
  EXPECT_EQ(summary.at("checkpoint").get<std::string>(), checkpoint_file("run", stopped).string());
  EXPECT_TRUE(fs::exists(checkpoint_file(dir / "run", stopped)));
  EXPECT_FALSE(fs::exists(dir / "run" / "particles_final.csv"));
  for (const char* f : {"timeseries.csv", "contacts.csv", "observables.csv"}) expect_complete_csv(dir / "run" / f);
  const std::string pvd = slurp(dir / "run" / "vtk" / "particles.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << "writer.vtk closed its collection";

  const std::uint64_t end = stopped + 257;
  const std::string length = " --set /time/steps=" + std::to_string(end);
  const Result cont = run_granula("run scene.json --restart run --quiet" + length, dir);
  ASSERT_EQ(cont.exit_code, 0) << cont.err;
  const Result ref = run_granula("run scene.json --out reference --quiet" + length, dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  expect_same_outputs(dir / "reference", dir / "run");
  expect_steps_without_gap(dir / "run" / "timeseries.csv", kOutputEvery, end);
}

TEST(Restart, CorruptedAndTruncatedCheckpointsAreRefusedAndThePreviousOneIsUsed) {
  const fs::path dir = scratch("bad");
  write_config(dir, dry_scene(1000));
  ASSERT_EQ(run_granula("run scene.json --out run --quiet", dir).exit_code, 0);
  // The finished run is the reference; its newest three checkpoints remain.
  for (const char* f : {"particles_final.csv", "timeseries.csv", "contacts.csv"}) fs::copy_file(dir / "run" / f, dir / f);
  ASSERT_EQ(checkpoint_steps(dir / "run"), (std::vector<std::uint64_t>{700, 800, 900}));
  {
    std::fstream f(checkpoint_file(dir / "run", 900), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(5000);
    char c = 0;
    f.read(&c, 1);
    f.seekp(5000);
    c = static_cast<char>(c ^ 0x40);
    f.write(&c, 1);
  }
  fs::resize_file(checkpoint_file(dir / "run", 800), fs::file_size(checkpoint_file(dir / "run", 800)) / 2);

  const Result r = run_granula("run scene.json --restart run", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[warning] refusing checkpoint " + checkpoint_file("run", 900).string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("checksum"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[warning] refusing checkpoint " + checkpoint_file("run", 800).string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("continuing from " + checkpoint_file("run", 700).string()), std::string::npos) << r.err;
  for (const char* f : {"particles_final.csv", "timeseries.csv", "contacts.csv"})
    EXPECT_TRUE(slurp(dir / f) == slurp(dir / "run" / f)) << f;
  expect_steps_without_gap(dir / "run" / "timeseries.csv", kOutputEvery, 1000);

  // The run wrote new checkpoints at 800 and 900; damage all three.
  for (const auto step : checkpoint_steps(dir / "run")) fs::resize_file(checkpoint_file(dir / "run", step), 30);
  const Result none = run_granula("run scene.json --restart run", dir);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("none of its 3 checkpoints is valid"), std::string::npos) << none.err;
}

TEST(Restart, AnotherConfigIsRefused) {
  const fs::path dir = scratch("other");
  write_config(dir, dry_scene(300));
  ASSERT_EQ(run_granula("run scene.json --out run --quiet", dir).exit_code, 0);
  const Result r = run_granula("run scene.json --restart run --set /pipeline/1/params/friction=0.3", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("written for another config"), std::string::npos) << r.err;
  const Result none = run_granula("run scene.json --restart nowhere", dir);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no checkpoints folder"), std::string::npos) << none.err;
}
