# SPDX-License-Identifier: MIT
granula_add_plugin(gas_uniform SOURCES gas_uniform.cpp SCHEMA schema.json)
