// SPDX-License-Identifier: MIT
#pragma once
// The run output contract (later issues and studies rely on it):
//   resolved_config.json  the config as run, defaults filled in
//   summary.json          steps, simulated_time, wall_time_s, particle_steps_per_s,
//                         threads, n_particles, plugins{name: wall-time and force shares}, ...
//   timeseries.csv        step,time, then every observable (kernel's, then plugins')
//   contacts.csv          one row per ended contact
//   particles_final.csv   the store at the end, every registered field
//   checkpoints/          checkpoint_<step>.gck (docs/checkpoints.md)
// A run that fails in its time loop (the stability guard, or any error) writes
// particles_failed.csv (the same format, the failing state) instead of
// particles_final.csv, and its summary.json says "status": "failed" with
// "error" and "failure" (docs/stability.md). An interrupted run (SIGINT,
// SIGTERM) writes neither; its summary says "status": "interrupted".
//
// Rows of timeseries.csv and contacts.csv reach the files only at flush(),
// whole; every write is checked and a failure throws WriteError naming the file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/output_file.hpp"
#include "io/run_folder.hpp"
#include "sim/contact_log.hpp"
#include "sim/stability_guard.hpp"

namespace granula::kernel {

class Simulation;

// Where a restart continues the row files (the sizes at the checkpoint).
struct ResumePoint {
  std::uint64_t timeseries_bytes = 0;
  std::uint64_t contacts_bytes = 0;
  std::int64_t last_row_step = -1;
};

class RunOutput {
 public:
  // Prepares the folder by `policy` (run_folder.hpp), writes
  // resolved_config.json and opens the row files: new ones, or with `resume`
  // the existing ones cut to the checkpoint's sizes. Throws (WriteError,
  // RunFolderError) naming the path.
  RunOutput(const std::filesystem::path& dir, const nlohmann::json& resolved_config, bool contact_log,
            FolderPolicy policy = FolderPolicy::kNew, const ResumePoint* resume = nullptr);
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  void write_timeseries_header(const std::vector<std::string>& names);
  void write_timeseries_row(std::uint64_t step, double time, const std::vector<double>& values);
  void write_contacts(const std::vector<EndedContact>& contacts);
  void write_particles_final(Simulation& sim);
  void write_particles_failed(Simulation& sim);
  // The step of the last time-series row, or -1 before the first.
  std::int64_t last_row_step() const { return last_row_step_; }
  // Marks the run failed: every summary written from now on gets "status":
  // "failed", "error": message and "failure": failure. The first call also
  // writes a summary of just these (and steps, simulated_time), so that one
  // exists even if the full summary cannot be made.
  void set_failure(const std::string& message, const nlohmann::json& failure, std::uint64_t steps, double time);
  bool failed() const { return !failure_.is_null(); }
  void write_summary(const nlohmann::json& summary);
  // Writes the collected rows of both files (a safe point); throws WriteError.
  void flush();
  // After flush(): what a checkpoint records to continue the files from.
  ResumePoint resume_point() const;
  // Flushes and closes both files (end of the run); throws WriteError.
  void close();

 private:
  std::filesystem::path dir_;
  OutputFile timeseries_;
  OutputFile contacts_;
  std::int64_t last_row_step_ = -1;
  nlohmann::json failure_;  // null while the run has not failed
  void write_particles(Simulation& sim, const char* name);
};

// summary.json's "failure" object for a stability trip: kind "stability",
// check, step, time, particles (ids), wall (name or null), plugin (instance
// name or null), suggested_dt, dt.
nlohmann::json failure_record(const StabilityFailure& failure);

}  // namespace granula::kernel
