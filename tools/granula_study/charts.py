# SPDX-License-Identifier: MIT
"""The study's PNG charts (matplotlib, headless Agg backend):

  pareto         each metric's error against wall time, the Pareto front
                 (no other variant both faster and more accurate) marked and
                 connected, unstable and failed variants in a strip on top
  sweep          each metric's value (the reference as a line) and error
                 against one setting, one series per combination of the
                 other settings, unstable and failed points marked
  stability_map  a cell per (x, y) pair of settings coloured by status, the
                 completed ones shaded by a metric's error; a panel per value
                 of a third setting
  bars           per variant: each metric's error (or value) and wall time
"""
import math
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from .results import pareto_front  # noqa: E402
from .spec import format_value  # noqa: E402

DPI = 150
STATUS_STYLE = {
    "completed": {"color": "tab:blue", "marker": "o"},
    "unstable": {"color": "tab:red", "marker": "X"},
    "failed": {"color": "dimgray", "marker": "x"},
}
MAP_COLORS = {"completed": "#4daf4a", "unstable": "#e41a1c", "failed": "#999999", "missing": "#ffffff"}
# Units of settings whose pointer ends in one of these keys (a grid axis may give its own "unit").
KNOWN_UNITS = {"dt": "s", "duration": "s", "youngs_modulus": "Pa", "viscosity": "Pa s", "density": "kg/m3",
               "radius": "m", "surface_tension": "N/m", "rpm": "1/min"}
LABEL_LIMIT = 25  # above this many points, only the Pareto front is labelled
STRIP_LABEL_LIMIT = 3  # above this many unstable and failed variants, they are counted, not labelled


def draw(chart, study, rows, path):
    kind = chart["type"]
    fig = {"pareto": pareto, "sweep": sweep, "stability_map": stability_map, "bars": bars}[kind](chart, study, rows)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


# -- labels -----------------------------------------------------------------
def setting_unit(study, name):
    for axis in study.doc.get("variants", {}).get("grid", []):
        if axis["name"] == name:
            if "unit" in axis:
                return axis["unit"]
            return KNOWN_UNITS.get(axis["pointer"].rsplit("/", 1)[-1], "")
    return KNOWN_UNITS.get(name, "")


def with_unit(text, unit):
    return f"{text} [{unit}]" if unit else text


def value_label(metric):
    return with_unit(metric.label, metric.unit)


def error_label(metric):
    kind = metric.error_kind
    if kind == "distance":
        d = metric.spec.get("distance", "ks")
        return f"{'KS distance' if d == 'ks' else 'Wasserstein distance / ref. mean'} of {metric.label}"
    if kind == "absolute":
        return with_unit(f"|error| of {metric.label}", metric.unit)
    return f"relative error of {metric.label}"


def suptitle(fig, chart, default, study):
    """The chart's title, or the default and the study's description, wrapped to the figure."""
    title = chart.get("title", default)
    if study.doc.get("description") and "title" not in chart:
        width = max(40, int(fig.get_figwidth() * 13))
        title += "\n" + textwrap.fill(_shorten(study.doc["description"], 3 * width), width)
    fig.suptitle(title, fontsize=11)


def _shorten(text, n):
    return text if len(text) <= n else text[: n - 3] + "..."


def _finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def _auto_log(values, flag):
    if flag is not None:
        return flag
    v = [x for x in values if _finite(x)]
    return bool(v) and min(v) > 0 and max(v) / min(v) > 20


def _grid(n, width=4.6, height=3.6, extra_height=0.0, layout=None):
    cols = min(n, 3)
    nrows = math.ceil(n / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(width * cols, height * nrows + extra_height), squeeze=False,
                             layout=layout)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def _outside_layout(artist):
    """Labels may run past their panel: tight_layout should not shrink the panel for them."""
    artist.set_in_layout(False)
    return artist


def _status_legend_handles(statuses):
    return [plt.Line2D([], [], linestyle="none", markersize=7, label=s, **STATUS_STYLE[s]) for s in statuses]


# -- pareto -----------------------------------------------------------------
def point_labels(study, rows):
    """Grid variants named by the settings that vary (all of them named the
    same: dt=1e-06,scheme=implicit -> dt=1e-06 when scheme is constant)."""
    if "grid" not in study.doc["variants"]:
        return {r["variant"]: r["variant"] for r in rows}
    varying = [n for n in study.setting_names if len({format_value(r["settings"].get(n)) for r in rows}) > 1]
    return {r["variant"]: ",".join(f"{n}={format_value(r['settings'][n])}" for n in varying) or r["variant"]
            for r in rows}


