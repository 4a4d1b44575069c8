# SPDX-License-Identifier: MIT
# Checkpoints and continuing a run (docs/checkpoints.md): the file format, a
# run killed (SIGKILL) or stopped (SIGTERM) and continued bitwise identical to
# an uninterrupted one, refused checkpoints, the run-folder policy, write
# errors on every kernel output file, --threads 0.
granula_add_test(checkpoint_format_tests SOURCES checkpoint_format_test.cpp)
granula_add_test(restart_cli_tests SOURCES restart_cli_test.cpp run_folder_cli_test.cpp write_error_cli_test.cpp
                 TIMEOUT 300)
target_include_directories(restart_cli_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
add_dependencies(restart_cli_tests granula_runtime)
