# SPDX-License-Identifier: MIT
# The SDK: public headers and the granula_add_plugin() function. Header-only.
add_library(granula_sdk INTERFACE)
add_library(granula::sdk ALIAS granula_sdk)
target_include_directories(granula_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# C++17 is the floor so that a C++17 and a C++20 plugin see the same headers.
target_compile_features(granula_sdk INTERFACE cxx_std_17)
target_link_libraries(granula_sdk INTERFACE nlohmann_json::nlohmann_json fmt::fmt Boost::headers)
set_target_properties(granula_sdk PROPERTIES EXPORT_NAME sdk)

include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/GranulaPlugin.cmake")

install(DIRECTORY include/granula DESTINATION include)
install(TARGETS granula_sdk EXPORT granulaTargets)
install(EXPORT granulaTargets NAMESPACE granula:: DESTINATION lib/cmake/granula)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/granulaConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/granulaConfig.cmake"
  INSTALL_DESTINATION lib/cmake/granula)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/granulaConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/granulaConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/granulaConfigVersion.cmake"
  cmake/GranulaPlugin.cmake cmake/GranulaEmbedSchema.cmake
  DESTINATION lib/cmake/granula)
