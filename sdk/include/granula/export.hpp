// SPDX-License-Identifier: MIT
#pragma once
// GRANULA_PLUGIN: the one line that exports a plugin. Use it once per library,
// in the plugin's .cpp, after the class definition:
//
//   GRANULA_PLUGIN(HertzMindlin, "contact.hertz_mindlin", "1.0.0",
//                  granula::kRolePairForce | granula::kRoleWallForce,
//                  "Hertz-Mindlin contact with Tsuji damping")
//
// The class needs a constructor taking `const granula::CreateArgs&`. The schema
// string comes from the file named in granula_add_plugin(... SCHEMA file), which
// the build embeds, so binary and schema cannot drift apart.
#include <cstdint>
#include <cstring>
#include <exception>
#include <vector>
#include <string>

#include <boost/dll/alias.hpp>

#include "granula/abi.hpp"
#include "granula/plugin.hpp"

extern "C" const char granula_plugin_schema_json[];

namespace granula::detail {
inline void copy_error(const char* what, char* buffer, std::uint32_t size) {
  if (!buffer || size == 0) return;
  std::strncpy(buffer, what, size - 1);
  buffer[size - 1] = '\0';
}
}  // namespace granula::detail

#define GRANULA_PLUGIN(Class, Id, Version, Roles, Summary)                                           \
  namespace {                                                                                        \
  granula::Plugin* granula_create_plugin(const granula::CreateArgs* args, char* error,              \
                                         std::uint32_t error_size) {                                 \
    try {                                                                                            \
      return new Class(*args);                                                                       \
    } catch (const std::exception& e) {                                                              \
      granula::detail::copy_error(e.what(), error, error_size);                                      \
    } catch (...) {                                                                                  \
      granula::detail::copy_error("unknown exception", error, error_size);                          \
    }                                                                                                \
    return nullptr;                                                                                  \
  }                                                                                                  \
  void granula_destroy_plugin(granula::Plugin* plugin) { delete plugin; }                            \
  const granula::Descriptor granula_descriptor = {                                                   \
      GRANULA_ABI_VERSION,     Id, Version, static_cast<std::uint32_t>(Roles), Summary,              \
      granula_plugin_schema_json, &granula_create_plugin, &granula_destroy_plugin};                  \
  }                                                                                                  \
  BOOST_DLL_ALIAS_SECTIONED(granula_descriptor, GRANULA_DESCRIPTOR_SYMBOL, GRANULA_DESCRIPTOR_SECTION)
