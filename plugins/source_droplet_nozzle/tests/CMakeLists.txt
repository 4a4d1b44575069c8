# SPDX-License-Identifier: MIT
granula_add_test(source_droplet_nozzle_tests SOURCES test_droplet_physics.cpp test_nozzle_scene.cpp test_nozzle_plugin.cpp
                 LABELS liquid physics)
target_include_directories(source_droplet_nozzle_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(source_droplet_nozzle_tests source_droplet_nozzle liquid_bridges body_gravity contact_hertz_mindlin)
