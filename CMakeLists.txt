# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.22)
project(granula VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANULA_BUILD_TESTS "Build the test suite" ON)
option(GRANULA_WERROR "Treat warnings in granula's own code as errors" ON)
# GRANULA_SANITIZE (e.g. address,undefined) and GRANULA_FUZZ (clang): cmake/Sanitizers.cmake.
include(cmake/Sanitizers.cmake)

# Build layout the README promises: build/bin/granula, build/lib/granula/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/lib/granula/plugins")

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_path(VALIJSON_INCLUDE_DIR valijson/schema.hpp REQUIRED)

# Warnings for granula's own targets (third-party headers are system headers).
add_library(granula_warnings INTERFACE)
target_compile_options(granula_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
  $<$<BOOL:${GRANULA_WERROR}>:-Werror>)
link_libraries(granula_warnings)
# sqrt and friends without errno: the compiler may then inline them as single
# instructions in the contact loops. Results are unchanged (IEEE rounding and
# NaN/inf stay as they are; only errno is never set, and nothing here reads it).
add_compile_options(-fno-math-errno)

add_subdirectory(sdk)
add_subdirectory(kernel)
add_subdirectory(plugins)
# What a run needs and nothing else: the executable and every plugin
# (scripts/run_default.sh builds this, not the test suite).
get_property(granula_plugin_targets GLOBAL PROPERTY GRANULA_PLUGIN_TARGETS)
add_custom_target(granula_runtime DEPENDS granula ${granula_plugin_targets})

if(GRANULA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

install(TARGETS granula RUNTIME DESTINATION bin)
