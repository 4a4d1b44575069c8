// SPDX-License-Identifier: MIT
#pragma once
// Schema helpers for plugin tests: the house conventions of a params schema,
// validation with valijson (as the kernel does), defaults filled in the way
// the kernel fills them, and the README's Usage snippet.
// A .cpp including this must start with the -Wrestrict pragma below before any
// include: g++ 12 at -O3 reports a false -Wrestrict inside std::string for
// valijson's json_pointer.hpp (GCC bug 105651; the kernel does the same).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

namespace granula::contact::testing {

// Conventions: draft-07, additionalProperties false, every property with a
// description and an x-unit (recursively into array items and objects).
inline void convention_problems(const nlohmann::json& schema, const std::string& where,
                                std::vector<std::string>& problems) {
  if (schema.value("type", "") == "object") {
    if (schema.value("additionalProperties", true) != false) {
      problems.push_back(where + ": additionalProperties is not false");
    }
    const nlohmann::json properties = schema.value("properties", nlohmann::json::object());
    for (const auto& [key, prop] : properties.items()) {
      const std::string at = where + "/properties/" + key;
      if (!prop.contains("description")) problems.push_back(at + ": no description");
      if (!prop.contains("x-unit")) problems.push_back(at + ": no x-unit");
      convention_problems(prop, at, problems);
    }
  }
  if (schema.contains("items")) convention_problems(schema["items"], where + "/items", problems);
}

inline std::vector<std::string> convention_problems(const nlohmann::json& schema) {
  std::vector<std::string> problems;
  if (schema.value("$schema", "") != "http://json-schema.org/draft-07/schema#") {
    problems.push_back("$schema is not draft-07");
  }
  convention_problems(schema, "", problems);
  return problems;
}

// Validation errors of `instance` against `schema` (empty: valid).
inline std::vector<std::string> validate(const nlohmann::json& schema, const nlohmann::json& instance) {
  valijson::Schema parsed;
  valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema);
  parser.populateSchema(schema_adapter, parsed);
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(instance);
  std::vector<std::string> errors;
  if (!validator.validate(parsed, target, &results)) {
    valijson::ValidationResults::Error e;
    while (results.popError(e)) {
      std::string context;
      for (const auto& c : e.context) context += c;
      errors.push_back(context + ": " + e.description);
    }
  }
  return errors;
}

// Top-level schema defaults for keys the params lack (what the kernel does).
inline nlohmann::json with_defaults(const nlohmann::json& schema, nlohmann::json params) {
  for (const auto& [key, prop] : schema.at("properties").items()) {
    if (!params.contains(key) && prop.contains("default")) params[key] = prop["default"];
  }
  return params;
}

// The first ```json block of a README.
inline nlohmann::json readme_usage(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto begin = s.find("```json");
  if (begin == std::string::npos) return nullptr;
  const auto body = s.find('\n', begin) + 1;
  const auto end = s.find("```", body);
  return nlohmann::json::parse(s.substr(body, end - body));
}

}  // namespace granula::contact::testing
