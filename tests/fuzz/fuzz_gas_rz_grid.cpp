// SPDX-License-Identifier: MIT
// Fuzz target gas_rz_grid: any bytes as a gas-field file through
// RzGrid::parse (plugins/gas_common/rz_grid.hpp), the reader behind
// gas.rz_grid and behind gas.openfoam's cached OpenFOAM export (RzGrid::read
// opens the file and calls it), then what the plugins do with a grid they
// read: gas.openfoam's metadata lookup in the comment lines
// (gas_openfoam/case_cache.hpp), and sampling (GridAxis cell lookup, bilinear
// interpolation) at every node, between nodes, and outside the grid.
// A grid that parsed must give back each node's values exactly at the node
// (the reader's comment promises it), and report points beyond it as clamped.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "gas_common/rz_grid.hpp"
#include "gas_openfoam/case_cache.hpp"

using granula::gas::RzGrid;
using granula::gas::RzValues;

namespace {

bool same(const RzValues& a, const RzValues& b) {
  return a.u_r == b.u_r && a.u_theta == b.u_theta && a.u_z == b.u_z && a.dp_dr == b.dp_dr && a.dp_dz == b.dp_dz;
}

// Nodes and midpoints of a grid of at most this many nodes per direction are
// all sampled; a larger one only along its first row and column (the parse
// was the expensive part; this keeps an input's run short).
constexpr std::size_t kFullSample = 64;

void sample(const RzGrid& grid) {
  const auto& r = grid.r();
  const auto& z = grid.z();
  RzValues v;
  for (std::size_t j = 0; j < grid.nz(); ++j) {
    for (std::size_t i = 0; i < grid.nr(); ++i) {
      if (grid.nr() > kFullSample && grid.nz() > kFullSample && i != 0 && j != 0) continue;
      granula::fuzz::check(grid.interpolate(r[i], z[j], &v), "a grid node reported as outside the grid");
      granula::fuzz::check(same(v, grid.at(i, j)), "interpolation at a node differs from the node's values");
      if (i + 1 < grid.nr() && j + 1 < grid.nz())
        // Halves first: the sum of two large coordinates may overflow.
        granula::fuzz::check(grid.interpolate(0.5 * r[i] + 0.5 * r[i + 1], 0.5 * z[j] + 0.5 * z[j + 1], &v),
                             "a point between nodes reported as outside the grid");
    }
  }
  const double beyond_r = r.back() + (r.back() - r.front()) + 1.0;
  granula::fuzz::check(!grid.interpolate(beyond_r, z.front(), &v), "a point beyond r_max not reported as clamped");
  granula::fuzz::check(!grid.interpolate(0.0, z.front() - (z.back() - z.front()) - 1.0, &v),
                       "a point below z_min not reported as clamped");
  granula::fuzz::check(!grid.interpolate(std::numeric_limits<double>::quiet_NaN(), z.front(), &v),
                       "a NaN distance not reported as clamped");
  // Between the axis and a first node off it the axis fills the gap.
  if (r.front() > 0.0) (void)grid.interpolate(0.5 * r.front(), z.front(), &v);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  granula::fuzz::refuses_or_returns([&] {
    const RzGrid grid = RzGrid::parse(in, "fuzz_gas_field.csv");
    granula::fuzz::check(grid.nr() >= 2 && grid.nz() >= 2, "a grid of fewer than 2 x 2 nodes was returned");
    (void)granula::gas_openfoam::metadata_number(grid.comments(), "density");
    (void)granula::gas_openfoam::metadata_number(grid.comments(), "viscosity");
    sample(grid);
  });
  return 0;
}
