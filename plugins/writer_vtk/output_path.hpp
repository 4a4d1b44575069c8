// SPDX-License-Identifier: MIT
#pragma once
// Output paths from params stay inside the run's output folder: relative, no
// "..", no "." component. The schema's pattern says the same; this check keeps a
// plugin created without the kernel's validation (a test, a third-party host)
// from writing elsewhere.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "granula/plugin.hpp"

namespace granula::writer {

inline std::string checked_relative_path(const std::string& value, const char* key, bool allow_empty) {
  const std::filesystem::path path(value);
  bool ok = allow_empty || !value.empty();
  ok = ok && !path.is_absolute() && value.find('\\') == std::string::npos;
  for (const auto& part : path) {
    if (part == "." || part == ".." || part.empty()) ok = false;
  }
  if (!value.empty() && value.back() == '/') ok = false;
  if (!ok) {
    throw std::invalid_argument(std::string("params/") + key +
                                ": expected a relative path inside the output folder (no '..', '.' or leading '/')" +
                                (allow_empty ? "" : ", not empty") + ", got \"" + value + "\"");
  }
  return value;
}

// Declares a file (or a pattern with '*') that a writer puts at `folder/name`
// of the output folder (folder may be empty) through AtomicFile: the name and
// its temporary name, so the kernel can refuse a name that another writer or
// the kernel itself also writes (Declarations::output_file).
inline void declare_atomic_output(Declarations& d, const std::string& folder, const std::string& name,
                                  const char* param) {
  const std::string path = folder.empty() ? name : folder + "/" + name;
  d.output_file(path.c_str(), param);
  d.output_file((path + ".tmp").c_str(), param);
}

}  // namespace granula::writer
