// SPDX-License-Identifier: MIT
// A config built on a base config: merge of its keys, JSON Patch operations,
// chains, and the errors (missing base, cycle, failing operation).
#include <gtest/gtest.h>

#include <fstream>

#include "config/config.hpp"
#include "support/scene.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

void write(const fs::path& file, const json& doc) { std::ofstream(file) << doc.dump(2); }

json gravity_scene() {
  json doc = granula::test::pellet_scene(1e-4, 10);
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}}});
  return doc;
}

std::string load_error(const fs::path& file) {
  try {
    granula::kernel::load_config(file, {}, granula::test::registry());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigBase, MergesKeysThenAppliesThePatch) {
  const auto dir = granula::test::scratch_dir("merge");
  write(dir / "base.json", gravity_scene());
  write(dir / "case.json",
        json{{"base", "base.json"},
             {"time", {{"steps", 25}}},  // merged into the base's time: dt stays
             {"patch", json::array({{{"op", "replace"}, {"path", "/pipeline/0/params/g"}, {"value", {0, 0, -1.62}}},
                                    {{"op", "add"}, {"path", "/pipeline/-"},
                                     {"value", {{"plugin", "writer.csv"}, {"name", "extra"}, {"params", json::object()}}}}})}});
  const auto c = granula::kernel::load_config(dir / "case.json", {}, granula::test::registry());
  EXPECT_EQ(c.doc["time"]["steps"], 25);
  EXPECT_EQ(c.doc["time"]["dt"], 1e-4);
  EXPECT_EQ(c.doc["pipeline"][0]["params"]["g"], json({0, 0, -1.62}));
  EXPECT_EQ(c.doc["pipeline"].size(), 2u);
  EXPECT_FALSE(c.doc.contains("base"));
  EXPECT_FALSE(c.doc.contains("patch"));
}

TEST(ConfigBase, BasesChainAndPathsAreRelativeToEachFile) {
  const auto dir = granula::test::scratch_dir("chain");
  fs::create_directories(dir / "cases");
  write(dir / "base.json", gravity_scene());
  write(dir / "cases" / "mid.json", json{{"base", "../base.json"}, {"time", {{"steps", 7}}}});
  write(dir / "cases" / "leaf.json", json{{"base", "mid.json"}, {"output", {{"interval", 0.5}}}});
  const auto c = granula::kernel::load_config(dir / "cases" / "leaf.json", {}, granula::test::registry());
  EXPECT_EQ(c.doc["time"]["steps"], 7);
  EXPECT_EQ(c.doc["output"]["interval"], 0.5);
}

TEST(ConfigBase, ProblemsNameTheFileAndTheKey) {
  const auto dir = granula::test::scratch_dir("errors");
  write(dir / "base.json", gravity_scene());
  write(dir / "missing.json", json{{"base", "nope.json"}});
  std::string e = load_error(dir / "missing.json");
  EXPECT_NE(e.find("missing.json"), std::string::npos) << e;
  EXPECT_NE(e.find("/base: no config file"), std::string::npos) << e;

  write(dir / "a.json", json{{"base", "b.json"}});
  write(dir / "b.json", json{{"base", "a.json"}});
  e = load_error(dir / "a.json");
  EXPECT_NE(e.find("cycle"), std::string::npos) << e;

  write(dir / "bad_op.json",
        json{{"base", "base.json"},
             {"patch", json::array({{{"op", "replace"}, {"path", "/time/dt"}, {"value", 2e-4}},
                                    {{"op", "replace"}, {"path", "/pipeline/5/params/g"}, {"value", 1}}})}});
  e = load_error(dir / "bad_op.json");
  EXPECT_NE(e.find("bad_op.json"), std::string::npos) << e;
  EXPECT_NE(e.find("/patch/1:"), std::string::npos) << e;

  write(dir / "no_base.json", json{{"patch", json::array()}});
  e = load_error(dir / "no_base.json");
  EXPECT_NE(e.find("/patch: a patch needs a \"base\""), std::string::npos) << e;

  // What the chain produces is validated like any config: a typo the patch
  // brings in is reported at its pointer.
  write(dir / "typo.json", json{{"base", "base.json"},
                                {"patch", json::array({{{"op", "add"}, {"path", "/pipeline/0/params/gg"}, {"value", 1}}})}});
  e = load_error(dir / "typo.json");
  EXPECT_NE(e.find("/pipeline/0/params/gg"), std::string::npos) << e;
}

TEST(ConfigBase, RelativePathsMayResolveAgainstTheBasesFolder) {
  // A generated case (a study's variant) lives apart from its base: with
  // "relative_paths": "base" the base's relative paths (meshes, particle
  // files, gas grids) resolve against the base's folder, through its own
  // "relative_paths" too.
  const auto dir = granula::test::scratch_dir("relative_paths");
  fs::create_directories(dir / "scene");
  fs::create_directories(dir / "study" / "runs" / "v");
  write(dir / "scene" / "base.json", gravity_scene());
  write(dir / "scene" / "mid.json", json{{"base", "base.json"}});
  const fs::path mid = dir / "scene" / "mid.json";
  write(dir / "study" / "runs" / "v" / "config.json",
        json{{"base", mid.string()}, {"relative_paths", "base"},
             {"patch", json::array({{{"op", "replace"}, {"path", "/time/dt"}, {"value", 2e-4}}})}});
  auto c = granula::kernel::load_config(dir / "study" / "runs" / "v" / "config.json", {}, granula::test::registry());
  EXPECT_EQ(c.base_dir, fs::weakly_canonical(dir / "scene"));
  EXPECT_EQ(c.doc["time"]["dt"], 2e-4);
  EXPECT_FALSE(c.doc.contains("relative_paths"));
  // Without it, the file's own folder, as before.
  write(dir / "study" / "runs" / "v" / "plain.json", json{{"base", mid.string()}});
  c = granula::kernel::load_config(dir / "study" / "runs" / "v" / "plain.json", {}, granula::test::registry());
  EXPECT_EQ(fs::weakly_canonical(c.base_dir), fs::weakly_canonical(dir / "study" / "runs" / "v"));

  write(dir / "scene" / "bad.json", json{{"base", "base.json"}, {"relative_paths", "mine"}});
  std::string e = load_error(dir / "scene" / "bad.json");
  EXPECT_NE(e.find("/relative_paths: expected \"base\", got \"mine\""), std::string::npos) << e;
  write(dir / "scene" / "lonely.json", json{{"relative_paths", "base"}});
  e = load_error(dir / "scene" / "lonely.json");
  EXPECT_NE(e.find("/relative_paths: needs a \"base\""), std::string::npos) << e;
}

TEST(RepositoryConfigs, EveryShippedConfigLoadsWithItsPlugins) {
  // What `granula check` does, for every run config under configs/ (the
  // rotor granulator's cases and their bases included): the chains resolve,
  // every plugin exists and accepts its params, references and paths resolve.
  int checked = 0;
  const fs::path root = fs::path(GRANULA_SOURCE_DIR) / "configs";
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".json" || entry.path().string().find("/runs/") != std::string::npos) continue;
    const json doc = json::parse(std::ifstream(entry.path()));
    if (!doc.is_object() || !(doc.contains("time") || doc.contains("base"))) continue;  // not a run config
    if (doc.contains("variants")) continue;  // a study file (granula study, docs/study.md)
    try {
      granula::kernel::load_config(entry.path(), {}, granula::test::registry());
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": " << e.what();
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);  // the small examples and the rotor granulator's base, 4 cases, 4 quick cases
}

TEST(RepositoryConfigs, TheDefaultSceneIsTheWaterQuickCase) {
  EXPECT_EQ(granula::kernel::default_scene_file().filename(), "case_II_water_quick.json");
  const auto c = granula::kernel::load_default_config({}, granula::test::registry());
  EXPECT_EQ(c.doc["species"][0]["radius"], 2.1e-3);
  EXPECT_EQ(c.doc["particles"][0]["count"], 8139);
}
