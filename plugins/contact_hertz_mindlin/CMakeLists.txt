# SPDX-License-Identifier: MIT
# GranulaPlugin.cmake sets GRANULA_PLUGIN_CMAKE_DIR in the sdk/ directory scope
# only, so it is empty in plugins/ and the schema embedding step cannot be
# found; until the SDK sets it globally, point it at the SDK's cmake folder.
if(NOT GRANULA_PLUGIN_CMAKE_DIR)
  set(GRANULA_PLUGIN_CMAKE_DIR "${PROJECT_SOURCE_DIR}/sdk/cmake")
endif()
granula_add_plugin(contact_hertz_mindlin SOURCES hertz_mindlin.cpp SCHEMA schema.json)
# The dry-contact headers shared with contact.linear_spring_dashpot live in
# plugins/contact_common/ (header-only) and are included as "contact_common/...".
target_include_directories(contact_hertz_mindlin PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
