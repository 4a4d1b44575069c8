# SPDX-License-Identifier: MIT
granula_add_test(walls_tests
  SOURCES
    geometry_test.cpp
    stl_reader_test.cpp
    motion_test.cpp
    candidates_test.cpp
    contacts_test.cpp
    mesh_contacts_test.cpp
    surfaces_test.cpp
  LABELS walls)
