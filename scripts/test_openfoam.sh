#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The tests that run OpenFOAM (label "openfoam": gas.openfoam's end-to-end run
# of configs/rotor_granulator/cfd, about a minute serial). Installs Debian's
# package `openfoam` (v1912) if simpleFoam is missing, builds if needed, then
#   ctest --test-dir build -L openfoam --output-on-failure
# GRANULA_REQUIRE_OPENFOAM=1 makes those tests fail, not skip, without OpenFOAM.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if ! command -v simpleFoam >/dev/null 2>&1; then
  echo "installing: openfoam"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends openfoam
fi
command -v simpleFoam >/dev/null 2>&1 || { echo "test_openfoam.sh: simpleFoam still not on PATH" >&2; exit 1; }
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export GRANULA_REQUIRE_OPENFOAM=1
"$root/scripts/build.sh"
ctest --test-dir "$root/build" -L openfoam --output-on-failure "$@"
