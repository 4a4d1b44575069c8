// SPDX-License-Identifier: MIT
#pragma once
// A small wet scene for the spray plugins' tests: pellets resting on a disc
// floor, the paper's water as the config's liquid, and a pipeline of gravity,
// Hertz-Mindlin and liquid.bridges; the caller appends the spray entry
// (source.droplet_nozzle, process.spray_zone or process.homogeneous_wetting).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scene.hpp"

namespace granula::spray::testing {

inline constexpr double kPelletRadius = 2.1e-3;

// The paper's water (Table 4).
inline nlohmann::json water() {
  return {{"name", "water"}, {"density", 1000.0}, {"surface_tension", 0.07575}, {"viscosity", 1.01e-3},
          {"contact_angle", 28.65}};
}

// `pellets` pellets on a square lattice of pitch 3 radii on a disc of radius
// `floor_radius` at z = 0; the domain is a box of half-width `half_width`
// from z = -0.01 to z = 0.06.
inline nlohmann::json resting_bed(const std::filesystem::path& dir, int per_side, double floor_radius,
                                  double half_width, double dt, std::uint64_t steps) {
  using nlohmann::json;
  std::vector<test::Particle> ps;
  const double pitch = 3.0 * kPelletRadius;
  for (int a = 0; a < per_side; ++a)
    for (int b = 0; b < per_side; ++b)
      ps.push_back({{(a - 0.5 * (per_side - 1)) * pitch, (b - 0.5 * (per_side - 1)) * pitch, kPelletRadius},
                    {0, 0, 0}, {0, 0, 0}, kPelletRadius});
  test::write_particles_csv(dir / "bed.csv", ps);
  json doc = test::pellet_scene(dt, steps);
  doc["domain"] = {{"min", {-half_width, -half_width, -0.01}}, {"max", {half_width, half_width, 0.06}}};
  doc["liquids"] = json::array({water()});
  doc["walls"] = json::array({{{"name", "floor"}, {"type", "disc"}, {"center", {0, 0, 0}}, {"normal", {0, 0, 1}},
                               {"radius", floor_radius}, {"material", "pellet"}}});
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "bed.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array(
      {{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
       {{"plugin", "contact.hertz_mindlin"}, {"params", {{"restitution", 0.73}, {"friction", 0.456}}}},
       {{"plugin", "liquid.bridges"}, {"params", {{"contact_angle", 28.65}}}}});
  return doc;
}

// The liquid balance of a run at its current state:
//   initial + injected - (particles + bridges + walls + in flight + dried + lost),
// relative to initial + injected (0 when nothing was injected yet).
inline double balance_error(kernel::Simulation& sim) {
  const auto& t = sim.observe();
  auto col = [&](const char* name) {
    for (std::size_t k = 0; k < t.names.size(); ++k)
      if (t.names[k] == name) return t.values[k];
    return 0.0;  // a column no plugin declared (liquid_dried without drying)
  };
  const double in = col("liquid_initial") + col("liquid_injected");
  const double out = col("liquid_on_particles") + col("liquid_in_bridges") + col("liquid_on_walls") +
                     col("liquid_in_flight") + col("liquid_dried") + col("liquid_lost");
  return in > 0.0 ? std::fabs(in - out) / in : std::fabs(out);
}

}  // namespace granula::spray::testing

namespace granula::spray::testing {

// Runs `doc` for `steps` steps; returns the final liquid_injected, and checks
// the liquid balance at every 100th step (1e-12 relative).
inline double injected_after(const nlohmann::json& doc, const std::filesystem::path& dir, std::uint64_t steps) {
  auto sim = test::build(doc, dir);
  while (sim->step_index() < steps) {
    sim->step();
    if (sim->step_index() % 100 == 0) {
      EXPECT_LT(balance_error(*sim), 1e-12) << "step " << sim->step_index();
    }
  }
  return test::observable(*sim, "liquid_injected");
}

// The nozzle these stand-ins replace: 3 cm above the bed, spraying down, no gas.
inline nlohmann::json reference_nozzle(double rate, double diameter) {
  return {{"plugin", "source.droplet_nozzle"},
          {"params", {{"position", {0, 0, 0.03}}, {"axis", {0, 0, -1}}, {"cone_angle", 60.0},
                      {"droplet_diameter", diameter}, {"speed", 35.0}, {"droplet_rate", rate}, {"liquid", "water"},
                      {"drag", false}, {"pressure_gradient", false}}}};
}

// Particle i's cumulative received liquid (untouched by bridges moving film).
inline double received(kernel::Simulation& sim, std::size_t i) {
  auto& s = sim.store();
  return s.scalar(s.find_scalar("liquid_received"))[i];
}

}  // namespace granula::spray::testing
