#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every study shipped in configs/studies/ validates: its file against the
study schema and every variant's config with `granula check` (--dry-run runs
nothing). A study that a config change broke fails here, not in a user's
hour-long run."""
import glob
import json
import os
import subprocess
import sys

granula = os.environ["GRANULA_EXECUTABLE"]
source = os.environ["GRANULA_SOURCE_DIR"]
scratch = os.environ["GRANULA_TEST_SCRATCH"]

studies = [p for p in sorted(glob.glob(os.path.join(source, "configs", "studies", "*.json")))
           if "variants" in json.load(open(p))]  # the rest are the studies' base scenes
failed = []
if len(studies) < 6:
    failed.append(f"expected the six shipped studies, found {len(studies)}: {studies}")
for path in studies:
    name = os.path.splitext(os.path.basename(path))[0]
    r = subprocess.run([granula, "study", path, "--dry-run", "--out", os.path.join(scratch, "shipped", name)],
                       capture_output=True, text=True)
    if r.returncode != 0 or "all valid" not in r.stdout + r.stderr:
        failed.append(f"{name}: exit {r.returncode}\n{r.stdout}{r.stderr}")
    else:
        print(f"{name}: valid")
for f in failed:
    print("FAILED", f, file=sys.stderr)
sys.exit(1 if failed else 0)
