// SPDX-License-Identifier: MIT
#pragma once
// Plugin params that refer to something outside the params, marked in the
// plugin's schema (top-level properties):
//   "x-path": "input"            a file or folder the plugin reads: a relative
//                                path is made absolute against the config's
//                                folder, so a run does not depend on the
//                                working directory (resolved_config.json
//                                records the path used).
//   "x-instance-role": "<role>"  the name of another pipeline instance whose
//                                plugin plays that role (e.g. "gas_field"):
//                                checked when the config is loaded, with the
//                                param's JSON pointer and "did you mean".
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.hpp"

namespace granula::kernel {

// The pipeline's entries as the checks need them (filled by check_pipeline).
struct PipelineEntryInfo {
  std::size_t index = 0;
  std::string name;                 // instance name
  std::uint32_t roles = 0;
  const nlohmann::json* schema = nullptr;  // the plugin's params schema
};

// Makes relative "x-path" params absolute against base_dir (nothing if it is empty).
void resolve_param_paths(nlohmann::json& doc, const std::vector<PipelineEntryInfo>& entries,
                         const std::filesystem::path& base_dir);
// Problems with "x-instance-role" params: no such instance, or not of that role.
std::vector<ConfigProblem> check_instance_references(const nlohmann::json& doc,
                                                     const std::vector<PipelineEntryInfo>& entries);

}  // namespace granula::kernel
