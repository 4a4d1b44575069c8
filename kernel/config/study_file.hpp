// SPDX-License-Identifier: MIT
#pragma once
// A study file (`granula study STUDY.json`, docs/study.md): read with the
// config reader (syntax errors with line and column, keys given twice) and
// validated against kernel/config/study_schema.json with the kernel's own
// schema checker, so its problems read like a run config's: file, JSON
// pointer, expected, found, "did you mean".
#include <filesystem>

#include <nlohmann/json.hpp>

namespace granula::kernel {

// The study schema (kernel/config/study_schema.json, embedded at build time).
const nlohmann::json& study_schema();

struct LoadedStudy {
  nlohmann::json doc;                // validated, the schema's defaults filled in
  std::filesystem::path file;        // absolute
  std::filesystem::path base_file;   // the run config named by "base", absolute
};

// Reads and validates `file`; `source_name` names it in messages (the path as
// the user gave it). Throws ConfigError listing every problem, and one at
// /base when the base config does not exist.
LoadedStudy load_study(const std::filesystem::path& file, const std::string& source_name);

}  // namespace granula::kernel
