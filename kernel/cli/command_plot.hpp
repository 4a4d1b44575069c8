// SPDX-License-Identifier: MIT
#pragma once
// `granula plot OUT_DIR [OUT_DIR...]`: PNG figures of runs' output folders,
// drawn by tools/granula_plot.py with matplotlib (headless, Agg backend).
#include <filesystem>
#include <string>
#include <vector>

namespace granula::cli {

struct PlotRequest {
  std::vector<std::filesystem::path> run_dirs;  // output folders of `granula run`
  std::filesystem::path out_dir;                // empty: run_dirs[0]/plots (one run only)
  std::string python;                           // empty: /usr/bin/python3, then python3 on PATH
};

// Runs argv[0] (searched on PATH when it has no '/') and waits; `quiet` sends
// its output to /dev/null. Returns the exit status, 127 if it could not be
// started, 128 + N if killed by signal N. (Also `granula study`'s.)
int spawn_and_wait(const std::vector<std::string>& argv, bool quiet);

// The interpreters tried, in order: `requested` alone if given, else
// /usr/bin/python3 (Debian's, which sees python3-matplotlib) and python3 on PATH.
std::vector<std::string> python_candidates(const std::string& requested);

// Whether `python -c "import matplotlib"` succeeds (its output is discarded).
bool python_has_matplotlib(const std::string& python);

// The first candidate with matplotlib. Throws std::runtime_error naming those
// tried, the Debian package python3-matplotlib and the apt-get command.
std::string find_python(const std::string& requested);

// granula_plot.py: <folder of the executable>/../share/granula (the build
// tree and an install), then the source tree's tools/. Throws if neither exists.
std::filesystem::path find_plot_script();

// Throws std::runtime_error for a folder that is not a run's output (all such
// folders named at once), UsageError for several folders without out_dir.
// Runs the script and returns 0, or 1 if it failed.
int plot_runs(const PlotRequest& request);

// `granula plot ARGS...`; returns the exit code.
int command_plot(const std::vector<std::string>& args);

}  // namespace granula::cli
