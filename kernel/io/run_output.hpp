// SPDX-License-Identifier: MIT
#pragma once
// The run output contract (later issues and studies rely on it):
//   resolved_config.json  the config as run, defaults filled in
//   summary.json          steps, simulated_time, wall_time_s, particle_steps_per_s,
//                         threads, n_particles, plugins{name: wall-time and force shares}, ...
//   timeseries.csv        step,time, then every observable (kernel's, then plugins')
//   contacts.csv          one row per ended contact
//   particles_final.csv   the store at the end, every registered field
// A run that fails in its time loop (the stability guard, or any error) writes
// particles_failed.csv (the same format, the failing state) instead of
// particles_final.csv, and its summary.json says "status": "failed" with
// "error" and "failure" (docs/stability.md).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/contact_log.hpp"
#include "sim/stability_guard.hpp"

namespace granula::kernel {

class Simulation;

class RunOutput {
 public:
  // Creates the folder and the files; throws std::runtime_error naming the path.
  RunOutput(const std::filesystem::path& dir, const nlohmann::json& resolved_config, bool contact_log);
  ~RunOutput();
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
  void write_summary(const nlohmann::json& summary);
  void flush();

 private:
  std::filesystem::path dir_;
  std::FILE* timeseries_ = nullptr;
  std::FILE* contacts_ = nullptr;
  std::int64_t last_row_step_ = -1;
  nlohmann::json failure_;  // null while the run has not failed
  void write_particles(Simulation& sim, const char* name);
};

// summary.json's "failure" object for a stability trip: kind "stability",
// check, step, time, particles (ids), wall (name or null), plugin (instance
// name or null), suggested_dt, dt.
nlohmann::json failure_record(const StabilityFailure& failure);

// Writes text to path via a temporary file and a rename, so a reader never
// sees a half-written file under the final name.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace granula::kernel
