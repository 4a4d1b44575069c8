// SPDX-License-Identifier: MIT
#pragma once
// Writes small gas-field files (plugins/gas_rz_grid/README.md format) for tests.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "gas_common/rz_grid.hpp"

namespace granula::gas::testing {

using FieldFunction = std::function<RzValues(double r, double z)>;

inline void write_rz_field(const std::filesystem::path& file, const std::vector<double>& r,
                           const std::vector<double>& z, const FieldFunction& f, const std::string& preamble = "") {
  std::ofstream out(file);
  out.precision(17);
  out << preamble << kRzHeader << '\n';
  for (double zj : z)
    for (double ri : r) {
      const RzValues v = f(ri, zj);
      out << ri << ',' << zj << ',' << v.u_r << ',' << v.u_theta << ',' << v.u_z << ',' << v.dp_dr << ',' << v.dp_dz
          << '\n';
    }
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

}  // namespace granula::gas::testing
