// SPDX-License-Identifier: MIT
#pragma once
// Running a resolved configuration: build the scene, create the pipeline's
// plugins, check what they need, then step and write the run output contract
// into the output directory (resolved_config.json, summary.json, timeseries.csv,
// contacts.csv, particles_final.csv, plus whatever writer plugins produce).
#include <filesystem>
#include <stdexcept>
#include <string>

#include "config/config.hpp"

namespace granula::kernel {

class PluginRegistry;

struct RunOptions {
  std::filesystem::path out_dir;  // empty: the config's /output/dir
  int threads = 0;                // 0: the config's /run/threads (0 there: all cores)
  bool progress = true;           // print the progress line
};

// Problems found after validation but before anything is written (a missing
// material property, a required field nobody provides, a malformed STL...).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns the process exit code. Throws SceneError before writing anything.
int run_simulation(const LoadedConfig& config, const RunOptions& options, PluginRegistry& registry);

}  // namespace granula::kernel
