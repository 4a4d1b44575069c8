# SPDX-License-Identifier: MIT
granula_add_test(sensor_solid_fraction_rz_tests SOURCES test_solid_fraction_rz.cpp LABELS sensor)
target_include_directories(sensor_solid_fraction_rz_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(sensor_solid_fraction_rz_tests sensor_solid_fraction_rz)
