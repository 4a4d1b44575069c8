# SPDX-License-Identifier: MIT
# Sanitizer and fuzzing builds (docs/sanitizers-and-fuzzing.md).
#
#   -DGRANULA_SANITIZE=address,undefined
#       Every target (kernel, plugins, executable, tests) is compiled and linked
#       with -fsanitize=<list>, frame pointers kept for the stack traces, and a
#       UBSan finding aborts the process (-fno-sanitize-recover) so that a test
#       fails on it instead of printing and passing. Works with g++ and clang++.
#       scripts/test_sanitizers.sh configures build-asan/ this way.
#   -DGRANULA_FUZZ=ON   (clang++ only)
#       Everything is instrumented for libFuzzer's coverage
#       (-fsanitize=fuzzer-no-link) and tests/fuzz builds one libFuzzer
#       executable per target. Implies GRANULA_SANITIZE=address,undefined
#       unless another list is given. scripts/fuzz.sh configures build-fuzz/.
#
# Plugins are MODULE libraries dlopen'ed by the kernel. They are linked with
# the same -fsanitize flags: with g++ both the executable and every plugin
# then use the one shared libasan/libubsan (g++ links the shared runtime by
# default); with clang++ the runtime is linked statically into the executable
# only and the plugins' references to it resolve against the executable's
# exported runtime symbols when they are loaded.
#
# GRANULA_SANITIZER_SOURCES is set to cmake/sanitizer_defaults.cpp in a
# sanitizer build (empty otherwise); every executable adds it to its sources
# (kernel/CMakeLists.txt, tests/CMakeLists.txt, tests/fuzz) so that the
# runtimes' default options and the leak suppressions are part of the binary
# and hold however the binary is started (ctest, a test that spawns granula,
# gtest_discover_tests at build time, by hand).
include_guard(GLOBAL)

set(GRANULA_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as -fsanitize takes them (e.g. address,undefined); empty: none")
option(GRANULA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang++ only)" OFF)

if(GRANULA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRANULA_FUZZ=ON needs clang++ (libFuzzer is part of clang), this build uses "
                        "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(GRANULA_SANITIZE STREQUAL "")
    set(GRANULA_SANITIZE "address,undefined" CACHE STRING "Sanitizers for every target" FORCE)
  endif()
endif()

set(GRANULA_SANITIZER_SOURCES "")
if(NOT GRANULA_SANITIZE STREQUAL "")
  # A CMake list (address;undefined) is accepted too.
  string(REPLACE ";" "," GRANULA_SANITIZE_FLAGS "${GRANULA_SANITIZE}")
  message(STATUS "granula: sanitizers ${GRANULA_SANITIZE_FLAGS}")
  add_compile_options(-fsanitize=${GRANULA_SANITIZE_FLAGS} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GRANULA_SANITIZE_FLAGS})
  if(GRANULA_SANITIZE_FLAGS MATCHES "undefined")
    # Abort at the first undefined behaviour (the default only prints it).
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  if(GRANULA_SANITIZE_FLAGS MATCHES "address|undefined|leak")
    set(GRANULA_SANITIZER_SOURCES "${CMAKE_CURRENT_LIST_DIR}/sanitizer_defaults.cpp")
  endif()
endif()

if(GRANULA_FUZZ)
  # Coverage counters and comparison hooks in every object; only the fuzz
  # executables link libFuzzer itself (-fsanitize=fuzzer, tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
