# SPDX-License-Identifier: MIT
# The plugin registry over temporary folders: libraries are built into libs/
# and each test copies them under the file names it needs.
set(libs "${CMAKE_CURRENT_BINARY_DIR}/libs")
set(marker "${CMAKE_CURRENT_BINARY_DIR}/abi0_loaded.marker")

# A valid plugin, built exactly as every plugin is.
set(GRANULA_PLUGIN_OUTPUT_DIR "${libs}")
granula_add_plugin(test_dummy SOURCES test_dummy_plugin.cpp SCHEMA test_dummy_schema.json NO_INSTALL)

# Built for plugin ABI 0; loading it would write the marker and abort.
add_library(test_fake_abi0 MODULE fake_abi0.cpp)
target_link_libraries(test_fake_abi0 PRIVATE granula::sdk)
target_compile_definitions(test_fake_abi0 PRIVATE GRANULA_TEST_LOAD_MARKER="${marker}")
set_target_properties(test_fake_abi0 PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${libs}")

# A shared library that is no plugin at all.
add_library(test_not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(test_not_a_plugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${libs}")

granula_add_test(plugin_host_tests SOURCES plugin_registry_test.cpp LABELS plugin_host)
target_compile_definitions(plugin_host_tests PRIVATE PLUGIN_HOST_TEST_LIBS="${libs}"
                           GRANULA_TEST_LOAD_MARKER="${marker}")
add_dependencies(plugin_host_tests test_dummy test_fake_abi0 test_not_a_plugin)
