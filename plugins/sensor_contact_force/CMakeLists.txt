# SPDX-License-Identifier: MIT
granula_add_plugin(sensor_contact_force SOURCES contact_force.cpp SCHEMA schema.json)
target_include_directories(sensor_contact_force PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
