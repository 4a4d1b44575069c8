// SPDX-License-Identifier: MIT
#pragma once
// A document against one schema: valijson finds what is wrong, and the
// messages are written from the schema at that place and the value found
// ("must be > 0 and <= 1, got 1.4"; "unknown key; did you mean ..."). Also
// fills the schema's defaults into the document.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.hpp"
#include "config/schema_resolver.hpp"

namespace granula::kernel {

struct SchemaPlace {
  std::string base_pointer;  // where `doc` sits in the config, e.g. "/pipeline/1/params"
  std::string owner;         // named in unknown-key messages ("contact.hertz_mindlin"); empty for the kernel
};

// Every problem of `doc` against `schema`: valijson's errors, plus `x-nonzero`
// (a vector that must not be all zeros), which JSON Schema cannot say.
std::vector<ConfigProblem> check_against_schema(const nlohmann::json& doc, const SchemaResolver& schema,
                                                const SchemaPlace& place);

enum class DefaultsMode {
  kAll,
  kContainersOnly,  // only empty-object/array defaults, so that --set can reach inside sections the file omits
};

// Adds every missing key that has a `default` in the schema that applies at
// its place, recursively (array items, if/then branches, inserted defaults).
void fill_defaults(nlohmann::json& doc, const SchemaResolver& schema, DefaultsMode mode = DefaultsMode::kAll);

}  // namespace granula::kernel
