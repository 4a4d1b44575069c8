// SPDX-License-Identifier: MIT
// Fuzz target lammps_data: any bytes as a LAMMPS/LIGGGHTS data file through
// parse_lammps_data (kernel/generate/lammps_data.hpp), the other particle
// file reader of a scene ({"type": "lammps_data"}), with its ids shifted as a
// second entry would ask (first_id). A returned set must keep the reader's
// promises: per-particle columns of one length, unique ids, finite values,
// radii > 0, atoms inside the box.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "generate/lammps_data.hpp"

using namespace granula::kernel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte picks the id option (the file's ids, or shifted to start
  // at 1000) so that both paths are fuzzed; the rest is the file.
  if (size == 0) return 0;
  LammpsReadOptions options;
  options.species = 1;
  if (data[0] & 1) options.first_id = 1000;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  LammpsData d;
  if (!granula::fuzz::refuses_or_returns([&] { d = parse_lammps_data(in, "fuzz.data", options); })) return 0;
  const ParticleRecords& p = d.particles;
  granula::fuzz::check(p.consistent(), "the returned columns differ in length");
  granula::fuzz::check(d.type.size() == p.size() && d.density.size() == p.size(), "type or density per particle missing");
  granula::fuzz::check(!p.find_duplicate_id(), "a returned id appears twice");
  for (std::size_t k = 0; k < p.size(); ++k) {
    granula::fuzz::check(p.radius[k] > 0.0 && std::isfinite(p.radius[k]), "a radius is not > 0 and finite");
    const auto& x = p.position[k];
    granula::fuzz::check(x.x >= d.box_min.x && x.x <= d.box_max.x && x.y >= d.box_min.y && x.y <= d.box_max.y &&
                             x.z >= d.box_min.z && x.z <= d.box_max.z,
                         "an atom outside the box was returned");
    granula::fuzz::check(p.species[k] == 1, "the species option was not applied");
  }
  return 0;
}
