// SPDX-License-Identifier: MIT
#pragma once
// Materials and species as the config defines them. Materials are data (named
// numbers); what they mean is up to the plugins that require them.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "granula/plugin.hpp"

namespace granula::kernel {

struct Material {
  std::string name;
  double density = 0.0;
  std::map<std::string, double> properties;  // youngs_modulus, poisson_ratio and free properties

  std::optional<double> property(const std::string& key) const {
    const auto it = properties.find(key);
    if (it == properties.end()) return std::nullopt;
    return it->second;
  }
};

struct Species {
  std::string name;
  std::int32_t material = 0;
  double min_radius = 0.0;
  double max_radius = 0.0;
};

struct Liquid {
  std::string name;
  LiquidProperties properties;
};

struct MaterialTable {
  std::vector<Material> materials;
  std::vector<Species> species;
  std::vector<Liquid> liquids;

  const Liquid* liquid(const std::string& name) const {
    for (const Liquid& l : liquids)
      if (l.name == name) return &l;
    return nullptr;
  }

  std::int32_t material_index(const std::string& name) const {
    for (std::size_t k = 0; k < materials.size(); ++k)
      if (materials[k].name == name) return static_cast<std::int32_t>(k);
    return -1;
  }
  std::int32_t species_index(const std::string& name) const {
    for (std::size_t k = 0; k < species.size(); ++k)
      if (species[k].name == name) return static_cast<std::int32_t>(k);
    return -1;
  }
};

}  // namespace granula::kernel
