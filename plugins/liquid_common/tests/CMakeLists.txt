# SPDX-License-Identifier: MIT
# Layer-1 tests of the shared liquid-bridge headers (no kernel, no plugin).
granula_add_test(liquid_common_tests SOURCES test_film.cpp test_capillary.cpp test_lubrication.cpp test_volume_rules.cpp test_liquid_params.cpp LABELS liquid physics)
target_include_directories(liquid_common_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
