# SPDX-License-Identifier: MIT
granula_add_plugin(body_drag SOURCES body_drag.cpp SCHEMA schema.json)
# Header-only drag law: plugins/gas_common/drag.hpp.
target_include_directories(body_drag PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
