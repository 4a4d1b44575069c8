// SPDX-License-Identifier: MIT
#pragma once
// Both particle file readers: CSV (particle_csv.hpp) and LAMMPS data
// (lammps_data.hpp), for the scene builder's `csv` and `lammps_data` entries.
#include "generate/lammps_data.hpp"   // IWYU pragma: export
#include "generate/particle_csv.hpp"  // IWYU pragma: export
