// SPDX-License-Identifier: MIT
#pragma once
// A config built on another one: the file names a "base" config (a path
// relative to its own folder), may change it with a "patch" (RFC 6902 JSON
// Patch operations: add, remove, replace, move, copy, test), and its other
// top-level keys are merged over the base (RFC 7386 JSON Merge Patch: objects
// merge key by key, anything else replaces). Bases may have bases.
//   { "base": "base.json",
//     "patch": [ { "op": "replace", "path": "/liquids/0/viscosity", "value": 0.62043 } ],
//     "output": { "dir": "runs/case_IV" } }
// Relative paths inside every file of the chain resolve against the folder of
// the config given to granula (keep bases and cases in one folder), or, where
// that file says "relative_paths": "base", against the folder they would
// resolve against if its base had been given (a generated case kept apart
// from its base, as `granula study` writes them).
#include <filesystem>

#include <nlohmann/json.hpp>

namespace granula::kernel {

// The document with its base chain resolved ("base" and "patch" consumed).
// Throws ConfigError naming the file and the key (/base, /patch/K) of any
// problem: a missing or unreadable base, a cycle, a failing patch operation.
nlohmann::json resolve_config_base(nlohmann::json doc, const std::filesystem::path& file);

// The folder relative paths of the config `doc` (as read from `file`, before
// resolve_config_base) resolve against: file's folder, or its base's folder
// (recursively) where doc has "relative_paths": "base".
std::filesystem::path config_paths_dir(const nlohmann::json& doc, const std::filesystem::path& file);

}  // namespace granula::kernel
