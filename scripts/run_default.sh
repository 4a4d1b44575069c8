#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job: builds what a run needs (the executable and the plugins, not
# the test suite), runs the default scene, the rotor granulator's water quick
# case (configs/rotor_granulator/case_II_water_quick.json), into ./granula-out,
# and draws its figures into ./granula-out/plots. Extra arguments go to
# `granula run` (e.g. --threads 2, --set /time/duration=0.1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
if [ ! -f "$root/build/build.ninja" ]; then
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$root/build" --target granula_runtime -j "$(nproc)"
# --overwrite: the script's own folder is replaced on every call (a run folder
# holds one run, docs/checkpoints.md).
"$root/build/bin/granula" run --overwrite "$@"
out=granula-out
for ((k = 1; k <= $#; k++)); do
  if [ "${!k}" = "--out" ] || [ "${!k}" = "-o" ]; then
    next=$((k + 1))
    out="${!next}"
  fi
done
"$root/build/bin/granula" plot "$out"
