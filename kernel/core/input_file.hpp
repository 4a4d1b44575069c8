// SPDX-License-Identifier: MIT
#pragma once
// Why an input file (a particle file, an STL mesh) cannot be read, in words a
// user can act on: std::ifstream opens a folder without complaint on Linux and
// then reads nothing, which a parser would report as an empty file.
#include <filesystem>
#include <string>

namespace granula::kernel {

// Empty when `file` is a file that opens for reading; else "no such file
// (expected <what>)", "is a folder, expected <what>" or "cannot be opened for
// reading: <reason>". `what` names the kind of file, e.g. "a particle CSV file".
std::string input_file_problem(const std::filesystem::path& file, const char* what);

}  // namespace granula::kernel
