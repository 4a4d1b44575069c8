#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds if needed, then runs the built-in default scene (output in ./granula-out).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
exec "$root/build/bin/granula" run "$@"
