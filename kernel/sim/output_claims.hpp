// SPDX-License-Identifier: MIT
#pragma once
// Writers may not write over the kernel's files or each other's (issue 11,
// item 3): every plugin declares the files it writes (Declarations::
// output_file: a name, a pattern with '*', or a folder ending in '/'), and the
// scene builder refuses a declaration that could name the same path as one
// of the kernel's files or another plugin's, or a file where the other needs
// a folder. docs/config.md, "Output files".
#include <string>
#include <vector>

#include "config/config.hpp"
#include "sim/plugin_slot.hpp"

namespace granula::kernel {

// The kernel's own names in every output folder: kernel_output_names() of
// kernel/io/run_folder.hpp, with the checkpoints folder ending in '/'.
const std::vector<std::string>& kernel_output_files();

// Whether some path could be written under both declarations: the two match
// a common path, or one is a file where the other has a folder. '*' matches
// any characters but '/'; a trailing '/' claims everything under the folder.
bool output_claims_collide(const std::string& a, const std::string& b);

// Throws SceneError at /pipeline/K/params/<param> for the first collision,
// naming both plugins (or the kernel's file) and both declarations.
void check_output_claims(const LoadedConfig& config, const std::vector<PluginSlot>& plugins);

}  // namespace granula::kernel
