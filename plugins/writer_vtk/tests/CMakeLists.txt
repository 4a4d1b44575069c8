# SPDX-License-Identifier: MIT
granula_add_test(writer_vtk_test SOURCES writer_vtk_test.cpp LABELS writer)
# The test loads the built library; build it first.
add_dependencies(writer_vtk_test writer_vtk)
# GCC 12 at -O3 reports a false -Wrestrict inside std::string code inlined from
# valijson (GCC bug 105329); the warning cannot be silenced at the include.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(writer_vtk_test PRIVATE -Wno-restrict)
endif()
# Where VTK's Python module is installed (Debian: python3-vtk9, for the system
# python3), the files are also read with VTK's own reader, as ParaView reads them.
find_package(Python3 COMPONENTS Interpreter QUIET)
set(writer_vtk_python "")
foreach(candidate IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
  if(candidate AND NOT writer_vtk_python)
    execute_process(COMMAND "${candidate}" -c "import vtk" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
    if(failed EQUAL 0)
      set(writer_vtk_python "${candidate}")
    endif()
  endif()
endforeach()
if(writer_vtk_python)
  add_test(NAME writer_vtk.vtk_reader
           COMMAND "${writer_vtk_python}" "${CMAKE_CURRENT_SOURCE_DIR}/vtk_reader_check.py"
                   "$<TARGET_FILE:writer_vtk_test>" "${CMAKE_CURRENT_BINARY_DIR}/out_vtk_reader")
  set_tests_properties(writer_vtk.vtk_reader PROPERTIES LABELS writer TIMEOUT 120)
else()
  message(STATUS "writer.vtk: no python3 with the vtk module; the VTK-reader check is skipped")
endif()
