#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds if needed, then runs the whole default test suite. Excluded here:
# tests labelled "long" (ctest --test-dir build -L long), "openfoam" (need
# Debian's OpenFOAM: scripts/test_openfoam.sh) and "rotor" (the rotor
# granulator's quick cases, minutes each: scripts/test_rotor.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" --tests
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$(nproc)" -LE 'long|openfoam|rotor' "$@"
