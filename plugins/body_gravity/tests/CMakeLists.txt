# SPDX-License-Identifier: MIT
granula_add_test(body_gravity_tests SOURCES gravity_test.cpp)
target_include_directories(body_gravity_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/..")
