# SPDX-License-Identifier: MIT
granula_add_test(process_spray_zone_tests SOURCES test_spray_zone_plugin.cpp test_spray_zone_scene.cpp LABELS liquid)
target_include_directories(process_spray_zone_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(process_spray_zone_tests process_spray_zone source_droplet_nozzle liquid_bridges body_gravity
                 contact_hertz_mindlin)
