// SPDX-License-Identifier: MIT
#pragma once
// The C-compatible plugin descriptor and the ABI number.
//
// A plugin library exports exactly one symbol, `granula_plugin_abi<N>`, in the
// ELF section "granula". The kernel lists that section's symbols *without
// loading the library* (boost::dll::library_info), so a library built for another
// ABI is refused before any of its code runs. After loading, the descriptor's
// first field repeats the ABI number and is checked again.
#include <cstdint>

#define GRANULA_VERSION_MAJOR 0
#define GRANULA_VERSION_MINOR 1
#define GRANULA_VERSION_PATCH 0
#define GRANULA_VERSION_STRING "0.1.0"

// Bump on any change to a type that crosses the plugin boundary (this file,
// plugin.hpp, views.hpp, span.hpp, vec3.hpp, log.hpp, state.hpp).
// 2: Declarations::changes_particle_mass, hold_pairs, hold_wall_contacts and
//    Plugin::held_range.
// 3: SceneQuery (StepContext::scene), SetupContext::liquid and ::domain,
//    ObservableSink::add.
// 4: Plugin::state_version, save_state, restore_state (granula/state.hpp).
//    Declarations::output_file (appended in the same number).
#define GRANULA_ABI_VERSION 4

#define GRANULA_PP_CAT_(a, b) a##b
#define GRANULA_PP_CAT(a, b) GRANULA_PP_CAT_(a, b)
#define GRANULA_PP_STR_(a) #a
#define GRANULA_PP_STR(a) GRANULA_PP_STR_(a)

// Symbol name and section of the exported descriptor pointer.
#define GRANULA_DESCRIPTOR_SYMBOL GRANULA_PP_CAT(granula_plugin_abi, GRANULA_ABI_VERSION)
#define GRANULA_DESCRIPTOR_SYMBOL_PREFIX "granula_plugin_abi"
#define GRANULA_DESCRIPTOR_SECTION granula

namespace granula {

class Plugin;

// What a plugin does; one plugin may play several roles (a contact law is
// usually both a pair force and a wall force).
enum Role : std::uint32_t {
  kRolePairForce = 1u << 0,
  kRoleWallForce = 1u << 1,
  kRoleBodyForce = 1u << 2,
  kRoleGasField = 1u << 3,
  kRoleSource = 1u << 4,
  kRoleProcess = 1u << 5,
  kRoleWriter = 1u << 6,
};

struct LogSink;

// Arguments of Descriptor::create. Plain C types only.
struct CreateArgs {
  std::uint32_t abi_version;
  const char* instance_name;  // e.g. "contact.hertz_mindlin" or the user's "name"
  const char* params_json;    // validated against the schema, defaults filled in
  const LogSink* log;         // outlives the plugin object
};

// The exported descriptor. Field order is fixed forever within one ABI number;
// abi_version is always first.
struct Descriptor {
  std::uint32_t abi_version;
  const char* id;           // "<role>.<name>", lower snake case
  const char* version;      // the plugin's own version
  std::uint32_t roles;      // bit set of Role
  const char* summary;      // one line for `granula plugins`
  const char* schema_json;  // JSON Schema (draft-07) of the plugin's params
  Plugin* (*create)(const CreateArgs* args, char* error, std::uint32_t error_size);
  void (*destroy)(Plugin* plugin);
};

}  // namespace granula
