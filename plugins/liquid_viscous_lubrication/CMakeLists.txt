# SPDX-License-Identifier: MIT
granula_add_plugin(liquid_viscous_lubrication SOURCES viscous_lubrication.cpp SCHEMA schema.json)
# Shared headers: plugins/liquid_common/, plugins/liquid_bridges/bridge_state.hpp,
# plugins/contact_common/ (contact cases for the time-step report).
target_include_directories(liquid_viscous_lubrication PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
