# SPDX-License-Identifier: MIT
# The granula executable end to end: output contract and refusals of bad input.
granula_add_test(cli_tests SOURCES cli_test.cpp accounting_test.cpp)
target_include_directories(cli_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
# The default scene (the rotor granulator water quick case) loads most plugins.
add_dependencies(cli_tests granula_runtime test_fake_abi0)
# A library built for plugin ABI 0 (tests/plugin_host), to be refused end to end.
target_compile_definitions(cli_tests PRIVATE
  FAKE_ABI0_LIBRARY="$<TARGET_FILE:test_fake_abi0>")
