# SPDX-License-Identifier: MIT
granula_add_plugin(sensor_speed_histogram SOURCES speed_histogram.cpp SCHEMA schema.json)
# Includes "sensor_speed_histogram/...", "sensor_common/..." and writer_vtk/atomic_file.hpp, output_path.hpp.
target_include_directories(sensor_speed_histogram PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
