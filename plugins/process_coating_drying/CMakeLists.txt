# SPDX-License-Identifier: MIT
granula_add_plugin(process_coating_drying SOURCES coating_drying.cpp SCHEMA schema.json)
# Shared liquid headers: plugins/liquid_common/ and plugins/liquid_bridges/bridge_state.hpp.
target_include_directories(process_coating_drying PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
