// SPDX-License-Identifier: MIT
// A run folder holds one run: a folder with an earlier run is refused, unless
// --overwrite (which deletes granula's files, nothing else) or --restart;
// --threads 0 means every core, over /run/threads.
#include <gtest/gtest.h>
#include <omp.h>

#include "restart/restart_support.hpp"

namespace {
using namespace granula::restart_test;
}  // namespace

TEST(RunFolder, AnEarlierRunIsRefusedAndOverwriteReplacesOnlyGranulasFiles) {
  const fs::path dir = scratch("folder");
  write_config(dir, dry_scene(300));
  ASSERT_EQ(run_granula("run scene.json --out run --quiet", dir).exit_code, 0);
  ASSERT_FALSE(checkpoint_steps(dir / "run").empty());
  std::ofstream(dir / "run" / "notes.txt") << "mine\n";

  const Result again = run_granula("run scene.json --out run --quiet", dir);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("output folder run holds an earlier run (resolved_config.json, summary.json"),
            std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--restart run"), std::string::npos) << again.err;
  EXPECT_EQ(json::parse(slurp(dir / "run" / "summary.json")).at("status"), "completed") << "left as it was";

  // The new run writes no checkpoint: the old ones must be gone, notes.txt kept.
  const Result over = run_granula("run scene.json --out run --quiet --overwrite --set /run/checkpoint/every_steps=0 "
                              "--set /time/steps=200",
                              dir);
  ASSERT_EQ(over.exit_code, 0) << over.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoints"));
  EXPECT_EQ(slurp(dir / "run" / "notes.txt"), "mine\n");
  EXPECT_EQ(json::parse(slurp(dir / "run" / "summary.json")).at("steps"), 200);

  const Result both = run_granula("run scene.json --restart run --overwrite", dir);
  EXPECT_EQ(both.exit_code, 2) << both.err;
}

TEST(RunFolder, ThreadsZeroMeansEveryCore) {
  const int cores = omp_get_num_procs();
  if (cores < 2) GTEST_SKIP() << "one core: 0 and 1 thread cannot be told apart";
  const fs::path dir = scratch("threads");
  json doc = dry_scene(50);
  doc["run"]["threads"] = 1;
  write_config(dir, doc);
  ASSERT_EQ(run_granula("run scene.json --out one --quiet", dir).exit_code, 0);
  EXPECT_EQ(json::parse(slurp(dir / "one" / "summary.json")).at("threads"), 1);
  const Result r = run_granula("run scene.json --out all --quiet --threads 0", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(slurp(dir / "all" / "summary.json")).at("threads"), cores);
}
