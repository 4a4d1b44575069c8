// SPDX-License-Identifier: MIT
// --set /json/pointer=value: command-line overrides of a config.
#include <stdexcept>

#include "config/config.hpp"
#include "config/json_text.hpp"
#include "config/suggest.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

std::string kind_of(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_null()) return "null";
  return "a value";
}

// Throws std::invalid_argument for JSON that is too deep or overflows a double.
json parse_value(const std::string& text) {
  try {
    return parse_json_value(text);
  } catch (const json::parse_error&) {
    // Not JSON: the text itself, so --set /output/dir=out2 needs no quotes.
    // It must be UTF-8 like every JSON string: otherwise writing
    // resolved_config.json threw nlohmann's raw type_error 316 (found by
    // tests/fuzz, config_loader).
    json value(text);
    try {
      (void)value.dump();
    } catch (const json::type_error&) {
      throw std::invalid_argument("the value is neither JSON nor UTF-8 text");
    }
    return value;
  }
}

std::string missing_message(const std::string& place, const json& container, const std::string& parent,
                            const std::string& token) {
  std::string text = "cannot set: " + place + " does not exist";
  if (container.is_object()) {
    std::vector<std::string> keys;
    for (auto it = container.begin(); it != container.end(); ++it) keys.push_back(it.key());
    auto hints = suggest(token, keys);
    for (auto& h : hints) h = append_pointer(parent, h);
    if (const auto hint = did_you_mean(hints); !hint.empty()) text += "; " + hint;
  } else if (container.is_array()) {
    text += " (" + (parent.empty() ? std::string("/") : parent) + " has " + std::to_string(container.size()) + " entries)";
  }
  return text;
}

}  // namespace

ConfigOverride parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    throw std::invalid_argument("--set expects /json/pointer=value, got \"" + text + "\" (no '=')");
  }
  ConfigOverride o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.pointer.empty() || o.pointer[0] != '/') {
    throw std::invalid_argument("--set expects /json/pointer=value, got \"" + text +
                                "\": the pointer must start with '/', e.g. /time/dt=1e-6");
  }
  try {
    (void)json::json_pointer(o.pointer);
  } catch (const json::exception&) {
    throw std::invalid_argument("--set: \"" + o.pointer + "\" is not a JSON pointer ('~' must be followed by 0 or 1)");
  }
  return o;
}

std::vector<ConfigProblem> apply_overrides(json& doc, const std::vector<ConfigOverride>& overrides) {
  std::vector<ConfigProblem> problems;
  for (const auto& o : overrides) {
    const auto tokens = pointer_tokens(o.pointer);
    if (tokens.empty()) {
      problems.push_back({o.pointer, "cannot set the whole document"});
      continue;
    }
    json* cur = &doc;
    std::string place;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < tokens.size() && ok; ++i) {
      const std::string& t = tokens[i];
      const std::string next = append_pointer(place, t);
      if (cur->is_object() && cur->contains(t)) {
        cur = &(*cur)[t];
      } else if (cur->is_array() && is_array_index(t) && std::stoul(t) < cur->size()) {
        cur = &(*cur)[std::stoul(t)];
      } else if (cur->is_object() || cur->is_array()) {
        problems.push_back({o.pointer, missing_message(next, *cur, place, t)});
        ok = false;
      } else {
        problems.push_back({o.pointer, "cannot set: " + (place.empty() ? std::string("/") : place) + " is " +
                                           kind_of(*cur) + ", not an object or array"});
        ok = false;
      }
      place = next;
    }
    if (!ok) continue;
    const std::string& last = tokens.back();
    json value;
    try {
      value = parse_value(o.value);
    } catch (const std::invalid_argument& e) {
      problems.push_back({o.pointer, std::string("cannot set: ") + e.what()});
      continue;
    }
    if (cur->is_object()) {
      (*cur)[last] = value;
    } else if (cur->is_array() && (last == "-" || (is_array_index(last) && std::stoul(last) == cur->size()))) {
      cur->push_back(value);
    } else if (cur->is_array() && is_array_index(last) && std::stoul(last) < cur->size()) {
      (*cur)[std::stoul(last)] = value;
    } else if (cur->is_array()) {
      problems.push_back({o.pointer, "cannot set: " + append_pointer(place, last) + " is not an index of " +
                                         (place.empty() ? std::string("/") : place) + " (" +
                                         std::to_string(cur->size()) + " entries; use an index or -)"});
    } else {
      problems.push_back({o.pointer, "cannot set: " + (place.empty() ? std::string("/") : place) + " is " +
                                         kind_of(*cur) + ", not an object or array"});
    }
  }
  return problems;
}

}  // namespace granula::kernel
