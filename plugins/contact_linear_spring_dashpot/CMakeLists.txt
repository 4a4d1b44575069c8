# SPDX-License-Identifier: MIT
granula_add_plugin(contact_linear_spring_dashpot SOURCES linear_spring_dashpot.cpp SCHEMA schema.json)
# Shared dry-contact headers: plugins/contact_common/ (header-only).
target_include_directories(contact_linear_spring_dashpot PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
