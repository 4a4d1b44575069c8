#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# template_test.sh BUILD_DIR TEMPLATE_DIR WORK_DIR
set -euo pipefail
build="$1"; template="$2"; work="$3"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$template" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
test -f "$work/build/plugins/example_body_constant_force.so"
listing=$("$work/prefix/bin/granula" plugins --plugin-path "$work/build/plugins")
echo "$listing" | grep -q "example.body.constant_force"
# The installed executable still finds its own plugins beside itself.
echo "$listing" | grep -q "contact.hertz_mindlin"
# A run with the third-party plugin in the pipeline.
cat > "$work/scene.json" <<'JSON'
{
  "time": { "dt": 1e-5, "steps": 100 },
  "domain": { "min": [-1, -1, -1], "max": [1, 1, 1] },
  "output": { "interval": 5e-4 },
  "run": { "require_contact_law": false },
  "materials": [ { "name": "m", "density": 1000 } ],
  "species": [ { "name": "p", "material": "m", "radius": 0.01 } ],
  "particles": [ { "type": "fill", "species": "p", "count": 3, "arrangement": "lattice",
                   "region": { "type": "box", "min": [-0.2, -0.2, -0.2], "max": [0.2, 0.2, 0.2] } } ],
  "pipeline": [ { "plugin": "example.body.constant_force", "params": { "force": [0, 0, 1e-3] } } ]
}
JSON
GRANULA_PLUGIN_PATH="$work/build/plugins" "$work/prefix/bin/granula" run "$work/scene.json" --out "$work/out" --quiet
grep -q '"example.body.constant_force"' "$work/out/summary.json"
echo "template plugin built out of tree, listed and run"
