# SPDX-License-Identifier: MIT
granula_add_test(sensor_contact_force_tests SOURCES test_contact_force.cpp LABELS sensor physics)
target_include_directories(sensor_contact_force_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(sensor_contact_force_tests sensor_contact_force contact_linear_spring_dashpot contact_hertz_mindlin
                 body_gravity liquid_bridges liquid_capillary_israelachvili)
