// SPDX-License-Identifier: MIT
// Parsing config text: syntax errors with line and column, and keys given
// twice in one object (nlohmann would silently keep the last one).
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/json_text.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

// Where the parser is, as a JSON pointer, from the callback's events.
class DuplicateKeyFinder {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames_.push_back({false, 0, {}, {}}); break;
      case json::parse_event_t::array_start: frames_.push_back({true, 0, {}, {}}); break;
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

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::vector<std::string> keys;
    std::string key;
  };
  void next_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string pointer() const {
    std::string p;
    for (const auto& f : frames_) p = f.array ? append_pointer(p, f.index) : append_pointer(p, f.key);
    return p;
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
  }
  if (!finder.problems().empty()) throw ConfigError(source_name, std::move(finder.problems()));
  return doc;
}

}  // namespace granula::kernel
