# SPDX-License-Identifier: MIT
granula_add_test(liquid_capillary_willett_tests
  SOURCES test_willett_plugin.cpp test_willett_cli.cpp test_willett_wet_pair.cpp
  LABELS liquid physics)
# Headers from plugins/ (liquid_capillary_common/testing, contact_common/testing)
# and tests/ (support/scene.hpp).
target_include_directories(liquid_capillary_willett_tests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../.." "${CMAKE_SOURCE_DIR}/tests")
# The tests open the built libraries and run the granula executable.
add_dependencies(liquid_capillary_willett_tests liquid_capillary_willett liquid_bridges granula)
