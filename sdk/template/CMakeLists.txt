# SPDX-License-Identifier: MIT
# A copy-me third-party plugin, built out of tree against an installed granula:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<granula prefix> && cmake --build build
#   granula plugins --plugin-path build/plugins
cmake_minimum_required(VERSION 3.22)
project(example_plugin CXX)
find_package(granula 0.1 REQUIRED)
set(GRANULA_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
# The target name is the plugin id with '.' replaced by '_'.
granula_add_plugin(example_body_constant_force SOURCES constant_force.cpp SCHEMA schema.json)
