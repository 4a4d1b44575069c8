# SPDX-License-Identifier: MIT
granula_add_plugin(liquid_bridges SOURCES liquid_bridges.cpp SCHEMA schema.json)
# Includes "liquid_bridges/..." and the header-only "liquid_common/...".
target_include_directories(liquid_bridges PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
