# SPDX-License-Identifier: MIT
# Set-ups that cannot be meant (issue 11, item 5) and hardened inputs (item 6),
# through the built `granula` executable: `check` and `run` refuse each alike,
# naming the file, the JSON pointer and what was expected; `run` writes nothing.
# The test plugin that fails in setup() goes to its own folder.
set(real_plugin_dir "${GRANULA_PLUGIN_OUTPUT_DIR}")
set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
granula_add_plugin(test_setup_error SOURCES plugins/test_setup_error.cpp
                   SCHEMA plugins/test_setup_error_schema.json NO_INSTALL)
granula_add_plugin(test_source SOURCES plugins/test_source.cpp SCHEMA plugins/test_source_schema.json NO_INSTALL)
set(GRANULA_PLUGIN_OUTPUT_DIR "${real_plugin_dir}")

granula_add_test(setup_checks_tests SOURCES setup_checks_test.cpp LABELS setup_checks)
target_include_directories(setup_checks_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
target_compile_definitions(setup_checks_tests PRIVATE
  TEST_SETUP_ERROR_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_plugins"
  TEST_BAD_FORCE_DIR="${CMAKE_BINARY_DIR}/tests/stability/test_plugins")
# test.bad_force (tests/stability) for the guard's floor with the guard off.
add_dependencies(setup_checks_tests granula_runtime test_setup_error test_source test_bad_force)
