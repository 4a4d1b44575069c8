# SPDX-License-Identifier: MIT
# granula_add_test(<name> SOURCES ... [LABELS ...] [TIMEOUT s])
# One GoogleTest executable; it sees the kernel, the SDK and the built plugins
# (GRANULA_TEST_PLUGIN_DIR), and each test case is registered with CTest.
function(granula_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()
set(GRANULA_ADD_TEST_DEFINED ON PARENT_SCOPE)

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT test_dirs)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

# Plugin tests live beside each plugin (plugins/<name>/tests/CMakeLists.txt) and
# are added here, where granula_add_test exists.
file(GLOB plugin_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/plugins/*/tests")
list(SORT plugin_test_dirs)
foreach(dir IN LISTS plugin_test_dirs)
  if(EXISTS "${dir}/CMakeLists.txt")
    get_filename_component(plugin_dir "${dir}" DIRECTORY)
    get_filename_component(plugin_name "${plugin_dir}" NAME)
    add_subdirectory("${dir}" "${CMAKE_BINARY_DIR}/plugin_tests/${plugin_name}")
  endif()
endforeach()
