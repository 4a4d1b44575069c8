# SPDX-License-Identifier: MIT
# A test-only source/sink plugin, built like any plugin but not installed.
set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
granula_add_plugin(test_source_sink SOURCES plugins/test_source_sink.cpp
                   SCHEMA plugins/test_source_sink_schema.json NO_INSTALL)

granula_add_test(kernel_tests SOURCES
  neighbor_list_test.cpp
  history_store_test.cpp
  particle_store_test.cpp
  source_sink_test.cpp)
target_include_directories(kernel_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
target_compile_definitions(kernel_tests PRIVATE TEST_SOURCE_SINK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
add_dependencies(kernel_tests test_source_sink)
