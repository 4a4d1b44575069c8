# SPDX-License-Identifier: MIT
granula_add_plugin(liquid_capillary_israelachvili SOURCES capillary_israelachvili.cpp SCHEMA schema.json)
# Header-only code from plugins/: liquid_common/, liquid_capillary_common/,
# liquid_bridges/bridge_state.hpp.
target_include_directories(liquid_capillary_israelachvili PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
