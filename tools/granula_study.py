#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The engine of `granula study STUDY.json` (docs/study.md): runs the
variants of a study validated by granula, measures them, writes study.csv,
study.json and the charts. Its parts are the package granula_study/ beside
this file: spec (checks and variants), expr (the expression evaluator),
runner (what runs the variants), reuse, metrics, results and charts.

Run it through `granula study`, which validates the study file against its
schema and passes it here with --input."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from granula_study.engine import main  # noqa: E402

if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
