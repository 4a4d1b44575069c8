// SPDX-License-Identifier: MIT
#include "config/schema_check.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <utility>

#include "config/json_text.hpp"
#include "config/suggest.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

// What one of valijson's error descriptions says (validation_visitor.hpp of
// valijson 1.0 writes these texts).
enum class Kind {
  kWrapper,      // "failed to validate against ..." around a nested error: the nested one is reported
  kBranchMark,   // "Failed to validate against child schema #i." (allOf/anyOf/oneOf bookkeeping)
  kType, kRange, kItemCount, kTooManyItems, kLength, kKeyCount, kEnum, kConst, kRequired, kUnknownKey,
  kNoneOf,       // anyOf / oneOf: no branch matched; the branches' own errors precede it
  kManyOf,       // oneOf: more than one branch matched
  kPattern, kNot, kMultipleOf, kUnique, kOther,
};

struct Classified {
  Classified(Kind k, std::string name = {}, int index = -1) : kind(k), key(std::move(name)), branch(index) {}
  Kind kind;
  std::string key;  // kRequired, kUnknownKey
  int branch;       // kBranchMark
};

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The text between `prefix` and the final "'." of a description.
std::string quoted_tail(const std::string& d, const std::string& prefix) {
  if (d.size() < prefix.size() + 2) return {};
  return d.substr(prefix.size(), d.size() - prefix.size() - 2);
}

Classified classify(const std::string& d) {
  static const std::string kRequiredText = "Missing required property '";
  static const std::string kUnknownText =
      "Object contains a property that could not be validated using 'properties' or 'additionalProperties' "
      "constraints: '";
  static const std::string kMarkText = "Failed to validate against child schema #";
  if (starts_with(d, kMarkText)) return {Kind::kBranchMark, {}, std::atoi(d.c_str() + kMarkText.size())};
  if (starts_with(d, kRequiredText)) return {Kind::kRequired, quoted_tail(d, kRequiredText)};
  if (starts_with(d, kUnknownText)) return {Kind::kUnknownKey, quoted_tail(d, kUnknownText)};
  if (starts_with(d, "Failed to validate against any child schemas allowed by oneOf") ||
      starts_with(d, "Failed to validate against any schemas allowed by anyOf")) return {Kind::kNoneOf};
  if (starts_with(d, "Failed to validate against exactly one child schema")) return {Kind::kManyOf};
  if (starts_with(d, "Failed to validate") || starts_with(d, "Cannot validate item #") ) {
    return {starts_with(d, "Cannot validate item #") ? Kind::kTooManyItems : Kind::kWrapper};
  }
  if (starts_with(d, "Value type not permitted")) return {Kind::kType};
  if (starts_with(d, "Expected number")) return {Kind::kRange};
  if (starts_with(d, "Array should contain")) return {Kind::kItemCount};
  if (starts_with(d, "Array contains more items")) return {Kind::kTooManyItems};
  if (starts_with(d, "String should be no")) return {Kind::kLength};
  if (starts_with(d, "Object should have")) return {Kind::kKeyCount};
  if (starts_with(d, "Failed to match against any enum")) return {Kind::kEnum};
  if (starts_with(d, "Failed to match expected value set by 'const'")) return {Kind::kConst};
  if (starts_with(d, "Failed to match regex")) return {Kind::kPattern};
  if (starts_with(d, "Target should not validate")) return {Kind::kNot};
  if (d.find("multiple of") != std::string::npos) return {Kind::kMultipleOf};
  if (d.find("uniqueness") != std::string::npos) return {Kind::kUnique};
  return {Kind::kOther};
}

std::string number_text(const json& n) { return n.dump(); }

// Whether a schema that applies here says "integer" (alone or among types).
bool declares_integer(const SchemaList& expanded) {
  for (const json* s : expanded) {
    const auto t = s->find("type");
    if (t == s->end()) continue;
    if (*t == "integer") return true;
    if (t->is_array() && std::find(t->begin(), t->end(), json("integer")) != t->end()) return true;
  }
  return false;
}

// JSON type names `value` satisfies ("integer" also satisfies "number").
bool has_type(const json& value, const std::string& type) {
  if (type == "number") return value.is_number();
  if (type == "integer") return value.is_number_integer();
  if (type == "string") return value.is_string();
  if (type == "boolean") return value.is_boolean();
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "null") return value.is_null();
  return false;
}

