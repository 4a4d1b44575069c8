// SPDX-License-Identifier: MIT
// Fuzz target stl_reader: any bytes through parse_stl (kernel/walls/
// stl_reader.hpp), the function read_stl hands a file's bytes to: the ASCII
// parser, the binary parser, and the choice between them (a binary header may
// begin with "solid"). Besides refusing or returning, a returned mesh must be
// what the header promises: at least one triangle, finite vertices, no
// degenerate triangle (those are skipped and counted in the report).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "walls/stl_reader.hpp"

using namespace granula::kernel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<Triangle> triangles;
  StlReport report;
  if (!granula::fuzz::refuses_or_returns([&] { triangles = parse_stl(bytes, "fuzz.stl", 1.0, &report); }))
    return 0;
  granula::fuzz::check(!triangles.empty(), "parse_stl returned no triangles");
  granula::fuzz::check(report.warnings.size() <= StlReport::kMaxWarnings, "more warnings than kMaxWarnings");
  granula::fuzz::check(report.warnings.size() == std::min(report.skipped_degenerate, StlReport::kMaxWarnings),
                       "one warning per skipped triangle, up to kMaxWarnings");
  for (const Triangle& t : triangles) {
    for (const auto& v : t.v)
      granula::fuzz::check(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z),
                           "a returned vertex is not finite");
    granula::fuzz::check(!is_degenerate(t), "a degenerate triangle was returned, not skipped");
  }
  return 0;
}
