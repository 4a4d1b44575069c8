# SPDX-License-Identifier: MIT
granula_add_plugin(sensor_contact_duration SOURCES contact_duration.cpp SCHEMA schema.json)
# Includes "sensor_contact_duration/...", "sensor_common/..." and the shared headers
# it names: writer_vtk/atomic_file.hpp, output_path.hpp and liquid_bridges/bridge_state.hpp.
target_include_directories(sensor_contact_duration PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
