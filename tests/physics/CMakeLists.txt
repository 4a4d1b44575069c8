# SPDX-License-Identifier: MIT
# Physics validation through the real kernel loop and the built plugins.
granula_add_test(physics_tests SOURCES
  impact_test.cpp
  friction_test.cpp
  conservation_test.cpp
  wet_conservation_test.cpp)
target_include_directories(physics_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
