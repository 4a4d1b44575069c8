# SPDX-License-Identifier: MIT
# Layer-1 tests of the shared dry-contact headers (no kernel, no plugin).
granula_add_test(contact_common_tests
  SOURCES test_effective_properties.cpp test_tangential_spring.cpp test_rolling_resistance.cpp
  LABELS contact physics)
target_include_directories(contact_common_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