std::string expected_type_phrase(const json& types, const SchemaList& expanded) {
  std::vector<std::string> names;
  if (types.is_string()) names.push_back(types.get<std::string>());
  if (types.is_array()) {
    for (const auto& t : types) if (t.is_string()) names.push_back(t.get<std::string>());
  }
  std::string phrase;
  for (const auto& name : names) {
    if (!phrase.empty()) phrase += " or ";
    const json* lo = SchemaResolver::keyword(expanded, "minItems");
    const json* hi = SchemaResolver::keyword(expanded, "maxItems");
    const json* items = SchemaResolver::keyword(expanded, "items");
    if (name == "array" && lo && hi && *lo == *hi && items && items->is_object() && items->value("type", "") == "number") {
      phrase += "an array of " + number_text(*lo) + " numbers";
    } else {
      phrase += type_phrase(name);
    }
  }
  return phrase;
}

std::string type_message(const json* value, const SchemaList& expanded) {
  for (const json* s : expanded) {
    const auto t = s->find("type");
    if (t == s->end() || !value) continue;
    bool ok = false;
    if (t->is_string()) ok = has_type(*value, t->get<std::string>());
    if (t->is_array()) {
      for (const auto& name : *t) ok = ok || (name.is_string() && has_type(*value, name.get<std::string>()));
    }
    if (!ok) return "expected " + expected_type_phrase(*t, expanded) + ", got " + short_json(*value);
  }
  return "has the wrong type";
}

