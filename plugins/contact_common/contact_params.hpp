// SPDX-License-Identifier: MIT
#pragma once
// Parameters both dry contact plugins share, and their resolution into one
// value per material pair (the plugins then precompute their coefficient
// tables from these, once, in setup()). Plumbing, not physics: runs at setup.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "contact_common/rolling_resistance.hpp"
#include "contact_common/tangential_spring.hpp"
#include "granula/params.hpp"
#include "granula/plugin.hpp"

namespace granula::contact {

// The per-pair physical constants a user may override per material pair.
struct PairValues {
  double restitution = 0.0;
  double friction = 0.0;
  double rolling_friction = 0.0;
};

struct PairOverride {
  std::string materials[2];
  std::optional<double> restitution, friction, rolling_friction;
};

struct CommonParams {
  PairValues defaults;
  RollingModel rolling_model = RollingModel::kNone;
  double rolling_damping = 0.0;
  SpringRotation rotation = SpringRotation::kRotate;
  std::vector<PairOverride> pairs;
};

// The schema's enum strings (already validated by the kernel).
inline RollingModel parse_rolling_model(const std::string& s) {
  if (s == "none") return RollingModel::kNone;
  if (s == "cdt") return RollingModel::kCdt;
  if (s == "epsd") return RollingModel::kEpsd;
  throw std::runtime_error("params/rolling_model: expected \"none\", \"cdt\" or \"epsd\", found \"" + s + "\"");
}

inline SpringRotation parse_spring_rotation(const std::string& s) {
  if (s == "rotate") return SpringRotation::kRotate;
  if (s == "project") return SpringRotation::kProject;
  throw std::runtime_error("params/tangential_spring: expected \"rotate\" or \"project\", found \"" + s + "\"");
}

inline std::optional<double> optional_number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return std::nullopt;
  return it->get<double>();
}

// `tangential_spring` has no schema default (the plugins pick it from their
// damping variant), so the caller passes the default.
inline CommonParams read_common_params(const nlohmann::json& p, SpringRotation default_rotation) {
  CommonParams c;
  c.defaults.restitution = param<double>(p, "restitution");
  c.defaults.friction = param<double>(p, "friction");
  c.defaults.rolling_friction = param<double>(p, "rolling_friction");
  c.rolling_model = parse_rolling_model(param<std::string>(p, "rolling_model"));
  c.rolling_damping = param<double>(p, "rolling_damping");
  const auto rotation = p.find("tangential_spring");
  c.rotation = rotation == p.end() ? default_rotation : parse_spring_rotation(rotation->get<std::string>());
  if (const auto it = p.find("pairs"); it != p.end()) {
    for (const auto& entry : *it) {
      PairOverride o;
      const auto& names = entry.at("materials");
      o.materials[0] = names.at(0).get<std::string>();
      o.materials[1] = names.at(1).get<std::string>();
      o.restitution = optional_number(entry, "restitution");
      o.friction = optional_number(entry, "friction");
      o.rolling_friction = optional_number(entry, "rolling_friction");
      c.pairs.push_back(std::move(o));
    }
  }
  return c;
}

inline int find_material(const SetupContext& ctx, const std::string& name) {
  for (int m = 0; m < ctx.material_count(); ++m) {
    if (name == ctx.material_name(m)) return m;
  }
  return -1;
}

inline std::string material_names(const SetupContext& ctx) {
  std::string s;
  for (int m = 0; m < ctx.material_count(); ++m) {
    if (m) s += ", ";
    s += ctx.material_name(m);
  }
  return s;
}

// M x M table (row-major, symmetric): the defaults, then each `pairs` entry.
// `who` names the plugin instance in error messages.
inline std::vector<PairValues> resolve_pair_values(const CommonParams& c, const SetupContext& ctx,
                                                   const std::string& who) {
  const int n = ctx.material_count();
  std::vector<PairValues> table(static_cast<std::size_t>(n) * n, c.defaults);
  std::vector<int> set_by(table.size(), -1);
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    const PairOverride& o = c.pairs[k];
    int m[2];
    for (int side = 0; side < 2; ++side) {
      m[side] = find_material(ctx, o.materials[side]);
      if (m[side] < 0) {
        throw std::runtime_error(who + ": params/pairs/" + std::to_string(k) + "/materials/" +
                                 std::to_string(side) + ": expected the name of a material (" +
                                 material_names(ctx) + "), found \"" + o.materials[side] + "\"");
      }
    }
    const std::size_t ab = static_cast<std::size_t>(m[0]) * n + m[1];
    const std::size_t ba = static_cast<std::size_t>(m[1]) * n + m[0];
    if (set_by[ab] >= 0) {
      throw std::runtime_error(who + ": params/pairs/" + std::to_string(k) + ": expected each material pair once, found (" +
                               o.materials[0] + ", " + o.materials[1] + ") again (first in params/pairs/" +
                               std::to_string(set_by[ab]) + ")");
    }
    PairValues v = c.defaults;
    if (o.restitution) v.restitution = *o.restitution;
    if (o.friction) v.friction = *o.friction;
    if (o.rolling_friction) v.rolling_friction = *o.rolling_friction;
    table[ab] = table[ba] = v;
    set_by[ab] = set_by[ba] = static_cast<int>(k);
  }
  return table;
}

struct ElasticProperties {
  double youngs_modulus = NAN;
  double poisson_ratio = NAN;
};

// Young's modulus and Poisson ratio of every material. The kernel guarantees
// them for every material a particle or wall uses; a material nobody uses may
// lack them and is left NaN (never looked up).
inline std::vector<ElasticProperties> read_elastic_properties(const SetupContext& ctx,
                                                              const std::string& who) {
  std::vector<ElasticProperties> out(static_cast<std::size_t>(ctx.material_count()));
  for (int m = 0; m < ctx.material_count(); ++m) {
    try {
      out[m].youngs_modulus = ctx.material_property(m, "youngs_modulus");
      out[m].poisson_ratio = ctx.material_property(m, "poisson_ratio");
    } catch (const std::runtime_error&) {
      out[m] = ElasticProperties{};
      continue;
    }
    const std::string where = who + ": material '" + ctx.material_name(m) + "': ";
    if (!(out[m].youngs_modulus > 0.0)) {
      throw std::runtime_error(where + "youngs_modulus: expected > 0 Pa, found " +
                               std::to_string(out[m].youngs_modulus));
    }
    if (!(out[m].poisson_ratio > -1.0 && out[m].poisson_ratio <= 0.5)) {
      throw std::runtime_error(where + "poisson_ratio: expected a value in (-1, 0.5], found " +
                               std::to_string(out[m].poisson_ratio));
    }
  }
  return out;
}

}  // namespace granula::contact
