# SPDX-License-Identifier: MIT
# `granula study`: the engine's pieces as Python unit tests (expression
# evaluator, KS and Wasserstein distances, reductions, variants, the study
# checks), and two small studies end to end through the real executable.
# Debian's /usr/bin/python3 sees python3-matplotlib (for the charts and for
# png_stats.py); without it the end-to-end test is skipped.
if(EXISTS /usr/bin/python3)
  set(study_python /usr/bin/python3)
else()
  find_program(study_python NAMES python3 REQUIRED)
endif()
add_test(NAME study_engine_units
  COMMAND "${study_python}" -m unittest -v test_engine_units
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(study_engine_units PROPERTIES LABELS study TIMEOUT 60
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME study_end_to_end
  COMMAND "${study_python}" "${CMAKE_CURRENT_SOURCE_DIR}/study_test.py"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(study_end_to_end PROPERTIES LABELS study TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "GRANULA_EXECUTABLE=$<TARGET_FILE:granula>;GRANULA_SOURCE_DIR=${CMAKE_SOURCE_DIR};GRANULA_TEST_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch;PYTHONDONTWRITEBYTECODE=1;GRANULA_PLUGIN_PATH=")
# The study file's schema and messages through load_study, without a process.
granula_add_test(study_file_tests SOURCES study_file_test.cpp LABELS study)
# Every study in configs/studies/ validates, every variant's config included.
add_test(NAME shipped_studies_validate
  COMMAND "${study_python}" "${CMAKE_CURRENT_SOURCE_DIR}/shipped_studies_test.py"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(shipped_studies_validate PROPERTIES LABELS study TIMEOUT 300
  ENVIRONMENT "GRANULA_EXECUTABLE=$<TARGET_FILE:granula>;GRANULA_SOURCE_DIR=${CMAKE_SOURCE_DIR};GRANULA_TEST_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch;PYTHONDONTWRITEBYTECODE=1")
