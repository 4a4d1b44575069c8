// SPDX-License-Identifier: MIT
#pragma once
// The contacts a run can have, by species and wall material, for the time-step
// report: every species pair (at the smallest and largest radius of each) and
// every species against every wall material in use.
#include <algorithm>
#include <string>
#include <vector>

#include "contact_common/effective_properties.hpp"
#include "granula/plugin.hpp"

namespace granula::contact {

struct ContactCase {
  double r_eff = 0.0;
  double m_eff = 0.0;
  int material_i = 0;
  int material_j = 0;
  double rolling_inertia = 0.0;  // I_r of the EPSD rolling model, solid spheres
  std::string label;  // "pellet-pellet" or "pellet-wall(steel)"
};

inline double sphere_mass(double density, double radius) {
  return density * 4.0 / 3.0 * kPi * radius * radius * radius;
}

inline std::vector<ContactCase> contact_cases(const SetupContext& ctx) {
  std::vector<ContactCase> cases;
  const int n_species = ctx.species_count();
  for (int a = 0; a < n_species; ++a) {
    const SpeciesInfo sa = ctx.species(a);
    for (int b = a; b < n_species; ++b) {
      const SpeciesInfo sb = ctx.species(b);
      for (const double ra : {sa.min_radius, sa.max_radius}) {
        for (const double rb : {sb.min_radius, sb.max_radius}) {
          if (!(ra > 0.0 && rb > 0.0)) continue;
          const double ma = sphere_mass(sa.density, ra), mb = sphere_mass(sb.density, rb);
          // I + m r^2 = 1.4 m r^2 for a solid sphere
          cases.push_back({reduced(ra, rb), reduced(ma, mb), sa.material, sb.material,
                           reduced(1.4 * ma * ra * ra, 1.4 * mb * rb * rb),
                           std::string(sa.name) + "-" + sb.name});
        }
      }
    }
  }
  std::vector<int> wall_materials;
  const WallElementView walls = ctx.wall_elements();
  for (std::size_t e = 0; e < walls.size; ++e) {
    if (std::find(wall_materials.begin(), wall_materials.end(), walls.material[e]) ==
        wall_materials.end()) {
      wall_materials.push_back(walls.material[e]);
    }
  }
  for (int a = 0; a < n_species; ++a) {
    const SpeciesInfo sa = ctx.species(a);
    for (const int wm : wall_materials) {
      for (const double r : {sa.min_radius, sa.max_radius}) {
        if (!(r > 0.0)) continue;
        const double m = sphere_mass(sa.density, r);
        cases.push_back({r, m, sa.material, wm, 1.4 * m * r * r,
                         std::string(sa.name) + "-wall(" + ctx.material_name(wm) + ")"});
      }
    }
  }
  return cases;
}

}  // namespace granula::contact
