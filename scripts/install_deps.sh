#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs granula's build dependencies from Debian's packages, only those missing.
#   install_deps.sh          what building and running need (matplotlib for
#                            `granula plot`, which the plot tests use too)
#   install_deps.sh --tests  also what the test suite uses (VTK's reader for
#                            the ParaView-format check of writer.vtk)
#   install_deps.sh --clang  also clang++ with its sanitizer runtimes and
#                            libFuzzer (libclang-rt-14-dev), its OpenMP (libomp)
#                            and llvm-symbolizer for readable reports: the fuzz
#                            targets (scripts/fuzz.sh) and a clang sanitizer
#                            build (CXX=clang++ scripts/test_sanitizers.sh)
# (g++'s own sanitizer runtimes come with g++.) Options may be combined.
set -euo pipefail
packages=(cmake ninja-build g++ libboost-dev libboost-program-options-dev libeigen3-dev
          nlohmann-json3-dev libspdlog-dev libfmt-dev libgtest-dev libvalijson-dev python3 python3-matplotlib)
for option in "$@"; do
  case "$option" in
    --tests) packages+=(python3-vtk9) ;;
    --clang) packages+=(clang libclang-rt-14-dev libomp-dev llvm) ;;
    *) echo "install_deps.sh: unknown option $option (--tests, --clang)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
