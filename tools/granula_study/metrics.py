# SPDX-License-Identifier: MIT
"""Metrics from a run's output folder: a column of timeseries.csv or of any
CSV the run wrote (reduced to one number, optionally over a time window or a
subset of rows), a value of summary.json, a distribution compared with the
reference variant's (Kolmogorov-Smirnov or Wasserstein), or an expression
over other metrics. Then each metric's error against its reference.
Standard library only (see expr.py)."""
import bisect
import csv
import json
import math
import os

from .expr import ExprError


class Column(list):
    """A CSV column: floats, or strings where a value is not a number (numeric False)."""

    def __init__(self, values, numeric):
        super().__init__(values)
        self.numeric = numeric


class MetricError(Exception):
    """A metric that cannot be computed for one run (a missing file or column)."""


def read_csv(path):
    """{column: Column} of a CSV file; `#` comment lines are skipped."""
    if not os.path.isfile(path):
        raise MetricError(f"no {os.path.basename(path)} in the run's folder")
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#")) if r]
    if not rows:
        raise MetricError(f"{os.path.basename(path)} is empty")
    header, body = [h.strip() for h in rows[0]], rows[1:]
    columns = {}
    for k, name in enumerate(header):
        values = [r[k].strip() if k < len(r) else "" for r in body]
        try:
            columns[name] = Column([float(v) for v in values], True)
        except ValueError:
            columns[name] = Column(values, False)
    return columns


def _mean(values):
    return math.fsum(values) / len(values)


def _std(values):
    """Population standard deviation (divided by n)."""
    m = _mean(values)
    return math.sqrt(math.fsum((v - m) ** 2 for v in values) / len(values))


def reduce(values, how):
    values = [float(v) for v in values]
    if how == "count":
        return float(len(values))
    if not values:
        raise MetricError("no values to reduce (an empty column or window)")
    if how == "first":
        return values[0]
    if how == "last":
        return values[-1]
    if how == "mean":
        return _mean(values)
    if how == "min":
        return min(values)
    if how == "max":
        return max(values)
    if how == "std":
        return _std(values)
    if how == "cv":
        mean = _mean(values)
        return _std(values) / mean if mean != 0 else math.nan
    if how == "median":
        v, n = sorted(values), len(values)
        return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])
    if how == "sum":
        return math.fsum(values)
    raise MetricError(f"unknown reduction {how}")


def _cdf(sorted_values, x):
    return bisect.bisect_right(sorted_values, x) / len(sorted_values)


def ks_distance(a, b):
    """Two-sample Kolmogorov-Smirnov statistic: the largest distance between
    the two empirical CDFs, sup_x |F_a(x) - F_b(x)| (0 .. 1)."""
    a, b = sorted(map(float, a)), sorted(map(float, b))
    if not a or not b:
        raise MetricError("a distribution has no values")
    return max(abs(_cdf(a, x) - _cdf(b, x)) for x in a + b)


def wasserstein_distance(a, b):
    """Earth mover's distance between the two empirical distributions, the
    integral of |F_a(x) - F_b(x)| dx (in the values' unit)."""
    a, b = sorted(map(float, a)), sorted(map(float, b))
    if not a or not b:
        raise MetricError("a distribution has no values")
    x = sorted(a + b)
    return math.fsum(abs(_cdf(a, x[k]) - _cdf(b, x[k])) * (x[k + 1] - x[k]) for k in range(len(x) - 1))


def relative_wasserstein(values, reference):
    """wasserstein_distance over |mean of the reference| (dimensionless)."""
    w = wasserstein_distance(values, reference)
    mean = _mean([float(v) for v in reference])
    return w / abs(mean) if mean != 0 else (0.0 if w == 0 else math.inf)


def error_of(value, reference, kind):
    """|m - ref| / |ref| (relative) or |m - ref| (absolute); nan without a reference."""
    if reference is None or value is None or math.isnan(value) or math.isnan(reference):
        return math.nan
    diff = abs(value - reference)
    if kind == "absolute":
        return diff
    if reference == 0:
        return 0.0 if diff == 0 else math.inf
    return diff / abs(reference)


