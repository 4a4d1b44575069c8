# SPDX-License-Identifier: MIT
"""The study file beyond its schema: the checks JSON Schema cannot say (names
that must exist, expressions, which keys go with which metric source), and
the variants with their settings and the JSON Patch each one applies to the
base config. Problems are reported like the kernel's:

    error: study.json: 2 problems
      /metrics/restitution/expr: unknown name ke_ned; did you mean "ke_end"?
      /reference_variant: no variant named "dt=1e-6"; did you mean "dt=1e-06"?
"""
import difflib
import itertools
import json
import re
from dataclasses import dataclass

from .expr import Expr, ExprError

SOURCES = ("timeseries", "summary", "csv", "distribution", "expr")
COMMON_KEYS = {"reference", "error", "chart", "unit", "label"}
SOURCE_KEYS = {
    "timeseries": {"timeseries", "reduce", "window"},
    "summary": {"summary"},
    "csv": {"csv", "column", "column_expr", "where", "reduce"},
    "distribution": {"distribution", "distance", "where"},
    "expr": {"expr"},
}
# Values of a run that expressions may use besides settings and metrics.
RUN_VALUES = ("t_end", "dt", "steps", "wall_time_s", "particle_steps_per_s", "n_particles")
FIXED_COLUMNS = ("variant", "status", "reused", "error", "suggested_dt", "wall_time_s", "particle_steps_per_s",
                 "steps", "run_dir")
CHART_KEYS = {
    "pareto": {"type", "metrics", "log_x", "log_y", "title", "file"},
    "sweep": {"type", "x", "metrics", "log_x", "log_y", "title", "file"},
    "stability_map": {"type", "x", "y", "panels", "metric", "log_x", "log_y", "title", "file"},
    "bars": {"type", "metrics", "log_y", "title", "file"},
}
_IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_DIR_UNSAFE = re.compile(r"[^A-Za-z0-9._=,+-]")


class StudyError(Exception):
    """Problems of a study file, each at its JSON pointer."""

    def __init__(self, source, problems):
        self.source = source
        self.problems = sorted(problems, key=lambda p: _pointer_key(p[0]))
        n = len(self.problems)
        lines = [f"error: {source}: {n} problem{'' if n == 1 else 's'}"]
        lines += [f"  {p}: {m}" if p else f"  {m}" for p, m in self.problems]
        super().__init__("\n".join(lines))


def _pointer_key(pointer):
    return [(0, int(t), "") if t.isdigit() else (1, 0, t) for t in pointer.split("/")[1:]]


def escape(token):
    return str(token).replace("~", "~0").replace("/", "~1")


def _article(word):
    return "an" if word[0] in "aeiou" else "a"


def did_you_mean(word, choices):
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return f'; did you mean "{close[0]}"?' if close else ""


