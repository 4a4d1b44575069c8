// SPDX-License-Identifier: MIT
#pragma once
// Where a wet plugin's liquid properties come from. Either by name, params
// "liquid": "water", an entry of the config's `liquids` section that the plugin
// reads in setup() (SetupContext::liquid), so that the bridges, the forces and
// the drying of one liquid read one definition; or from the plugin's own params
// (contact_angle, surface_tension, ...), as before liquids existed. A plugin
// takes from the liquid only the properties it uses, and each of them has one
// source: params that name a liquid and also give one of those keys, or give
// neither, are refused when the plugin is created.
//
// Unlike the rest of liquid_common this is plumbing, not physics: it reads
// params and throws the refusals (the kernel reports them with the entry's
// JSON pointer, /pipeline/N/params).
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granula/params.hpp"
#include "granula/plugin.hpp"

namespace granula::liquid {

// The params key that names a liquid (a convention of the SDK: the loader
// refuses a name that /liquids does not define, at /pipeline/N/params/liquid).
inline constexpr const char* kLiquidParam = "liquid";

namespace detail {

// "a", "a and b", "a, b and c".
inline std::string and_list(const std::vector<std::string>& keys) {
  std::string s;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k > 0) s += k + 1 == keys.size() ? " and " : ", ";
    s += keys[k];
  }
  return s;
}

}  // namespace detail

// The liquid named in params "liquid", or nullopt when the params give the
// properties themselves. `keys`: the plugin's params for the properties it
// takes from a liquid, e.g. {"surface_tension", "contact_angle"}. Throws unless
// exactly one source gives them: the name alone, or every one of the keys.
inline std::optional<std::string> liquid_name(const nlohmann::json& params, std::initializer_list<const char*> keys) {
  std::vector<std::string> all, given, missing;
  for (const char* key : keys) {
    all.emplace_back(key);
    (params.contains(key) ? given : missing).emplace_back(key);
  }
  if (params.contains(kLiquidParam)) {
    if (!given.empty())
      throw std::invalid_argument("params: give either liquid or " + detail::and_list(given) +
                                  ", not both (the liquid defines " + detail::and_list(given) + ")");
    return param<std::string>(params, kLiquidParam);
  }
  if (given.empty())
    throw std::invalid_argument("params: give liquid (the name of an entry of /liquids) or " + detail::and_list(all) +
                                "; found neither");
  if (!missing.empty())
    throw std::invalid_argument("params: missing " + detail::and_list(missing) + ": give " + detail::and_list(all) +
                                ", or liquid (the name of an entry of /liquids) instead");
  return std::nullopt;
}

// The liquid `name` of the config's liquids section. The loader has already
// refused a params "liquid" that names none; this throws for a host that has
// not.
inline LiquidProperties named_liquid(const SetupContext& ctx, const std::string& name) {
  LiquidProperties l;
  if (!ctx.liquid(name.c_str(), &l)) throw std::runtime_error("params/liquid: no liquid \"" + name + "\" in /liquids");
  return l;
}

}  // namespace granula::liquid
