// SPDX-License-Identifier: MIT
#pragma once
// The params the capillary plugins share (liquid.capillary_israelachvili and
// liquid.capillary_willett), read from a config the kernel has already checked
// against the plugin's schema (ranges and defaults included).
#include <numbers>

#include <nlohmann/json.hpp>

#include "granula/params.hpp"

namespace granula::liquid {

struct CapillaryParams {
  double surface_tension = 0.0;  // gamma, N/m
  double contact_angle = 0.0;    // theta, rad (the config gives degrees)
  double min_gap = 0.0;          // m: the formula uses max(gap, min_gap)
};

inline constexpr double degrees_to_radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

inline CapillaryParams read_capillary_params(const nlohmann::json& p) {
  CapillaryParams c;
  c.surface_tension = param<double>(p, "surface_tension");
  c.contact_angle = degrees_to_radians(param<double>(p, "contact_angle"));
  c.min_gap = param<double>(p, "min_gap");
  return c;
}

// The gap a capillary law is evaluated at: max(gap, min_gap). An overlapping
// pair (gap < 0) therefore gets the value at min_gap (the contact value when
// min_gap = 0), and a NaN gap is treated as min_gap.
inline constexpr double formula_gap(double gap, double min_gap) { return gap > min_gap ? gap : min_gap; }

}  // namespace granula::liquid
