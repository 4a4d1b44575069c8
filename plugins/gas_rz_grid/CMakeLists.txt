# SPDX-License-Identifier: MIT
granula_add_plugin(gas_rz_grid SOURCES gas_rz_grid.cpp SCHEMA schema.json)
# Header-only reader and sampler: plugins/gas_common/.
target_include_directories(gas_rz_grid PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
