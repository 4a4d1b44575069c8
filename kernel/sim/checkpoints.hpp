// SPDX-License-Identifier: MIT
#pragma once
// Checkpoints of a run (docs/checkpoints.md): when to write them
// (/run/checkpoint), writing one atomically into <out>/checkpoints/ and
// keeping the newest few, and finding the newest valid one to continue from.
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/checkpoint_file.hpp"
#include "io/run_output.hpp"

namespace granula::kernel {

class Simulation;
class ObservableMeans;

struct CheckpointSettings {
  std::uint64_t every_steps = 0;  // 0: not by steps
  double every_seconds = 0.0;     // wall-clock; 0: not by time
  int keep = 2;                   // newest checkpoints kept
};
CheckpointSettings read_checkpoint_settings(const nlohmann::json& resolved_config);

// The hash of the resolved config without what a continued run may change:
// /output/dir, /output/progress_interval_s, /run/threads, /run/checkpoint and
// the run's length (/time/duration, /time/steps).
std::uint64_t config_identity(const nlohmann::json& resolved_config);

// What the run loop keeps beside the simulation.
struct RunCounters {
  std::int32_t frame = 0;  // the next writer frame
  ResumePoint files;       // timeseries.csv and contacts.csv at the checkpoint
  std::int32_t threads = 1;
};

std::filesystem::path checkpoint_folder(const std::filesystem::path& out_dir);

// Writes checkpoint_<step>.gck (temporary file, fsync, rename) and deletes
// all but the newest `keep`. Throws WriteError naming the file.
std::filesystem::path write_checkpoint(const std::filesystem::path& out_dir, const Simulation& sim,
                                       const RunCounters& counters, const ObservableMeans& means,
                                       std::uint64_t config_hash, int keep);

struct LoadedCheckpoint {
  CheckpointData data;
  std::filesystem::path file;
  RunCounters counters;
};

// The newest checkpoint in out_dir's checkpoints folder that parses and was
// written by this plugin ABI; each one refused on the way is logged as a
// warning naming it and why. Throws CheckpointError when none is valid, and
// when the newest valid one belongs to another config (config_hash).
LoadedCheckpoint load_newest_checkpoint(const std::filesystem::path& out_dir, std::uint64_t config_hash);

// Restores the accounting means saved by write_checkpoint.
void restore_run_state(const LoadedCheckpoint& checkpoint, ObservableMeans& means);

}  // namespace granula::kernel
