# SPDX-License-Identifier: MIT
# granula_add_plugin(<target> SOURCES <src>... SCHEMA <schema.json> [NO_INSTALL])
#
# Builds one granula plugin: a shared module with hidden visibility whose JSON
# Schema is embedded at build time (edit schema.json, rebuild, and the binary
# follows). In-tree plugins and third-party plugins use this same function.
#   - output: <GRANULA_PLUGIN_OUTPUT_DIR>/<target>.so (default: the build's lib/granula/plugins)
#   - install: <prefix>/lib/granula/plugins, where the granula executable looks
#     (NO_INSTALL: build only, for test plugins).
include_guard(GLOBAL)

function(granula_add_plugin target)
  # The folder of this file, wherever the function is called from.
  set(GRANULA_PLUGIN_CMAKE_DIR "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
  cmake_parse_arguments(ARG "NO_INSTALL" "SCHEMA" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "granula_add_plugin(${target}): SOURCES is required")
  endif()
  if(NOT ARG_SCHEMA)
    message(FATAL_ERROR "granula_add_plugin(${target}): SCHEMA is required")
  endif()
  get_filename_component(schema "${ARG_SCHEMA}" ABSOLUTE)
  set(embedded "${CMAKE_CURRENT_BINARY_DIR}/${target}_schema.cpp")
  add_custom_command(
    OUTPUT "${embedded}"
    COMMAND "${CMAKE_COMMAND}" -DINPUT=${schema} -DOUTPUT=${embedded}
            -P "${GRANULA_PLUGIN_CMAKE_DIR}/GranulaEmbedSchema.cmake"
    DEPENDS "${schema}" "${GRANULA_PLUGIN_CMAKE_DIR}/GranulaEmbedSchema.cmake"
    COMMENT "Embedding ${target} schema"
    VERBATIM)

  add_library(${target} MODULE ${ARG_SOURCES} "${embedded}")
  target_link_libraries(${target} PRIVATE granula::sdk)
  find_package(OpenMP QUIET)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(${target} PRIVATE OpenMP::OpenMP_CXX)
  endif()
  if(NOT GRANULA_PLUGIN_OUTPUT_DIR)
    set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/lib/granula/plugins")
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${GRANULA_PLUGIN_OUTPUT_DIR}")
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION lib/granula/plugins)
    # The plugins a project ships, for a target that builds them without tests.
    set_property(GLOBAL APPEND PROPERTY GRANULA_PLUGIN_TARGETS ${target})
  endif()
endfunction()
