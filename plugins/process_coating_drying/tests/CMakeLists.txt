# SPDX-License-Identifier: MIT
granula_add_test(process_coating_drying_tests
  SOURCES test_coating_physics.cpp test_coating_run.cpp test_coating_cli.cpp
  LABELS liquid physics)
target_include_directories(process_coating_drying_tests PRIVATE
  "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}/.." "${CMAKE_CURRENT_SOURCE_DIR}/../..")
# The run and CLI tests load the built plugins and run the executable; the
# liquid comes from liquid.bridges, insertions from the kernel's test source.
add_dependencies(process_coating_drying_tests process_coating_drying liquid_bridges test_source_sink granula)
target_compile_definitions(process_coating_drying_tests PRIVATE
  TEST_SOURCE_SINK_DIR="$<TARGET_FILE_DIR:test_source_sink>")