class RunData:
    """One run's output folder, files read once."""

    def __init__(self, run_dir):
        self.dir = run_dir
        self._csv = {}
        self._summary = None
        self._config = None

    def csv(self, name):
        if name not in self._csv:
            path = os.path.normpath(os.path.join(self.dir, name))
            try:
                self._csv[name] = read_csv(path)
            except MetricError as e:
                self._csv[name] = e
        value = self._csv[name]
        if isinstance(value, MetricError):
            raise value
        return value

    def summary(self):
        if self._summary is None:
            path = os.path.join(self.dir, "summary.json")
            try:
                with open(path) as f:
                    self._summary = json.load(f)
            except (OSError, ValueError):
                self._summary = {}
        return self._summary

    def config(self):
        if self._config is None:
            try:
                with open(os.path.join(self.dir, "resolved_config.json")) as f:
                    self._config = json.load(f)
            except (OSError, ValueError):
                self._config = {}
        return self._config

    def run_values(self, wall_time_s):
        """t_end, dt, steps, wall_time_s, particle_steps_per_s, n_particles, where known."""
        s = self.summary()
        values = {"wall_time_s": wall_time_s}
        if "simulated_time" in s:
            values["t_end"] = s["simulated_time"]
        else:
            try:
                values["t_end"] = float(self.csv("timeseries.csv")["time"][-1])
            except (MetricError, KeyError, IndexError):
                pass
        for key in ("steps", "particle_steps_per_s"):
            if key in s:
                values[key] = s[key]
        if "n_particles" in s:
            values["n_particles"] = s["n_particles"]
        dt = self.config().get("time", {}).get("dt")
        if dt is not None:
            values["dt"] = dt
        return {k: float(v) for k, v in values.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}


def column_of(run, file, spec_column, column_expr, where):
    """The values of a column (or of column_expr, row by row) of the rows that match `where`."""
    table = run.csv(file)
    n = len(next(iter(table.values()))) if table else 0
    keep = list(range(n))
    for key, wanted in (where or {}).items():
        if key not in table:
            raise MetricError(f"{file} has no column {key!r} (in where); columns: {', '.join(table)}")
        col = table[key]
        if col.numeric and isinstance(wanted, (int, float)) and not isinstance(wanted, bool):
            keep = [i for i in keep if col[i] == float(wanted)]
        else:
            text = str(wanted).lower() if isinstance(wanted, bool) else str(wanted)
            keep = [i for i in keep if str(col[i]) == text]
    if column_expr is not None:
        numeric = {k: v for k, v in table.items() if v.numeric}
        try:
            return [column_expr.evaluate({k: v[i] for k, v in numeric.items()}) for i in keep]
        except ExprError as e:
            raise MetricError(f"{file}: {e}; numeric columns: {', '.join(numeric)}") from None
    if spec_column not in table:
        raise MetricError(f"{file} has no column {spec_column!r}; columns: {', '.join(table)}")
    col = table[spec_column]
    if not col.numeric:
        raise MetricError(f"{file}: column {spec_column!r} is not numeric")
    return [col[i] for i in keep]


def raw_value(metric, run):
    """The metric's value from one run's files (expr and distribution metrics
    are not computed here). Raises MetricError."""
    spec = metric.spec
    if metric.source == "timeseries":
        table = run.csv("timeseries.csv")
        name = spec["timeseries"]
        if name not in table:
            raise MetricError(f"timeseries.csv has no column {name!r}; columns: {', '.join(table)}")
        values = table[name]
        if not values.numeric:
            raise MetricError(f"timeseries.csv: column {name!r} is not numeric")
        if "window" in spec:
            t0, t1 = spec["window"]
            t = table["time"]
            values = [v for v, ti in zip(values, t) if t0 <= ti <= t1]
            if not values:
                raise MetricError(f"no timeseries rows in the window [{t0:g}, {t1:g}] s"
                                  + (f" (the rows span {t[0]:g} .. {t[-1]:g} s)" if t else ""))
        return reduce(values, spec["reduce"])
    if metric.source == "summary":
        node = run.summary()
        if not node:
            raise MetricError("no summary.json in the run's folder")
        for token in spec["summary"].split("/")[1:]:
            token = token.replace("~1", "/").replace("~0", "~")
            if isinstance(node, dict) and token in node:
                node = node[token]
            elif isinstance(node, list) and token.isdigit() and int(token) < len(node):
                node = node[int(token)]
            else:
                keys = ", ".join(node) if isinstance(node, dict) else ""
                raise MetricError(f"summary.json has nothing at {spec['summary']}"
                                  + (f"; keys there: {keys}" if keys else ""))
        if isinstance(node, bool) or not isinstance(node, (int, float)):
            raise MetricError(f"summary.json{spec['summary']} is {json.dumps(node)[:40]}, not a number")
        return float(node)
    if metric.source == "csv":
        values = column_of(run, spec["csv"], spec.get("column"), metric.column_expr, spec.get("where"))
        return reduce(values, spec["reduce"])
    raise MetricError(f"{metric.source} metrics are computed from other values")


