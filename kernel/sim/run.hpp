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
  int threads = -1;               // -1: the config's /run/threads; 0 (here or there): all cores
  bool progress = true;           // print the progress line
  bool overwrite = false;         // an earlier run in out_dir is deleted first (run_folder.hpp)
  // Continue the run in this folder from its newest valid checkpoint
  // (docs/checkpoints.md); it is the output folder too.
  std::filesystem::path restart_dir;
  std::string config_name;        // as the user named it, for the message of an interrupted run
};

// Problems found after validation but before anything is written (a missing
// material property, a required field nobody provides, a malformed STL...).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns the process exit code: 0, or kExitInterrupted (run_signals.hpp)
// after SIGINT or SIGTERM. Throws SceneError before writing anything.
int run_simulation(const LoadedConfig& config, const RunOptions& options, PluginRegistry& registry);

}  // namespace granula::kernel
