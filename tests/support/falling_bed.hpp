// SPDX-License-Identifier: MIT
#pragma once
// A small valid scene for tests of the executable: 50 glass pellets in a
// lattice, thrown down at 0.5 m/s onto a plane under gravity, Hertz-Mindlin
// contacts. Tests change what they probe with --set or by editing the JSON.
#include <cstdint>

#include <nlohmann/json.hpp>

namespace granula::test {

inline nlohmann::json falling_bed(std::uint64_t steps, double output_interval) {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "time": { "dt": 2e-6 },
    "domain": { "min": [-0.05, -0.05, -0.01], "max": [0.05, 0.05, 0.1] },
    "materials": [ { "name": "m", "density": 2922, "youngs_modulus": 1.68e9, "poisson_ratio": 0.25 } ],
    "species": [ { "name": "p", "material": "m", "radius": 2.1e-3 } ],
    "walls": [ { "name": "floor", "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m" } ],
    "particles": [ { "type": "fill", "species": "p", "count": 50, "arrangement": "lattice",
                     "region": { "type": "box", "min": [-0.02, -0.02, 0.0], "max": [0.02, 0.02, 0.04] },
                     "velocity": [0, 0, -0.5] } ],
    "pipeline": [
      { "plugin": "body.gravity" },
      { "plugin": "contact.hertz_mindlin", "params": { "restitution": 0.73, "friction": 0.456 } }
    ]
  })");
  doc["time"]["steps"] = steps;
  doc["output"] = {{"interval", output_interval}};
  return doc;
}

}  // namespace granula::test
