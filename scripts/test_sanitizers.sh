#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The sanitizer stage (docs/sanitizers-and-fuzzing.md): builds the unit tests
# with AddressSanitizer and UndefinedBehaviorSanitizer into build-asan/ and
# runs them. "Unit tests" are the tests labelled "sanitize": every test
# executable except the suites labelled long, rotor, openfoam and plot
# (minutes each, or other programs), plus the fuzz targets' replay tests;
# only those and what they load are built (target granula_sanitize_tests).
#   scripts/test_sanitizers.sh [ctest options]     e.g. -R Config, -j 1
# Environment: CXX (default g++; clang++ works too, after
# scripts/install_deps.sh --clang), GRANULA_SANITIZE (default
# address,undefined), GRANULA_ASAN_BUILD_DIR (default build-asan).
# Flags: Debug (asserts on) at -O1 with line tables (-g1): the reports name
# files and lines, the physics tests run in minutes, not tens of them.
# Warnings are not errors here: the default build holds the code to them, and
# sanitizer instrumentation makes g++ warn where it otherwise would not.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
compiler="${CXX:-g++}"
case "$(basename "$compiler")" in
  clang*) "$root/scripts/install_deps.sh" --clang ;;
  *) "$root/scripts/install_deps.sh" ;;
esac
build="${GRANULA_ASAN_BUILD_DIR:-$root/build-asan}"
sanitizers="${GRANULA_SANITIZE:-address,undefined}"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
start=$SECONDS
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DCMAKE_CXX_COMPILER="$compiler" -DGRANULA_SANITIZE="$sanitizers" -DGRANULA_WERROR=OFF "${launcher[@]}"
fi
cmake --build "$build" --target granula_sanitize_tests -j "$(nproc)"
built=$SECONDS
ctest --test-dir "$build" -L sanitize --output-on-failure -j "$(nproc)" "$@"
echo "test_sanitizers.sh: build $((built - start)) s, tests $((SECONDS - built)) s"
