# SPDX-License-Identifier: MIT
granula_add_plugin(process_spray_zone SOURCES spray_zone.cpp SCHEMA schema.json)
target_include_directories(process_spray_zone PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
