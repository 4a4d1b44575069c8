# SPDX-License-Identifier: MIT
granula_add_plugin(source_droplet_nozzle SOURCES droplet_nozzle.cpp SCHEMA schema.json)
# Includes "source_droplet_nozzle/...", and the header-only "spray_common/...",
# "gas_common/..." and "liquid_bridges/bridge_state.hpp".
target_include_directories(source_droplet_nozzle PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
