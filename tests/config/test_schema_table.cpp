// SPDX-License-Identifier: MIT
// The parameters table generated from a schema.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "config/schema_table.hpp"

namespace granula::kernel {
namespace {

using nlohmann::json;

TEST(SchemaTable, RowsOfTheTestPluginSchema) {
  std::ifstream in(std::string(GRANULA_SOURCE_DIR) + "/tests/config/test_contact_schema.json");
  std::stringstream text;
  text << in.rdbuf();
  const SchemaResolver schema(json::parse(text.str()));
  const auto rows = parameter_rows(schema);
  auto row = [&](const std::string& key) {
    for (const auto& r : rows) if (r.key == key) return r;
    ADD_FAILURE() << "no row " << key;
    return ParameterRow{};
  };
  const auto restitution = row("restitution");
  EXPECT_EQ(restitution.type, "number");
  EXPECT_EQ(restitution.range, "(0, 1]");
  EXPECT_EQ(restitution.default_text, "required");
  EXPECT_EQ(restitution.unit, "1");
  EXPECT_EQ(row("friction").default_text, "0.5");
  EXPECT_EQ(row("friction").range, ">= 0");
  EXPECT_EQ(row("model").type, "string");
  EXPECT_EQ(row("model").range, "\"hertz\" | \"linear\"");
  EXPECT_EQ(row("nozzle.direction").type, "number[3]");
  EXPECT_EQ(row("nozzle.rate").unit, "m^3/s");
  EXPECT_EQ(row("zones").type, "object[]");
  EXPECT_EQ(row("zones[].radius").range, "> 0");
}

TEST(SchemaTable, RowsFollowRefs) {
  const SchemaResolver schema(json::parse(R"({"type": "object", "definitions": {"len": {"type": "number", "exclusiveMinimum": 0}},
    "properties": {"r": {"$ref": "#/definitions/len", "x-unit": "m", "description": "radius"}}})"));
  const auto rows = parameter_rows(schema);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].type, "number");
  EXPECT_EQ(rows[0].range, "> 0");
  EXPECT_EQ(rows[0].unit, "m");
  EXPECT_EQ(rows[0].description, "radius");
}

TEST(SchemaTable, TextTablePadsColumns) {
  EXPECT_EQ(text_table({{"A", "B", "C"}, {"long", "x", "last"}}), "A     B  C\nlong  x  last\n");
}

}  // namespace
}  // namespace granula::kernel
