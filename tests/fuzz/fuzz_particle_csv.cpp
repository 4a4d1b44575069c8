// SPDX-License-Identifier: MIT
// Fuzz target particle_csv: any bytes as a particle CSV file through
// parse_particle_csv (kernel/generate/particle_csv.hpp), the function
// read_particle_csv hands the opened file to, with the options a scene's
// {"type": "csv"} entry gives it: two species, a default radius, two extra
// particle fields. A returned set must keep the reader's promises: columns of
// one length, unique ids, finite positions and velocities, radii > 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <unordered_set>

#include "fuzz_support.hpp"
#include "generate/particle_csv.hpp"

using namespace granula::kernel;

namespace {

bool finite(const granula::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CsvReadOptions options;
  options.species_names = {"pellet", "droplet"};
  options.default_species = 0;
  options.default_radius = 0.0021;
  options.allowed_fields = {"liquid_volume", "coating_mass"};
  options.first_id = 1;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  ParticleRecords records;
  if (!granula::fuzz::refuses_or_returns([&] { records = parse_particle_csv(in, "fuzz.csv", options); })) return 0;
  granula::fuzz::check(records.consistent(), "the returned columns differ in length");
  granula::fuzz::check(!records.find_duplicate_id(), "a returned id appears twice");
  std::unordered_set<std::uint64_t> ids;
  for (std::size_t p = 0; p < records.size(); ++p) {
    granula::fuzz::check(records.radius[p] > 0.0 && std::isfinite(records.radius[p]), "a radius is not > 0 and finite");
    granula::fuzz::check(finite(records.position[p]) && finite(records.velocity[p]) &&
                             finite(records.angular_velocity[p]),
                         "a position or velocity is not finite");
    granula::fuzz::check(records.species[p] >= 0 && records.species[p] < 2, "a species index out of range");
  }
  for (const auto& column : records.field_values)
    for (const double value : column) granula::fuzz::check(std::isfinite(value), "a field value is not finite");
  return 0;
}
