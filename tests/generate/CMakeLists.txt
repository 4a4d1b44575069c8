# SPDX-License-Identifier: MIT
granula_add_test(generate_tests
  SOURCES
    test_particle_records.cpp
    test_random_fill.cpp
    test_lattice_fill.cpp
    test_particle_csv.cpp
    test_lammps_data.cpp
    test_particle_round_trip.cpp
  LABELS generate)
# The round trip runs a wet scene through the real plugins.
target_include_directories(generate_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
add_dependencies(generate_tests granula_runtime)