def format_value(value):
    """A setting's value as it appears in a variant's name and in study.csv:
    the shortest round-trip form of a number (1e-06, 0.25, 3), a string as is,
    true/false, anything else as compact JSON."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return value
    return json.dumps(value, separators=(",", ":"))


def set_operation(pointer, value):
    """A `set` entry as an RFC 6902 operation: replace an array item (the last
    token an index), add an object member (a new key is then refused by the
    kernel's schema at its pointer) or append with "-"."""
    last = pointer.rsplit("/", 1)[-1]
    return {"op": "replace" if last.isdigit() else "add", "path": pointer, "value": value}


def dir_name(name):
    """A variant's folder under OUT/runs: its name with anything but letters,
    digits and . _ = , + - replaced by _."""
    safe = _DIR_UNSAFE.sub("_", name).strip(".")
    return safe or "variant"


@dataclass
class Variant:
    name: str
    settings: dict
    operations: list
    dir: str = ""
    defined_at: str = ""  # where in the study file


@dataclass
class Metric:
    name: str
    spec: dict
    source: str
    expr: Expr = None          # expr metrics
    column_expr: Expr = None   # csv / distribution with column_expr
    reference_expr: Expr = None
    match_reference: dict = None  # {"match": ...}: variant name -> its reference's name

    @property
    def reference(self):
        return self.spec.get("reference")

    @property
    def has_error(self):
        return self.source == "distribution" or self.reference is not None

    @property
    def charted(self):
        return self.spec.get("chart", True)

    @property
    def label(self):
        return self.spec.get("label", self.name)

    @property
    def unit(self):
        return self.spec.get("unit", "")

    @property
    def error_kind(self):
        return "distance" if self.source == "distribution" else self.spec.get("error", "relative")


class Study:
    """A validated study: variants, metrics in evaluation order, charts."""

    def __init__(self, doc, source="study.json"):
        self.doc = doc
        self.source = source
        self.problems = []
        self.variants = self._variants()
        self.setting_names = []
        for v in self.variants:
            for k in v.settings:
                if k not in self.setting_names:
                    self.setting_names.append(k)
        self.reference_variant = doc.get("reference_variant")
        self._check_names()
        self.metrics = self._metrics()
        self.charts = self._charts()
        if self.problems:
            raise StudyError(source, self.problems)

    def problem(self, pointer, message):
        self.problems.append((pointer, message))

    # -- variants ---------------------------------------------------------
    def _check_pointer(self, at, pointer):
        if not isinstance(pointer, str) or not pointer.startswith("/"):
            self.problem(at, "expected a JSON pointer into the run config (starting with /), got "
                         + json.dumps(pointer))
            return False
        if re.search(r"~[^01]|~$", pointer):
            self.problem(at, f"bad escape in {pointer}: ~ must be followed by 0 or 1")
            return False
        return True

    def _variants(self):
        doc = self.doc
        common = []
        for pointer, value in doc.get("set", {}).items():
            if self._check_pointer("/set/" + escape(pointer), pointer):
                common.append(set_operation(pointer, value))
        spec = doc.get("variants", {})
        variants = []
        if "grid" in spec:
            axes = spec["grid"]
            seen = {}
            for i, axis in enumerate(axes):
                at = f"/variants/grid/{i}"
                if axis["name"] in seen:
                    self.problem(at + "/name", f'axis "{axis["name"]}" is also {seen[axis["name"]]}')
                seen.setdefault(axis["name"], at)
                self._check_pointer(at + "/pointer", axis["pointer"])
                names = [format_value(v) for v in axis["values"]]
                for k, n in enumerate(names):
                    if names.index(n) != k:
                        self.problem(f"{at}/values/{k}", f"the value {n} is given twice")
            for combo in itertools.product(*[a["values"] for a in axes]):
                settings = {a["name"]: v for a, v in zip(axes, combo)}
                name = ",".join(f"{a['name']}={format_value(v)}" for a, v in zip(axes, combo))
                ops = common + [set_operation(a["pointer"], v) for a, v in zip(axes, combo)]
                variants.append(Variant(name, settings, ops, defined_at="/variants/grid"))
        else:
            for i, item in enumerate(spec.get("list", [])):
                at = f"/variants/list/{i}"
                ops = list(common)
                for pointer, value in item.get("set", {}).items():
                    if self._check_pointer(f"{at}/set/{escape(pointer)}", pointer):
                        ops.append(set_operation(pointer, value))
                for op in item.get("patch", []):
                    ops.append({k: op[k] for k in ("op", "path", "from", "value") if k in op})
                for k in item.get("settings", {}):
                    if not _IDENTIFIER.match(k):
                        self.problem(f"{at}/settings/{escape(k)}",
                                     "a setting's name must be an identifier (letters, digits, _; "
                                     "not starting with a digit)")
                variants.append(Variant(item["name"], dict(item.get("settings", {})), ops, defined_at=at))
            names = [v.name for v in variants]
            for i, n in enumerate(names):
                if names.index(n) != i:
                    self.problem(f"/variants/list/{i}/name", f'variant "{n}" is also /variants/list/{names.index(n)}')
        used = set()
        for v in variants:
            d = dir_name(v.name)
            base, k = d, 2
            while d in used:
                d, k = f"{base}-{k}", k + 1
            used.add(d)
            v.dir = d
        return variants

    def _match_references(self, at, match):
        """{variant name: its reference's name} for a {"match": {...}} reference;
        every variant must have one."""
        for k in match:
            if k not in self.setting_names:
                self.problem(f"{at}/{escape(k)}", f'no setting named "{k}"' + did_you_mean(k, self.setting_names))
        if any(k not in self.setting_names for k in match):
            return {}
        key = lambda settings: json.dumps({k: settings.get(k) for k in self.setting_names}, sort_keys=True)
        by_settings = {key(v.settings): v.name for v in self.variants}
        refs = {}
        for v in self.variants:
            wanted = dict(v.settings)
            wanted.update(match)
            name = by_settings.get(key(wanted))
            if name is None:
                self.problem(at, f'variant "{v.name}" has no reference: no variant has its settings with '
                             + ", ".join(f"{k}={format_value(x)}" for k, x in match.items()))
                return {}
            refs[v.name] = name
        return refs

    def _check_names(self):
        if self.reference_variant is not None:
            names = [v.name for v in self.variants]
            if self.reference_variant not in names:
                self.problem("/reference_variant", f'no variant named "{self.reference_variant}"'
                             + did_you_mean(self.reference_variant, names)
                             + ("" if len(names) > 8 else "; variants: " + ", ".join(f'"{n}"' for n in names)))
        for name in self.setting_names:
            if name in FIXED_COLUMNS:
                where = "/variants/grid" if "grid" in self.doc["variants"] else "/variants/list"
                self.problem(where, f'the setting name "{name}" is reserved (a column of study.csv)')

    # -- metrics ----------------------------------------------------------
    def _expr(self, at, text):
        try:
            return Expr(text)
        except ExprError as e:
            self.problem(at, str(e))
            return None

    def _metrics(self):
        specs = self.doc.get("metrics", {})
        metrics = {}
        for name, spec in specs.items():
            at = "/metrics/" + escape(name)
            if not _IDENTIFIER.match(name):
                self.problem(at, "a metric's name must be an identifier (letters, digits, _; "
                             "not starting with a digit)")
            elif name in FIXED_COLUMNS or name in RUN_VALUES or name in self.setting_names or name.endswith("_error"):
                self.problem(at, f'the metric name "{name}" is taken (a column of study.csv, a run value or a setting,'
                             ' or ends in _error)')
            source = next((s for s in SOURCES if s in spec), None)
            if source is None:
                continue  # the schema has said so
            allowed = SOURCE_KEYS[source] | COMMON_KEYS
            for key in spec:
                if key not in allowed:
                    self.problem(f"{at}/{escape(key)}",
                                 f"not used by {_article(source)} {source} metric; allowed here: "
                                 + ", ".join(f'"{k}"' for k in sorted(allowed)))
            m = Metric(name, spec, source)
            if source in ("timeseries", "csv") and "reduce" not in spec:
                self.problem(at, f'a {source} metric needs "reduce" (first, last, mean, min, max, std, cv, median,'
                             ' count, sum)')
            if "window" in spec and spec["window"][0] > spec["window"][1]:
                self.problem(at + "/window", f"expected [t0, t1] with t0 <= t1, got {json.dumps(spec['window'])}")
            if source == "csv":
                if ("column" in spec) == ("column_expr" in spec):
                    self.problem(at, 'expected exactly one of "column" or "column_expr", found '
                                 + ("both" if "column" in spec else "neither"))
                if "column_expr" in spec:
                    m.column_expr = self._expr(at + "/column_expr", spec["column_expr"])
            if source == "distribution":
                if "column_expr" in spec["distribution"]:
                    m.column_expr = self._expr(at + "/distribution/column_expr", spec["distribution"]["column_expr"])
                if "reference" in spec:
                    self.problem(at + "/reference", "a distribution is always compared with the reference_variant's")
                if "error" in spec:
                    self.problem(at + "/error", "a distribution's error is its distance to the reference_variant's")
                if self.reference_variant is None:
                    self.problem(at, "a distribution metric needs \"reference_variant\" to compare with")
            if source == "expr":
                m.expr = self._expr(at + "/expr", spec["expr"])
            ref = spec.get("reference")
            if ref == "variant" and self.reference_variant is None:
                self.problem(at + "/reference", "\"variant\" needs \"reference_variant\" at the top of the study")
            if isinstance(ref, dict) and "expr" in ref:
                m.reference_expr = self._expr(at + "/reference/expr", ref["expr"])
            if isinstance(ref, dict) and "match" in ref:
                m.match_reference = self._match_references(at + "/reference/match", ref["match"])
            metrics[name] = m
        known = set(metrics) | set(self.setting_names) | set(RUN_VALUES)
        for m in metrics.values():
            at = "/metrics/" + escape(m.name)
            for e, where in ((m.expr, "/expr"), (m.reference_expr, "/reference/expr")):
                if e is None:
                    continue
                for n in sorted(e.names):
                    if n == m.name and where == "/expr":
                        self.problem(at + where, f"{m.name} refers to itself")
                    elif n not in known:
                        self.problem(at + where, f"unknown name {n}" + did_you_mean(n, known)
                                     + "; expressions may use the metrics, the settings and "
                                     + ", ".join(RUN_VALUES))
        return self._ordered(metrics)

    def _ordered(self, metrics):
        """Metrics in an order where each expression comes after the metrics it reads."""
        def deps(m):
            names = set()
            for e in (m.expr, m.reference_expr):
                if e is not None:
                    names |= {n for n in e.names if n in metrics and n != m.name}
            return names
        order, state = [], {}

        def visit(name, path):
            if state.get(name) == "done":
                return
            if state.get(name) == "visiting":
                cycle = path[path.index(name):] + [name]
                self.problem("/metrics/" + escape(name), "the expressions form a cycle: " + " -> ".join(cycle))
                return
            state[name] = "visiting"
            for d in sorted(deps(metrics[name])):
                visit(d, path + [name])
            state[name] = "done"
            order.append(metrics[name])
        for name in metrics:
            visit(name, [])
        return order

    # -- charts -----------------------------------------------------------
    def metric(self, name):
        return next((m for m in self.metrics if m.name == name), None)

    def _charts(self):
        specs = self.doc.get("charts")
        names = [m.name for m in self.metrics]
        if specs is None:
            return self._default_charts()
        charts = []
        for i, c in enumerate(specs):
            at = f"/charts/{i}"
            kind = c["type"]
            for key in c:
                if key not in CHART_KEYS[kind]:
                    self.problem(f"{at}/{escape(key)}", f"not used by a {kind} chart; allowed here: "
                                 + ", ".join(f'"{k}"' for k in sorted(CHART_KEYS[kind])))
            for k, name in enumerate(c.get("metrics", [])):
                m = self.metric(name)
                if m is None:
                    self.problem(f"{at}/metrics/{k}", f'no metric named "{name}"' + did_you_mean(name, names))
                elif kind == "pareto" and not m.has_error:
                    self.problem(f"{at}/metrics/{k}", f'"{name}" has no reference, so no error to chart against '
                                 'wall time; give it a "reference"')
            if "metric" in c:
                m = self.metric(c["metric"])
                if m is None:
                    self.problem(f"{at}/metric", f'no metric named "{c["metric"]}"' + did_you_mean(c["metric"], names))
                elif not m.has_error:
                    self.problem(f"{at}/metric", f'"{c["metric"]}" has no reference, so no error to shade the cells by')
            for key in ("x", "y", "panels"):
                if key in c and c[key] not in self.setting_names:
                    self.problem(f"{at}/{key}", f'no setting named "{c[key]}"'
                                 + did_you_mean(c[key], self.setting_names)
                                 + ("; settings: " + ", ".join(f'"{s}"' for s in self.setting_names)
                                    if self.setting_names else "; the variants have no settings"))
            chart = dict(c)
            if "metrics" not in chart and kind != "stability_map":
                chart["metrics"] = [m.name for m in self.metrics if m.charted and (m.has_error or kind != "pareto")]
            charts.append(chart)
        return _with_files(charts)

    def _default_charts(self):
        charted = [m for m in self.metrics if m.charted]
        charts = []
        with_error = [m.name for m in charted if m.has_error]
        if with_error:
            charts.append({"type": "pareto", "metrics": with_error})
        if "grid" in self.doc["variants"] and charted:
            charts.append({"type": "sweep", "x": self.doc["variants"]["grid"][0]["name"],
                           "metrics": [m.name for m in charted]})
        elif charted:
            charts.append({"type": "bars", "metrics": [m.name for m in charted]})
        return _with_files(charts)


def _with_files(charts):
    used = set()
    for c in charts:
        if "file" not in c:
            kind = c["type"]
            if kind == "sweep":
                stem = f"sweep_{c['x']}"
            elif kind == "stability_map":
                stem = f"stability_map_{c['x']}_{c['y']}"
            else:
                stem = kind
            name, k = stem + ".png", 2
            while name in used:
                name, k = f"{stem}_{k}.png", k + 1
            c["file"] = name
        used.add(c["file"])
    return charts
