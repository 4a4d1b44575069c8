// SPDX-License-Identifier: MIT
#pragma once
// The params the capillary plugins share (liquid.capillary_israelachvili and
// liquid.capillary_willett), read from a config the kernel has already checked
// against the plugin's schema (ranges and defaults included). The liquid's
// properties come from the params or from the liquid they name.
#include <numbers>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "granula/params.hpp"
#include "liquid_common/liquid_params.hpp"

namespace granula::liquid {

struct CapillaryParams {
  double surface_tension = 0.0;  // gamma, N/m
  double contact_angle = 0.0;    // theta, rad (the config gives degrees)
  double min_gap = 0.0;          // m: the formula uses max(gap, min_gap)
};

inline constexpr double degrees_to_radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

// The liquid's part of the params: gamma, and theta from the config's degrees.
inline void set_liquid_properties(CapillaryParams& c, double surface_tension, double contact_angle_degrees) {
  c.surface_tension = surface_tension;
  c.contact_angle = degrees_to_radians(contact_angle_degrees);
}

// The params as given, and the liquid they name instead of surface_tension
// and contact_angle, if they do (liquid_common/liquid_params.hpp: exactly one
// of the two sources, or this throws). With a name, gamma and theta are 0
// until the plugin's setup() reads them from the config's liquids section.
struct CapillaryConfig {
  CapillaryParams params;
  std::optional<std::string> liquid;
};

inline CapillaryConfig read_capillary_params(const nlohmann::json& p) {
  CapillaryConfig c;
  c.liquid = liquid_name(p, {"surface_tension", "contact_angle"});
  if (!c.liquid)
    set_liquid_properties(c.params, param<double>(p, "surface_tension"), param<double>(p, "contact_angle"));
  c.params.min_gap = param<double>(p, "min_gap");
  return c;
}

// The gap a capillary law is evaluated at: max(gap, min_gap). An overlapping
// pair (gap < 0) therefore gets the value at min_gap (the contact value when
// min_gap = 0), and a NaN gap is treated as min_gap.
inline constexpr double formula_gap(double gap, double min_gap) { return gap > min_gap ? gap : min_gap; }

}  // namespace granula::liquid
