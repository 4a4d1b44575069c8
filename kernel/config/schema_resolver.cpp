// SPDX-License-Identifier: MIT
// g++ 12 at -O3 reports a false -Wrestrict inside std::string for valijson's
// json_pointer.hpp (GCC bug 105651); the pragma must precede every include.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "config/schema_resolver.hpp"

#include <algorithm>
#include <map>
#include <regex>
#include <stdexcept>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "config/json_text.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {
// Deeper than any real schema; stops $ref cycles.
constexpr int kMaxDepth = 64;
}  // namespace

struct SchemaResolver::Compiled {
  json source;  // kept alive beside the parsed schema
  valijson::Schema schema;
};

struct SchemaResolver::Cache {
  std::map<const json*, std::unique_ptr<Compiled>> subschemas;
};

namespace {
void compile(const json& source, valijson::Schema& schema) {
  valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
  valijson::adapters::NlohmannJsonAdapter adapter(source);
  parser.populateSchema(adapter, schema);
}
}  // namespace

SchemaResolver::SchemaResolver(json schema) : root_(std::move(schema)), cache_(std::make_unique<Cache>()) {
  if (!root_.is_object()) throw std::runtime_error("a schema must be a JSON object, got " + short_json(root_));
  compiled_root_ = std::make_unique<Compiled>();
  try {
    compile(root_, compiled_root_->schema);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("not a usable JSON Schema (draft-07): ") + e.what());
  }
}

SchemaResolver::~SchemaResolver() = default;

const SchemaResolver::Compiled& SchemaResolver::compiled_for(const json& subschema) const {
  auto& slot = cache_->subschemas[&subschema];
  if (!slot) {
    auto compiled = std::make_unique<Compiled>();
    compiled->source = subschema;
    // A subschema alone loses the root, so its $refs into #/definitions would
    // dangle; carry the root's definitions along.
    if (compiled->source.is_object() && root_.contains("definitions") && !compiled->source.contains("definitions")) {
      compiled->source["definitions"] = root_["definitions"];
    }
    compile(compiled->source, compiled->schema);
    slot = std::move(compiled);
  }
  return *slot;
}

namespace {
std::vector<SchemaError> errors_of(const valijson::Schema& schema, const json& value) {
  valijson::Validator validator;
  valijson::ValidationResults results;
  validator.validate(schema, valijson::adapters::NlohmannJsonAdapter(value), &results);
  std::vector<SchemaError> errors;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) errors.push_back({error.context, error.description});
  return errors;
}
}  // namespace

std::vector<SchemaError> SchemaResolver::validate(const json& value) const {
  return errors_of(compiled_root_->schema, value);
}

std::vector<SchemaError> SchemaResolver::validate_against(const json& subschema, const json& value) const {
  if (subschema.is_boolean()) return {};
  return errors_of(compiled_for(subschema).schema, value);
}

bool SchemaResolver::matches(const json& subschema, const json& value) const {
  if (subschema.is_boolean()) return subschema.get<bool>();
  valijson::Validator validator;
  return validator.validate(compiled_for(subschema).schema, valijson::adapters::NlohmannJsonAdapter(value), nullptr);
}

const json* SchemaResolver::follow_ref(const json& schema) const {
  if (!schema.is_object()) return nullptr;
  const auto ref = schema.find("$ref");
  if (ref == schema.end() || !ref->is_string()) return nullptr;
  const std::string text = ref->get<std::string>();
  if (text.empty() || text[0] != '#') return nullptr;  // remote refs: valijson refuses them already
  const json* target = &root_;
  for (const auto& token : pointer_tokens(text.substr(1))) {
    if (target->is_object() && target->contains(token)) {
      target = &(*target)[token];
    } else if (target->is_array() && is_array_index(token) && std::stoul(token) < target->size()) {
      target = &(*target)[std::stoul(token)];
    } else {
      return nullptr;
    }
  }
  return target;
}

