# SPDX-License-Identifier: MIT
granula_add_plugin(gas_openfoam SOURCES gas_openfoam.cpp SCHEMA schema.json)
# Header-only reader and sampler shared with gas.rz_grid: plugins/gas_common/.
target_include_directories(gas_openfoam PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
