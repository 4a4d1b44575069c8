# SPDX-License-Identifier: MIT
granula_add_test(generate_tests
  SOURCES
    test_particle_records.cpp
    test_random_fill.cpp
    test_lattice_fill.cpp
    test_particle_csv.cpp
    test_lammps_data.cpp
  LABELS generate)
