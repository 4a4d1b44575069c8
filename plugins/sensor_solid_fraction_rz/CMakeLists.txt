# SPDX-License-Identifier: MIT
granula_add_plugin(sensor_solid_fraction_rz SOURCES solid_fraction_rz.cpp SCHEMA schema.json)
# Includes "sensor_solid_fraction_rz/...", "sensor_common/..." and writer_vtk/atomic_file.hpp, output_path.hpp.
target_include_directories(sensor_solid_fraction_rz PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
