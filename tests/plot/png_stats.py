#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Decodes PNG files with matplotlib and prints, as one JSON object keyed by
file, what tells a drawn figure from a blank or empty one:

  width, height   pixels
  grey_std        standard deviation of the grey level (0 black .. 1 white);
                  0 for a blank page
  colored         fraction of pixels whose red, green and blue differ by more
                  than 0.1: the data (tab10 series, viridis/plasma maps); the
                  frame, ticks and text are black or grey and count nothing

    python3 png_stats.py FILE.png [FILE.png ...]

A file that cannot be decoded gets {"error": "..."}.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402


def stats(path):
    try:
        image = matplotlib.image.imread(path)
    except Exception as e:  # any decoding failure is the answer
        return {"error": f"{type(e).__name__}: {e}"}
    rgb = np.asarray(image, dtype=float)[..., :3]
    if rgb.max() > 1.0:
        rgb = rgb / 255.0
    grey = rgb.mean(axis=2)
    spread = rgb.max(axis=2) - rgb.min(axis=2)
    return {"width": int(rgb.shape[1]), "height": int(rgb.shape[0]), "grey_std": float(grey.std()),
            "colored": float((spread > 0.1).mean())}


if __name__ == "__main__":
    print(json.dumps({path: stats(path) for path in sys.argv[1:]}, indent=1))
