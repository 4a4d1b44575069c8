# SPDX-License-Identifier: MIT
# The run-time stability guard (docs/stability.md): each check trips on a
# scene made to fail and stays quiet on a resolved one; the command line's
# exit code 3 and the failed run's output.
# The test plugin goes to its own folder; the tests still see the real ones.
set(real_plugin_dir "${GRANULA_PLUGIN_OUTPUT_DIR}")
set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
granula_add_plugin(test_bad_force SOURCES plugins/test_bad_force.cpp
                   SCHEMA plugins/test_bad_force_schema.json NO_INSTALL)
set(GRANULA_PLUGIN_OUTPUT_DIR "${real_plugin_dir}")

granula_add_test(stability_tests SOURCES stability_test.cpp stability_cli_test.cpp)
target_include_directories(stability_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
target_compile_definitions(stability_tests PRIVATE TEST_BAD_FORCE_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
add_dependencies(stability_tests test_bad_force granula_runtime)
