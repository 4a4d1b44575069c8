# SPDX-License-Identifier: MIT
granula_add_test(contact_linear_spring_dashpot_tests
  SOURCES test_linear_physics.cpp test_linear_plugin.cpp
  LABELS contact physics plugin)
target_include_directories(contact_linear_spring_dashpot_tests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/.." "${CMAKE_CURRENT_SOURCE_DIR}/../..")
# test_linear_plugin.cpp opens the built library.
add_dependencies(contact_linear_spring_dashpot_tests contact_linear_spring_dashpot)
