// SPDX-License-Identifier: MIT
// Parsing config text: syntax errors with line and column, keys given twice
// in one object (nlohmann would silently keep the last one), documents nested
// deeper than kMaxJsonNesting (refused while parsing, before anything recurses
// over them: the schema walk, merge_patch and valijson all recurse), and
// numbers beyond a double's range (named by their JSON pointer).
#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/json_text.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

// Thrown from inside the parse (the callback cannot stop it otherwise).
struct TooDeep {
  std::string pointer;
};

// Where the parser is, as a JSON pointer, from the callback's events.
class DuplicateKeyFinder {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: open(false); break;
      case json::parse_event_t::array_start: open(true); break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (std::find(f.keys.begin(), f.keys.end(), f.key) != f.keys.end()) {
          problems_.push_back({pointer(), "key \"" + f.key + "\" appears twice in this object; only one may be given"});
        } else {
          f.keys.push_back(f.key);
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        next_element();
        break;
      case json::parse_event_t::value: next_element(); break;
    }
    return true;
  }
  std::vector<ConfigProblem>& problems() { return problems_; }
  // The place of the value being parsed (a key's value once the key was seen).
  std::string pointer() const {
    std::string p;
    for (const auto& f : frames_) p = f.array ? append_pointer(p, f.index) : append_pointer(p, f.key);
    return p;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::vector<std::string> keys;
    std::string key;
  };
  void open(bool array) {
    // The container about to open sits at pointer(); it would be level
    // frames_.size() + 1.
    if (frames_.size() >= static_cast<std::size_t>(kMaxJsonNesting)) throw TooDeep{pointer()};
    frames_.push_back({array, 0, {}, {}});
  }
  void next_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
  std::vector<ConfigProblem> problems_;
};

// "line 3, column 5" of the byte nlohmann stopped at.
std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 0;
  for (std::size_t i = 0; i < text.size() && i < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 0;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column == 0 ? 1 : column);
}

std::string nesting_message() {
  return "nested deeper than " + std::to_string(kMaxJsonNesting) +
         " levels of arrays and objects; a config needs far fewer (docs/config.md, Limits)";
}

// nlohmann's out_of_range 406 says "number overflow parsing '1e400'": the literal.
std::string overflow_message(const std::exception& e) {
  const std::string what = e.what();
  const auto open = what.find('\'');
  const auto close = what.rfind('\'');
  const std::string literal = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : what;
  return "expected a number within the range of a double (magnitude up to 1.8e308), got " + literal;
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& source_name) {
  DuplicateKeyFinder finder;
  json doc;
  try {
    doc = json::parse(text, std::ref(finder));
  } catch (const json::parse_error& e) {
    // what(): "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
    std::string why = e.what();
    if (const auto at = why.find(": ", why.find("parse error")); at != std::string::npos) why = why.substr(at + 2);
    throw ConfigError(source_name, {{"", line_column(text, e.byte) + ": " + why}});
  } catch (const TooDeep& e) {
    throw ConfigError(source_name, {{e.pointer, nesting_message()}});
  } catch (const json::out_of_range& e) {
    // 406: a number literal beyond a double's range (1e400); the parser has
    // not yet reported the value, so the finder is at its place.
    throw ConfigError(source_name, {{finder.pointer(), overflow_message(e)}});
  }
  if (!finder.problems().empty()) throw ConfigError(source_name, std::move(finder.problems()));
  return doc;
}

json parse_json_value(const std::string& text) {
  DuplicateKeyFinder finder;
  try {
    return json::parse(text, std::ref(finder));
  } catch (const TooDeep&) {
    throw std::invalid_argument(nesting_message());
  } catch (const json::out_of_range& e) {
    throw std::invalid_argument(overflow_message(e));
  }
}

}  // namespace granula::kernel
