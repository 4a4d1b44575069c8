// SPDX-License-Identifier: MIT
#pragma once
// `granula study STUDY.json`: a model-comparison study (docs/study.md). The
// study file is validated here, against kernel/config/study_schema.json; the
// variants are run, measured and charted by the Python engine
// tools/granula_study.py, which runs this executable (`granula check`,
// `granula run`) on each variant's config.
#include <filesystem>
#include <string>
#include <vector>

namespace granula::cli {

struct StudyRequest {
  std::filesystem::path study_file;  // as the user named it
  std::filesystem::path out_dir;     // empty: ./<study file stem>-out
  int jobs = -1;                     // -1: the file's runner.jobs
  int threads = -1;                  // -1: the file's runner.threads
  bool rerun = false;                // run every variant again, reusing none
  bool dry_run = false;              // validate the study and every variant, run nothing
  std::string python;                // empty: /usr/bin/python3, then python3 on PATH
};

// ./<stem>-out for STUDY.json, in the current folder.
std::filesystem::path default_study_out(const std::filesystem::path& study_file);

// granula_study.py: <folder of the executable>/../share/granula, then the
// source tree's tools/. Throws if neither exists.
std::filesystem::path find_study_script();

// Validates the study (throws ConfigError), runs the engine and returns its
// exit code; 1 when the engine could draw no chart for want of matplotlib.
int run_study(const StudyRequest& request);

// `granula study ARGS...`; returns the exit code.
int command_study(const std::vector<std::string>& args);

}  // namespace granula::cli
