// SPDX-License-Identifier: MIT
#pragma once
// A parameters table generated from a schema (for `granula plugins show` and
// plugin READMEs): key, type, unit, default, range, description.
#include <string>
#include <vector>

#include "config/schema_resolver.hpp"

namespace granula::kernel {

struct ParameterRow {
  std::string key;          // "friction", "nozzle.position", "zones[].radius"
  std::string type;         // "number", "integer", "number[3]", "object[]", "string"
  std::string unit;         // x-unit
  std::string default_text; // the default as JSON, "required", or empty
  std::string range;        // "(0, 1]", ">= 0", "\"a\" | \"b\""
  std::string description;
};

// Rows for every property, nested objects flattened with '.', arrays of
// objects with "[].". Follows $ref and allOf, and lists the keys of every
// if/then/else and anyOf/oneOf branch.
std::vector<ParameterRow> parameter_rows(const SchemaResolver& schema);

// Interval notation for numeric bounds of one schema: "(0, 1]", "> 0", "".
std::string range_text(const nlohmann::json& schema);

// Columns padded to their widest cell; the first row is the header. The last
// column is not padded.
std::string text_table(const std::vector<std::vector<std::string>>& rows);

}  // namespace granula::kernel
