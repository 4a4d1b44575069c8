// SPDX-License-Identifier: MIT
#pragma once
// A run folder holds one run (docs/checkpoints.md, "The output folder"). A
// folder holding any of the kernel's files is an earlier run: a new run
// refuses it unless told to overwrite (which deletes the kernel's files and
// checkpoints, nothing else) or to continue it (--restart).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace granula::kernel {

enum class FolderPolicy { kNew, kOverwrite, kRestart };

class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folder of a run folder that holds the checkpoints (kernel/sim/checkpoints.hpp).
inline constexpr char kCheckpointFolder[] = "checkpoints";

// The names the kernel writes into a run folder (files, and the checkpoints folder).
const std::vector<std::string>& kernel_output_names();

// The kernel's files found in dir (empty for a missing or fresh folder).
std::vector<std::string> earlier_run_files(const std::filesystem::path& dir);

// kNew: throws RunFolderError if dir holds an earlier run, naming the files
// and the two options. kOverwrite: deletes them. kRestart: deletes only the
// end-of-run files (particles_final.csv, particles_failed.csv) the continued
// run writes again. Creates dir. Throws naming the path.
void prepare_run_folder(const std::filesystem::path& dir, FolderPolicy policy);

}  // namespace granula::kernel
