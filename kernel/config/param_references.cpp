// SPDX-License-Identifier: MIT
#include "config/param_references.hpp"

#include <algorithm>

#include "config/json_text.hpp"
#include "config/suggest.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

// The top-level params properties of an entry's schema carrying `annotation`.
template <class F>
void for_each_annotated(const PipelineEntryInfo& e, const char* annotation, F&& f) {
  if (!e.schema || !e.schema->contains("properties")) return;
  const json& properties = (*e.schema)["properties"];
  for (auto it = properties.begin(); it != properties.end(); ++it) {
    const json& prop = it.value();
    if (!prop.is_object() || !prop.contains(annotation) || !prop[annotation].is_string()) continue;
    const std::string value = prop[annotation].get<std::string>();
    f(it.key(), value);
  }
}

}  // namespace

void resolve_param_paths(json& doc, const std::vector<PipelineEntryInfo>& entries, const std::filesystem::path& base_dir) {
  if (base_dir.empty()) return;
  for (const PipelineEntryInfo& e : entries) {
    json& params = doc["pipeline"][e.index]["params"];
    for_each_annotated(e, "x-path", [&](const std::string& key, const std::string&) {
      if (!params.contains(key) || !params[key].is_string()) return;
      const std::filesystem::path p = params[key].get<std::string>();
      if (!p.empty() && p.is_relative()) params[key] = (base_dir / p).lexically_normal().string();
    });
  }
}

std::vector<ConfigProblem> check_instance_references(const json& doc, const std::vector<PipelineEntryInfo>& entries) {
  std::vector<ConfigProblem> problems;
  std::vector<std::string> names;
  for (const PipelineEntryInfo& e : entries) names.push_back(e.name);
  for (const PipelineEntryInfo& e : entries) {
    const json& params = doc["pipeline"][e.index]["params"];
    for_each_annotated(e, "x-instance-role", [&](const std::string& key, const std::string& role) {
      if (!params.contains(key) || !params[key].is_string()) return;
      const std::string ref = params[key].get<std::string>();
      const std::string at = append_pointer("/pipeline", e.index) + "/params/" + key;
      // The instances that could be meant: those of the role asked for.
      std::vector<std::string> of_role;
      const PipelineEntryInfo* target = nullptr;
      for (const PipelineEntryInfo& other : entries) {
        const auto r = role_names(other.roles);
        if (std::find(r.begin(), r.end(), role) != r.end()) of_role.push_back(other.name);
        if (other.name == ref) target = &other;
      }
      const std::string listed = of_role.empty() ? "the pipeline has none" : "the pipeline's are " + quoted_list(of_role);
      if (!target) {
        std::string text = "no pipeline instance named \"" + ref + "\"";
        if (const auto hint = did_you_mean(suggest(ref, of_role.empty() ? names : of_role)); !hint.empty()) text += "; " + hint;
        else text += "; expected a " + role + " plugin: " + listed;
        problems.push_back({at, text});
        return;
      }
      const auto r = role_names(target->roles);
      if (std::find(r.begin(), r.end(), role) == r.end()) {
        std::string roles;
        for (const auto& n : r) roles += (roles.empty() ? "" : ", ") + n;
        problems.push_back({at, "\"" + ref + "\" is a " + roles + " plugin, expected a " + role + " plugin: " + listed});
      }
    });
  }
  return problems;
}

}  // namespace granula::kernel
