# SPDX-License-Identifier: MIT
granula_add_test(process_homogeneous_wetting_tests SOURCES test_homogeneous_wetting_plugin.cpp
                 test_homogeneous_wetting_scene.cpp LABELS liquid)
target_include_directories(process_homogeneous_wetting_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/../..")
add_dependencies(process_homogeneous_wetting_tests process_homogeneous_wetting source_droplet_nozzle liquid_bridges
                 body_gravity contact_hertz_mindlin)
