# SPDX-License-Identifier: MIT
# granula_add_test(<name> SOURCES ... [LABELS ...] [TIMEOUT s] [NO_SANITIZE])
# One GoogleTest executable; it sees the kernel, the SDK and the built plugins
# (GRANULA_TEST_PLUGIN_DIR), and each test case is registered with CTest.
# Every executable not labelled long, rotor, openfoam or plot (minutes each,
# or other programs) and not marked NO_SANITIZE also gets the label
# "sanitize" and is built by the target granula_sanitize_tests: the unit tests
# the sanitizer stage builds and runs (scripts/test_sanitizers.sh).
function(granula_add_test name)
  cmake_parse_arguments(ARG "NO_SANITIZE" "TIMEOUT" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${GRANULA_SANITIZER_SOURCES})
  target_link_libraries(${name} PRIVATE granula_kernel GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GRANULA_TEST_PLUGIN_DIR="${GRANULA_PLUGIN_OUTPUT_DIR}"
    GRANULA_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    GRANULA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GRANULA_EXECUTABLE="$<TARGET_FILE:granula>")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # gtest_discover_tests re-splits every list it forwards, so several labels
  # would arrive as one label and stray property names. They go as one label
  # joined by commas instead: ctest -L/-LE take regular expressions, so
  # `ctest -L physics` and `ctest -LE long` still select by any of them.
  set(labels ${ARG_LABELS})
  if(NOT ARG_NO_SANITIZE AND NOT "${ARG_LABELS}" MATCHES "(^|;)(long|rotor|openfoam|plot)(;|$)")
    list(APPEND labels sanitize)
    set_property(GLOBAL APPEND PROPERTY GRANULA_SANITIZE_TEST_TARGETS ${name})
  endif()
  string(JOIN "," labels ${labels})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${labels}")
endfunction()
set(GRANULA_ADD_TEST_DEFINED ON PARENT_SCOPE)

# Globbing the CMakeLists.txt files themselves (not the folders) makes a build
# notice a test folder whose CMakeLists.txt appeared after the folder did.
file(GLOB test_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT test_lists)
foreach(list_file IN LISTS test_lists)
  get_filename_component(dir "${list_file}" DIRECTORY)
  add_subdirectory("${dir}")
endforeach()

# Plugin tests live beside each plugin (plugins/<name>/tests/CMakeLists.txt) and
# are added here, where granula_add_test exists.
file(GLOB plugin_test_lists CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/plugins/*/tests/CMakeLists.txt")
list(SORT plugin_test_lists)
foreach(list_file IN LISTS plugin_test_lists)
  get_filename_component(dir "${list_file}" DIRECTORY)
  get_filename_component(plugin_dir "${dir}" DIRECTORY)
  get_filename_component(plugin_name "${plugin_dir}" NAME)
  add_subdirectory("${dir}" "${CMAKE_BINARY_DIR}/plugin_tests/${plugin_name}")
endforeach()

# The sanitizer stage's build: the "sanitize" test executables, the test
# plugins they name in add_dependencies, and granula_runtime (the executable
# and every plugin: several tests load real plugins or run granula without
# saying so, as the default build makes them all anyway).
get_property(sanitize_test_targets GLOBAL PROPERTY GRANULA_SANITIZE_TEST_TARGETS)
add_custom_target(granula_sanitize_tests)
add_dependencies(granula_sanitize_tests granula_runtime)
if(sanitize_test_targets)
  add_dependencies(granula_sanitize_tests ${sanitize_test_targets})
endif()
