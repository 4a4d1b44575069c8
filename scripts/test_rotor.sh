#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The rotor granulator's integration tests (label "rotor"): the dry and the
# water quick cases of configs/rotor_granulator run end to end (a few minutes
# each on two cores), and their outputs are checked. Builds if needed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
ctest --test-dir "$root/build" -L rotor --output-on-failure "$@"
