// SPDX-License-Identifier: MIT
#pragma once
// gas.openfoam's cache of an OpenFOAM case's exported gas field: the case hash,
// the search for OpenFOAM on PATH, and running the case's export script with
// its output in a log file. No OpenFOAM code is linked; see README.md.
//
// Case hash (the same as configs/rotor_granulator/cfd/export_grid.py's):
// FNV-1a 64 over the regular files under the case's 0/, constant/ and system/
// folders (recursively), taken in byte order of their '/'-separated paths
// relative to the case; for each file the bytes hashed are
//   path, NUL, size in decimal ASCII, NUL, contents.
// Files elsewhere in the case folder (README, scripts, the cached field) do not
// count; every byte of the hashed ones does, comments included.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

extern char** environ;

namespace granula::gas_openfoam {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;  // 0xcbf29ce484222325
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;          // 0x100000001b3
inline constexpr const char* kHashedFolders[] = {"0", "constant", "system"};
// Where OpenFOAM comes from: Debian's package (v1912, executables in /usr/bin).
inline constexpr const char* kDebianPackage = "openfoam";

inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnvOffset) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

// The hashed files of a case, as sorted '/'-separated paths relative to it.
inline std::vector<std::string> case_files(const std::filesystem::path& case_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const char* top : kHashedFolders) {
    const fs::path root = case_dir / top;
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec)) files.push_back(it->path().lexically_relative(case_dir).generic_string());
    if (ec) throw std::runtime_error("cannot list " + root.string() + ": " + ec.message());
  }
  std::sort(files.begin(), files.end());  // std::string compares bytes as unsigned char
  return files;
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// 16 lower-case hex digits; throws std::runtime_error if the folder holds no
// file under 0/, constant/ or system/ (then it is no OpenFOAM case).
inline std::string case_hash(const std::filesystem::path& case_dir) {
  const auto files = case_files(case_dir);
  if (files.empty())
    throw std::runtime_error(case_dir.string() + ": no files under 0/, constant/ or system/: not an OpenFOAM case");
  std::uint64_t h = kFnvOffset;
  for (const auto& rel : files) {
    const std::string data = read_file(case_dir / rel);
    h = fnv1a64(rel, h);
    h = fnv1a64(std::string_view("\0", 1), h);
    h = fnv1a64(std::to_string(data.size()), h);
    h = fnv1a64(std::string_view("\0", 1), h);
    h = fnv1a64(data, h);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// The first executable file `name` in a PATH-style list (an empty entry is the
// working directory), or an empty path.
inline std::filesystem::path find_executable(const std::string& name, const char* path_list) {
  if (!path_list) return {};
  std::string_view rest(path_list);
  while (true) {
    const auto colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return {};
    rest.remove_prefix(colon + 1);
  }
}

// Runs argv (argv[0] a path, not searched on PATH) with stdin from /dev/null
// and stdout and stderr into log_file (truncated); waits and returns the exit
// status (128 + signal if it was killed). Throws if it cannot start.
inline int run_logged(const std::vector<std::string>& argv, const std::filesystem::path& log_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, argv.at(0).c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 255;
}

// The last n lines of a text file (empty if it cannot be read), each line cut
// to `width` characters, for error messages.
inline std::string tail_lines(const std::filesystem::path& file, std::size_t n, std::size_t width = 160) {
  std::ifstream in(file);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.size() > width) line = line.substr(0, width) + "...";
    lines.push_back(std::move(line));
    if (lines.size() > n) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += "  " + l + "\n";
  return out;
}

// The number after "key:" in the field file's comment lines (the first line
// that has it), e.g. metadata_number(comments, "density") for
// "# density: 1.18 kg/m^3; viscosity: 1.7894e-05 Pa s".
inline std::optional<double> metadata_number(const std::vector<std::string>& comments, std::string_view key) {
  const std::string tag = std::string(key) + ":";
  for (const auto& line : comments) {
    std::size_t at = line.find(tag);
    auto inside_a_word = [&](std::size_t i) {
      return i > 0 && (std::isalnum(static_cast<unsigned char>(line[i - 1])) || line[i - 1] == '_');
    };
    while (at != std::string::npos && inside_a_word(at)) at = line.find(tag, at + 1);
    if (at == std::string::npos) continue;
    const char* p = line.data() + at + tag.size();
    const char* end = line.data() + line.size();
    while (p < end && *p == ' ') ++p;
    double v = 0.0;
    const auto [stop, ec] = std::from_chars(p, end, v);
    if (ec == std::errc() && stop != p) return v;
  }
  return std::nullopt;
}

}  // namespace granula::gas_openfoam
