# SPDX-License-Identifier: MIT
# The rotor granulator's quick cases end to end through the granula executable
# (label "rotor", run by scripts/test_rotor.sh and CI; minutes each).
granula_add_test(rotor_quick_tests SOURCES rotor_quick_test.cpp LABELS rotor TIMEOUT 1800)
target_include_directories(rotor_quick_tests PRIVATE "${CMAKE_SOURCE_DIR}/tests")
add_dependencies(rotor_quick_tests granula body_gravity contact_hertz_mindlin gas_rz_grid body_drag writer_vtk
                 liquid_bridges liquid_capillary_israelachvili liquid_viscous_lubrication process_coating_drying
                 source_droplet_nozzle)