// "must be > 0 and <= 1, got 1.4" from every bound that applies here.
std::string range_message(const json* value, const SchemaList& expanded) {
  std::optional<std::pair<double, std::string>> lower, upper;  // bound, text
  auto consider = [](auto& slot, const json& bound, const char* op, bool stricter_if_greater, bool exclusive) {
    const double b = bound.get<double>();
    const std::string text = std::string(op) + " " + number_text(bound);
    if (!slot || (stricter_if_greater ? b > slot->first : b < slot->first) || (b == slot->first && exclusive)) {
      slot = std::make_pair(b, text);
    }
  };
  for (const json* s : expanded) {
    if (auto it = s->find("minimum"); it != s->end() && it->is_number()) consider(lower, *it, ">=", true, false);
    if (auto it = s->find("exclusiveMinimum"); it != s->end() && it->is_number()) consider(lower, *it, ">", true, true);
    if (auto it = s->find("maximum"); it != s->end() && it->is_number()) consider(upper, *it, "<=", false, false);
    if (auto it = s->find("exclusiveMaximum"); it != s->end() && it->is_number()) consider(upper, *it, "<", false, true);
  }
  std::string text = "must be ";
  if (lower) text += lower->second;
  if (lower && upper) text += " and ";
  if (upper) text += upper->second;
  return text + (value ? ", got " + short_json(*value) : "");
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

std::string count_message(const SchemaList& expanded, const char* lo_key, const char* hi_key, const char* unit,
                          std::size_t found) {
  const json* lo = SchemaResolver::keyword(expanded, lo_key);
  const json* hi = SchemaResolver::keyword(expanded, hi_key);
  std::string text;
  if (lo && hi && *lo == *hi) text = "expected exactly " + plural(lo->get<std::size_t>(), unit);
  else if (lo && hi) text = "expected " + number_text(*lo) + " to " + plural(hi->get<std::size_t>(), unit);
  else if (lo) text = "expected at least " + plural(lo->get<std::size_t>(), unit);
  else if (hi) text = "expected at most " + plural(hi->get<std::size_t>(), unit);
  else text = "has the wrong number of " + std::string(unit) + "s";
  return text + ", got " + std::to_string(found);
}

std::string enum_message(const json* value, const SchemaList& expanded) {
  const json* options = SchemaResolver::keyword(expanded, "enum");
  if (!options || !options->is_array()) return "is not one of the allowed values";
  std::vector<std::string> words;
  std::string list;
  for (const auto& o : *options) {
    if (!list.empty()) list += ", ";
    list += o.dump();
    if (o.is_string()) words.push_back(o.get<std::string>());
  }
  std::string text = "expected one of " + list + (value ? ", got " + short_json(*value) : "");
  if (value && value->is_string()) {
    if (const auto hint = did_you_mean(suggest(value->get<std::string>(), words)); !hint.empty()) text += "; " + hint;
  }
  return text;
}

// oneOf/anyOf whose branches each only require one key: "exactly one of a or b".
std::optional<std::vector<std::string>> exclusive_keys(const json& branches) {
  std::vector<std::string> keys;
  for (const auto& b : branches) {
    if (!b.is_object() || b.size() != 1 || !b.contains("required") || !b["required"].is_array() ||
        b["required"].size() != 1 || !b["required"][0].is_string()) return std::nullopt;
    keys.push_back(b["required"][0].get<std::string>());
  }
  return keys;
}

std::string alternatives_message(Kind kind, const json* value, const SchemaList& expanded) {
  const json* branches = SchemaResolver::keyword(expanded, "oneOf");
  if (!branches) branches = SchemaResolver::keyword(expanded, "anyOf");
  if (branches && branches->is_array()) {
    if (const auto keys = exclusive_keys(*branches)) {
      std::vector<std::string> present;
      for (const auto& k : *keys) if (value && value->is_object() && value->contains(k)) present.push_back(k);
      std::string all;
      for (std::size_t i = 0; i < keys->size(); ++i) {
        if (i > 0) all += i + 1 == keys->size() ? " or " : ", ";
        all += '"' + (*keys)[i] + '"';
      }
      std::string found = present.empty() ? (keys->size() == 2 ? "neither" : "none")
                          : present.size() == 2 && keys->size() == 2 ? "both" : quoted_list(present);
      return "expected exactly one of " + all + ", found " + found;
    }
    const std::string n = std::to_string(branches->size());
    return kind == Kind::kNoneOf ? "matches none of the " + n + " allowed forms, got " + (value ? short_json(*value) : "")
                                 : "matches more than one of the " + n + " mutually exclusive forms";
  }
  return kind == Kind::kNoneOf ? "matches none of the allowed forms" : "matches more than one exclusive form";
}

std::string unknown_key_message(const std::string& key, const SchemaList& expanded, const std::string& owner) {
  const auto known = SchemaResolver::known_keys(expanded);
  std::string text = owner.empty() ? "unknown key" : "unknown key for " + owner;
  if (const auto hint = did_you_mean(suggest(key, known)); !hint.empty()) return text + "; " + hint;
  if (known.empty()) return text + (owner.empty() ? "; no keys are allowed here" : "; it takes no parameters");
  return text + "; allowed: " + quoted_list(known);
}

const json* value_at(const json& doc, const std::string& pointer) {
  try {
    const json::json_pointer p(pointer);
    return doc.contains(p) ? &doc.at(p) : nullptr;
  } catch (const json::exception&) {
    return nullptr;
  }
}

// valijson's raw errors turned into problems.
std::vector<ConfigProblem> describe_schema_errors(const std::vector<SchemaError>& errors, const json& doc,
                                                  const SchemaResolver& schema, const SchemaPlace& place) {
  std::vector<Classified> kinds;
  for (const auto& e : errors) kinds.push_back(classify(e.description));
  // The branches of a failed anyOf/oneOf each fail for their own reasons; one
  // message about the alternatives says more than all of those. valijson lists
  // them before the verdict as: branch 0's errors, "child schema #0", branch 1's
  // errors, "#1", ... Branch 0's errors have no mark in front, so their number
  // comes from validating against branch 0 alone.
  std::function<std::size_t(std::size_t)> block_start = [&](std::size_t t) -> std::size_t {
    std::size_t j = t;
    while (j > 0) {
      --j;
      if (errors[j].context != errors[t].context) continue;
      if (kinds[j].kind == Kind::kNoneOf) {
        j = block_start(j);  // a nested anyOf/oneOf at the same place
      } else if (kinds[j].kind == Kind::kBranchMark && kinds[j].branch == 0) {
        const std::string local = pointer_from_context(errors[t].context);
        const json* value = value_at(doc, local);
        const bool one_of = errors[t].description.find("oneOf") != std::string::npos;
        const json* branches = SchemaResolver::keyword(schema.at(doc, local), one_of ? "oneOf" : "anyOf");
        std::size_t first = 0;
        if (value && branches && branches->is_array() && !branches->empty()) {
          first = schema.validate_against((*branches)[0], *value).size();
        }
        return j >= first ? j - first : 0;
      }
    }
    return 0;
  };
  std::vector<bool> hidden(errors.size(), false);
  for (std::size_t t = errors.size(); t-- > 0;) {
    if (kinds[t].kind != Kind::kNoneOf || hidden[t]) continue;
    for (std::size_t j = block_start(t); j < t; ++j) hidden[j] = true;
  }

  std::vector<ConfigProblem> problems;
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const Kind kind = kinds[i].kind;
    if (hidden[i] || kind == Kind::kWrapper || kind == Kind::kBranchMark) continue;
    const std::string local = pointer_from_context(errors[i].context);
    const json* value = value_at(doc, local);
    const SchemaList expanded = schema.at(doc, local);
    std::string pointer = place.base_pointer + local;
    std::string message;
    switch (kind) {
      case Kind::kType: message = type_message(value, expanded); break;
      case Kind::kRange: message = range_message(value, expanded); break;
      case Kind::kItemCount:
      case Kind::kTooManyItems:
        message = count_message(expanded, "minItems", "maxItems", "item", value ? value->size() : 0);
        break;
      case Kind::kLength: {
        const std::size_t n = value && value->is_string() ? value->get<std::string>().size() : 0;
        const json* lo = SchemaResolver::keyword(expanded, "minLength");
        message = n == 0 && lo && *lo == 1 ? "must not be empty"
                                           : count_message(expanded, "minLength", "maxLength", "character", n);
        break;
      }
      case Kind::kKeyCount:
        message = count_message(expanded, "minProperties", "maxProperties", "key", value ? value->size() : 0);
        break;
      case Kind::kEnum: message = enum_message(value, expanded); break;
      case Kind::kConst: {
        const json* c = SchemaResolver::keyword(expanded, "const");
        message = "expected " + (c ? c->dump() : std::string("a fixed value")) + (value ? ", got " + short_json(*value) : "");
        break;
      }
      case Kind::kRequired: message = "missing required key \"" + kinds[i].key + "\""; break;
      case Kind::kUnknownKey:
        pointer = append_pointer(pointer, kinds[i].key);
        message = unknown_key_message(kinds[i].key, expanded, place.owner);
        break;
      case Kind::kNoneOf:
      case Kind::kManyOf: message = alternatives_message(kind, value, expanded); break;
      case Kind::kPattern: {
        const json* p = SchemaResolver::keyword(expanded, "pattern");
        message = "expected a string matching " + (p ? p->dump() : std::string("the pattern")) +
                  (value ? ", got " + short_json(*value) : "");
        break;
      }
      case Kind::kNot: message = "is not allowed here, got " + (value ? short_json(*value) : std::string("it")); break;
      case Kind::kMultipleOf: {
        const json* m = SchemaResolver::keyword(expanded, "multipleOf");
        message = "must be a multiple of " + (m ? m->dump() : std::string("?")) + (value ? ", got " + short_json(*value) : "");
        break;
      }
      case Kind::kUnique: message = "items must be unique: " + errors[i].description; break;
      default: message = errors[i].description; break;
    }
    if (seen.insert({pointer, message}).second) problems.push_back({pointer, message});
  }
  return problems;
}

}  // namespace

