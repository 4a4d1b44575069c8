# SPDX-License-Identifier: MIT
granula_add_test(liquid_viscous_lubrication_tests
  SOURCES test_viscous_physics.cpp test_viscous_plugin.cpp test_stability_map.cpp
    test_lubrication_approach.cpp test_viscous_liquid_by_name.cpp
  LABELS liquid physics)
target_include_directories(liquid_viscous_lubrication_tests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/.." "${CMAKE_CURRENT_SOURCE_DIR}/../.." "${CMAKE_SOURCE_DIR}/tests")
# The tests open the built libraries (the integration scenes need liquid.bridges and Hertz contact).
add_dependencies(liquid_viscous_lubrication_tests liquid_viscous_lubrication liquid_bridges contact_hertz_mindlin)
