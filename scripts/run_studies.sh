#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs the studies shipped in configs/studies/ (docs/studies.md), each into
# studies-out/<study>/, builds first. With --docs, copies each study's charts
# to docs/images/studies/<study>/ for docs/studies.md. Any other arguments go
# to every `granula study` call (e.g. --rerun, --jobs 1).
#   ./scripts/run_studies.sh [--docs] [study names...] [-- granula study options]
# About 10 minutes on two cores; the rotor studies are most of it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
docs=0
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --docs) docs=1 ;;
    --) shift; break ;;
    *) names+=("$1") ;;
  esac
  shift
done
if [ ${#names[@]} -eq 0 ]; then
  names=(time_step_binary_impacts viscous_damping_stability capillary_laws capillary_laws_wet_bed
         reduced_stiffness_rotor spray_representations)
fi
"$root/scripts/build.sh"
for name in "${names[@]}"; do
  echo "== $name"
  "$root/build/bin/granula" study "$root/configs/studies/$name.json" --out "$root/studies-out/$name" "$@"
  if [ "$docs" = 1 ]; then
    mkdir -p "$root/docs/images/studies/$name"
    cp "$root/studies-out/$name"/charts/*.png "$root/docs/images/studies/$name/"
    cp "$root/studies-out/$name/study.csv" "$root/docs/images/studies/$name/"
  fi
done
