# SPDX-License-Identifier: MIT
granula_add_plugin(sensor_film_distribution SOURCES film_distribution.cpp SCHEMA schema.json)
# Includes "sensor_common/...", liquid_common/film.hpp (Eq. 13), liquid_bridges/bridge_state.hpp
# (the field name) and writer_vtk/atomic_file.hpp, output_path.hpp.
target_include_directories(sensor_film_distribution PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