def pareto(chart, study, rows):
    metrics = [study.metric(n) for n in chart["metrics"]]
    names = point_labels(study, rows)
    fig, axes = _grid(len(metrics), width=5.4, height=4.2, extra_height=0.9)
    walls = [r["wall_time_s"] for r in rows]
    log_x = _auto_log(walls, chart.get("log_x"))
    walls_f = [w for w in walls if _finite(w) and (w > 0 or not log_x)]
    for ax, m in zip(axes, metrics):
        good = [r for r in rows if r["status"] == "completed" and _finite(r["metrics"][m.name]["error"])]
        apart = [r for r in rows if r not in good]
        errors = [r["metrics"][m.name]["error"] for r in good]
        positive = [e for e in errors if e > 0]
        log_y = _auto_log(positive, chart.get("log_y")) if positive else False
        floor = min(positive) / 10 if (log_y and positive) else 0.0
        pts = [(r["wall_time_s"], r["metrics"][m.name]["error"]) for r in good]
        shown = [(x, max(e, floor) if log_y else e) for x, e in pts]
        zero = [p for p, (_, e) in zip(shown, pts) if log_y and e <= 0]
        front = pareto_front(pts)
        if shown:
            ax.scatter([p[0] for p in shown], [p[1] for p in shown], s=30, zorder=3, label="completed",
                       **STATUS_STYLE["completed"])
        if zero:
            ax.scatter([p[0] for p in zero], [p[1] for p in zero], marker="v", s=60, color="tab:green", zorder=4,
                       label="error 0 (the reference)")
        if front:
            fx = [shown[i][0] for i in front]
            fy = [shown[i][1] for i in front]
            ax.plot(fx, fy, "-", color="tab:orange", lw=1.8, zorder=2, label="Pareto front")
            ax.scatter(fx, fy, s=110, facecolors="none", edgecolors="tab:orange", lw=1.8, zorder=4)
        label_all = len(rows) <= LABEL_LIMIT
        x_lo, x_hi = (min(walls_f), max(walls_f)) if walls_f else (0.0, 1.0)
        for k, i in enumerate(sorted(range(len(good)), key=lambda i: shown[i])):
            if label_all or i in front:
                px = shown[i][0]
                right = (math.log(px / x_lo) / math.log(x_hi / x_lo) if log_x and x_hi > x_lo > 0
                         else (px - x_lo) / (x_hi - x_lo) if x_hi > x_lo else 0.0) > 0.5
                _outside_layout(ax.annotate(names[good[i]["variant"]], shown[i],
                                            xytext=(-5 if right else 5, 5 if k % 2 == 0 else -11),
                                            textcoords="offset points", fontsize=7, ha="right" if right else "left"))
        # Unstable and failed variants: their error means nothing; a strip above the panel, at their wall time.
        strip = ax.inset_axes([0.0, 1.02, 1.0, 0.13], sharex=ax)
        strip.set_yticks([])
        strip.set_ylim(0, 1)
        strip.tick_params(labelbottom=False)
        strip.set_ylabel("unstable,\nfailed", rotation=0, fontsize=6, ha="right", va="center", color="dimgray")
        for status in ("unstable", "failed"):
            xs = [r for r in apart if r["status"] == status and _finite(r["wall_time_s"])]
            if xs:
                strip.scatter([r["wall_time_s"] for r in xs], [0.5] * len(xs), s=45, zorder=5, **STATUS_STYLE[status])
                ax.scatter([], [], label=f"{len(xs)} {status} (above: error not meaningful)", **STATUS_STYLE[status])
                if len(apart) <= STRIP_LABEL_LIMIT:
                    for r in xs:
                        _outside_layout(strip.annotate(names[r["variant"]], (r["wall_time_s"], 0.5), xytext=(6, -3),
                                       textcoords="offset points", fontsize=6, color=STATUS_STYLE[status]["color"]))
        if log_x:
            ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        if shown:
            lo = min(p[1] for p in shown)
            hi = max(p[1] for p in shown)
            if log_y:
                ax.set_ylim(lo / 3, hi * 3)
            else:
                span = hi - lo if hi > lo else (abs(hi) or 1.0)
                ax.set_ylim(lo - 0.1 * span, hi + 0.15 * span)
        else:
            ax.text(0.5, 0.5, "no completed variant with an error", transform=ax.transAxes, ha="center",
                    va="center", color="dimgray")
        strip.set_title(m.label)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(error_label(m))
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7, loc="best", framealpha=0.7)
    suptitle(fig, chart, "Error against cost: the Pareto front", study)
    fig.tight_layout()
    return fig


