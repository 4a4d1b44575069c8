// SPDX-License-Identifier: MIT
#pragma once
// Reading a plugin's params. By the time a plugin is created the kernel has
// validated them against the plugin's schema and filled in the schema's
// defaults, so a plugin reads keys without re-checking types or ranges.
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "granula/abi.hpp"

namespace granula {

inline nlohmann::json parse_params(const CreateArgs& args) {
  if (!args.params_json) return nlohmann::json::object();
  return nlohmann::json::parse(args.params_json);
}

// A required key (present after defaults were applied); throws naming it.
template <class T>
T param(const nlohmann::json& params, const char* key) {
  const auto it = params.find(key);
  if (it == params.end()) throw std::runtime_error(std::string("missing parameter '") + key + "'");
  return it->get<T>();
}

}  // namespace granula