def distribution_values(metric, run):
    d = metric.spec["distribution"]
    return column_of(run, d["csv"], d.get("column"), metric.column_expr, metric.spec.get("where"))


def compute_all(study, rows, runs):
    """Fills row["metrics"][name] = {"value", "reference", "error", "problem"}
    for every variant row. `runs` maps variant name -> RunData."""
    reference_name = study.reference_variant
    for row in rows:
        row["metrics"] = {}
    by_name = {row["variant"]: row for row in rows}
    ref_row = by_name.get(reference_name)
    ref_dist = {}
    ref_usable = ref_row is not None and ref_row["status"] == "completed"
    for metric in study.metrics:
        if metric.source == "distribution" and ref_row is not None and not ref_usable:
            ref_dist[metric.name] = MetricError(f"the reference variant is {ref_row['status']}")
        elif metric.source == "distribution" and ref_row is not None:
            try:
                ref_dist[metric.name] = distribution_values(metric, runs[reference_name])
            except MetricError as e:
                ref_dist[metric.name] = e
    for metric in study.metrics:  # in dependency order
        # Values first, in every row, so that "reference": "variant" can read the reference row's.
        for row in rows:
            run = runs[row["variant"]]
            env = dict(row["run_values"])
            env.update({k: v for k, v in row["settings"].items() if isinstance(v, (int, float))
                        and not isinstance(v, bool)})
            env.update({k: m["value"] for k, m in row["metrics"].items() if m["value"] is not None})
            entry = {"value": math.nan, "reference": None, "error": math.nan, "problem": None}
            try:
                if metric.source == "expr":
                    entry["value"] = _evaluate(metric.expr, env)
                elif metric.source == "distribution":
                    values = distribution_values(metric, run)
                    entry["value"] = _mean(values) if values else math.nan
                    ref = ref_dist.get(metric.name)
                    if isinstance(ref, MetricError):
                        raise MetricError(str(ref) if str(ref).startswith("the reference variant")
                                          else f"the reference variant's distribution: {ref}")
                    if ref is not None:
                        entry["error"] = (ks_distance(values, ref) if metric.spec.get("distance", "ks") == "ks"
                                          else relative_wasserstein(values, ref))
                else:
                    entry["value"] = raw_value(metric, run)
            except MetricError as e:
                entry["problem"] = str(e)
            row["metrics"][metric.name] = entry
        for row in rows:
            entry = row["metrics"][metric.name]
            ref = metric.reference
            if ref is None or metric.source == "distribution":
                continue
            try:
                if ref == "variant":
                    if ref_row is None:
                        continue
                    if not ref_usable:
                        entry["problem"] = entry["problem"] or f"the reference variant is {ref_row['status']}"
                        continue
                    r = ref_row["metrics"][metric.name]["value"]
                elif "match" in ref:
                    other = by_name[metric.match_reference[row["variant"]]]
                    if other["status"] != "completed":
                        entry["problem"] = entry["problem"] or f'the reference variant {other["variant"]} is {other["status"]}'
                        continue
                    r = other["metrics"][metric.name]["value"]
                elif "value" in ref:
                    r = float(ref["value"])
                else:
                    env = dict(row["run_values"])
                    env.update({k: v for k, v in row["settings"].items() if isinstance(v, (int, float))
                                and not isinstance(v, bool)})
                    env.update({k: m["value"] for k, m in row["metrics"].items() if m["value"] is not None})
                    r = _evaluate(metric.reference_expr, env)
            except MetricError as e:
                entry["problem"] = entry["problem"] or f"reference: {e}"
                continue
            entry["reference"] = r
            entry["error"] = error_of(entry["value"], r, metric.spec.get("error", "relative"))


def _evaluate(expr, env):
    try:
        value = expr.evaluate(env)
    except ExprError as e:
        raise MetricError(str(e)) from None
    return value
