# SPDX-License-Identifier: MIT
granula_add_plugin(contact_hertz_mindlin SOURCES hertz_mindlin.cpp SCHEMA schema.json)
# The dry-contact headers shared with contact.linear_spring_dashpot live in
# plugins/contact_common/ (header-only) and are included as "contact_common/...".
target_include_directories(contact_hertz_mindlin PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
