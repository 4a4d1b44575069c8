// SPDX-License-Identifier: MIT
#pragma once
// Integration scene for the capillary plugins (needs liquid.bridges): two wet
// pellets at rest a small gap apart, no gravity and no contact law. On the
// set-up pass liquid.bridges forms their bridge (gap < h0_i + h0_j, Eq. 13);
// the capillary plugin sees it on step 1, and the second half kick of step 1
// turns its force into the velocity v1 = (dt/2) F/m. The first half kick used
// the set-up forces (no bridge yet: zero) and the drift moved nothing (v = 0),
// so the gap at step 1 is the initial gap exactly and a = 2 v1 / dt.
// The tests of params "liquid" run the same pair longer, with the liquid by
// name and by its values. Needs tests/support/scene.hpp (include dir tests/).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liquid_common/testing/liquid_by_name.hpp"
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

// The scene, its particle file written into `dir`: liquid.bridges is pipeline
// entry 0, `capillary` (the pipeline entry of the plugin under test) entry 1,
// for `steps` steps. The liquids section defines the paper's water.
inline nlohmann::json wet_pair_scene(const WetPair& w, const nlohmann::json& capillary,
                                     const std::filesystem::path& dir, std::uint64_t steps = 1) {
  const double x = w.radius + 0.5 * w.gap;
  granula::test::write_particles_csv(dir / "p.csv", {{{-x, 0, 0}, {}, {}, w.radius}, {{x, 0, 0}, {}, {}, w.radius}});
  nlohmann::json doc = granula::test::pellet_scene(w.dt, steps);
  doc["liquids"] = liquids_with_water();
  doc["particles"] = nlohmann::json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = nlohmann::json::array(
      {{{"plugin", "liquid.bridges"},
        {"params", {{"contact_angle", w.contact_angle}, {"initial_liquid_volume", w.liquid_per_particle}}}},
       capillary});
  return doc;
}

// `capillary`: the pipeline entry of the plugin under test.
inline WetPairResult run_wet_pair(const WetPair& w, const nlohmann::json& capillary) {
  const auto dir = granula::test::scratch_dir("wet_pair");
  auto sim = granula::test::build(wet_pair_scene(w, capillary, dir), dir);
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

// Params "liquid" of the capillary plugin `id` (liquid_common/liquid_params.hpp).

// The wet pair pulled together over 200 steps, with "liquid": "water" and with
// water's surface_tension and contact_angle as params: the same run bit for
// bit. A third run with another surface tension shows the comparison sees it.
inline void expect_liquid_by_name_is_explicit(const std::string& id) {
  const WetPair w;
  auto trace = [&](const std::string& name, const nlohmann::json& params) {
    const auto dir = granula::test::scratch_dir(name);
    auto sim = granula::test::build(wet_pair_scene(w, {{"plugin", id}, {"params", params}}, dir, 200), dir);
    std::vector<double> t = run_trace(*sim, 200);
    EXPECT_GT(granula::test::observable(*sim, "mean_capillary_force"), 0.0) << name;
    return t;
  };
  const std::vector<double> by_name = trace("by_name", {{"liquid", "water"}});
  expect_bitwise_equal(
      by_name, trace("explicit", {{"surface_tension", kWaterSurfaceTension}, {"contact_angle", kWaterContactAngle}}));
  EXPECT_NE(by_name, trace("other_gamma",
                           {{"surface_tension", 0.5 * kWaterSurfaceTension}, {"contact_angle", kWaterContactAngle}}));
}

// Each property from one source: "liquid" with either explicit key, or
// neither (none of the three keys, or one key alone), is refused naming the
// entry and the keys.
inline void expect_liquid_sources_refused(const std::string& id) {
  const WetPair w;
  const auto dir = granula::test::scratch_dir("sources");
  auto refused = [&](const nlohmann::json& params, const std::vector<std::string>& fragments) {
    std::vector<std::string> all = {"/pipeline/1/params", id};
    all.insert(all.end(), fragments.begin(), fragments.end());
    expect_refused(wet_pair_scene(w, {{"plugin", id}, {"params", params}}, dir), dir, all);
  };
  refused({{"liquid", "water"}, {"surface_tension", 0.07575}}, {"give either liquid or surface_tension, not both"});
  refused({{"liquid", "water"}, {"contact_angle", 28.65}}, {"give either liquid or contact_angle, not both"});
  refused({{"liquid", "water"}, {"surface_tension", 0.07575}, {"contact_angle", 28.65}},
          {"give either liquid or surface_tension and contact_angle, not both"});
  refused(nlohmann::json::object(), {"give liquid", "or surface_tension and contact_angle; found neither"});
  refused({{"min_gap", 1e-7}}, {"found neither"});
  refused({{"surface_tension", 0.07575}}, {"missing contact_angle", "or liquid"});
  refused({{"contact_angle", 28.65}}, {"missing surface_tension", "or liquid"});
}

// A name /liquids does not define: refused by the loader at its pointer, with
// a suggestion.
inline void expect_unknown_liquid_refused(const std::string& id) {
  const WetPair w;
  const auto dir = granula::test::scratch_dir("unknown");
  expect_refused(wet_pair_scene(w, {{"plugin", id}, {"params", {{"liquid", "Water"}}}}, dir), dir,
                 {"/pipeline/1/params/liquid", "unknown liquid \"Water\"", "did you mean \"water\""});
}

}  // namespace granula::liquid::testing
