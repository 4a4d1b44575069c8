// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

namespace granula::cli {

// `granula check ARGS...` (the words after "check"); returns the exit code. Throws
// UsageError for a bad command line, other exceptions for errors (exit 1).
int command_check(const std::vector<std::string>& args);

}  // namespace granula::cli
