# SPDX-License-Identifier: MIT
granula_add_plugin(writer_vtk SOURCES writer_vtk.cpp SCHEMA schema.json)
