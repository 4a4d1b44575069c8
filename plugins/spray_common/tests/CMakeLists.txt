# SPDX-License-Identifier: MIT
granula_add_test(spray_common_tests SOURCES test_spray_rate.cpp LABELS liquid)
target_include_directories(spray_common_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
