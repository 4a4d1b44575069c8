// SPDX-License-Identifier: MIT
// Study files through load_study (what `granula study` does before its
// engine runs): defaults filled, and problems reported like a run config's,
// each at its JSON pointer with the file named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config/config.hpp"
#include "config/study_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GRANULA_TEST_BINARY_DIR) / "scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "base.json") << "{}";
  return dir;
}

fs::path write(const fs::path& dir, const json& doc) {
  std::ofstream(dir / "s.json") << doc.dump(2);
  return dir / "s.json";
}

json minimal() {
  return {{"base", "base.json"},
          {"variants", {{"grid", json::array({{{"name", "dt"}, {"pointer", "/time/dt"}, {"values", {1e-6, 2e-6}}}})}}},
          {"metrics", {{"ke", {{"timeseries", "kinetic_energy"}, {"reduce", "last"}}}}}};
}

std::string problems_of(const fs::path& file) {
  try {
    granula::kernel::load_study(file, "s.json");
  } catch (const granula::kernel::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StudyFile, FillsDefaultsAndResolvesTheBase) {
  const auto dir = scratch("defaults");
  const auto study = granula::kernel::load_study(write(dir, minimal()), "s.json");
  EXPECT_EQ(study.doc["runner"], json({{"type", "local"}, {"jobs", 0}, {"threads", 1}}));
  EXPECT_EQ(study.doc["set"], json::object());
  EXPECT_EQ(study.doc["metrics"]["ke"]["chart"], true);
  EXPECT_FALSE(study.doc["metrics"]["ke"].contains("error"));  // the engine's default, by source
  EXPECT_EQ(study.base_file, fs::weakly_canonical(dir / "base.json"));
  EXPECT_TRUE(study.file.is_absolute());
}

TEST(StudyFile, ProblemsNameTheFileAndThePointer) {
  const auto dir = scratch("problems");
  json doc = minimal();
  doc["metrics"]["ke"]["reduc"] = "mean";
  doc["metrics"]["r"] = {{"expr", "ke"}, {"timeseries", "x"}};
  doc["variants"]["grid"][0]["pointer"] = "time/dt";
  doc["runner"] = {{"type", "slurm"}};
  doc["charts"] = json::array({{{"type", "sweep"}}});
  const std::string e = problems_of(write(dir, doc));
  EXPECT_NE(e.find("error: s.json: 5 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("/charts/0: missing required key \"x\""), std::string::npos) << e;
  EXPECT_NE(e.find("/metrics/ke/reduc: unknown key; did you mean \"reduce\"?"), std::string::npos) << e;
  EXPECT_NE(e.find("/metrics/r: expected exactly one of \"timeseries\", \"summary\", \"csv\", \"distribution\" or "
                   "\"expr\", found \"timeseries\", \"expr\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("/runner/type: expected one of \"local\", got \"slurm\""), std::string::npos) << e;
  EXPECT_NE(e.find("/variants/grid/0/pointer: expected a string matching \"^/\", got \"time/dt\""), std::string::npos)
      << e;
}

TEST(StudyFile, GridOrListAndAnExistingBase) {
  const auto dir = scratch("variants");
  json doc = minimal();
  doc["base"] = "nope.json";
  doc["variants"]["list"] = json::array({{{"name", "a"}}});
  const std::string e = problems_of(write(dir, doc));
  EXPECT_NE(e.find("/base: no config file"), std::string::npos) << e;
  EXPECT_NE(e.find("/variants: expected exactly one of \"grid\" or \"list\", found both"), std::string::npos) << e;
  std::ofstream(dir / "s.json") << "{\"base\": \"base.json\",\n \"base\": \"x\"}";
  const std::string twice = problems_of(dir / "s.json");
  EXPECT_NE(twice.find("key \"base\" appears twice"), std::string::npos) << twice;
}
