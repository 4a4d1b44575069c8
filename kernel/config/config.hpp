// SPDX-License-Identifier: MIT
#pragma once
// A run's configuration: one JSON file, validated against the kernel's schema
// (kernel/config/kernel_schema.json) and every pipeline plugin's schema before
// anything runs, with the schemas' defaults filled in.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granula::kernel {

class PluginRegistry;

struct ConfigProblem {
  std::string pointer;  // JSON pointer into the config, e.g. "/pipeline/1/params/friction"
  std::string message;  // what was expected, what was found, "did you mean"
};

// Every problem of a config at once. what() is the formatted report:
//   error: configs/drum.json: 2 problems
//     /pipeline/1/params/fricton: unknown key for contact.hertz_mindlin; did you mean "friction"?
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, std::vector<ConfigProblem> problems);
  const std::string& source() const { return source_; }
  const std::vector<ConfigProblem>& problems() const { return problems_; }

 private:
  std::string source_;
  std::vector<ConfigProblem> problems_;
};

struct LoadedConfig {
  nlohmann::json doc;            // resolved: validated, defaults filled in
  std::string source_name;       // the file as the user named it, or "<built-in default scene>"
  std::filesystem::path base_dir;  // relative file paths in the config resolve against this
};

// "--set /json/pointer=value": value is parsed as JSON, and taken as a string
// if it is not valid JSON.
struct ConfigOverride {
  std::string pointer;
  std::string value;
};

// Reads, applies overrides, validates against the kernel and plugin schemas,
// fills defaults. Throws ConfigError listing every problem.
LoadedConfig load_config(const std::filesystem::path& file, const std::vector<ConfigOverride>& overrides,
                         PluginRegistry& registry);
// The default scene: the rotor granulator's water quick case
// (configs/rotor_granulator/case_II_water_quick.json), installed beside the
// executable or, in a build tree, from the source tree.
std::filesystem::path default_scene_file();
LoadedConfig load_default_config(const std::vector<ConfigOverride>& overrides, PluginRegistry& registry);
// The same for an in-memory document (tests, studies).
LoadedConfig load_config_json(nlohmann::json doc, const std::string& source_name,
                              const std::filesystem::path& base_dir,
                              const std::vector<ConfigOverride>& overrides, PluginRegistry& registry);

// The pieces of load_config, for the CLI, tests and tools.

// "/json/pointer=value" (the text after --set). Throws std::invalid_argument,
// a usage error, if there is no '=' or the pointer is not a JSON pointer.
ConfigOverride parse_override(const std::string& text);
// Applies the overrides in order. A pointer whose parent does not exist is a
// problem naming that parent (with "did you mean" over the keys that do).
std::vector<ConfigProblem> apply_overrides(nlohmann::json& doc, const std::vector<ConfigOverride>& overrides);
// Arrays and objects nested deeper than this are refused while parsing
// (docs/config.md, Limits): the validator, merge_patch and valijson recurse
// over the document, and a 50,000-level document would overflow the stack.
// The shipped configs and studies nest at most 9 levels.
inline constexpr int kMaxJsonNesting = 64;

// Parses a JSON file; a syntax error is a ConfigError naming line and column,
// and so is a key that appears twice in one object, nesting deeper than
// kMaxJsonNesting (at its pointer) and a number beyond a double's range (at
// its pointer). A folder or a missing file is a ConfigError saying so.
nlohmann::json read_json_file(const std::filesystem::path& file, const std::string& source_name);
nlohmann::json parse_json_text(const std::string& text, const std::string& source_name);
// A --set value: JSON text, limited like a file. Throws nlohmann's parse_error
// for text that is not JSON, std::invalid_argument for nesting too deep or a
// number out of range.
nlohmann::json parse_json_value(const std::string& text);
// Every problem of a document (overrides already applied), filling the
// kernel's and the plugins' defaults into it on the way, and making the
// plugins' relative input paths absolute against base_dir (if not empty).
std::vector<ConfigProblem> validate_config(nlohmann::json& doc, PluginRegistry& registry,
                                           const std::filesystem::path& base_dir = {});
// The kernel schema (kernel/config/kernel_schema.json, embedded at build time).
const nlohmann::json& kernel_schema();
// "error: <source>: N problems" and one indented line per problem.
std::string format_problems(const std::string& source, const std::vector<ConfigProblem>& problems);

}  // namespace granula::kernel
