# SPDX-License-Identifier: MIT
# Every folder here with a CMakeLists.txt is one plugin, built through the same
# granula_add_plugin() a third party uses (sdk/cmake/GranulaPlugin.cmake).
file(GLOB plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT plugin_dirs)
foreach(dir IN LISTS plugin_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
