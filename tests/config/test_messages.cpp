// SPDX-License-Identifier: MIT
// Each kind of problem gets the right JSON pointer and a message saying what
// was expected and what was found. Expected texts are written out by hand from
// the schemas' bounds (kernel_schema.json, test_contact_schema.json).
#include "config_test_util.hpp"

namespace granula::kernel::test {
namespace {

using nlohmann::json;

TEST(Messages, ReportFormatOfTheStyleGuide) {
  json doc = valid_config();
  doc["pipeline"] = json::parse(R"([
    { "plugin": "test.contact", "name": "first", "params": { "restitution": 0.5 } },
    { "plugin": "test.contact", "params": { "fricton": 0.4, "restitution": 1.4 } } ])");
  try {
    load_config_json(doc, "configs/drum.json", ".", {}, test_registry());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "error: configs/drum.json: 2 problems\n"
              "  /pipeline/1/params/fricton: unknown key for test.contact; did you mean \"friction\"?\n"
              "  /pipeline/1/params/restitution: must be > 0 and <= 1, got 1.4");
    EXPECT_EQ(e.source(), "configs/drum.json");
    EXPECT_EQ(e.problems().size(), 2u);
  }
}

TEST(Messages, UnknownKernelKeyWithSuggestion) {
  json doc = valid_config();
  doc["neighbor"]["skn"] = 1;
  const auto p = problems_of(doc);
  ASSERT_EQ(p.size(), 1u) << listing(p);
  EXPECT_EQ(message_at(p, "/neighbor/skn"), "unknown key; did you mean \"skin\"?");
}

TEST(Messages, UnknownKeyWithoutCloseMatchListsAllowedKeys) {
  json doc = valid_config();
  doc["walls"][0]["length"] = 0.1;  // a cylinder's key on a disc: the disc's keys are listed
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/walls/0/length"),
            "unknown key; allowed: \"center\", \"material\", \"motion\", \"name\", \"normal\", \"radius\", \"type\"")
      << listing(p);
}

TEST(Messages, WrongType) {
  json doc = valid_config();
  doc["time"]["dt"] = "abc";
  doc["time"].erase("duration");
  doc["time"]["steps"] = 2.5;
  doc["domain"]["min"] = "abc";
  doc["output"]["contacts"] = 1;
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/time/dt"), "expected a number, got \"abc\"") << listing(p);
  EXPECT_EQ(message_at(p, "/time/steps"), "expected an integer, got 2.5") << listing(p);
  EXPECT_EQ(message_at(p, "/domain/min"), "expected an array of 3 numbers, got \"abc\"") << listing(p);
  EXPECT_EQ(message_at(p, "/output/contacts"), "expected a boolean, got 1") << listing(p);
}

TEST(Messages, OutOfRangeNamesTheWholeRange) {
  json doc = valid_config();
  doc["materials"][0]["poisson_ratio"] = 0.5;  // [0, 0.5)
  doc["materials"][0]["density"] = -1;
  doc["particles"][0]["count"] = 0;
  doc["pipeline"][0]["params"]["restitution"] = 0;
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/materials/0/poisson_ratio"), "must be >= 0 and < 0.5, got 0.5") << listing(p);
  EXPECT_EQ(message_at(p, "/materials/0/density"), "must be > 0, got -1") << listing(p);
  EXPECT_EQ(message_at(p, "/particles/0/count"), "must be >= 1 and <= 2147483647, got 0") << listing(p);
  EXPECT_EQ(message_at(p, "/pipeline/0/params/restitution"), "must be > 0 and <= 1, got 0") << listing(p);
  EXPECT_EQ(p.size(), 4u) << listing(p);
}

TEST(Messages, VectorLength) {
  json doc = valid_config();
  doc["domain"]["max"] = {1, 1};
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/domain/max"), "expected exactly 3 items, got 2") << listing(p);
}

TEST(Messages, MissingRequiredKey) {
  json doc = valid_config();
  doc["time"].erase("dt");
  doc["walls"][1].erase("radius");
  doc.erase("output");
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/time"), "missing required key \"dt\"") << listing(p);
  EXPECT_EQ(message_at(p, "/walls/1"), "missing required key \"radius\"") << listing(p);
  EXPECT_EQ(message_at(p, ""), "missing required key \"output\"") << listing(p);
}

TEST(Messages, ExactlyOneOfDurationAndSteps) {
  json doc = valid_config();
  doc["time"]["steps"] = 100;
  auto p = problems_of(doc);
  ASSERT_EQ(p.size(), 1u) << listing(p);  // not also the branches' own "missing" errors
  EXPECT_EQ(message_at(p, "/time"), "expected exactly one of \"duration\" or \"steps\", found both");
  doc["time"].erase("steps");
  doc["time"].erase("duration");
  p = problems_of(doc);
  ASSERT_EQ(p.size(), 1u) << listing(p);
  EXPECT_EQ(message_at(p, "/time"), "expected exactly one of \"duration\" or \"steps\", found neither");
}

