# SPDX-License-Identifier: MIT
granula_add_test(gas_rz_grid_tests SOURCES test_gas_rz_grid.cpp LABELS gas)
# support/scene.hpp, contact_common/testing/ (schema checks, fake host),
# gas_common/ and its test-file writer.
target_include_directories(gas_rz_grid_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../.."
                                                     "${CMAKE_CURRENT_SOURCE_DIR}/../../gas_common/tests")
add_dependencies(gas_rz_grid_tests gas_rz_grid body_drag)