SchemaList SchemaResolver::expand(const SchemaList& schemas, const json& value) const {
  SchemaList out;
  std::function<void(const json*, int)> add = [&](const json* s, int depth) {
    if (!s || !s->is_object() || depth > kMaxDepth) return;
    if (std::find(out.begin(), out.end(), s) != out.end()) return;
    out.push_back(s);  // a $ref holder too: it carries description, default, x-unit
    if (const json* target = follow_ref(*s)) {
      add(target, depth + 1);  // draft-07: a $ref's siblings do not validate
      return;
    }
    if (const auto all = s->find("allOf"); all != s->end() && all->is_array()) {
      for (const auto& sub : *all) add(&sub, depth + 1);
    }
    if (const auto cond = s->find("if"); cond != s->end()) {
      const char* branch = matches(*cond, value) ? "then" : "else";
      if (const auto b = s->find(branch); b != s->end()) add(&*b, depth + 1);
    }
    for (const char* key : {"anyOf", "oneOf"}) {
      if (const auto alts = s->find(key); alts != s->end() && alts->is_array()) {
        for (const auto& sub : *alts) {
          if (matches(sub, value)) add(&sub, depth + 1);
        }
      }
    }
  };
  for (const json* s : schemas) add(s, 0);
  return out;
}

SchemaList SchemaResolver::member(const SchemaList& expanded, const std::string& key) const {
  SchemaList out;
  for (const json* s : expanded) {
    bool named = false;
    if (const auto props = s->find("properties"); props != s->end() && props->is_object() && props->contains(key)) {
      out.push_back(&(*props)[key]);
      named = true;
    }
    if (const auto patterns = s->find("patternProperties"); patterns != s->end() && patterns->is_object()) {
      for (auto it = patterns->begin(); it != patterns->end(); ++it) {
        if (std::regex_search(key, std::regex(it.key(), std::regex::ECMAScript))) {
          out.push_back(&it.value());
          named = true;
        }
      }
    }
    if (const auto extra = s->find("additionalProperties"); !named && extra != s->end() && extra->is_object()) {
      out.push_back(&*extra);
    }
  }
  return out;
}

SchemaList SchemaResolver::item(const SchemaList& expanded, std::size_t index) const {
  SchemaList out;
  for (const json* s : expanded) {
    const auto items = s->find("items");
    if (items == s->end()) continue;
    if (items->is_object()) {
      out.push_back(&*items);
    } else if (items->is_array()) {
      if (index < items->size()) {
        out.push_back(&(*items)[index]);
      } else if (const auto extra = s->find("additionalItems"); extra != s->end() && extra->is_object()) {
        out.push_back(&*extra);
      }
    }
  }
  return out;
}

SchemaList SchemaResolver::at(const json& doc, const std::string& pointer) const {
  const json* value = &doc;
  SchemaList schemas{&root_};
  for (const auto& token : pointer_tokens(pointer)) {
    const SchemaList expanded = expand(schemas, *value);
    if (value->is_object()) {
      schemas = member(expanded, token);
      if (!value->contains(token)) return schemas;
      value = &(*value)[token];
    } else if (value->is_array()) {
      if (!is_array_index(token)) return {};
      const std::size_t index = std::stoul(token);
      schemas = item(expanded, index);
      if (index >= value->size()) return schemas;
      value = &(*value)[index];
    } else {
      return {};
    }
  }
  return expand(schemas, *value);
}

std::vector<std::string> SchemaResolver::known_keys(const SchemaList& expanded) {
  std::vector<std::string> keys;
  for (const json* s : expanded) {
    if (const auto props = s->find("properties"); props != s->end() && props->is_object()) {
      for (auto it = props->begin(); it != props->end(); ++it) keys.push_back(it.key());
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

const json* SchemaResolver::keyword(const SchemaList& expanded, const char* name) {
  for (const json* s : expanded) {
    if (const auto it = s->find(name); it != s->end()) return &*it;
  }
  return nullptr;
}

const json* SchemaResolver::default_of(const json& property_schema) const {
  const json* s = &property_schema;
  for (int hop = 0; s && s->is_object() && hop < kMaxDepth; ++hop) {
    if (const auto it = s->find("default"); it != s->end()) return &*it;
    s = follow_ref(*s);
  }
  return nullptr;
}

void SchemaResolver::walk(json& doc, const Visitor& visitor) const { walk_value("", doc, {&root_}, visitor); }

void SchemaResolver::walk_value(const std::string& pointer, json& value, const SchemaList& schemas,
                                const Visitor& visitor) const {
  SchemaList expanded = expand(schemas, value);
  // A change (a filled default) may switch an if/then branch; a few rounds settle it.
  for (int round = 0; round < 4 && visitor(pointer, value, expanded); ++round) expanded = expand(schemas, value);
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      walk_value(append_pointer(pointer, it.key()), it.value(), member(expanded, it.key()), visitor);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      walk_value(append_pointer(pointer, i), value[i], item(expanded, i), visitor);
    }
  }
}

}  // namespace granula::kernel
