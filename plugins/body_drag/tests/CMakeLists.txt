# SPDX-License-Identifier: MIT
granula_add_test(body_drag_tests SOURCES test_body_drag.cpp LABELS gas physics)
# support/scene.hpp, contact_common/testing/ (schema checks, fake host) and gas_common/.
target_include_directories(body_drag_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(body_drag_tests body_drag gas_uniform body_gravity)
