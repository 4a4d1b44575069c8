// SPDX-License-Identifier: MIT
// `granula plot`: checks the folders, finds a Python with matplotlib and the
// drawing script, and runs it. The figures themselves are tools/granula_plot.py.
#include "cli/command_plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "cli/cli_common.hpp"

extern char** environ;

namespace granula::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDebianHint =
    "  granula plot draws with matplotlib; on Debian and Ubuntu install the package python3-matplotlib:\n"
    "    sudo apt-get install python3-matplotlib\n"
    "  or name a Python that has matplotlib with --python PATH";

}  // namespace

int spawn_and_wait(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> c_argv;
  for (const auto& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
  c_argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  std::cout.flush();
  std::cerr.flush();
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, c_argv[0], &actions, nullptr, c_argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

std::vector<std::string> python_candidates(const std::string& requested) {
  if (!requested.empty()) return {requested};
  return {"/usr/bin/python3", "python3"};
}

bool python_has_matplotlib(const std::string& python) {
  return spawn_and_wait({python, "-c", "import matplotlib"}, true) == 0;
}

std::string find_python(const std::string& requested) {
  const auto candidates = python_candidates(requested);
  for (const auto& python : candidates) {
    if (python_has_matplotlib(python)) return python;
  }
  if (!requested.empty()) {
    const bool runs = spawn_and_wait({requested, "-c", "pass"}, true) == 0;
    throw std::runtime_error("--python " + requested + (runs ? " cannot import matplotlib" : " cannot be run") +
                             "\n" + kDebianHint);
  }
  throw std::runtime_error("no Python with matplotlib found (tried " + joined(candidates, ", ") + ")\n" + kDebianHint);
}

fs::path find_plot_script() {
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back((exe.parent_path() / ".." / "share" / "granula" / "granula_plot.py").lexically_normal());
  }
#ifdef GRANULA_PLOT_SOURCE_SCRIPT
  candidates.emplace_back(GRANULA_PLOT_SOURCE_SCRIPT);
#endif
  std::vector<std::string> tried;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c;
    tried.push_back(c.string());
  }
  throw std::runtime_error("granula_plot.py not found (looked for " + joined(tried, ", ") + ")");
}

int plot_runs(const PlotRequest& request) {
  if (request.run_dirs.empty()) throw UsageError("plot needs at least one OUT_DIR");
  if (request.run_dirs.size() > 1 && request.out_dir.empty()) {
    throw UsageError("plot with several OUT_DIRs needs --out DIR for the figures");
  }
  std::vector<std::string> problems;
  std::error_code ec;
  for (const auto& dir : request.run_dirs) {
    if (!fs::is_directory(dir, ec)) {
      problems.push_back(dir.string() + ": no such folder");
    } else if (!fs::is_regular_file(dir / "timeseries.csv", ec)) {
      problems.push_back(dir.string() + ": no timeseries.csv; not the output folder of `granula run`?");
    }
  }
  if (!problems.empty()) {
    std::string text = problems[0];
    for (std::size_t k = 1; k < problems.size(); ++k) text += "\nerror: " + problems[k];
    throw std::runtime_error(text);
  }
  const std::string python = find_python(request.python);
  const fs::path script = find_plot_script();
  const fs::path out_dir = request.out_dir.empty() ? request.run_dirs[0] / "plots" : request.out_dir;
  std::vector<std::string> argv{python, script.string(), "--out", out_dir.string()};
  for (const auto& dir : request.run_dirs) argv.push_back(dir.string());
  const int status = spawn_and_wait(argv, false);
  if (status != 0) {
    std::cerr << "error: " << script.string() << " failed (exit status " << status << ")\n";
    return 1;
  }
  return 0;
}

int command_plot(const std::vector<std::string>& args) {
  po::options_description options = command_options("plot options");
  options.add_options()("out,o", po::value<std::string>(),
                        "folder for the figures (default OUT_DIR/plots; required for several OUT_DIRs)");
  options.add_options()("python", po::value<std::string>(),
                        "Python interpreter with matplotlib (default /usr/bin/python3, then python3 on PATH)");
  const Parsed p = parse(args, options, -1);
  if (p.vars.count("help")) {
    print_command_help("granula plot OUT_DIR [OUT_DIR...] [options]", options);
    return 0;
  }
  if (p.positional.empty()) throw UsageError("plot needs at least one OUT_DIR");
  PlotRequest request;
  for (const auto& d : p.positional) request.run_dirs.emplace_back(d);
  if (p.vars.count("out")) request.out_dir = p.vars["out"].as<std::string>();
  if (p.vars.count("python")) request.python = p.vars["python"].as<std::string>();
  return plot_runs(request);
}

}  // namespace granula::cli
