# SPDX-License-Identifier: MIT
granula_add_test(writer_csv_test SOURCES writer_csv_test.cpp LABELS writer)
# The test loads the built library; build it first.
add_dependencies(writer_csv_test writer_csv)
# The writer test kit (synthetic OutputContext, plugin loading, schema checks)
# is shared with writer.vtk's tests.
target_include_directories(writer_csv_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../writer_vtk/tests")
# GCC 12 at -O3 reports a false -Wrestrict inside std::string code inlined from
# valijson (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(writer_csv_test PRIVATE -Wno-restrict)
endif()
