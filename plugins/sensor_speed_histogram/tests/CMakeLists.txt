# SPDX-License-Identifier: MIT
granula_add_test(sensor_speed_histogram_tests SOURCES test_speed_histogram.cpp LABELS sensor)
target_include_directories(sensor_speed_histogram_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(sensor_speed_histogram_tests sensor_speed_histogram body_gravity)
