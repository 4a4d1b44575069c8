# SPDX-License-Identifier: MIT
"""granula study's engine; tools/granula_study.py runs it (docs/study.md)."""
