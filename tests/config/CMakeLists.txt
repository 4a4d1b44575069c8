# SPDX-License-Identifier: MIT
# Config loading and validation, and the CLI. The tests validate plugin params
# against test.contact, built here into its own folder, not the real plugins.
set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/plugins")
granula_add_plugin(test_contact SOURCES test_contact_plugin.cpp SCHEMA test_contact_schema.json NO_INSTALL)

granula_add_test(config_tests
  SOURCES test_load_config.cpp test_messages.cpp test_overrides.cpp test_json_file.cpp
          test_suggest.cpp test_schema_table.cpp test_cli.cpp test_hardening.cpp
  LABELS config)
target_compile_definitions(config_tests PRIVATE CONFIG_TEST_PLUGIN_DIR="${GRANULA_PLUGIN_OUTPUT_DIR}")
add_dependencies(config_tests test_contact)
