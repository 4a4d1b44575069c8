# SPDX-License-Identifier: MIT
# Config features that need real plugins: bases and patches, params naming
# files (x-path) and other instances (x-instance-role).
granula_add_test(pipeline_config_tests SOURCES config_base_test.cpp param_references_test.cpp LABELS config)
target_include_directories(pipeline_config_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
# Every shipped config is loaded, so every plugin must be built.
add_dependencies(pipeline_config_tests granula_runtime)
