# SPDX-License-Identifier: MIT
granula_add_test(sensor_contact_duration_tests SOURCES test_contact_tracker.cpp test_contact_duration.cpp
                 LABELS sensor physics liquid)
# hertz_fixture.hpp (the one-body Verlet impact of the Hertz tests) includes
# "hertz_mindlin_physics.hpp" from its plugin's folder.
target_include_directories(sensor_contact_duration_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests"
                           "${CMAKE_CURRENT_SOURCE_DIR}/../.." "${CMAKE_SOURCE_DIR}/plugins/contact_hertz_mindlin")
add_dependencies(sensor_contact_duration_tests sensor_contact_duration contact_hertz_mindlin body_gravity
                 liquid_bridges liquid_capillary_israelachvili)
