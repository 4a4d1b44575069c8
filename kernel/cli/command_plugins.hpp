// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

namespace granula::cli {

// `granula plugins ARGS...` (the words after "plugins"); returns the exit code. Throws
// UsageError for a bad command line, other exceptions for errors (exit 1).
int command_plugins(const std::vector<std::string>& args);

}  // namespace granula::cli
