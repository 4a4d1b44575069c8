# SPDX-License-Identifier: MIT
# Fuzz targets (docs/sanitizers-and-fuzzing.md): fuzz_<target>.cpp defines
# LLVMFuzzerTestOneInput for one reader. Every build makes
#   fuzz_<target>_replay  the entry function under a plain main (replay_main.cpp)
# and the CTest test fuzz_replay.<target>, which runs the committed seed
# corpus (corpus/<target>/) and every committed reproducer
# (regressions/<target>/) through it: a crash once found stays fixed, with the
# default compiler, no libFuzzer needed. With GRANULA_FUZZ=ON (clang++,
# scripts/fuzz.sh) each target is also built as
#   fuzz_<target>         the libFuzzer executable (target granula_fuzz_targets).
# A new target: add fuzz_<name>.cpp and corpus/<name>/, and <name> here.
set(granula_fuzz_targets config_loader stl_reader particle_csv lammps_data gas_rz_grid checkpoint)
add_custom_target(granula_fuzz_targets)
# Compiled once for all replay executables.
add_library(granula_fuzz_replay_main OBJECT replay_main.cpp ${GRANULA_SANITIZER_SOURCES})
foreach(target IN LISTS granula_fuzz_targets)
  set(entry "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp")
  add_executable(fuzz_${target}_replay ${entry} $<TARGET_OBJECTS:granula_fuzz_replay_main>)
  set(executables fuzz_${target}_replay)
  if(GRANULA_FUZZ)
    add_executable(fuzz_${target} ${entry} ${GRANULA_SANITIZER_SOURCES})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    list(APPEND executables fuzz_${target})
    add_dependencies(granula_fuzz_targets fuzz_${target})
  endif()
  foreach(exe IN LISTS executables)
    target_link_libraries(${exe} PRIVATE granula_kernel)
    # The gas-field reader is header-only in plugins/gas_common and plugins/gas_openfoam.
    target_include_directories(${exe} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_SOURCE_DIR}/plugins")
    target_compile_definitions(${exe} PRIVATE GRANULA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              GRANULA_FUZZ_PLUGIN_DIR="${GRANULA_PLUGIN_OUTPUT_DIR}")
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
    if(target STREQUAL "config_loader")
      add_dependencies(${exe} granula_runtime)  # the registry loads the real plugins' schemas
    endif()
  endforeach()
  add_test(NAME fuzz_replay.${target}
           COMMAND fuzz_${target}_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}"
                   --if-exists "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
  set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 300)
  # The sanitizer stage replays them too (tests/CMakeLists.txt).
  set_property(GLOBAL APPEND PROPERTY GRANULA_SANITIZE_TEST_TARGETS fuzz_${target}_replay)
endforeach()
