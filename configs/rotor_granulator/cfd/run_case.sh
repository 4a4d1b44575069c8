#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs the rotor granulator's gas case and exports granula's (r, z) grid file.
#
#   run_case.sh OUT_FILE [WORK_DIR] [--case DIR] [--resolution F]
#
# Copies the case (system/, constant/, 0/ of DIR, default: this script's
# folder) to WORK_DIR (default: a fresh temporary folder, removed on success),
# runs blockMesh, simpleFoam and the export (postProcess -dict
# system/exportDict), and writes OUT_FILE. --resolution F multiplies the
# mesh's cell counts by F (default 1: about 2,700 cells; 2: about 10,700).
# Needs OpenFOAM v1912 (Debian package `openfoam`) and python3. Exits non-zero
# with a message if OpenFOAM is missing, the solver does not converge, or the
# exported grid is incomplete. See README.md.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
die() { echo "run_case.sh: error: $*" >&2; exit 1; }
usage() { echo "usage: run_case.sh OUT_FILE [WORK_DIR] [--case DIR] [--resolution F]" >&2; exit 2; }

out="" work="" case_dir="$here" resolution=1
while [ $# -gt 0 ]; do
  case "$1" in
    --case) [ $# -ge 2 ] || usage; case_dir="$2"; shift 2 ;;
    --resolution) [ $# -ge 2 ] || usage; resolution="$2"; shift 2 ;;
    -h|--help) sed -n '3,16p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) usage ;;
    *) if [ -z "$out" ]; then out="$1"; elif [ -z "$work" ]; then work="$1"; else usage; fi; shift ;;
  esac
done
[ -n "$out" ] || usage
[[ "$resolution" =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--resolution must be a positive number, got '$resolution'"

for tool in blockMesh simpleFoam postProcess; do
  command -v "$tool" >/dev/null 2>&1 ||
    die "OpenFOAM not found ('$tool' is not on PATH): install Debian's package 'openfoam' (apt-get install openfoam)"
done
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
[ -f "$WM_PROJECT_DIR/etc/controlDict" ] ||
  die "WM_PROJECT_DIR=$WM_PROJECT_DIR has no etc/controlDict (Debian's 'openfoam' installs /usr/share/openfoam)"
command -v python3 >/dev/null 2>&1 || die "python3 not found"
py="$here/export_grid.py"
[ -f "$py" ] || die "$py not found"

case_dir="$(cd "$case_dir" 2>/dev/null && pwd)" || die "case folder not found"
for d in system constant 0; do [ -d "$case_dir/$d" ] || die "$case_dir is not an OpenFOAM case (no $d/)"; done
mkdir -p "$(dirname "$out")"
out="$(cd "$(dirname "$out")" && pwd)/$(basename "$out")"

# The work folder: a fresh one, or one this script made before (marked).
temp_work=0
if [ -z "$work" ]; then
  work="$(mktemp -d "${TMPDIR:-/tmp}/granula_cfd.XXXXXX")"; temp_work=1
elif [ -e "$work" ]; then
  if [ -f "$work/.granula_cfd_work" ]; then
    rm -rf "${work:?}"/*
  elif [ -n "$(ls -A "$work")" ]; then
    die "WORK_DIR $work exists, is not empty and was not made by run_case.sh: refusing to clear it"
  fi
fi
mkdir -p "$work"
work="$(cd "$work" && pwd)"
touch "$work/.granula_cfd_work"
cp -r "$case_dir/system" "$case_dir/constant" "$case_dir/0" "$work/"
rm -rf "$work/constant/polyMesh"

if [ "$resolution" != 1 ]; then
  # Cell counts are plain integers in blockMeshDict (blockMesh takes no #eval there).
  python3 - "$work/system/blockMeshDict" "$resolution" <<'PY'
import re, sys
path, f = sys.argv[1], float(sys.argv[2])
text = open(path).read()
for key in ("nCore", "nGap", "nZ", "nChannel"):
    text, n = re.subn(r"(?m)^(%s\s+)(\d+)(\s*;)" % key,
                      lambda m: m.group(1) + str(max(1, round(int(m.group(2)) * f))) + m.group(3), text)
    if n != 1:
        sys.exit("run_case.sh: error: blockMeshDict has no '%s <integer>;' line" % key)
open(path, "w").write(text)
PY
fi
# The hash of the case as run (after --resolution, before anything is generated).
hash="$(python3 "$py" hash "$work")"
python3 "$py" points "$work"

cd "$work"
run() {  # run TOOL LOG ARGS...: an OpenFOAM tool, its output in LOG
  local tool="$1" log="$2"; shift 2
  echo "run_case.sh: $tool $* > $work/$log"
  "$tool" "$@" > "$log" 2>&1 || die "$tool failed (exit $?); the end of $work/$log:
$(tail -n 20 "$log")"
}
start=$(date +%s)
run blockMesh log.blockMesh
run simpleFoam log.simpleFoam
grep -q "SIMPLE solution converged in" log.simpleFoam ||
  die "simpleFoam did not converge (residualControl not met within controlDict's endTime); see $work/log.simpleFoam"
run postProcess log.export -dict system/exportDict -latestTime
python3 "$py" convert "$work" "$out" --hash "$hash" --case "$case_dir" --resolution "$resolution" ||
  die "export failed; the work folder $work is kept"
echo "run_case.sh: wrote $out (case hash $hash, $(( $(date +%s) - start )) s)"
if [ "$temp_work" = 1 ]; then cd / && rm -rf "$work"; fi
