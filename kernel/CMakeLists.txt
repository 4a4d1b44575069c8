# SPDX-License-Identifier: MIT
# The kernel: everything but physics. Each subfolder is one module; its .cpp
# files are picked up here so that modules can be added without editing this file.
file(GLOB GRANULA_KERNEL_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp")
list(FILTER GRANULA_KERNEL_SOURCES EXCLUDE REGEX ".*/cli/main\\.cpp$")

add_library(granula_kernel STATIC ${GRANULA_KERNEL_SOURCES})
target_include_directories(granula_kernel PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(granula_kernel SYSTEM PUBLIC "${VALIJSON_INCLUDE_DIR}")
target_compile_definitions(granula_kernel PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(granula_kernel PUBLIC
  granula::sdk Boost::headers Boost::program_options nlohmann_json::nlohmann_json
  spdlog::spdlog fmt::fmt Eigen3::Eigen OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})

# Kernel's own JSON schema, embedded like a plugin's.
set(kernel_schema_cpp "${CMAKE_CURRENT_BINARY_DIR}/kernel_schema.cpp")
add_custom_command(OUTPUT "${kernel_schema_cpp}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/config/kernel_schema.json
          -DOUTPUT=${kernel_schema_cpp} -DSYMBOL=granula_kernel_schema_json
          -P "${CMAKE_CURRENT_SOURCE_DIR}/config/EmbedText.cmake"
  DEPENDS config/kernel_schema.json config/EmbedText.cmake VERBATIM)
target_sources(granula_kernel PRIVATE "${kernel_schema_cpp}")
# The default scene (`granula run` without a config): the rotor granulator's
# water quick case, read from the installed share folder, else from the
# source tree it was built from.
set_property(SOURCE config/config.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRANULA_DEFAULT_SCENE_SOURCE="${CMAKE_SOURCE_DIR}/configs/rotor_granulator/case_II_water_quick.json")
install(DIRECTORY "${CMAKE_SOURCE_DIR}/configs/rotor_granulator" DESTINATION share/granula/configs
        PATTERN "runs" EXCLUDE PATTERN "*.work" EXCLUDE PATTERN "*.log" EXCLUDE)

# GRANULA_SANITIZER_SOURCES: the sanitizer runtimes' options (cmake/Sanitizers.cmake), empty unless sanitized.
add_executable(granula cli/main.cpp ${GRANULA_SANITIZER_SOURCES})
target_link_libraries(granula PRIVATE granula_kernel)
# Plugins are found relative to the executable: <bin>/../lib/granula/plugins.

# `granula plot` runs tools/granula_plot.py (with its helper module beside it),
# looked up at <bin>/../share/granula (copied there in the build tree, installed
# there) and then in the source tree.
set(plot_script "${CMAKE_SOURCE_DIR}/tools/granula_plot.py")
set(plot_files "${plot_script}" "${CMAKE_SOURCE_DIR}/tools/granula_plot_data.py")
set(plot_copies "")
foreach(file IN LISTS plot_files)
  get_filename_component(name "${file}" NAME)
  set(copy "${CMAKE_BINARY_DIR}/share/granula/${name}")
  add_custom_command(OUTPUT "${copy}" COMMAND "${CMAKE_COMMAND}" -E copy "${file}" "${copy}" DEPENDS "${file}" VERBATIM)
  list(APPEND plot_copies "${copy}")
endforeach()
add_custom_target(granula_plot_script DEPENDS ${plot_copies})
add_dependencies(granula granula_plot_script)
set_property(SOURCE cli/command_plot.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRANULA_PLOT_SOURCE_SCRIPT="${plot_script}")
install(FILES ${plot_files} DESTINATION share/granula)

# `granula study` validates study files against config/study_schema.json
# (embedded like the kernel's schema) and runs tools/granula_study.py with its
# package tools/granula_study/, looked up like the plot script.
set(study_schema_cpp "${CMAKE_CURRENT_BINARY_DIR}/study_schema.cpp")
add_custom_command(OUTPUT "${study_schema_cpp}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/config/study_schema.json
          -DOUTPUT=${study_schema_cpp} -DSYMBOL=granula_study_schema_json
          -P "${CMAKE_CURRENT_SOURCE_DIR}/config/EmbedText.cmake"
  DEPENDS config/study_schema.json config/EmbedText.cmake VERBATIM)
target_sources(granula_kernel PRIVATE "${study_schema_cpp}")
set(study_script "${CMAKE_SOURCE_DIR}/tools/granula_study.py")
file(GLOB study_package CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tools/granula_study/*.py")
set(study_copies "${CMAKE_BINARY_DIR}/share/granula/granula_study.py")
add_custom_command(OUTPUT "${CMAKE_BINARY_DIR}/share/granula/granula_study.py"
  COMMAND "${CMAKE_COMMAND}" -E copy "${study_script}" "${CMAKE_BINARY_DIR}/share/granula/granula_study.py"
  DEPENDS "${study_script}" VERBATIM)
foreach(file IN LISTS study_package)
  get_filename_component(name "${file}" NAME)
  set(copy "${CMAKE_BINARY_DIR}/share/granula/granula_study/${name}")
  add_custom_command(OUTPUT "${copy}" COMMAND "${CMAKE_COMMAND}" -E copy "${file}" "${copy}" DEPENDS "${file}" VERBATIM)
  list(APPEND study_copies "${copy}")
endforeach()
add_custom_target(granula_study_script DEPENDS ${study_copies})
add_dependencies(granula granula_study_script)
set_property(SOURCE cli/command_study.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRANULA_STUDY_SOURCE_SCRIPT="${study_script}")
install(FILES "${study_script}" DESTINATION share/granula)
install(FILES ${study_package} DESTINATION share/granula/granula_study)