# -- sweep ------------------------------------------------------------------
def _positions(values):
    """x positions of a setting's values: the numbers themselves, or 0, 1, ...
    for anything else (with the labels)."""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return {v: float(v) for v in values}, None
    labels = []
    for v in values:
        if format_value(v) not in labels:
            labels.append(format_value(v))
    return {v: float(labels.index(format_value(v))) for v in values}, labels


def sweep(chart, study, rows):
    x = chart["x"]
    metrics = [study.metric(n) for n in chart["metrics"]]
    others = [s for s in study.setting_names if s != x]
    swept = [r for r in rows if x in r["settings"]]
    pos, labels = _positions([r["settings"][x] for r in swept])
    log_x = labels is None and _auto_log(list(pos.values()), chart.get("log_x"))
    has_error = any(m.has_error for m in metrics)
    nrows = 2 if has_error else 1
    fig, axes = plt.subplots(nrows, len(metrics), figsize=(4.8 * len(metrics), 3.5 * nrows + 0.9), squeeze=False)
    series = {}
    for r in swept:
        key = ",".join(f"{o}={format_value(r['settings'][o])}" for o in others if o in r["settings"])
        series.setdefault(key, []).append(r)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    statuses = [s for s in ("unstable", "failed") if any(r["status"] == s for r in swept)]
    for c, m in enumerate(metrics):
        panels = [(axes[0][c], "value")]
        if has_error:
            if m.has_error:
                panels.append((axes[1][c], "error"))
            else:
                axes[1][c].set_visible(False)
        for ax, field in panels:
            completed = [r for r in swept if r["status"] == "completed" and _finite(r["metrics"][m.name][field])]
            log_y = field == "error" and _auto_log([r["metrics"][m.name]["error"] for r in completed
                                                    if r["metrics"][m.name]["error"] > 0], chart.get("log_y"))
            if log_x:
                ax.set_xscale("log")
            if log_y:
                ax.set_yscale("log")
            for k, (key, members) in enumerate(sorted(series.items())):
                ok = sorted((r for r in members if r in completed and (not log_y or r["metrics"][m.name][field] > 0)),
                            key=lambda r: pos[r["settings"][x]])
                ax.plot([pos[r["settings"][x]] for r in ok], [r["metrics"][m.name][field] for r in ok], "o-",
                        color=colors[k % len(colors)], ms=5, label=key or m.label)
            if field == "value":
                # The reference: a dashed line, constant or varying with the setting.
                refs = sorted({(pos[r["settings"][x]], r["metrics"][m.name]["reference"]) for r in swept
                               if _finite(r["metrics"][m.name].get("reference"))})
                if refs and len({v for _, v in refs}) == 1:
                    ax.axhline(refs[0][1], color="black", ls="--", lw=1.2, label=f"reference {refs[0][1]:.4g}")
                elif refs:
                    ax.plot([p for p, _ in refs], [v for _, v in refs], "k--", lw=1.2, label="reference")
                ax.set_ylabel(value_label(m))
                ax.set_title(m.label)
            else:
                ax.set_ylabel(error_label(m))
            _set_x_range(ax, list(pos.values()), log_x)
            ax.set_ylim(ax.get_ylim())  # from the completed points: failures are drawn inside them
            for k, (key, members) in enumerate(sorted(series.items())):
                _mark_failures(ax, sorted(members, key=lambda r: pos[r["settings"][x]]), x, pos, m, field,
                               colors[k % len(colors)])
            if labels is not None:
                ax.set_xticks(range(len(labels)))
                ax.set_xticklabels(labels, rotation=30, ha="right")
            ax.set_xlabel(with_unit(x, setting_unit(study, x)))
            ax.grid(True, alpha=0.3)
            handles, names = ax.get_legend_handles_labels()
            extra = _status_legend_handles(statuses)
            if len(handles) + len(extra) <= 5:
                ax.legend(handles + extra, names + statuses, fontsize=7, loc="best", framealpha=0.7)
            elif c == len(metrics) - 1:  # many series: one legend, beside the last column
                ax.legend(handles + extra, names + statuses, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    suptitle(fig, chart, f"Metrics against {x}", study)
    fig.tight_layout()
    return fig


def _set_x_range(ax, xs, log_x):
    xs = [v for v in xs if _finite(v) and (v > 0 or not log_x)]
    if not xs:
        return
    lo, hi = min(xs), max(xs)
    if log_x:
        ax.set_xlim(lo / 1.6, hi * 1.6)
    else:
        pad = 0.06 * (hi - lo) if hi > lo else 0.5
        ax.set_xlim(lo - pad, hi + pad)


def _mark_failures(ax, members, x, pos, m, field, color):
    """Unstable and failed points, in the series' colour with the status's
    marker and edge: at their value where it lies in the range of the
    completed ones, else on the panel's top or bottom edge. The first one of
    a series is labelled with its failure (and its value if off the range)."""
    edge = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    lo, hi = ax.get_ylim()
    first = True
    for r in members:
        if r["status"] == "completed":
            continue
        style = STATUS_STYLE[r["status"]]
        marker = {"marker": style["marker"], "s": 80, "zorder": 5, "linewidths": 1.6}
        if r["status"] == "unstable":  # filled: the series' colour inside the status's
            marker.update(edgecolors=style["color"], facecolors=color)
        else:
            marker.update(color=style["color"])
        px = pos[r["settings"][x]]
        v = r["metrics"][m.name].get(field)
        note = ""
        if _finite(v) and lo <= v <= hi:
            ax.scatter([px], [v], **marker)
            at, coords, up = (px, v), ax.transData, (v - lo) < 0.5 * (hi - lo)
        else:
            top = _finite(v) and v > hi
            y = 0.96 if top else 0.04
            ax.scatter([px], [y], transform=edge, clip_on=False, **marker)
            at, coords, up = (px, y), edge, not top
            note = f" ({field} {v:.3g})" if _finite(v) else ""
        if first:
            failure = r.get("failure") or {}
            text = r["status"] + (f": {failure['check']}" if failure.get("check") else "") + note
            if _finite(failure.get("suggested_dt")):
                text += f"\nsuggested dt {failure['suggested_dt']:.3g} s"
            # Text towards the panel's middle, so that it stays inside the figure.
            left_half = ax.transAxes.inverted().transform(ax.transData.transform((px, lo)))[0] < 0.5
            _outside_layout(ax.annotate(text, at, xycoords=coords, xytext=(8 if left_half else -8, 12 if up else -12),
                        textcoords="offset points", fontsize=7, ha="left" if left_half else "right",
                        va="bottom" if up else "top", color=style["color"],
                        arrowprops={"arrowstyle": "-", "color": style["color"], "lw": 0.8}))
            first = False


# -- stability map ------------------------------------------------------------
def _sorted_values(values):
    unique = []
    for v in values:
        if v not in unique:
            unique.append(v)
    try:
        return sorted(unique)
    except TypeError:
        return unique


def stability_map(chart, study, rows):
    x, y, panels = chart["x"], chart["y"], chart.get("panels")
    metric = study.metric(chart["metric"]) if "metric" in chart else None
    xs = _sorted_values([r["settings"][x] for r in rows if x in r["settings"]])
    ys = _sorted_values([r["settings"][y] for r in rows if y in r["settings"]])
    ps = _sorted_values([r["settings"][panels] for r in rows if panels and panels in r["settings"]]) or [None]
    fig, axes = _grid(len(ps), width=max(3.2, 0.85 * len(xs) + 1.8), height=max(3.0, 0.5 * len(ys) + 2.2),
                      extra_height=0.9, layout="constrained")
    fig.set_figwidth(max(fig.get_figwidth() + (1.6 if metric else 0.0), 7.0))
    errors = [r["metrics"][metric.name]["error"] for r in rows if metric and r["status"] == "completed"
              and _finite(r["metrics"][metric.name]["error"]) and r["metrics"][metric.name]["error"] > 0]
    norm = None
    cmap = plt.get_cmap("Greens")
    if errors:
        # At most six decades of shading: an error of 1e-300 (a decay to
        # nothing, exact to round-off) is not 290 decades better than 1e-10.
        hi = max(errors)
        lo = max(min(errors), hi * 1e-6)
        log = chart.get("log_y", hi > 20 * lo)
        norm = mcolors.LogNorm(lo, hi if hi > lo else lo * 10) if log else mcolors.Normalize(0, hi)
    for ax, p in zip(axes, ps):
        grid = np.ones((len(ys), len(xs), 3))
        texts = {}
        for r in rows:
            if x not in r["settings"] or y not in r["settings"]:
                continue
            if p is not None and r["settings"].get(panels) != p:
                continue
            i, j = ys.index(r["settings"][y]), xs.index(r["settings"][x])
            color = mcolors.to_rgb(MAP_COLORS[r["status"]])
            if r["status"] != "completed":
                texts[(i, j)] = r["status"]
            elif metric and norm is not None:
                e = r["metrics"][metric.name]["error"]
                if _finite(e):
                    # 0.25 .. 1 of the map: the palest green stays visible on white
                    color = cmap(0.25 + 0.75 * float(norm(max(e, norm.vmin))))[:3]
                    texts[(i, j)] = f"{e:.2g}"
            grid[i, j] = color
        ax.imshow(grid, origin="lower", aspect="auto", interpolation="nearest")
        for (i, j), t in texts.items():
            dark = sum(grid[i, j]) / 3 < 0.55
            ax.text(j, i, t, ha="center", va="center", fontsize=7, color="white" if dark else "black")
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([format_value(v) for v in xs], rotation=30, ha="right")
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([format_value(v) for v in ys])
        ax.set_xlabel(with_unit(x, setting_unit(study, x)))
        ax.set_ylabel(with_unit(y, setting_unit(study, y)))
        ax.set_title(f"{panels} = {format_value(p)}" if p is not None else "status of each variant", fontsize=10)
    handles = [Patch(color=MAP_COLORS[s] if s != "completed" or norm is None else cmap(0.6),
                     label=s + (" (shaded by error)" if s == "completed" and norm is not None else ""))
               for s in ("completed", "unstable", "failed")] + [Patch(facecolor="white", edgecolor="gray",
                                                                       label="not run")]
    axes[-1].legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    if norm is not None:
        sm = plt.cm.ScalarMappable(norm=norm, cmap=mcolors.LinearSegmentedColormap.from_list(
                                       "greens_visible", [cmap(0.25 + 0.75 * t) for t in np.linspace(0, 1, 64)]))
        fig.colorbar(sm, ax=axes, label=error_label(metric), shrink=0.9)
    suptitle(fig, chart, f"Stability over {x} and {y}", study)
    return fig


# -- bars -------------------------------------------------------------------
def bars(chart, study, rows):
    metrics = [study.metric(n) for n in chart["metrics"]]
    fig, axes = _grid(len(metrics) + 1, width=max(4.6, 0.45 * len(rows) + 2.0), extra_height=0.9)
    names = [r["variant"] for r in rows]
    positions = np.arange(len(rows))
    colors = [STATUS_STYLE[r["status"]]["color"] for r in rows]
    for ax, m in zip(axes, metrics):
        field = "error" if m.has_error else "value"
        vals = [r["metrics"][m.name][field] for r in rows]
        heights = [v if _finite(v) else 0.0 for v in vals]
        ax.bar(positions, heights, color=colors, hatch=None)
        for pos_, r, h, v in zip(positions, rows, heights, vals):
            if r["status"] != "completed" or not _finite(v):
                text = r["status"] if _finite(v) else f"{r['status']}: no value"
                _outside_layout(ax.annotate(text, (pos_, max(h, 0.0)),
                            xytext=(0, 3), textcoords="offset points", ha="center", va="bottom", fontsize=7,
                            color="black"))
        if field == "value":
            refs = {r["metrics"][m.name]["reference"] for r in rows if _finite(r["metrics"][m.name].get("reference"))}
            if len(refs) == 1:
                ax.axhline(refs.pop(), color="black", ls="--", lw=1.2, label="reference")
        if chart.get("log_y") and all(h > 0 for h in heights):
            ax.set_yscale("log")
        ax.set_title(m.label)
        ax.set_ylabel(error_label(m) if field == "error" else value_label(m))
        _variant_axis(ax, positions, names)
    ax = axes[-1]
    walls = [r["wall_time_s"] if _finite(r["wall_time_s"]) else 0.0 for r in rows]
    ax.bar(positions, walls, color=colors)
    ax.set_title("cost: wall time")
    ax.set_ylabel("wall time [s]")
    _variant_axis(ax, positions, names)
    present = [s for s in ("completed", "unstable", "failed") if any(r["status"] == s for r in rows)]
    for a in axes:
        handles, labels = a.get_legend_handles_labels()
        patches = [Patch(color=STATUS_STYLE[s]["color"], label=s) for s in present]
        a.legend(handles + patches, labels + present, fontsize=7)
    suptitle(fig, chart, "Metrics and cost per variant", study)
    fig.tight_layout()
    return fig


def _variant_axis(ax, positions, names):
    ax.set_xticks(positions)
    ax.set_xticklabels(names, rotation=35, ha="right", fontsize=7)
    ax.set_xlabel("variant")
    ax.grid(True, axis="y", alpha=0.3)
