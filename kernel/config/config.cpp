// SPDX-License-Identifier: MIT
// Loading a run configuration: read, override, fill defaults, validate against
// the kernel's and every plugin's schema, and report all problems at once.
#include "config/config.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "config/config_base.hpp"
#include "config/json_text.hpp"
#include "config/param_references.hpp"
#include "config/pipeline_checks.hpp"
#include "config/scene_checks.hpp"
#include "config/schema_check.hpp"
#include "config/suggest.hpp"
#include "plugin_host/plugin_registry.hpp"

extern const char granula_kernel_schema_json[];

namespace granula::kernel {

using nlohmann::json;

namespace {

const SchemaResolver& kernel_resolver() {
  static const SchemaResolver resolver(kernel_schema());
  return resolver;
}

// Orders problems as the document reads: by pointer, numbers as numbers.
bool pointer_less(const ConfigProblem& a, const ConfigProblem& b) {
  const auto ta = pointer_tokens(a.pointer), tb = pointer_tokens(b.pointer);
  for (std::size_t i = 0; i < std::min(ta.size(), tb.size()); ++i) {
    if (ta[i] == tb[i]) continue;
    if (is_array_index(ta[i]) && is_array_index(tb[i])) return std::stoul(ta[i]) < std::stoul(tb[i]);
    return ta[i] < tb[i];
  }
  return ta.size() < tb.size();
}

std::string unknown_plugin_message(const std::string& id, const PluginRegistry& registry) {
  std::string text = "unknown plugin \"" + id + "\"";
  if (const auto hint = did_you_mean(registry.suggestions(id)); !hint.empty()) return text + "; " + hint;
  std::vector<std::string> ids;
  for (const auto& f : registry.files()) ids.push_back(f.id);
  if (!ids.empty()) return text + "; available: " + quoted_list(ids);
  std::string dirs;
  for (const auto& d : registry.search_path()) dirs += (dirs.empty() ? "" : ", ") + d.string();
  return text + "; no plugins were found on the plugin path (" + (dirs.empty() ? "empty" : dirs) +
         "); add a folder with --plugin-path or GRANULA_PLUGIN_PATH";
}

std::vector<ConfigProblem> check_pipeline(json& doc, PluginRegistry& registry, const std::filesystem::path& base_dir) {
  std::vector<ConfigProblem> problems;
  if (!doc.is_object() || !doc.contains("pipeline") || !doc["pipeline"].is_array()) return problems;
  std::vector<PipelineEntryInfo> valid;  // entries whose params passed their schema
  json& pipeline = doc["pipeline"];
  for (std::size_t i = 0; i < pipeline.size(); ++i) {
    json& entry = pipeline[i];
    if (!entry.is_object() || !entry.contains("plugin") || !entry["plugin"].is_string()) continue;
    const std::string id = entry["plugin"].get<std::string>();
    const std::string at = append_pointer("/pipeline", i);
    // A .so of that name which is no plugin gets the registry's own message.
    const auto& ignored = registry.ignored_files();
    const bool not_a_plugin = std::any_of(ignored.begin(), ignored.end(), [&](const IgnoredFile& f) {
      return f.path.filename() == plugin_file_stem(id) + ".so";
    });
    if (!registry.has(id) && !not_a_plugin) {
      problems.push_back({at + "/plugin", unknown_plugin_message(id, registry)});
      continue;
    }
    std::shared_ptr<const LoadedPlugin> plugin;
    try {
      plugin = registry.load(id);
    } catch (const PluginError& e) {
      problems.push_back({at + "/plugin", e.what()});
      continue;
    }
    if (!entry.contains("params") || !entry["params"].is_object()) continue;  // the kernel schema said so
    const SchemaResolver& schema = plugin->schema_resolver();
    fill_defaults(entry["params"], schema);
    const auto found = check_against_schema(entry["params"], schema, {at + "/params", id});
    problems.insert(problems.end(), found.begin(), found.end());
    if (found.empty() && entry.contains("name") && entry["name"].is_string())
      valid.push_back({i, entry["name"].get<std::string>(), plugin->descriptor().roles, &plugin->schema()});
  }
  // Params naming files or other instances (schema annotations x-path and
  // x-instance-role), once the params themselves are valid.
  resolve_param_paths(doc, valid, base_dir);
  const auto refs = check_instance_references(doc, valid);
  problems.insert(problems.end(), refs.begin(), refs.end());
  const auto repeated = check_repeated_force_plugins(doc, valid);
  problems.insert(problems.end(), repeated.begin(), repeated.end());
  return problems;
}

}  // namespace

ConfigError::ConfigError(std::string source, std::vector<ConfigProblem> problems)
    : std::runtime_error(format_problems(source, problems)), source_(std::move(source)), problems_(std::move(problems)) {}

std::string format_problems(const std::string& source, const std::vector<ConfigProblem>& problems) {
  std::string text = "error: " + source + ": " + std::to_string(problems.size()) +
                     (problems.size() == 1 ? " problem" : " problems");
  for (const auto& p : problems) text += "\n  " + (p.pointer.empty() ? "" : p.pointer + ": ") + p.message;
  return text;
}

const json& kernel_schema() {
  static const json schema = json::parse(granula_kernel_schema_json);
  return schema;
}

std::vector<ConfigProblem> validate_config(json& doc, PluginRegistry& registry, const std::filesystem::path& base_dir) {
  const SchemaResolver& kernel = kernel_resolver();
  fill_defaults(doc, kernel);
  fill_instance_names(doc);
  auto problems = check_against_schema(doc, kernel, {"", ""});
  const auto plugin_problems = check_pipeline(doc, registry, base_dir);
  problems.insert(problems.end(), plugin_problems.begin(), plugin_problems.end());
  const auto scene_problems = check_scene_consistency(doc);
  problems.insert(problems.end(), scene_problems.begin(), scene_problems.end());
  std::stable_sort(problems.begin(), problems.end(), pointer_less);
  return problems;
}

LoadedConfig load_config_json(json doc, const std::string& source_name, const std::filesystem::path& base_dir,
                              const std::vector<ConfigOverride>& overrides, PluginRegistry& registry) {
  // Empty sections first, so that --set can reach into a section the file leaves out.
  fill_defaults(doc, kernel_resolver(), DefaultsMode::kContainersOnly);
  auto problems = apply_overrides(doc, overrides);
  const auto found = validate_config(doc, registry, base_dir);
  problems.insert(problems.end(), found.begin(), found.end());
  if (!problems.empty()) {
    std::stable_sort(problems.begin(), problems.end(), pointer_less);
    throw ConfigError(source_name, std::move(problems));
  }
  return LoadedConfig{std::move(doc), source_name, base_dir};
}

LoadedConfig load_config(const std::filesystem::path& file, const std::vector<ConfigOverride>& overrides,
                         PluginRegistry& registry) {
  json raw = read_json_file(file, file.string());
  json doc = resolve_config_base(raw, file);
  return load_config_json(std::move(doc), file.string(), config_paths_dir(raw, file), overrides, registry);
}

std::filesystem::path default_scene_file() {
  // Installed: <prefix>/bin/granula and <prefix>/share/granula/configs/...
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed =
        exe.parent_path().parent_path() / "share" / "granula" / "configs" / "rotor_granulator" / "case_II_water_quick.json";
    if (std::filesystem::is_regular_file(installed)) return installed;
  }
  return GRANULA_DEFAULT_SCENE_SOURCE;
}

LoadedConfig load_default_config(const std::vector<ConfigOverride>& overrides, PluginRegistry& registry) {
  const std::filesystem::path file = default_scene_file();
  if (!std::filesystem::is_regular_file(file))
    throw ConfigError("<default scene>", {{"", "the default scene " + file.string() +
                                                   " is missing: reinstall granula, or name a config"}});
  return load_config(file, overrides, registry);
}

json read_json_file(const std::filesystem::path& file, const std::string& source_name) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ConfigError(source_name, {{"", "is a folder, expected a JSON config file"}});
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ConfigError(source_name, {{"", std::string("cannot read the file: ") + std::strerror(errno)}});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json_text(text.str(), source_name);
}

}  // namespace granula::kernel
