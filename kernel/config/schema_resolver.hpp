// SPDX-License-Identifier: MIT
#pragma once
// One JSON Schema (draft-07) and the questions the validator and the default
// filler ask about it: which subschemas apply to a value at a place (through
// $ref, allOf, if/then/else and the anyOf/oneOf branches the value matches),
// which keys an object may have there, and valijson's verdict. valijson stays
// behind this interface, so only schema_resolver.cpp compiles its templates.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granula::kernel {

// One error as valijson reports it.
struct SchemaError {
  std::vector<std::string> context;  // "<root>", "[pipeline]", "[1]", ...
  std::string description;
};

using SchemaList = std::vector<const nlohmann::json*>;

class SchemaResolver {
 public:
  // Throws std::runtime_error if valijson cannot use the schema (an unresolvable
  // $ref, a keyword of the wrong type).
  explicit SchemaResolver(nlohmann::json schema);
  ~SchemaResolver();
  SchemaResolver(const SchemaResolver&) = delete;
  SchemaResolver& operator=(const SchemaResolver&) = delete;

  const nlohmann::json& root() const { return root_; }

  // All of valijson's errors for `value` against the whole schema.
  std::vector<SchemaError> validate(const nlohmann::json& value) const;

  // Whether `value` satisfies one subschema of this schema (local $refs into
  // #/definitions resolve), and valijson's errors against it alone.
  bool matches(const nlohmann::json& subschema, const nlohmann::json& value) const;
  std::vector<SchemaError> validate_against(const nlohmann::json& subschema, const nlohmann::json& value) const;

  // The subschemas that apply to `value` given the ones in `schemas`: each of
  // them, the targets of their $refs, their allOf members, the then/else branch
  // chosen by their `if`, and the anyOf/oneOf branches `value` satisfies.
  SchemaList expand(const SchemaList& schemas, const nlohmann::json& value) const;
  // Schemas (not yet expanded) of member `key` of an object under `expanded`.
  SchemaList member(const SchemaList& expanded, const std::string& key) const;
  // Schemas (not yet expanded) of item `index` of an array under `expanded`.
  SchemaList item(const SchemaList& expanded, std::size_t index) const;
  // Expanded schemas at a JSON pointer of `doc`; if the place does not exist,
  // the unexpanded schemas it would have.
  SchemaList at(const nlohmann::json& doc, const std::string& pointer) const;

  // Keys named in `properties` by any of `expanded`, sorted and unique.
  static std::vector<std::string> known_keys(const SchemaList& expanded);
  // A keyword of the first schema in `expanded` that has it, or nullptr. Looks
  // through $ref holders too, since those carry the annotations.
  static const nlohmann::json* keyword(const SchemaList& expanded, const char* name);
  // The default of a property schema (its own, or its $ref target's), or nullptr.
  const nlohmann::json* default_of(const nlohmann::json& property_schema) const;
  // One $ref step ("#/definitions/x", "#/properties/y"), or nullptr.
  const nlohmann::json* follow_ref(const nlohmann::json& schema) const;

  // Visits every value of `doc` depth first, parents before children, with its
  // JSON pointer and expanded schemas. A visitor that returns true changed the
  // value (e.g. added defaults): the value is expanded and visited once more
  // before its children are.
  using Visitor = std::function<bool(const std::string& pointer, nlohmann::json& value, const SchemaList& expanded)>;
  void walk(nlohmann::json& doc, const Visitor& visitor) const;

 private:
  struct Compiled;
  const Compiled& compiled_for(const nlohmann::json& subschema) const;
  void walk_value(const std::string& pointer, nlohmann::json& value, const SchemaList& schemas,
                  const Visitor& visitor) const;

  nlohmann::json root_;
  std::unique_ptr<Compiled> compiled_root_;
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

}  // namespace granula::kernel
