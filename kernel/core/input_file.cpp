// SPDX-License-Identifier: MIT
#include "core/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace granula::kernel {

std::string input_file_problem(const std::filesystem::path& file, const char* what) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) return std::string("no such file (expected ") + what + ")";
  if (status.type() == std::filesystem::file_type::directory) return std::string("is a folder, expected ") + what;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::string("cannot be opened for reading: ") + std::strerror(errno);
  return {};
}

}  // namespace granula::kernel
