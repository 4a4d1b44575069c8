# SPDX-License-Identifier: MIT
granula_add_test(liquid_bridges_tests SOURCES test_bridges.cpp LABELS liquid physics)
target_include_directories(liquid_bridges_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
# The schema and README checks shared with the contact plugins: plugins/contact_common/testing/.
add_dependencies(liquid_bridges_tests liquid_bridges body_gravity contact_hertz_mindlin)
