# SPDX-License-Identifier: MIT
granula_add_plugin(writer_csv SOURCES writer_csv.cpp SCHEMA schema.json)
# atomic_file.hpp, frame_schedule.hpp and output_path.hpp are shared with writer.vtk (same owner);
# they would sit better in the SDK, where the kernel could use them too.
target_include_directories(writer_csv PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../writer_vtk")
