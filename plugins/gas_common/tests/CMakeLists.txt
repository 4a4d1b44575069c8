# SPDX-License-Identifier: MIT
# Layer-1 tests of the shared gas headers (no kernel loop, no plugin).
granula_add_test(gas_common_tests SOURCES test_drag.cpp test_rz_grid.cpp LABELS gas physics)
target_include_directories(gas_common_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
