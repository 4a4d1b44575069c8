# SPDX-License-Identifier: MIT
# The kernel's SceneQuery (StepContext::scene) on real scenes.
granula_add_test(scene_query_tests SOURCES scene_query_test.cpp)
target_include_directories(scene_query_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
add_dependencies(scene_query_tests body_gravity contact_hertz_mindlin)
