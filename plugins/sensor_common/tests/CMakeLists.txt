# SPDX-License-Identifier: MIT
# The five sensors together in one run (sensor_common holds no plugin, only
# what they share).
granula_add_test(sensor_common_tests SOURCES test_all_sensors.cpp LABELS sensor liquid)
target_include_directories(sensor_common_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(sensor_common_tests sensor_contact_force sensor_contact_duration sensor_speed_histogram
                 sensor_film_distribution sensor_solid_fraction_rz body_gravity contact_hertz_mindlin liquid_bridges
                 liquid_capillary_israelachvili)
