// SPDX-License-Identifier: MIT
// --set /json/pointer=value, applied before validation.
#include "config_test_util.hpp"

namespace granula::kernel::test {
namespace {

using nlohmann::json;

LoadedConfig load_with(const std::vector<std::string>& sets, json doc = valid_config()) {
  std::vector<ConfigOverride> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  return load_config_json(std::move(doc), "t", ".", overrides, test_registry());
}

TEST(Overrides, ValueIsJsonElseString) {
  const auto c = load_with({"/time/dt=1e-6", "/output/dir=run 2", "/output/contacts=false",
                            "/pipeline/0/params/friction=0.3", "/domain/max=[1,1,1]", "/output/interval=0.02"});
  EXPECT_EQ(c.doc["time"]["dt"], 1e-6);
  EXPECT_EQ(c.doc["output"]["dir"], "run 2");
  EXPECT_EQ(c.doc["output"]["contacts"], false);
  EXPECT_EQ(c.doc["pipeline"][0]["params"]["friction"], 0.3);
  EXPECT_EQ(c.doc["domain"]["max"], json({1, 1, 1}));
}

TEST(Overrides, ReachIntoSectionsTheFileLeavesOut) {
  // "run" and the plugin's "params" are absent in the file; their empty
  // defaults are in place before the overrides apply.
  json doc = valid_config();
  doc["pipeline"][0] = {{"plugin", "test.contact"}};
  const auto c = load_with({"/run/threads=4", "/pipeline/0/params/restitution=0.6"}, doc);
  EXPECT_EQ(c.doc["run"]["threads"], 4);
  EXPECT_EQ(c.doc["run"]["seed"], 1);  // and the rest of the defaults after them
  EXPECT_EQ(c.doc["pipeline"][0]["params"]["restitution"], 0.6);
}

TEST(Overrides, ArrayIndexAndAppend) {
  const auto c = load_with({"/materials/1/density=8000", "/materials/-={\"name\":\"glass\",\"density\":2500}"});
  EXPECT_EQ(c.doc["materials"][1]["density"], 8000);
  EXPECT_EQ(c.doc["materials"][2]["name"], "glass");
}

TEST(Overrides, OverriddenValuesAreValidated) {
  const auto p = problems_of(valid_config(), {parse_override("/time/dt=-1"), parse_override("/time/dtt=1")});
  EXPECT_EQ(message_at(p, "/time/dt"), "must be > 0, got -1") << listing(p);
  EXPECT_EQ(message_at(p, "/time/dtt"), "unknown key; did you mean \"dt\"?") << listing(p);
}

TEST(Overrides, MissingParentIsNamed) {
  const auto p = problems_of(valid_config(), {parse_override("/timee/dt=1"), parse_override("/walls/9/radius=1"),
                                              parse_override("/time/dt/x=1")});
  ASSERT_EQ(p.size(), 3u) << listing(p);
  EXPECT_EQ(message_at(p, "/timee/dt"), "cannot set: /timee does not exist; did you mean \"/time\"?");
  EXPECT_EQ(message_at(p, "/walls/9/radius"), "cannot set: /walls/9 does not exist (/walls has 4 entries)");
  EXPECT_EQ(message_at(p, "/time/dt/x"), "cannot set: /time/dt is a number, not an object or array");
}

TEST(Overrides, MalformedTextIsAUsageError) {
  EXPECT_THROW(parse_override("/time/dt"), std::invalid_argument);       // no '='
  EXPECT_THROW(parse_override("time/dt=1"), std::invalid_argument);      // not a pointer
  EXPECT_THROW(parse_override("/a~2b=1"), std::invalid_argument);        // bad escape
  const auto o = parse_override("/a~1b/c=x=y");                          // first '=' splits
  EXPECT_EQ(o.pointer, "/a~1b/c");
  EXPECT_EQ(o.value, "x=y");
}

}  // namespace
}  // namespace granula::kernel::test
