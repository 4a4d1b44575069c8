// SPDX-License-Identifier: MIT
#include "io/run_folder.hpp"

#include <fmt/format.h>

namespace granula::kernel {

const std::vector<std::string>& kernel_output_names() {
  static const std::vector<std::string> names = {"resolved_config.json", "summary.json",        "timeseries.csv",
                                                 "contacts.csv",         "particles_final.csv", "particles_failed.csv",
                                                 kCheckpointFolder};
  return names;
}

std::vector<std::string> earlier_run_files(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return found;
  for (const auto& name : kernel_output_names())
    if (std::filesystem::exists(dir / name, ec)) found.push_back(name);
  return found;
}

namespace {
void remove_or_throw(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove_all(p, ec);
  if (ec) throw RunFolderError(fmt::format("cannot delete {}: {}", p.string(), ec.message()));
}
}  // namespace

void prepare_run_folder(const std::filesystem::path& dir, FolderPolicy policy) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw RunFolderError(fmt::format("output folder {} is a file, not a folder", dir.string()));
  const std::vector<std::string> found = earlier_run_files(dir);
  switch (policy) {
    case FolderPolicy::kNew:
      if (!found.empty()) {
        std::string list;
        for (const auto& f : found) list += (list.empty() ? "" : ", ") + f;
        throw RunFolderError(fmt::format(
            "output folder {} holds an earlier run ({}); pass --overwrite to replace it, --restart {} to continue it "
            "from its newest checkpoint, or choose another --out",
            dir.string(), list, dir.string()));
      }
      break;
    case FolderPolicy::kOverwrite:
      for (const auto& f : found) remove_or_throw(dir / f);
      break;
    case FolderPolicy::kRestart:
      for (const char* f : {"particles_final.csv", "particles_failed.csv"}) remove_or_throw(dir / f);
      break;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunFolderError(fmt::format("cannot create output folder {}: {}", dir.string(), ec.message()));
}

}  // namespace granula::kernel
