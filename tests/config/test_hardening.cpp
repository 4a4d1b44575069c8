// SPDX-License-Identifier: MIT
// Inputs hardened (issue 11, item 6): nesting beyond the documented limit is
// refused while parsing, numbers beyond a double and integers beyond 2^63 are
// named by their JSON pointer, counts have limits, a folder is no config, a
// force plugin twice and a duration below one step are config problems.
#include <filesystem>

#include "config_test_util.hpp"

namespace granula::kernel::test {
namespace {

using nlohmann::json;

ConfigError parse_error_of(const std::string& text) {
  try {
    parse_json_text(text, "configs/bad.json");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text.substr(0, 80);
  return ConfigError("", {});
}

std::string nested(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

TEST(Hardening, NestingBeyondTheLimitIsRefusedAtItsPointer) {
  EXPECT_NO_THROW(parse_json_text(nested(kMaxJsonNesting), "x"));
  const auto e = parse_error_of("{\"a\": " + nested(kMaxJsonNesting) + "}");
  ASSERT_EQ(e.problems().size(), 1u) << e.what();
  std::string pointer = "/a";
  for (int k = 0; k < kMaxJsonNesting - 1; ++k) pointer += "/0";
  EXPECT_EQ(e.problems()[0].pointer, pointer);
  EXPECT_EQ(e.problems()[0].message.rfind("nested deeper than 64 levels of arrays and objects", 0), 0u) << e.what();
  // The document that crashed the schema resolver: refused, not recursed into.
  const auto deep = parse_error_of(nested(50000));
  EXPECT_NE(std::string(deep.what()).find("nested deeper than 64 levels"), std::string::npos);
}

TEST(Hardening, NumberOverflowNamesItsPointer) {
  const auto e = parse_error_of(R"({"time": {"dt": 1e-6}, "list": [1, {"x": [0, -1e400]}]})");
  ASSERT_EQ(e.problems().size(), 1u) << e.what();
  EXPECT_EQ(e.problems()[0].pointer, "/list/1/x/1");
  EXPECT_EQ(e.problems()[0].message,
            "expected a number within the range of a double (magnitude up to 1.8e308), got -1e400");
  // Large integers are not doubles: 2^64 and beyond parse as doubles and stay
  // accepted where a number is expected.
  EXPECT_NO_THROW(parse_json_text(R"({"a": 18446744073709551616})", "x"));
}

TEST(Hardening, SetValuesAreLimitedLikeFiles) {
  const auto p = problems_of(valid_config(), {{"/time/dt", "1e999"}, {"/description", nested(80)}});
  EXPECT_EQ(message_at(p, "/time/dt"),
            "cannot set: expected a number within the range of a double (magnitude up to 1.8e308), got 1e999")
      << listing(p);
  EXPECT_EQ(message_at(p, "/description").rfind("cannot set: nested deeper than 64 levels", 0), 0u) << listing(p);
}

TEST(Hardening, IntegersBeyond2To63AndHugeCountsNameTheirPointer) {
  json doc = valid_config();
  doc["run"] = {{"seed", 9223372036854775808ull}, {"threads", 18446744073709551615ull}};
  doc["particles"][0]["count"] = 1000000000000000;
  doc["particles"][1]["seed"] = 9223372036854775807ll;  // the largest accepted
  auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/run/seed"), "expected an integer below 2^63 (at most 9223372036854775807), got 9223372036854775808")
      << listing(p);
  EXPECT_EQ(message_at(p, "/run/threads"),
            "expected an integer below 2^63 (at most 9223372036854775807), got 18446744073709551615")
      << listing(p);
  EXPECT_EQ(message_at(p, "/particles/0/count"), "must be >= 1 and <= 2147483647, got 1000000000000000") << listing(p);
  EXPECT_EQ(message_at(p, "/particles/1/seed"), "<none>") << listing(p);
  doc = valid_config();
  doc["time"] = {{"dt", 1e-6}, {"steps", 1e30}};
  p = problems_of(doc);
  EXPECT_NE(listing(p).find("/time/steps: expected an integer, got 1e+30"), std::string::npos) << listing(p);
  // 2^53 + 2: the bound compares as a double, where 2^53 + 1 is 2^53.
  doc["time"] = {{"dt", 1e-6}, {"steps", 9007199254740994ull}};
  p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/time/steps"), "must be >= 1 and <= 9007199254740992, got 9007199254740994") << listing(p);
}

TEST(Hardening, DurationNeedsOneStepAndAtMost2To53) {
  json doc = valid_config();
  doc["time"] = {{"dt", 1e-3}, {"duration", 4e-4}};
  auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/time/duration"),
            "expected at least one time step (/time/dt = 0.001 s), got 0.0004 s, which rounds to 0 steps")
      << listing(p);
  doc["time"] = {{"dt", 1e-3}, {"duration", 6e-4}};  // rounds to one step
  EXPECT_EQ(message_at(problems_of(doc), "/time/duration"), "<none>");
  doc["time"] = {{"dt", 1e-20}, {"duration", 1.0}};
  p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/time/duration").rfind("expected at most 2^53 time steps of /time/dt = 1e-20 s, got 1.0 s", 0),
            0u)
      << listing(p);
}

TEST(Hardening, AForcePluginTwiceIsRefused) {
  json doc = valid_config();
  doc["pipeline"].push_back({{"plugin", "test.contact"}, {"name", "second"}, {"params", {{"restitution", 0.5}}}});
  const auto p = problems_of(doc);
  EXPECT_EQ(message_at(p, "/pipeline/1/plugin"),
            "force plugin \"test.contact\" appears twice (also at /pipeline/0): each instance adds its force, so the "
            "pipeline would count that model twice; expected each force plugin at most once")
      << listing(p);
}

TEST(Hardening, AFolderIsNoConfig) {
  const auto dir = std::filesystem::path(GRANULA_TEST_BINARY_DIR) / "hardening_folder.json";
  std::filesystem::create_directories(dir);
  try {
    read_json_file(dir, "configs/folder.json");
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "error: configs/folder.json: 1 problem\n  is a folder, expected a JSON config file");
  }
}

}  // namespace
}  // namespace granula::kernel::test
