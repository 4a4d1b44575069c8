#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Figures of granula runs: what `granula plot OUT_DIR [OUT_DIR...]` draws.

    python3 tools/granula_plot.py [--out DIR] OUT_DIR [OUT_DIR...]

Reads the files `granula run` and its sensors write into each output folder
(the reading and labelling are granula_plot_data.py, beside this file) and
draws PNGs (150 dpi, matplotlib's headless Agg backend) into DIR (default
OUT_DIR/plots for one folder; required for several):

  timeseries_<group>.png  every column of timeseries.csv against time, one
                          panel per column, on pages by group: motion,
                          contacts, liquid, droplets, coating, forces, other
  speed_histogram.png     speed_histogram.csv (bin_low, bin_high, ...)
  film_thickness_cdf.png  film_thickness_cdf.csv ([requested_time,] time, h0,
                          cdf), a curve per (requested) time
  solid_fraction_rz.png   solid_fraction_rz.csv (r_low, r_high, z_low, z_high,
                          solid_fraction) as an (r, z) colour map
  contact_durations.png   durations of the ended contacts of contacts.csv
  snapshot[_<run>].png    particles_final.csv from above (x-y) and from the
                          side (r-z), coloured by speed

Several folders overlay on one chart per quantity, each labelled by its
folder's name; the snapshot is drawn once per folder. A figure whose input is
absent is skipped with a line on stdout. manifest.json in DIR lists the runs,
every figure with its panels and the series drawn in each, and what was
skipped. Exit status: 0, or 1 when a folder has no timeseries.csv, when
matplotlib is missing (on Debian: apt-get install python3-matplotlib) or when
a figure cannot be drawn.
"""
import argparse
import json
import math
import os
import sys
import textwrap

from granula_plot_data import (DIMENSIONS, GROUP_TITLES, GROUPS, Table, axis_label, display_scale, duration_bins,
                               find_file, format_time, group_of, merged_edges, pretty, read_walls, run_dt, run_labels,
                               safe_name, split_by_time, unit_of)

DPI = 150
SNAPSHOT_MAX_PARTICLES = 50000  # beyond this the snapshot draws a random sample


# --- drawing helpers -----------------------------------------------------------

def setup_matplotlib():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({
        "figure.dpi": DPI, "savefig.dpi": DPI, "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9,
        "axes.grid": True, "grid.alpha": 0.3, "legend.fontsize": 8, "legend.framealpha": 0.85,
        "axes.spines.top": False, "axes.spines.right": False, "figure.facecolor": "white",
    })
    return plt


class Plotter:
    def __init__(self, plt, runs, out_dir):
        self.plt = plt
        self.runs = runs  # [{"dir", "label"}]
        self.out_dir = out_dir
        self.figures = []
        self.skipped = []
        cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        self.colors = {r["label"]: cycle[k % len(cycle)] for k, r in enumerate(runs)}
        # Later runs dashed and thinner, so that a series hidden under an equal
        # one of another run still shows.
        dashes = ["-", "--", "-.", ":"]
        self.lines = {r["label"]: {"color": self.colors[r["label"]], "ls": dashes[k % len(dashes)],
                                   "lw": 2.0 if k == 0 else 1.6} for k, r in enumerate(runs)}
        self.several = len(runs) > 1

    def subtitle(self, labels=None):
        labels = labels if labels is not None else [r["label"] for r in self.runs]
        return ", ".join(labels)

    def save(self, fig, file_name, title, kind, panels):
        path = os.path.join(self.out_dir, file_name)
        fig.savefig(path, dpi=DPI)
        self.plt.close(fig)
        self.figures.append({"file": file_name, "title": title, "kind": kind, "panels": panels})
        print(f"wrote {path}", flush=True)

    def skip(self, figure, label, reason):
        self.skipped.append({"figure": figure, "run": label, "reason": reason})
        print(f"skipped {figure}" + (f" for {label}" if label else "") + f": {reason}", flush=True)

    def legend(self, ax, labels):
        """One legend for the page in its first panel (a run has one colour on
        every panel), when several runs share the page."""
        if len(labels) < 2:
            return
        handles = [self.plt.Line2D([], [], **self.lines[label]) for label in labels]
        ax.legend(handles, labels, loc="best")

    def grid(self, n, panel_w=4.2, panel_h=2.9):
        ncols = 1 if n == 1 else 2 if n <= 4 else 3
        nrows = math.ceil(n / ncols)
        fig, axes = self.plt.subplots(nrows, ncols, figsize=(panel_w * ncols, panel_h * nrows + 0.5), squeeze=False,
                                      layout="constrained")
        flat = [ax for row in axes for ax in row]
        for ax in flat[n:]:
            ax.set_visible(False)
        return fig, flat[:n]

    # -- timeseries.csv --------------------------------------------------------
    def timeseries(self, tables):
        columns = []
        for label, table in tables:
            for name in table.names:
                if name != "time" and name not in columns:
                    columns.append(name)
        all_times = [t for _, table in tables if table.has("time") for t in table.floats("time")]
        t_factor, t_unit = display_scale("s", all_times)
        pages = {}
        for name in columns:
            pages.setdefault(group_of(name), []).append(name)
        order = [key for key, _, _ in GROUPS]
        for key in sorted(pages, key=order.index):
            names = pages[key]
            known = next(c for k, _, c in GROUPS if k == key)
            names.sort(key=lambda n: known.index(n) if n in known else len(known))
            fig, axes = self.grid(len(names))
            panels = []
            page_labels = []
            for ax, name in zip(axes, names):
                unit = unit_of(name)
                # Each panel in the prefix that puts its values between 1 and 1000:
                # a page's quantities span many decades (liquid on particles and dried).
                factor, shown = display_scale(
                    unit, [v for _, table in tables if name in table.columns for v in table.floats(name)])
                series = []
                for label, table in tables:
                    if name not in table.columns or not table.has("time"):
                        continue
                    t = [x * t_factor for x in table.floats("time")]
                    y = [v * factor for v in table.floats(name)]
                    if not any(math.isfinite(v) for v in y):
                        continue
                    ax.plot(t, y, label=label, marker="o" if len(t) <= 25 else None, ms=3, **self.lines[label])
                    series.append(label)
                    if label not in page_labels:
                        page_labels.append(label)
                ax.set_title(pretty(name))
                ax.set_xlabel(axis_label("time", t_unit))
                ax.set_ylabel("time steps" if name == "step" else axis_label(DIMENSIONS.get(unit, "value"), shown))
                if unit == "1":
                    ax.yaxis.get_major_locator().set_params(integer=True)
                drawn = [v for _, table in tables if name in table.columns for v in table.floats(name)]
                note = ("no finite values" if not series else
                        "zero throughout" if all(v == 0 for v in drawn if math.isfinite(v)) else None)
                if note:
                    ax.text(0.5, 0.62, note, transform=ax.transAxes, ha="center", va="center", color="0.45")
                    if unit == "1":
                        ax.set_ylim(-0.1, 1.0)  # whole counts, not +-0.04
                panels.append({"quantity": name, "unit": unit, "series": series})
            title = f"{GROUP_TITLES[key]}: timeseries.csv"
            fig.suptitle(f"{title} — {self.subtitle(page_labels or None)}", x=0.02, ha="left", fontsize=11)
            self.legend(axes[0], page_labels)
            self.save(fig, f"timeseries_{key}.png", title, "timeseries", panels)

    # -- speed_histogram.csv ----------------------------------------------------
    def speed_histogram(self):
        found = []
        for run in self.runs:
            path = find_file(run["dir"], "speed_histogram.csv")
            if not path:
                self.skip("speed_histogram", run["label"], "no speed_histogram.csv")
                continue
            table = Table(path)
            if not table.has("bin_low", "bin_high") or len(table) == 0:
                self.skip("speed_histogram", run["label"], f"{path} has no bin_low, bin_high rows")
                continue
            found.append((run["label"], table))
        if not found:
            return
        y_name = next((n for n in ("probability_density", "fraction", "count") if all(t.has(n) for _, t in found)),
                      None)
        if y_name is None:
            self.skip("speed_histogram", "", "no common probability_density, fraction or count column")
            return
        y_labels = {"probability_density": "probability density [s/m]", "fraction": "fraction of particles",
                    "count": "particles"}
        fig, ax = self.plt.subplots(figsize=(6.4, 4.0), layout="constrained")
        series = []
        cmap = self.plt.get_cmap("viridis")
        for label, table in found:
            groups = split_by_time(table)
            if len(groups) > 6:  # a few evenly spaced times, the last included
                picks = sorted({round(k * (len(groups) - 1) / 5) for k in range(6)})
                groups = [groups[k] for k in picks]
            for k, (time, rows) in enumerate(groups):
                # The overflow row [e_n, inf) has no width to draw: its share goes
                # into the legend.
                over = [i for i in rows if not math.isfinite(table.floats("bin_high")[i])]
                rows = [i for i in rows if math.isfinite(table.floats("bin_low")[i])
                        and math.isfinite(table.floats("bin_high")[i])]
                if not rows:
                    continue
                lo = [table.floats("bin_low")[i] for i in rows]
                hi = [table.floats("bin_high")[i] for i in rows]
                y = [table.floats(y_name)[i] for i in rows]
                name = label if time is None else f"{label}, t = {format_time(time)}"
                if over and table.has("fraction"):
                    share = sum(table.floats("fraction")[i] for i in over)
                    if share > 0:
                        name += f" ({share:.1%} ≥ {table.floats('bin_low')[over[0]]:g} m/s)"
                one_curve = time is None or len(groups) == 1
                color = self.colors[label] if one_curve or self.several else time_color(cmap, k, len(groups))
                style = "-" if not self.several or k == len(groups) - 1 else ":"
                if len(found) == 1 and one_curve:
                    ax.stairs(y, lo + [hi[-1]], fill=True, alpha=0.3, color=color)
                ax.stairs(y, lo + [hi[-1]], lw=1.6, color=color, ls=style, label=name)
                series.append(name)
        ax.set_xlabel("speed [m/s]")
        ax.set_ylabel(y_labels[y_name])
        fig.suptitle(f"Particle speeds: speed_histogram.csv — {self.subtitle([l for l, _ in found])}", x=0.02,
                     ha="left", fontsize=11)
        note = next((c for _, t in found for c in t.comments if c), "") if len(found) == 1 else ""
        if note:
            ax.set_title(textwrap.fill(textwrap.shorten(note, 260, placeholder=" ..."), 130), fontsize=7,
                         color="0.35")
        ax.set_ylim(bottom=0)
        if len(series) > 1 or any("≥" in n for n in series):
            ax.legend()
        self.save(fig, "speed_histogram.png", "Particle speeds: speed_histogram.csv", "histogram",
                  [{"quantity": "speed", "unit": "m/s", "series": series}])

    # -- film_thickness_cdf.csv -------------------------------------------------
    def film_cdf(self):
        found = []
        for run in self.runs:
            path = find_file(run["dir"], "film_thickness_cdf.csv")
            if not path:
                self.skip("film_thickness_cdf", run["label"], "no film_thickness_cdf.csv")
                continue
            table = Table(path)
            h_name = table.first_of("h0", "film_thickness", "thickness", "h")
            c_name = table.first_of("cdf", "fraction", "cumulative_fraction")
            if h_name is None or c_name is None or len(table) == 0:
                self.skip("film_thickness_cdf", run["label"], f"{path} has no h0 and cdf columns")
                continue
            found.append((run["label"], table, h_name, c_name))
        if not found:
            return
        h_all = [v for _, t, h, _ in found for v in t.floats(h)]
        factor, shown = display_scale("m", h_all)
        fig, axes = self.grid(len(found), panel_w=5.0, panel_h=3.6)
        panels = []
        cmap = self.plt.get_cmap("viridis")
        for ax, (label, table, h_name, c_name) in zip(axes, found):
            # A block per requested time (sensor.film_distribution); `time` is
            # the output time that sampled it.
            by = "requested_time" if table.has("requested_time") else "time"
            groups = split_by_time(table, by)
            series = []
            for k, (time, rows) in enumerate(groups):
                h = [table.floats(h_name)[i] * factor for i in rows]
                c = [table.floats(c_name)[i] for i in rows]
                pairs = sorted((a, b) for a, b in zip(h, c) if math.isfinite(a) and math.isfinite(b))
                if not pairs:
                    continue
                color = (self.colors[label] if len(groups) == 1 else time_color(cmap, k, len(groups))
                         if len(groups) <= 12 else time_value_color(cmap, time, groups))
                name = "final" if time is None else f"t = {format_time(time)}"
                if by == "requested_time" and table.has("time"):
                    sampled = table.floats("time")[rows[0]]
                    if math.isfinite(sampled) and abs(sampled - time) > 1e-9 * max(abs(time), 1e-300):
                        name += f" (sampled at {format_time(sampled)})"
                # The empirical CDF: 0 below the thinnest film, then a step at each value.
                pairs.insert(0, (pairs[0][0], 0.0))
                # Earlier times wider: a curve equal to a later one still shows beneath it.
                ax.step([a for a, _ in pairs], [b for _, b in pairs], where="post", color=color, label=name,
                        lw=1.3 + 2.0 * (len(groups) - 1 - k) / max(1, len(groups) - 1) if len(groups) <= 12 else 1.2)
                series.append(name)
            ax.set_xlabel(axis_label("film thickness h0", shown))
            ax.set_ylabel("fraction of particles ≤ h0")
            ax.set_ylim(-0.02, 1.02)
            ax.set_title(label)
            if 1 < len(series) <= 12:
                ax.legend(loc="best")
            elif len(series) > 12:
                add_time_colorbar(self.plt, fig, ax, cmap, groups)
            panels.append({"quantity": "film_thickness_cdf", "unit": "m", "run": label, "series": series})
        fig.suptitle("Film thickness distribution: film_thickness_cdf.csv", x=0.02, ha="left", fontsize=11)
        self.save(fig, "film_thickness_cdf.png", "Film thickness distribution: film_thickness_cdf.csv", "cdf", panels)

    # -- solid_fraction_rz.csv --------------------------------------------------
    def solid_fraction(self):
        import numpy as np
        found = []
        for run in self.runs:
            path = find_file(run["dir"], "solid_fraction_rz.csv")
            if not path:
                self.skip("solid_fraction_rz", run["label"], "no solid_fraction_rz.csv")
                continue
            table = Table(path)
            if not table.has("r_low", "r_high", "z_low", "z_high", "solid_fraction") or len(table) == 0:
                self.skip("solid_fraction_rz", run["label"],
                          f"{path} lacks r_low, r_high, z_low, z_high, solid_fraction rows")
                continue
            groups = split_by_time(table)
            time, rows = groups[-1]  # the last time written
            found.append((run["label"], table, rows, time))
        if not found:
            return
        fig, axes = self.grid(len(found), panel_w=4.6, panel_h=4.4)
        panels = []
        maps = []
        for ax, (label, table, rows, time) in zip(axes, found):
            cols = {n: [table.floats(n)[i] for i in rows] for n in ("r_low", "r_high", "z_low", "z_high",
                                                                     "solid_fraction")}
            r_edges = merged_edges(cols["r_low"] + cols["r_high"])
            z_edges = merged_edges(cols["z_low"] + cols["z_high"])
            grid = np.full((max(1, len(z_edges) - 1), max(1, len(r_edges) - 1)), np.nan)
            for rl, zl, phi in zip(cols["r_low"], cols["z_low"], cols["solid_fraction"]):
                i = min(int(np.argmin(np.abs(z_edges - zl))), grid.shape[0] - 1)
                k = min(int(np.argmin(np.abs(r_edges - rl))), grid.shape[1] - 1)
                grid[i, k] = phi
            maps.append((ax, label, time, r_edges * 1e3, z_edges * 1e3, grid))
        vmax = max(float(np.nanmax(m[5])) if np.isfinite(m[5]).any() else 0.0 for m in maps)
        vmax = max(vmax, 1e-6)
        mesh = None
        for ax, label, time, r_mm, z_mm, grid in maps:
            ax.grid(False)
            mesh = ax.pcolormesh(r_mm, z_mm, np.ma.masked_invalid(grid), cmap="viridis", vmin=0.0, vmax=vmax,
                                 shading="flat")
            ax.set_aspect("equal")
            ax.set_xlabel("r [mm]")
            ax.set_ylabel("z [mm]")
            ax.set_title(label if time is None else f"{label}, t = {format_time(time)}")
            panels.append({"quantity": "solid_fraction", "unit": "1", "run": label, "series": [label]})
        fig.colorbar(mesh, ax=axes, label="solid fraction [-]", shrink=0.9)
        fig.suptitle("Solid fraction over (r, z): solid_fraction_rz.csv", x=0.02, ha="left", fontsize=11)
        self.save(fig, "solid_fraction_rz.png", "Solid fraction over (r, z): solid_fraction_rz.csv", "map", panels)

    # -- contacts.csv -----------------------------------------------------------
    def contact_durations(self):
        import numpy as np
        found = []
        for run in self.runs:
            path = os.path.join(run["dir"], "contacts.csv")
            if not os.path.isfile(path):
                self.skip("contact_durations", run["label"], "no contacts.csv (the run's contact log is off)")
                continue
            table = Table(path)
            if not table.has("duration") or len(table) == 0:
                self.skip("contact_durations", run["label"], "contacts.csv has no ended contacts")
                continue
            partner = table.text("partner") if table.has("partner") else ["particle"] * len(table)
            d = table.floats("duration")
            by = {}
            for p, v in zip(partner, d):
                if math.isfinite(v) and v > 0:
                    by.setdefault(p, []).append(v)
            if not by:
                self.skip("contact_durations", run["label"], "contacts.csv has no positive durations")
                continue
            found.append((run["label"], by))
        if not found:
            return
        kinds = [k for k in ("particle", "wall") if any(k in by for _, by in found)]
        kinds += sorted({k for _, by in found for k in by} - set(kinds))
        all_d = [v for _, by in found for vs in by.values() for v in vs]
        factor, shown = display_scale("s", all_d)
        dts = [r["dt"] * factor for r in self.runs if r.get("dt")]
        fig, axes = self.grid(len(kinds), panel_w=4.8, panel_h=3.4)
        panels = []
        names = {"particle": "particle-particle", "wall": "particle-wall"}
        for ax, kind in zip(axes, kinds):
            # Bins per panel: wall contacts may last much longer than pair contacts.
            kind_d = [v * factor for _, by in found for v in by.get(kind, [])]
            lo, hi = min(kind_d), max(kind_d)
            edges = duration_bins(lo, hi, dts)
            log = edges is None
            if log:
                edges = np.geomspace(lo, hi * 1.0001, 31)
            series = []
            for label, by in found:
                if kind not in by:
                    continue
                values = np.array(by[kind]) * factor
                counts, _ = np.histogram(values, bins=edges)
                if len(found) == 1:
                    ax.stairs(counts, edges, fill=True, alpha=0.35, color=self.colors[label])
                ax.stairs(counts, edges, label=f"{label} ({len(values)})", **self.lines[label])
                series.append(label)
            if log:
                ax.set_xscale("log")
            ax.set_xlabel(axis_label("contact duration", shown))
            ax.set_ylabel("contacts")
            ax.set_title(f"{names.get(kind, kind)} contacts")
            ax.legend()
            panels.append({"quantity": f"duration_{kind}", "unit": "s", "series": series})
        fig.suptitle(f"Contact durations: contacts.csv — {self.subtitle([l for l, _ in found])}", x=0.02, ha="left",
                     fontsize=11)
        self.save(fig, "contact_durations.png", "Contact durations: contacts.csv", "histogram", panels)

    # -- particles_final.csv ----------------------------------------------------
    def snapshots(self):
        import numpy as np
        from matplotlib.collections import EllipseCollection
        for run in self.runs:
            label = run["label"]
            file_name = f"snapshot_{safe_name(label)}.png" if self.several else "snapshot.png"
            path = os.path.join(run["dir"], "particles_final.csv")
            if not os.path.isfile(path):
                self.skip("snapshot", label, "no particles_final.csv")
                continue
            table = Table(path)
            needed = ("x", "y", "z", "vx", "vy", "vz")
            if not table.has(*needed) or len(table) == 0:
                self.skip("snapshot", label, "particles_final.csv has no particles")
                continue
            x, y, z, vx, vy, vz = (np.array(table.floats(n)) for n in needed)
            radius = np.array(table.floats("radius")) if table.has("radius") else np.full(len(x), np.nan)
            if not np.isfinite(radius).any():
                radius = np.full(len(x), 0.005 * max(np.ptp(x), np.ptp(y), np.ptp(z), 1e-6))
            n_total = len(x)
            if n_total > SNAPSHOT_MAX_PARTICLES:
                keep = np.sort(np.random.default_rng(0).choice(n_total, SNAPSHOT_MAX_PARTICLES, replace=False))
                x, y, z, vx, vy, vz, radius = (a[keep] for a in (x, y, z, vx, vy, vz, radius))
            speed = np.sqrt(vx * vx + vy * vy + vz * vz)
            r = np.sqrt(x * x + y * y)
            vmax = float(np.nanmax(speed)) if np.isfinite(speed).any() and np.nanmax(speed) > 0 else 1.0
            fig, (top, side) = self.plt.subplots(1, 2, figsize=(11.0, 5.2), layout="constrained")
            norm = self.plt.Normalize(0.0, vmax)
            # Top view: the highest particles drawn last; side view: those nearest
            # the viewer (smallest |y|, the x-z plane) last.
            views = ((top, x, y, np.argsort(z, kind="stable")), (side, r, z, np.argsort(-np.abs(y), kind="stable")))
            circles = None
            for ax, h, v, order in views:
                d = 2e3 * radius[order]
                circles = EllipseCollection(d, d, np.zeros(len(d)), units="xy",
                                            offsets=np.column_stack([h[order] * 1e3, v[order] * 1e3]),
                                            offset_transform=ax.transData, cmap="plasma", norm=norm,
                                            edgecolors="none")
                circles.set_array(speed[order])
                ax.add_collection(circles)
            pad = 1e3 * float(np.nanmax(radius))
            box = {"top": [np.nanmin(x) * 1e3 - pad, np.nanmax(x) * 1e3 + pad, np.nanmin(y) * 1e3 - pad,
                           np.nanmax(y) * 1e3 + pad],
                   "side": [0.0, np.nanmax(r) * 1e3 + pad, np.nanmin(z) * 1e3 - pad, np.nanmax(z) * 1e3 + pad]}
            draw_walls(self.plt, top, side, read_walls(run["dir"]), box)
            for ax, key in ((top, "top"), (side, "side")):
                x0, x1, y0, y1 = box[key]
                margin = 0.03 * max(x1 - x0, y1 - y0)
                ax.set_xlim(x0 - margin, x1 + margin)
                ax.set_ylim(y0 - margin, y1 + margin)
                ax.set_aspect("equal")
                ax.grid(alpha=0.2)
            top.set_xlabel("x [mm]")
            top.set_ylabel("y [mm]")
            top.set_title("top view (x-y)")
            side.set_xlabel("r = √(x² + y²) [mm]")
            side.set_ylabel("z [mm]")
            side.set_title("side view (r-z)")
            fig.colorbar(circles, ax=[top, side], label="speed [m/s]", shrink=0.9)
            shown = f"{len(x)} of {n_total}" if len(x) < n_total else f"{n_total}"
            title = f"Particles at the end of the run: {label} ({shown} particles)"
            fig.suptitle(title, x=0.02, ha="left", fontsize=11)
            self.save(fig, file_name, title, "snapshot", [{"quantity": "speed", "unit": "m/s", "series": [label]}])


def time_color(cmap, k, n):
    """The k-th of n times on a colour map, without its palest end."""
    return cmap(0.05 + 0.8 * k / max(1, n - 1))


def add_time_colorbar(plt, fig, ax, cmap, groups):
    """A colour bar of time for many curves coloured by time_value_color."""
    times = [t for t, _ in groups]
    factor, shown = display_scale("s", times)
    mappable = plt.cm.ScalarMappable(cmap=truncated(cmap), norm=plt.Normalize(min(times) * factor,
                                                                           max(times) * factor))
    fig.colorbar(mappable, ax=ax, label=f"time [{shown}]")


def truncated(cmap):
    from matplotlib.colors import ListedColormap
    return ListedColormap([cmap(0.05 + 0.8 * k / 255) for k in range(256)])


def time_value_color(cmap, t, groups):
    times = [g for g, _ in groups]
    span = max(times) - min(times)
    return truncated(cmap)((t - min(times)) / span if span > 0 else 0.0)


def is_vertical(v):
    return isinstance(v, list) and len(v) == 3 and abs(v[0]) < 1e-12 and abs(v[1]) < 1e-12 and v[2] != 0


def draw_walls(plt, top, side, walls, box):
    """Dashed outlines of the vertical cylinders and horizontal discs on the z
    axis (the rotor and chamber of the rotor scenes); `box` ([x0, x1, y0, y1] in
    mm per view) grows to hold them."""
    style = dict(color="0.4", lw=1.0, ls="--", zorder=0)

    def grow(key, x0, x1, y0, y1):
        b = box[key]
        box[key] = [min(b[0], x0), max(b[1], x1), min(b[2], y0), max(b[3], y1)]

    for w in walls:
        kind = w.get("type")
        try:
            if kind == "cylinder" and is_vertical(w["axis"]) and w["base"][0] == 0 and w["base"][1] == 0:
                R = w["radius"] * 1e3
                z0 = w["base"][2] * 1e3
                z1 = z0 + w["length"] * 1e3 * (1 if w["axis"][2] > 0 else -1)
                # Only what is near the particles: a tall chamber is cut at the box.
                z_lo, z_hi = max(min(z0, z1), box["side"][2]), min(max(z0, z1), box["side"][3])
                top.add_patch(plt.Circle((0, 0), R, fill=False, **style))
                side.plot([R, R], [z_lo, z_hi], **style)
                side.text(R, z_hi, f" {w.get('name', 'cylinder')}", rotation=90, va="top", ha="left", fontsize=7,
                          color="0.4")
                grow("top", -R, R, -R, R)
                grow("side", 0, R, z_lo, z_hi)
            elif kind == "disc" and is_vertical(w["normal"]) and w["center"][0] == 0 and w["center"][1] == 0:
                R = w["radius"] * 1e3
                zc = w["center"][2] * 1e3
                top.add_patch(plt.Circle((0, 0), R, fill=False, **style))
                side.plot([0, R], [zc, zc], **style)
                side.text(0.02 * R, zc, w.get("name", "disc"), va="bottom", ha="left", fontsize=7, color="0.4")
                grow("top", -R, R, -R, R)
                grow("side", 0, R, zc, zc)
        except (KeyError, TypeError, IndexError):
            continue


def main(argv):
    parser = argparse.ArgumentParser(description="PNG figures of granula run output folders.")
    parser.add_argument("runs", nargs="+", metavar="OUT_DIR", help="output folder of `granula run`")
    parser.add_argument("--out", help="folder for the figures (default OUT_DIR/plots for one folder)")
    args = parser.parse_args(argv)
    if args.out is None and len(args.runs) > 1:
        parser.error("several OUT_DIRs need --out DIR")
    out_dir = args.out if args.out is not None else os.path.join(args.runs[0], "plots")

    problems = []
    for d in args.runs:
        if not os.path.isdir(d):
            problems.append(f"{d}: no such folder")
        elif not os.path.isfile(os.path.join(d, "timeseries.csv")):
            problems.append(f"{d}: no timeseries.csv; not the output folder of `granula run`?")
    if problems:
        for p in problems:
            print(f"error: {p}", file=sys.stderr)
        return 1
    try:
        plt = setup_matplotlib()
    except ImportError as e:
        print(f"error: matplotlib is missing ({e}); on Debian: sudo apt-get install python3-matplotlib",
              file=sys.stderr)
        return 1

    os.makedirs(out_dir, exist_ok=True)
    labels = run_labels(args.runs)
    runs = [{"dir": d, "label": label, "dt": run_dt(d)} for d, label in zip(args.runs, labels)]
    plotter = Plotter(plt, runs, out_dir)
    tables = []
    for run in runs:
        table = Table(os.path.join(run["dir"], "timeseries.csv"))
        if len(table) == 0:
            plotter.skip("timeseries", run["label"], "timeseries.csv has no rows")
        else:
            tables.append((run["label"], table))
    failed = []
    steps = [("timeseries", lambda: plotter.timeseries(tables) if tables else None),
             ("speed_histogram", plotter.speed_histogram), ("film_thickness_cdf", plotter.film_cdf),
             ("solid_fraction_rz", plotter.solid_fraction), ("contact_durations", plotter.contact_durations),
             ("snapshot", plotter.snapshots)]
    for name, step in steps:
        try:
            step()
        except Exception as e:  # one broken input must not cost the other figures
            failed.append(name)
            print(f"error: {name}: {type(e).__name__}: {e}", file=sys.stderr)
    manifest = {"runs": runs, "figures": plotter.figures, "skipped": plotter.skipped, "failed": failed}
    manifest_path = os.path.join(out_dir, "manifest.json")
    with open(manifest_path, "w") as f:
        json.dump(manifest, f, indent=2)
        f.write("\n")
    print(f"wrote {manifest_path}")
    print(f"{len(plotter.figures)} figures in {out_dir}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