std::vector<ConfigProblem> check_against_schema(const json& doc, const SchemaResolver& schema, const SchemaPlace& place) {
  auto problems = describe_schema_errors(schema.validate(doc), doc, schema, place);
  std::set<std::string> flagged;
  for (const auto& p : problems) flagged.insert(p.pointer);
  // x-nonzero: a direction of [0, 0, 0] has no meaning (JSON Schema cannot say so).
  json copy = doc;
  schema.walk(copy, [&](const std::string& pointer, json& value, const SchemaList& expanded) {
    const json* flag = SchemaResolver::keyword(expanded, "x-nonzero");
    const std::string where = place.base_pointer + pointer;
    if (flag && *flag == true && value.is_array() && !value.empty() && !flagged.count(where) &&
        std::all_of(value.begin(), value.end(), [](const json& x) { return x.is_number() && x.get<double>() == 0.0; })) {
      problems.push_back({where, "must be a non-zero vector, got " + short_json(value)});
    }
    // An integer key takes values that fit a signed 64-bit integer. valijson
    // reads integers as int64, so 2^63 .. 2^64-1 (nlohmann's unsigned range)
    // would wrap to negative numbers and pass or fail by accident; larger
    // literals parse as doubles and fail the type check already.
    if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX) &&
        declares_integer(expanded)) {
      const std::string message = "expected an integer below 2^63 (at most 9223372036854775807), got " + value.dump();
      const auto same = std::find_if(problems.begin(), problems.end(), [&](const ConfigProblem& p) { return p.pointer == where; });
      if (same != problems.end()) same->message = message;  // valijson's verdict on the wrapped value
      else problems.push_back({where, message});
    }
    return false;
  });
  return problems;
}

void fill_defaults(json& doc, const SchemaResolver& schema, DefaultsMode mode) {
  schema.walk(doc, [&](const std::string&, json& value, const SchemaList& expanded) {
    if (!value.is_object()) return false;
    bool changed = false;
    for (const json* s : expanded) {
      const auto props = s->find("properties");
      if (props == s->end() || !props->is_object()) continue;
      for (auto it = props->begin(); it != props->end(); ++it) {
        if (value.contains(it.key())) continue;
        const json* d = schema.default_of(it.value());
        if (!d) continue;
        const bool container = (d->is_object() || d->is_array()) && d->empty();
        if (mode == DefaultsMode::kAll || container) {
          value[it.key()] = *d;
          changed = true;
        }
      }
    }
    return changed;
  });
}

}  // namespace granula::kernel
