// SPDX-License-Identifier: MIT
#include "config/schema_table.hpp"

#include <algorithm>
#include <functional>

namespace granula::kernel {

using nlohmann::json;

namespace {

// Every subschema of `s` that describes the same value, without looking at a value.
void collect(const SchemaResolver& schema, const json& s, SchemaList& out, int depth = 0) {
  if (!s.is_object() || depth > 32 || std::find(out.begin(), out.end(), &s) != out.end()) return;
  out.push_back(&s);
  if (const json* target = schema.follow_ref(s)) {
    collect(schema, *target, out, depth + 1);
    return;
  }
  for (const char* key : {"then", "else"}) {
    if (const auto it = s.find(key); it != s.end()) collect(schema, *it, out, depth + 1);
  }
  for (const char* key : {"allOf", "anyOf", "oneOf"}) {
    if (const auto it = s.find(key); it != s.end() && it->is_array()) {
      for (const auto& sub : *it) collect(schema, sub, out, depth + 1);
    }
  }
}

std::string type_text(const SchemaList& all) {
  const json* type = SchemaResolver::keyword(all, "type");
  std::string base;
  if (type && type->is_string()) base = type->get<std::string>();
  if (type && type->is_array()) {
    for (const auto& t : *type) {
      if (!base.empty()) base += '|';
      base += t.get<std::string>();
    }
  }
  if (const json* options = SchemaResolver::keyword(all, "enum"); base.empty() && options && options->is_array()) {
    const bool strings = std::all_of(options->begin(), options->end(), [](const json& o) { return o.is_string(); });
    const bool numbers = std::all_of(options->begin(), options->end(), [](const json& o) { return o.is_number(); });
    base = strings ? "string" : numbers ? "number" : "enum";
  }
  if (base.empty() && SchemaResolver::keyword(all, "const")) base = "const";
  if (base == "array") {
    const json* items = SchemaResolver::keyword(all, "items");
    const json* lo = SchemaResolver::keyword(all, "minItems");
    const json* hi = SchemaResolver::keyword(all, "maxItems");
    std::string item = items && items->is_object() ? items->value("type", "") : "";
    if (item.empty()) item = "any";
    return item + "[" + (lo && hi && *lo == *hi ? lo->dump() : "") + "]";
  }
  return base;
}

std::string number(const json& n) { return n.dump(); }

}  // namespace

std::string range_text(const json& s) {
  auto get = [&](const char* k) -> const json* {
    const auto it = s.find(k);
    return it != s.end() && it->is_number() ? &*it : nullptr;
  };
  const json* lo = get("exclusiveMinimum");
  const bool lo_open = lo != nullptr;
  if (!lo) lo = get("minimum");
  const json* hi = get("exclusiveMaximum");
  const bool hi_open = hi != nullptr;
  if (!hi) hi = get("maximum");
  if (lo && hi) return std::string(lo_open ? "(" : "[") + number(*lo) + ", " + number(*hi) + (hi_open ? ")" : "]");
  if (lo) return std::string(lo_open ? "> " : ">= ") + number(*lo);
  if (hi) return std::string(hi_open ? "< " : "<= ") + number(*hi);
  if (const auto e = s.find("enum"); e != s.end() && e->is_array()) {
    std::string text;
    for (const auto& v : *e) text += (text.empty() ? "" : " | ") + v.dump();
    return text;
  }
  if (const auto c = s.find("const"); c != s.end()) return "= " + c->dump();
  return {};
}

std::vector<ParameterRow> parameter_rows(const SchemaResolver& schema) {
  std::vector<ParameterRow> rows;
  std::function<void(const json&, const std::string&, int)> visit = [&](const json& object_schema,
                                                                       const std::string& prefix, int depth) {
    SchemaList all;
    collect(schema, object_schema, all);
    std::vector<std::string> required;
    for (const json* s : all) {
      if (const auto r = s->find("required"); r != s->end() && r->is_array()) {
        for (const auto& k : *r) if (k.is_string()) required.push_back(k.get<std::string>());
      }
    }
    std::vector<std::string> done;
    for (const json* s : all) {
      const auto props = s->find("properties");
      if (props == s->end() || !props->is_object()) continue;
      for (auto it = props->begin(); it != props->end(); ++it) {
        if (std::find(done.begin(), done.end(), it.key()) != done.end()) continue;
        done.push_back(it.key());
        SchemaList prop;
        collect(schema, it.value(), prop);
        ParameterRow row;
        row.key = prefix + it.key();
        row.type = type_text(prop);
        if (const json* u = SchemaResolver::keyword(prop, "x-unit")) row.unit = u->is_string() ? u->get<std::string>() : u->dump();
        if (const json* d = schema.default_of(it.value())) row.default_text = d->dump();
        else if (std::find(required.begin(), required.end(), it.key()) != required.end()) row.default_text = "required";
        for (const json* p : prop) {
          if (row.range.empty()) row.range = range_text(*p);
        }
        if (row.range.empty() && row.type.size() > 2 && row.type.back() == ']') {
          // For vectors, the range of their items.
          if (const json* items = SchemaResolver::keyword(prop, "items"); items && items->is_object()) {
            const std::string r = range_text(*items);
            if (!r.empty()) row.range = "each " + r;
          }
        }
        if (const json* d = SchemaResolver::keyword(prop, "description"); d && d->is_string()) row.description = d->get<std::string>();
        rows.push_back(row);
        if (depth > 8) continue;
        if (row.type == "object") visit(it.value(), row.key + ".", depth + 1);
        if (row.type.rfind("object[", 0) == 0) {
          if (const json* items = SchemaResolver::keyword(prop, "items")) visit(*items, row.key + "[].", depth + 1);
        }
      }
    }
  };
  visit(schema.root(), "", 0);
  return rows;
}

std::string text_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows) {
    if (width.size() < r.size()) width.resize(r.size(), 0);
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  std::string text;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += r[c];
      if (c + 1 < r.size()) line += std::string(width[c] - r[c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + "\n";
  }
  return text;
}

}  // namespace granula::kernel
