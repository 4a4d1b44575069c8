// SPDX-License-Identifier: MIT
#pragma once
// Shared by the config tests: a valid config touching every section and entry
// type, a registry holding only test.contact, and problem lookup.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::kernel::test {

inline nlohmann::json valid_config() {
  return nlohmann::json::parse(R"({
    "time": { "dt": 2e-6, "duration": 0.5 },
    "domain": { "min": [-0.2, -0.2, -0.05], "max": [0.2, 0.2, 0.5] },
    "neighbor": { "skin": 1e-3 },
    "output": { "interval": 0.01 },
    "materials": [ { "name": "ceramic", "density": 2922, "youngs_modulus": 1.68e9, "poisson_ratio": 0.25 },
                   { "name": "steel", "density": 7800, "properties": { "surface_tension": 0.072 } } ],
    "species": [ { "name": "pellet", "material": "ceramic", "radius": 2.1e-3 },
                 { "name": "fines", "material": "ceramic", "radius_range": [1e-4, 2e-4] } ],
    "walls": [
      { "name": "rotor", "type": "disc", "center": [0, 0, 0], "normal": [0, 0, 1], "radius": 0.134, "material": "steel",
        "motion": { "rotation": { "axis": [0, 0, 1], "rpm": 300 } } },
      { "name": "chamber", "type": "cylinder", "base": [0, 0, 0], "axis": [0, 0, 1], "radius": 0.137, "length": 0.4,
        "material": "steel" },
      { "name": "floor", "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "steel" },
      { "name": "plate", "type": "mesh", "file": "plate.stl", "material": "steel" }
    ],
    "particles": [
      { "type": "fill", "species": "pellet", "count": 20,
        "region": { "type": "cylinder", "base": [0, 0, 0.003], "axis": [0, 0, 1], "radius": 0.12, "length": 0.1 } },
      { "type": "fill", "species": "fines", "count": 10, "arrangement": "lattice", "seed": 3,
        "region": { "type": "box", "min": [0, 0, 0], "max": [0.1, 0.1, 0.1] } },
      { "type": "csv", "file": "particles.csv" },
      { "type": "lammps_data", "file": "rot.data", "species": "pellet" }
    ],
    "pipeline": [ { "plugin": "test.contact", "params": { "restitution": 0.73 } } ]
  })");
}

inline PluginRegistry& test_registry() {
  static PluginRegistry registry({CONFIG_TEST_PLUGIN_DIR});
  return registry;
}

// The problems load_config_json reports (none: it succeeded).
inline std::vector<ConfigProblem> problems_of(nlohmann::json doc, const std::vector<ConfigOverride>& overrides = {}) {
  try {
    load_config_json(std::move(doc), "test.json", ".", overrides, test_registry());
  } catch (const ConfigError& e) {
    return e.problems();
  }
  return {};
}

inline std::string listing(const std::vector<ConfigProblem>& problems) {
  std::string text;
  for (const auto& p : problems) text += "\n  " + p.pointer + ": " + p.message;
  return text;
}

// The message at `pointer`, or "<none>".
inline std::string message_at(const std::vector<ConfigProblem>& problems, const std::string& pointer) {
  for (const auto& p : problems) {
    if (p.pointer == pointer) return p.message;
  }
  return "<none>";
}

}  // namespace granula::kernel::test
