// SPDX-License-Identifier: MIT
#pragma once
// Small helpers for talking about JSON values and places in messages.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granula::kernel {

// A value as it would appear in the file, cut to about `max_chars`.
inline std::string short_json(const nlohmann::json& value, std::size_t max_chars = 60) {
  std::string text = value.dump();
  if (text.size() > max_chars) text = text.substr(0, max_chars) + "...";
  return text;
}

// One reference token escaped for a JSON pointer (RFC 6901: ~ -> ~0, / -> ~1).
inline std::string escape_pointer_token(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

inline std::string append_pointer(const std::string& pointer, const std::string& token) {
  return pointer + "/" + escape_pointer_token(token);
}

inline std::string append_pointer(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

// valijson's error context ("<root>", "[pipeline]", "[1]", "[params]") as a
// JSON pointer ("/pipeline/1/params"). Each element is one token, so keys that
// contain brackets survive.
inline std::string pointer_from_context(const std::vector<std::string>& context) {
  std::string pointer;
  for (const auto& element : context) {
    if (element == "<root>") continue;
    std::string token = element;
    if (token.size() >= 2 && token.front() == '[' && token.back() == ']') token = token.substr(1, token.size() - 2);
    pointer = append_pointer(pointer, token);
  }
  return pointer;
}

// A pointer token that indexes an array ("0", "12"; short enough for stoul).
inline bool is_array_index(const std::string& token) {
  return !token.empty() && token.size() < 10 && token.find_first_not_of("0123456789") == std::string::npos;
}

// The reference tokens of a pointer, unescaped ("/a~1b/0" -> {"a/b", "0"}).
inline std::vector<std::string> pointer_tokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  std::string current;
  for (std::size_t i = 1; i <= pointer.size(); ++i) {
    if (i == pointer.size() || pointer[i] == '/') {
      tokens.push_back(current);
      current.clear();
    } else if (pointer[i] == '~' && i + 1 < pointer.size() && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
      current += pointer[i + 1] == '0' ? '~' : '/';
      ++i;
    } else {
      current += pointer[i];
    }
  }
  return tokens;
}

// "a number", "an array", ... for the JSON Schema type names.
inline std::string type_phrase(const std::string& type) {
  if (type == "integer" || type == "object" || type == "array") return "an " + type;
  if (type == "null") return "null";
  return "a " + type;
}

}  // namespace granula::kernel
