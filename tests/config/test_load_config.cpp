// SPDX-License-Identifier: MIT
// A valid config loads, with every documented default filled in.
#include <fstream>
#include <sstream>

#include "config_test_util.hpp"

namespace granula::kernel::test {
namespace {

using nlohmann::json;

TEST(LoadConfig, ValidConfigPassesAndGetsDocumentedDefaults) {
  const LoadedConfig c = load_config_json(valid_config(), "test.json", "/tmp", {}, test_registry());
  const json& d = c.doc;
  EXPECT_EQ(c.source_name, "test.json");
  EXPECT_EQ(c.base_dir, std::filesystem::path("/tmp"));
  // The defaults docs/config.md promises.
  EXPECT_EQ(d["time"]["expected_impact_speed"], 5.0);
  EXPECT_EQ(d["neighbor"]["sort_every_rebuilds"], 2);
  EXPECT_EQ(d["run"]["threads"], 0);
  EXPECT_EQ(d["run"]["seed"], 1);
  EXPECT_EQ(d["run"]["warmup_steps"], 0);
  EXPECT_EQ(d["run"]["stability_guard"],
            json({{"enabled", true}, {"check_every", 1}, {"max_overlap_fraction", 0.1}, {"energy_check", "auto"},
                  {"energy_growth_tolerance", 0.01}, {"max_lost_fraction", 0.1}}));
  EXPECT_EQ(d["output"]["dir"], "out");
  EXPECT_EQ(d["output"]["progress_interval_s"], 2.0);
  EXPECT_EQ(d["output"]["contacts"], true);
  EXPECT_EQ(d["materials"][0]["properties"], json::object());
  EXPECT_EQ(d["materials"][1]["properties"]["surface_tension"], 0.072);  // kept
  // Defaults inside if/then branches and nested objects of array items.
  EXPECT_EQ(d["walls"][0]["motion"]["rotation"]["axis_point"], json({0, 0, 0}));
  EXPECT_EQ(d["walls"][1]["side"], "inside");
  EXPECT_FALSE(d["walls"][2].contains("side"));  // a plane has no side
  EXPECT_EQ(d["walls"][3]["scale"], 1.0);
  EXPECT_EQ(d["particles"][0]["arrangement"], "random");
  EXPECT_EQ(d["particles"][0]["velocity"], json({0, 0, 0}));
  EXPECT_FALSE(d["particles"][0].contains("seed"));  // no default: derived from run.seed
  EXPECT_EQ(d["particles"][1]["arrangement"], "lattice");
  EXPECT_FALSE(d["particles"][3].contains("velocity"));  // no default: the file's own velocities
  // Plugin params: the plugin schema's defaults, nested and in array items.
  const json& params = d["pipeline"][0]["params"];
  EXPECT_EQ(params["restitution"], 0.73);
  EXPECT_EQ(params["friction"], 0.5);
  EXPECT_EQ(params["model"], "hertz");
  EXPECT_EQ(params["nozzle"], json({{"direction", {0, 0, -1}}, {"rate", 1e-6}}));
  EXPECT_EQ(params["zones"], json::array());
  EXPECT_EQ(d["pipeline"][0]["name"], "test.contact");  // instance name defaults to the id
}

TEST(LoadConfig, MissingParamsBecomeEmptyThenDefaults) {
  json doc = valid_config();
  doc["pipeline"] = json::parse(R"([{ "plugin": "test.contact", "name": "a", "params": { "restitution": 0.5,
      "zones": [ { "radius": 0.1 }, { "radius": 0.2, "weight": 3 } ] } }])");
  const LoadedConfig c = load_config_json(doc, "t", ".", {}, test_registry());
  EXPECT_EQ(c.doc["pipeline"][0]["params"]["zones"][0]["weight"], 1.0);
  EXPECT_EQ(c.doc["pipeline"][0]["params"]["zones"][1]["weight"], 3);
  EXPECT_EQ(c.doc["pipeline"][0]["name"], "a");

  // A plugin whose params are left out entirely still gets its required key checked.
  doc["pipeline"] = json::parse(R"([{ "plugin": "test.contact" }])");
  const auto problems = problems_of(doc);
  EXPECT_EQ(message_at(problems, "/pipeline/0/params"), "missing required key \"restitution\"") << listing(problems);
}

TEST(LoadConfig, ResolvedConfigIsValidAgain) {
  // Filling defaults must not create anything the schemas refuse.
  const LoadedConfig c = load_config_json(valid_config(), "t", ".", {}, test_registry());
  EXPECT_TRUE(problems_of(c.doc).empty()) << listing(problems_of(c.doc));
}

// The example of docs/config.md is a valid config (with test.contact standing in for its plugins).
TEST(LoadConfig, DocumentationExampleValidates) {
  std::ifstream in(std::string(GRANULA_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md not found";
  std::stringstream text;
  text << in.rdbuf();
  const std::string md = text.str();
  const auto begin = md.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = md.find("```", begin + 8);
  json doc = json::parse(md.substr(begin + 8, end - begin - 8));
  ASSERT_TRUE(doc.contains("pipeline"));
  doc["pipeline"] = json::parse(R"([{ "plugin": "test.contact", "params": { "restitution": 0.73 } }])");
  const auto problems = problems_of(doc);
  EXPECT_TRUE(problems.empty()) << listing(problems);
}

// Every config at the top of configs/ and bench/ passes the kernel schema, so
// the schema and the configs the project ships cannot drift apart. Their
// plugins are others' work, so each pipeline is replaced by test.contact
// (tests/pipeline loads every config under configs/ with its real plugins).
TEST(LoadConfig, RepositoryConfigsValidate) {
  int checked = 0;
  for (const char* folder : {"configs", "bench"}) {
    const auto dir = std::filesystem::path(GRANULA_SOURCE_DIR) / folder;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      json doc = read_json_file(entry.path(), entry.path().string());
      if (!doc.is_object() || !doc.contains("time")) continue;  // not a run config
      doc["pipeline"] = json::parse(R"([{ "plugin": "test.contact", "params": { "restitution": 0.5 } }])");
      const auto problems = problems_of(doc);
      EXPECT_TRUE(problems.empty()) << entry.path() << listing(problems);
      ++checked;
    }
  }
  EXPECT_GE(checked, 1) << "configs/default.json at least";
}

TEST(LoadConfig, ReadsFileAndResolvesBaseDir) {
  const auto dir = std::filesystem::path(GRANULA_TEST_BINARY_DIR) / "load_config_file";
  std::filesystem::create_directories(dir);
  const auto file = dir / "scene.json";
  std::ofstream(file) << valid_config().dump(2);
  const LoadedConfig c = load_config(file, {}, test_registry());
  EXPECT_EQ(c.source_name, file.string());
  EXPECT_EQ(c.base_dir, std::filesystem::absolute(file).parent_path());
}

TEST(LoadConfig, MissingFileIsAConfigError) {
  try {
    load_config("no/such/config.json", {}, test_registry());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "error: no/such/config.json: 1 problem\n  cannot read the file: No such file or directory");
  }
}

}  // namespace
}  // namespace granula::kernel::test
