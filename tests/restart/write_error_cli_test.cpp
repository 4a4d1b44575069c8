// SPDX-License-Identifier: MIT
// A write error (a full disk) on any kernel output file stops the run with a
// non-zero exit and an error naming the file; where the summary itself can
// still be written it says "failed". The disk fills through the kernel's test
// hook GRANULA_FAULT_WRITE=NAME:BYTES (kernel/io/output_file.hpp): every write
// to NAME fails once BYTES bytes are in it.
#include <gtest/gtest.h>

#include "restart/restart_support.hpp"

namespace {

using namespace granula::restart_test;

struct Case {
  const char* file;
  int bytes;
  bool summary_failed;  // summary.json exists and says "failed"
};

void check(const Case& c) {
  const fs::path dir = scratch(c.file);
  write_config(dir, dry_scene(400));
  const Result r = run_granula("run scene.json --out run --quiet", dir,
                           "GRANULA_FAULT_WRITE=" + std::string(c.file) + ":" + std::to_string(c.bytes));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error: cannot write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  if (c.summary_failed) {
    const json summary = json::parse(slurp(dir / "run" / "summary.json"));
    EXPECT_EQ(summary.at("status"), "failed");
    EXPECT_NE(summary.at("error").get<std::string>().find(c.file), std::string::npos) << summary.dump(2);
    expect_complete_csv(dir / "run" / "timeseries.csv");
    expect_complete_csv(dir / "run" / "contacts.csv");
    EXPECT_FALSE(fs::exists(dir / "run" / "particles_final.csv"));
  }
}

}  // namespace

TEST(WriteErrors, ResolvedConfig) { check({"resolved_config.json", 100, false}); }
TEST(WriteErrors, TimeSeriesMidRun) { check({"timeseries.csv", 1200, true}); }
TEST(WriteErrors, Contacts) { check({"contacts.csv", 200, true}); }
TEST(WriteErrors, ParticlesFinal) { check({"particles_final.csv", 1000, true}); }
TEST(WriteErrors, Checkpoint) { check({"checkpoint_000000000200.gck", 1000, true}); }
TEST(WriteErrors, Summary) { check({"summary.json", 10, false}); }
