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
// The same for the built-in default scene (configs/default.json, embedded).
LoadedConfig load_default_config(const std::vector<ConfigOverride>& overrides, PluginRegistry& registry);
// The same for an in-memory document (tests, studies).
LoadedConfig load_config_json(nlohmann::json doc, const std::string& source_name,
                              const std::filesystem::path& base_dir,
                              const std::vector<ConfigOverride>& overrides, PluginRegistry& registry);

}  // namespace granula::kernel
