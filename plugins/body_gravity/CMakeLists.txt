# SPDX-License-Identifier: MIT
granula_add_plugin(body_gravity SOURCES gravity.cpp SCHEMA schema.json)
