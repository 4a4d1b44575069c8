// SPDX-License-Identifier: MIT
// JSON text: syntax errors name file, line and column; duplicate keys are refused.
#include "config_test_util.hpp"

namespace granula::kernel::test {
namespace {

ConfigError parse_error_of(const std::string& text) {
  try {
    parse_json_text(text, "configs/bad.json");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return ConfigError("", {});
}

TEST(JsonFile, SyntaxErrorNamesLineAndColumn) {
  // Line 3 holds the bad literal; its 'x' is the 8th character of the line.
  const auto e = parse_error_of("{\n  \"a\": 1,\n  \"b\": x\n}\n");
  ASSERT_EQ(e.problems().size(), 1u);
  EXPECT_EQ(e.problems()[0].message.rfind("line 3, column 8: syntax error", 0), 0u) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("error: configs/bad.json: 1 problem\n  line 3, column 8: ", 0), 0u) << e.what();
}

TEST(JsonFile, MissingCommaOnALaterLine) {
  const auto e = parse_error_of("{\n  \"a\": 1\n  \"b\": 2\n}");
  EXPECT_EQ(e.problems()[0].message.rfind("line 3, column ", 0), 0u) << e.what();
}

TEST(JsonFile, DuplicateKeysAreRefusedWithTheirPlace) {
  const auto e = parse_error_of(R"({"time": {"dt": 1, "dt": 2}, "list": [{"a": 1}, {"b": 1, "b": 2}]})");
  ASSERT_EQ(e.problems().size(), 2u) << e.what();
  EXPECT_EQ(e.problems()[0].pointer, "/time/dt");
  EXPECT_EQ(e.problems()[0].message, "key \"dt\" appears twice in this object; only one may be given");
  EXPECT_EQ(e.problems()[1].pointer, "/list/1/b");
}

TEST(JsonFile, ValidTextParses) {
  EXPECT_EQ(parse_json_text(R"({"a": [1, {"b": 2}], "c": {"a": 3}})", "x")["c"]["a"], 3);
}

}  // namespace
}  // namespace granula::kernel::test
