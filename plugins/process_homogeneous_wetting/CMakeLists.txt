# SPDX-License-Identifier: MIT
granula_add_plugin(process_homogeneous_wetting SOURCES homogeneous_wetting.cpp SCHEMA schema.json)
target_include_directories(process_homogeneous_wetting PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
