#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds if needed, then runs the whole default test suite (long tests carry the
# label "long" and are excluded; run them with: ctest --test-dir build -L long).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" --tests
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$(nproc)" -LE long "$@"
