# SPDX-License-Identifier: MIT
# Every folder here with a CMakeLists.txt is one plugin, built through the same
# granula_add_plugin() a third party uses (sdk/cmake/GranulaPlugin.cmake).
# The CMakeLists.txt files are globbed (not the folders), so a build notices a
# plugin folder whose CMakeLists.txt appeared after the folder did.
file(GLOB plugin_lists CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT plugin_lists)
foreach(list_file IN LISTS plugin_lists)
  get_filename_component(dir "${list_file}" DIRECTORY)
  add_subdirectory("${dir}")
endforeach()
