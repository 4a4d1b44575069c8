#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""What tools/granula_plot.py reads and how it labels it, without matplotlib:
the groups and SI units of timeseries.csv's columns, display prefixes, a
tolerant CSV reader (`#` comment lines, text and numbers, blank lines), where a
sensor's file lies in an output folder, run labels, time blocks, cell edges and
the run's resolved config (time step, walls). Installed beside granula_plot.py.
"""
import csv
import json
import math
import os
import re

# Columns of timeseries.csv by page, in the order drawn. A column not named here
# is placed by its name (see group_of); every column appears on some page.
GROUPS = [
    ("motion", "Motion", ["kinetic_energy", "rotational_energy", "mean_speed", "n_particles", "particles_lost"]),
    ("contacts", "Contacts", ["n_contacts", "mean_contact_force", "n_wall_contacts", "mean_wall_contact_force"]),
    ("liquid", "Liquid", ["liquid_on_particles", "liquid_in_bridges", "liquid_on_walls", "liquid_injected",
                          "liquid_in_flight", "liquid_lost", "liquid_dried", "liquid_initial", "n_bridges",
                          "bridges_formed", "bridges_ruptured"]),
    ("droplets", "Droplets", ["n_droplets", "droplet_hits_particles", "droplet_hits_walls", "droplets_lost",
                              "spray_zone_particles"]),
    ("coating", "Coating", ["mean_film_thickness", "mean_dry_layer_thickness"]),
    ("forces", "Liquid and gas forces", ["mean_capillary_force", "mean_viscous_force", "mean_drag_force"]),
    ("other", "Other", ["step", "gas_samples_clamped"]),
]
GROUP_TITLES = {key: title for key, title, _ in GROUPS}

# SI units of the known observables ("1": a count).
UNITS = {
    "step": "1", "n_particles": "1", "particles_lost": "1", "kinetic_energy": "J", "rotational_energy": "J",
    "mean_speed": "m/s", "mean_contact_force": "N", "n_contacts": "1", "n_wall_contacts": "1",
    "mean_wall_contact_force": "N", "particles_in_contact": "1", "n_bridges": "1", "bridges_formed": "1",
    "bridges_ruptured": "1", "mean_film_thickness": "m", "mean_dry_layer_thickness": "m",
    "mean_capillary_force": "N", "mean_viscous_force": "N", "mean_drag_force": "N", "n_droplets": "1",
    "droplet_hits_particles": "1", "droplet_hits_walls": "1", "droplets_lost": "1", "spray_zone_particles": "1",
    "gas_samples_clamped": "1",
}
# What a unit measures, for axis labels.
DIMENSIONS = {"J": "energy", "N": "force", "m/s": "speed", "m": "thickness", "m^3": "volume", "1": "count",
              "s": "time", "": "value"}
PREFIXES = [("G", 1e9), ("M", 1e6), ("k", 1e3), ("", 1.0), ("m", 1e-3), ("µ", 1e-6), ("n", 1e-9), ("p", 1e-12)]
# Liquid volumes in litres: 1 µL = 1 mm³, 1 pL = 1000 µm³ (a droplet of 12 µm).
VOLUME_UNITS = [("m³", 1.0), ("L", 1e-3), ("mL", 1e-6), ("µL", 1e-9), ("nL", 1e-12), ("pL", 1e-15), ("fL", 1e-18)]


def group_of(name):
    for key, _, columns in GROUPS:
        if name in columns:
            return key
    if name.startswith("liquid_") or "bridge" in name:
        return "liquid"
    if "droplet" in name or "spray" in name:
        return "droplets"
    if "film" in name or "dry_layer" in name or "coating" in name:
        return "coating"
    if "contact" in name:
        return "contacts"
    if "force" in name:
        return "forces"
    if "energy" in name or "speed" in name:
        return "motion"
    return "other"


def unit_of(name):
    if name in UNITS:
        return UNITS[name]
    if name.startswith("liquid_") or name.endswith("_volume"):
        return "m^3"
    if "force" in name:
        return "N"
    if "energy" in name:
        return "J"
    if "speed" in name or "velocity" in name:
        return "m/s"
    if "thickness" in name or name.endswith("_length"):
        return "m"
    if name.startswith("n_") or name.endswith("_count"):
        return "1"
    return ""


def display_scale(unit, values):
    """(factor, shown unit): values * factor are printed in `shown unit`, chosen
    so that the largest magnitude lies between 1 and 1000 where a prefix exists."""
    finite = [abs(v) for v in values if math.isfinite(v) and v != 0.0]
    peak = max(finite) if finite else 1.0
    if unit == "m^3":
        for shown, size in VOLUME_UNITS:
            if peak >= size:
                return 1.0 / size, shown
        return 1.0 / VOLUME_UNITS[-1][1], VOLUME_UNITS[-1][0]
    if unit in ("J", "N", "m/s", "m", "s"):
        base, suffix = (unit, "") if unit != "m/s" else ("m", "/s")
        for prefix, size in PREFIXES:
            if peak >= size:
                return 1.0 / size, prefix + base + suffix
        prefix, size = PREFIXES[-1]
        return 1.0 / size, prefix + base + suffix
    return 1.0, ("" if unit == "1" else unit)


def pretty(name):
    return name.replace("_", " ")


def axis_label(name_or_dimension, shown_unit):
    return f"{name_or_dimension} [{shown_unit}]" if shown_unit else name_or_dimension


# --- reading -------------------------------------------------------------------

class Table:
    """A CSV file as columns: floats where a value parses, else the text."""

    def __init__(self, path):
        self.path = path
        self.comments = []
        self._floats = {}
        with open(path, newline="") as f:
            lines = []
            for line in f:
                stripped = line.strip()
                if not stripped:
                    continue
                if stripped.startswith("#"):
                    self.comments.append(stripped.lstrip("#").strip())
                    continue
                lines.append(line)
        rows = list(csv.reader(lines))
        if not rows:
            raise ValueError(f"{path}: no header row")
        self.names = [n.strip() for n in rows[0]]
        self.rows = [r for r in rows[1:] if any(c.strip() for c in r)]
        self.columns = {}
        for k, name in enumerate(self.names):
            self.columns[name] = [(r[k].strip() if k < len(r) else "") for r in self.rows]

    def __len__(self):
        return len(self.rows)

    def has(self, *names):
        return all(n in self.columns for n in names)

    def first_of(self, *names):
        for n in names:
            if n in self.columns:
                return n
        return None

    def floats(self, name):
        """The column as floats (NaN where a value does not parse), computed once."""
        if name not in self._floats:
            out = []
            for text in self.columns[name]:
                try:
                    out.append(float(text))
                except ValueError:
                    out.append(math.nan)
            self._floats[name] = out
        return self._floats[name]

    def text(self, name):
        return self.columns[name]


def find_file(run_dir, name):
    """OUT_DIR/name, else the first OUT_DIR/<folder>/name (a sensor may write
    into a folder of its own)."""
    direct = os.path.join(run_dir, name)
    if os.path.isfile(direct):
        return direct
    try:
        entries = sorted(os.listdir(run_dir))
    except OSError:
        return None
    for entry in entries:
        nested = os.path.join(run_dir, entry, name)
        if entry != "plots" and os.path.isfile(nested):
            return nested
    return None


def run_labels(dirs):
    """Folder names, with as many parent folders as needed to tell them apart."""
    parts = [os.path.normpath(os.path.abspath(d)).split(os.sep) for d in dirs]
    depth = 1
    while True:
        labels = [os.sep.join(p[-depth:]) for p in parts]
        if len(set(labels)) == len(labels) or depth >= max(len(p) for p in parts):
            return labels
        depth += 1


def safe_name(label):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", label).strip("_") or "run"


def merged_edges(values):
    """The distinct cell edges among `values` (numpy array, sorted): values
    closer than 1e-9 of the span are one edge (0.1 + 0.2 is 0.3)."""
    import numpy as np
    v = np.sort(np.array([x for x in values if math.isfinite(x)]))
    if len(v) == 0:
        return np.array([0.0, 1.0])
    tol = 1e-9 * max(v[-1] - v[0], abs(v[-1]), 1e-300)
    edges = [v[0]]
    for x in v[1:]:
        if x - edges[-1] > tol:
            edges.append(x)
    return np.array(edges if len(edges) > 1 else [edges[0], edges[0] + 1.0])


def duration_bins(lo, hi, dts):
    """Linear bin edges for contact durations in [lo, hi], or None where they
    span more than a factor 20 (then log bins). A duration is a whole number of
    time steps, so with the runs' common dt every bin holds the same number of
    possible values: its width is a multiple of dt and its edges lie halfway
    between multiples."""
    import numpy as np
    if hi > 20 * lo:
        return None
    dt = dts[0] if dts and all(abs(d - dts[0]) <= 1e-9 * dts[0] for d in dts) else None
    if not dt:
        return np.linspace(lo, hi * 1.0001 + 1e-12, 31)
    width = dt * max(1, math.ceil((hi - lo) / (30 * dt)))
    start = (round(lo / dt) - 0.5) * dt
    n = max(1, math.ceil((hi - start) / width + 1e-9))
    return start + width * np.arange(n + 1)


def split_by_time(table, column="time"):
    """[(time or None, row indices)] by increasing time: one group per value of
    the column, or one group of all rows without it."""
    if not table.has(column):
        return [(None, list(range(len(table))))]
    groups = {}
    for k, t in enumerate(table.floats(column)):
        groups.setdefault(t, []).append(k)
    return sorted(groups.items(), key=lambda item: item[0])


def format_time(t):
    if t == 0:
        return "0 s"
    factor, shown = display_scale("s", [t])
    return f"{t * factor:.4g} {shown}"


def resolved_config(run_dir):
    try:
        with open(os.path.join(run_dir, "resolved_config.json")) as f:
            doc = json.load(f)
        return doc if isinstance(doc, dict) else {}
    except (OSError, ValueError):
        return {}


def run_dt(run_dir):
    dt = resolved_config(run_dir).get("time", {}).get("dt")
    return float(dt) if isinstance(dt, (int, float)) and dt > 0 else None


def read_walls(run_dir):
    """The walls of resolved_config.json (none if it is absent)."""
    walls = resolved_config(run_dir).get("walls", [])
    return [w for w in walls if isinstance(w, dict)] if isinstance(walls, list) else []
