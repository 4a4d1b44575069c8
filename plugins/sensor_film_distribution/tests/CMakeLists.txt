# SPDX-License-Identifier: MIT
granula_add_test(sensor_film_distribution_tests SOURCES test_film_distribution.cpp LABELS sensor liquid)
target_include_directories(sensor_film_distribution_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(sensor_film_distribution_tests sensor_film_distribution liquid_bridges process_coating_drying)