TEST(Messages, EnumWithSuggestion) {
  json doc = valid_config();
  doc["walls"][2]["type"] = "plan";
  doc["particles"][0]["arrangement"] = "lattise";
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/walls/2/type"),
            "expected one of \"plane\", \"disc\", \"cylinder\", \"mesh\", got \"plan\"; did you mean \"plane\"?")
      << listing(p);
  EXPECT_EQ(message_at(p, "/particles/0/arrangement"),
            "expected one of \"random\", \"lattice\", got \"lattise\"; did you mean \"lattice\"?")
      << listing(p);
}

TEST(Messages, NonZeroDirection) {
  json doc = valid_config();
  doc["walls"][2]["normal"] = {0, 0, 0};
  doc["pipeline"][0]["params"]["nozzle"] = {{"direction", {0.0, 0.0, 0.0}}};
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/walls/2/normal"), "must be a non-zero vector, got [0,0,0]") << listing(p);
  EXPECT_EQ(message_at(p, "/pipeline/0/params/nozzle/direction"), "must be a non-zero vector, got [0.0,0.0,0.0]")
      << listing(p);
}

TEST(Messages, BadCrossReferences) {
  json doc = valid_config();
  doc["species"][0]["material"] = "ceramc";
  doc["walls"][0]["material"] = "wood";
  doc["particles"][3]["species"] = "pelet";
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/species/0/material"), "unknown material \"ceramc\"; did you mean \"ceramic\"?") << listing(p);
  EXPECT_EQ(message_at(p, "/walls/0/material"),
            "unknown material \"wood\"; /materials defines \"ceramic\", \"steel\"") << listing(p);
  EXPECT_EQ(message_at(p, "/particles/3/species"), "unknown species \"pelet\"; did you mean \"pellet\"?") << listing(p);
}

TEST(Messages, DuplicateNames) {
  json doc = valid_config();
  doc["materials"][1]["name"] = "ceramic";
  doc["walls"][3]["name"] = "rotor";
  doc["pipeline"].push_back({{"plugin", "test.contact"}, {"params", {{"restitution", 0.5}}}});
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/materials/1/name"), "duplicate material name \"ceramic\" (also at /materials/0/name)")
      << listing(p);
  EXPECT_EQ(message_at(p, "/walls/3/name"), "duplicate wall name \"rotor\" (also at /walls/0/name)") << listing(p);
  // Two unnamed instances of one plugin share the default name.
  EXPECT_EQ(message_at(p, "/pipeline/1/name"), "duplicate instance name \"test.contact\" (also at /pipeline/0/name)")
      << listing(p);
}

TEST(Messages, UnknownPluginWithSuggestion) {
  json doc = valid_config();
  doc["pipeline"].push_back({{"plugin", "test.contcat"}, {"name", "x"}});
  doc["pipeline"].push_back({{"plugin", "body.gravity_field"}, {"name", "y"}});
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/pipeline/1/plugin"), "unknown plugin \"test.contcat\"; did you mean \"test.contact\"?")
      << listing(p);
  EXPECT_EQ(message_at(p, "/pipeline/2/plugin"), "unknown plugin \"body.gravity_field\"; available: \"test.contact\"")
      << listing(p);
}

TEST(Messages, MinMaxOrder) {
  json doc = valid_config();
  doc["domain"]["max"][2] = -0.05;
  doc["particles"][1]["region"]["min"][0] = 0.2;
  doc["species"][1]["radius_range"] = {3e-4, 2e-4};
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/domain/max/2"), "must be greater than /domain/min/2 = -0.05, got -0.05") << listing(p);
  EXPECT_EQ(message_at(p, "/particles/1/region/max/0"), "must be greater than /particles/1/region/min/0 = 0.2, got 0.1")
      << listing(p);
  EXPECT_EQ(message_at(p, "/species/1/radius_range"), "expected [min, max] with min <= max, got [0.0003,0.0002]")
      << listing(p);
}

TEST(Messages, SpeciesNeedsExactlyOneRadius) {
  json doc = valid_config();
  doc["species"][0]["radius_range"] = {1e-3, 2e-3};
  doc["species"][1].erase("radius_range");
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/species/0"), "expected exactly one of \"radius\" or \"radius_range\", found both") << listing(p);
  EXPECT_EQ(message_at(p, "/species/1"), "expected exactly one of \"radius\" or \"radius_range\", found neither")
      << listing(p);
}

TEST(Messages, ManyProblemsAreReportedTogetherSortedByPointer) {
  json doc = valid_config();
  doc["time"]["dt"] = 0;
  doc["walls"][0]["radius"] = -1;
  doc["species"][0]["material"] = "nope";
  doc["pipeline"][0]["params"]["model"] = "hertzian";
  doc["extra"] = true;
  const auto p = problems_of(doc);
  ASSERT_EQ(p.size(), 5u) << listing(p);
  std::vector<std::string> pointers;
  for (const auto& x : p) pointers.push_back(x.pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{"/extra", "/pipeline/0/params/model", "/species/0/material",
                                                "/time/dt", "/walls/0/radius"}));
}

}  // namespace
}  // namespace granula::kernel::test
