#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (clang++, ASan + UBSan) into build-fuzz/ and
# runs each for SECONDS (default 60). docs/sanitizers-and-fuzzing.md.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 3600 stl_reader
# Targets: config_loader stl_reader particle_csv lammps_data gas_rz_grid
# checkpoint (default: all, one after the other).
# Each target's corpus grows in build-fuzz/fuzz-work/<target>/corpus (kept
# between runs, so a longer run goes on from the last one); it starts from the
# committed seeds (tests/fuzz/corpus/<target>/), the reproducers already fixed
# (tests/fuzz/regressions/<target>/) and, for the config loader, the shipped
# configs. A finding (crash, sanitizer report, uncaught exception, a broken
# property, a hang over 10 s, more than 2 GB of memory) fails the script; its
# input is kept in build-fuzz/fuzz-work/<target>/findings/ and the script
# says how to replay it and make it a regression test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
all_targets=(config_loader stl_reader particle_csv lammps_data gas_rz_grid checkpoint)
seconds=60
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
  seconds="$1"
  shift
fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=("${all_targets[@]}"); fi
for t in "${targets[@]}"; do
  if [[ ! " ${all_targets[*]} " == *" $t "* ]]; then
    echo "fuzz.sh: unknown target '$t' (targets: ${all_targets[*]})" >&2
    exit 2
  fi
done
# The longest input each target is given: enough for every structure its
# format has (a config with a base, patches and a pipeline; a few dozen
# triangles, rows or sections), short enough to keep executions fast.
declare -A max_len=([config_loader]=8192 [stl_reader]=4096 [particle_csv]=4096 [lammps_data]=4096
                    [gas_rz_grid]=4096 [checkpoint]=2048)

"$root/scripts/install_deps.sh" --clang
build="${GRANULA_FUZZ_BUILD_DIR:-$root/build-fuzz}"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
start=$SECONDS
if [ ! -f "$build/build.ninja" ]; then
  # Warnings are not errors: the default (g++) build holds the code to them.
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DCMAKE_CXX_COMPILER=clang++ -DGRANULA_FUZZ=ON -DGRANULA_WERROR=OFF "${launcher[@]}"
fi
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$build" --target "${build_targets[@]}" -j "$(nproc)"
echo "fuzz.sh: build $((SECONDS - start)) s"

failed=()
for t in "${targets[@]}"; do
  work="$build/fuzz-work/$t"
  mkdir -p "$work/corpus" "$work/seeds" "$work/findings"
  cp "$root/tests/fuzz/corpus/$t"/* "$work/seeds/"
  if [ -d "$root/tests/fuzz/regressions/$t" ]; then
    find "$root/tests/fuzz/regressions/$t" -maxdepth 1 -type f -exec cp {} "$work/seeds/" \;
  fi
  if [ "$t" = config_loader ]; then
    # Every shipped config, under a name that keeps its folder.
    while IFS= read -r f; do
      rel="${f#"$root/configs/"}"
      cp "$f" "$work/seeds/shipped_${rel//\//_}"
    done < <(find "$root/configs" -name '*.json' -size -16k -not -path '*/runs/*')
  fi
  dict=()
  if [ -f "$root/tests/fuzz/$t.dict" ]; then dict=(-dict="$root/tests/fuzz/$t.dict"); fi
  echo "== fuzz_$t: ${seconds} s"
  t0=$SECONDS
  set +e
  "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="${max_len[$t]}" \
    "${dict[@]}" -artifact_prefix="$work/findings/" -print_final_stats=1 "$work/corpus" "$work/seeds" \
    >"$work/fuzz.log" 2>&1
  rc=$?
  set -e
  tail -n 15 "$work/fuzz.log"
  echo "== fuzz_$t: exit $rc after $((SECONDS - t0)) s (log: $work/fuzz.log)"
  if [ $rc -ne 0 ]; then
    failed+=("$t")
    echo "fuzz_$t found a problem; its input is kept in $work/findings/:" >&2
    ls -l "$work/findings/" >&2 || true
    echo "  replay:    $build/fuzz/fuzz_$t $work/findings/<file>" >&2
    echo "  keep it:   cp $work/findings/<file> $root/tests/fuzz/regressions/$t/  (then fix the reader;" >&2
    echo "             the test fuzz_replay.$t replays it in the default suite)" >&2
  fi
done
echo "fuzz.sh: $((SECONDS - start)) s in all"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]}" >&2
  exit 1
fi
