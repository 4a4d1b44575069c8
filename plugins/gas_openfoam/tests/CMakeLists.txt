# SPDX-License-Identifier: MIT
# Default tests: need no OpenFOAM (a stand-in script and PATH stand in for it).
granula_add_test(gas_openfoam_tests SOURCES test_cache.cpp)
# The real case, end to end (about a minute serial): label "openfoam", run by
# scripts/test_openfoam.sh. Skipped when simpleFoam is not on PATH, unless
# GRANULA_REQUIRE_OPENFOAM is set.
granula_add_test(gas_openfoam_run_tests SOURCES test_openfoam_run.cpp LABELS openfoam TIMEOUT 900)
foreach(t gas_openfoam_tests gas_openfoam_run_tests)
  # support/scene.hpp, contact_common/testing/, gas_common/ and this plugin's headers.
  target_include_directories(${t} PRIVATE "${CMAKE_SOURCE_DIR}/tests" "${CMAKE_SOURCE_DIR}/plugins"
                                          "${CMAKE_CURRENT_SOURCE_DIR}/..")
  add_dependencies(${t} gas_openfoam)
endforeach()
