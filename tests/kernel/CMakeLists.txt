# SPDX-License-Identifier: MIT
granula_add_test(kernel_tests SOURCES
  neighbor_list_test.cpp
  history_store_test.cpp
  particle_store_test.cpp)
