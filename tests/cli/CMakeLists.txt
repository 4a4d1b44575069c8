# SPDX-License-Identifier: MIT
# The granula executable end to end: output contract and refusals of bad input.
granula_add_test(cli_tests SOURCES cli_test.cpp)
target_include_directories(cli_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
add_dependencies(cli_tests granula)
