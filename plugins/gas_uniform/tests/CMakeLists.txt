# SPDX-License-Identifier: MIT
granula_add_test(gas_uniform_tests SOURCES test_gas_uniform.cpp LABELS gas)
# support/scene.hpp and contact_common/testing/ (schema checks, fake host).
target_include_directories(gas_uniform_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(gas_uniform_tests gas_uniform)
