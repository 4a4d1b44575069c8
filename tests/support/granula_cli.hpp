// SPDX-License-Identifier: MIT
#pragma once
// Running the real `granula` executable from a test: a scratch folder per
// test, the command's exit code (a crash reads as 128 + signal, never as a
// success), its stdout and stderr. The test target defines
// GRANULA_EXECUTABLE and GRANULA_TEST_BINARY_DIR (tests/CMakeLists.txt).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace granula::test {

namespace cli_fs = std::filesystem;

// A file's whole content, byte for byte ("" when it cannot be read).
inline std::string slurp(const cli_fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty folder <test binary dir>/scratch/<prefix><name>, made anew.
inline cli_fs::path scratch_dir(const std::string& prefix, const std::string& name) {
  const cli_fs::path dir = cli_fs::path(GRANULA_TEST_BINARY_DIR) / "scratch" / (prefix + name);
  cli_fs::remove_all(dir);
  cli_fs::create_directories(dir);
  return dir;
}

struct CliResult {
  int exit_code = -1;  // the exit status, or 128 + the signal that ended it
  std::string out, err;
};

struct CliOptions {
  std::string env;      // "NAME=value ..." set for the command, or "-u NAME" to unset one
  bool in_dir = false;  // run with `dir` as the working folder (relative paths in args resolve there)
};

// Runs `granula ARGS`; its stdout and stderr go to numbered files in dir, kept
// for reading after a failure.
inline CliResult run_granula(const std::string& args, const cli_fs::path& dir, const CliOptions& options = {}) {
  static int count = 0;
  const std::string n = std::to_string(count++);
  const cli_fs::path out = dir / ("granula_" + n + ".stdout"), err = dir / ("granula_" + n + ".stderr");
  std::string cmd = options.in_dir ? "cd '" + dir.string() + "' && " : "";
  if (!options.env.empty()) cmd += "env " + options.env + " ";
  cmd += std::string(GRANULA_EXECUTABLE) + " " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
  return {code, slurp(out), slurp(err)};
}

}  // namespace granula::test
