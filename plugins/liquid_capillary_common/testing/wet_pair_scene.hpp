// SPDX-License-Identifier: MIT
#pragma once
// Integration scene for the capillary plugins (needs liquid.bridges): two wet
// pellets at rest a small gap apart, no gravity and no contact law. On the
// set-up pass liquid.bridges forms their bridge (gap < h0_i + h0_j, Eq. 13);
// the capillary plugin sees it on step 1, and the second half kick of step 1
// turns its force into the velocity v1 = (dt/2) F/m. The first half kick used
// the set-up forces (no bridge yet: zero) and the drift moved nothing (v = 0),
// so the gap at step 1 is the initial gap exactly and a = 2 v1 / dt.
// Needs tests/support/scene.hpp (include dir tests/).
#include <string>

#include <nlohmann/json.hpp>

#include "support/scene.hpp"

namespace granula::liquid::testing {

struct WetPair {
  double radius = 2.1e-3;              // m, the paper's 4.2 mm pellets
  double density = 2922.0;             // kg/m^3 (pellet_scene's material)
  double liquid_per_particle = 1e-10;  // m^3: film h0 ~ 1.8 um (Eq. 13)
  double gap = 1e-6;                   // m, below h0_i + h0_j
  double contact_angle = 28.65;        // deg, the paper's water
  double dt = 1e-6;                    // s
};

struct WetPairResult {
  double acceleration_i = 0.0;         // along +x, of the particle at -x (m/s^2)
  double acceleration_j = 0.0;         // along +x, of the particle at +x
  double mass = 0.0;                   // kg, as the kernel holds it
  double mean_capillary_force = -1.0;  // observable after step 1 (N)
};

// `capillary`: the pipeline entry of the plugin under test.
inline WetPairResult run_wet_pair(const WetPair& w, const nlohmann::json& capillary) {
  const auto dir = granula::test::scratch_dir("wet_pair");
  const double x = w.radius + 0.5 * w.gap;
  granula::test::write_particles_csv(dir / "p.csv", {{{-x, 0, 0}, {}, {}, w.radius}, {{x, 0, 0}, {}, {}, w.radius}});
  nlohmann::json doc = granula::test::pellet_scene(w.dt, 1);
  doc["particles"] = nlohmann::json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = nlohmann::json::array(
      {{{"plugin", "liquid.bridges"},
        {"params", {{"contact_angle", w.contact_angle}, {"initial_liquid_volume", w.liquid_per_particle}}}},
       capillary});
  auto sim = granula::test::build(doc, dir);
  sim->step();
  WetPairResult r;
  const auto& store = sim->store();
  const std::size_t left = store.position[0].x < 0 ? 0 : 1;  // the kernel may re-sort
  r.acceleration_i = 2.0 * store.velocity[left].x / w.dt;
  r.acceleration_j = 2.0 * store.velocity[1 - left].x / w.dt;
  r.mass = store.mass[left];
  const auto& table = sim->observe();
  for (std::size_t k = 0; k < table.names.size(); ++k)
    if (table.names[k] == "mean_capillary_force") r.mean_capillary_force = table.values[k];
  return r;
}

}  // namespace granula::liquid::testing
