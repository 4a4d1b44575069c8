// SPDX-License-Identifier: MIT
#include "config/study_file.hpp"

#include <algorithm>

#include "config/config.hpp"
#include "config/json_text.hpp"
#include "config/schema_check.hpp"

extern const char granula_study_schema_json[];

namespace granula::kernel {

using nlohmann::json;

namespace {

// As the file reads: by pointer, numbers as numbers (like a run config's report).
bool pointer_less(const ConfigProblem& a, const ConfigProblem& b) {
  const auto ta = pointer_tokens(a.pointer), tb = pointer_tokens(b.pointer);
  for (std::size_t i = 0; i < std::min(ta.size(), tb.size()); ++i) {
    if (ta[i] == tb[i]) continue;
    if (is_array_index(ta[i]) && is_array_index(tb[i])) return std::stoul(ta[i]) < std::stoul(tb[i]);
    return ta[i] < tb[i];
  }
  return ta.size() < tb.size();
}

}  // namespace

const json& study_schema() {
  static const json schema = json::parse(granula_study_schema_json);
  return schema;
}

LoadedStudy load_study(const std::filesystem::path& file, const std::string& source_name) {
  static const SchemaResolver resolver(study_schema());
  json doc = read_json_file(file, source_name);
  fill_defaults(doc, resolver);
  auto problems = check_against_schema(doc, resolver, {"", ""});
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(file, ec).lexically_normal();
  std::filesystem::path base;
  if (doc.is_object() && doc.contains("base") && doc["base"].is_string() && !doc["base"].get<std::string>().empty()) {
    base = std::filesystem::weakly_canonical(absolute.parent_path() / doc["base"].get<std::string>(), ec);
    if (!std::filesystem::is_regular_file(base)) problems.push_back({"/base", "no config file " + base.string()});
  }
  if (!problems.empty()) {
    std::stable_sort(problems.begin(), problems.end(), pointer_less);
    throw ConfigError(source_name, std::move(problems));
  }
  return LoadedStudy{std::move(doc), absolute, base};
}

}  // namespace granula::kernel
