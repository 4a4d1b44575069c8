# SPDX-License-Identifier: MIT
granula_add_test(contact_hertz_mindlin_tests
  SOURCES test_hertz_impact.cpp test_liggghts_variant.cpp test_hertz_plugin.cpp
  LABELS contact physics plugin)
target_include_directories(contact_hertz_mindlin_tests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/.." "${CMAKE_CURRENT_SOURCE_DIR}/../..")
# test_hertz_plugin.cpp opens the built library.
add_dependencies(contact_hertz_mindlin_tests contact_hertz_mindlin)
