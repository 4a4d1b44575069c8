# SPDX-License-Identifier: MIT
# `granula plot` end to end: a short real run of the default scene, its figures
# (decoded by matplotlib through png_stats.py), overlays and refusals.
granula_add_test(plot_tests SOURCES plot_test.cpp LABELS plot)
add_dependencies(plot_tests granula body_gravity contact_hertz_mindlin writer_vtk)
