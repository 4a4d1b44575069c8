# SPDX-License-Identifier: MIT
"""study.csv (one row per variant) and study.json (the same, machine-readable,
with the study as resolved)."""
import csv
import json
import math
import os

from .spec import format_value


def _number(value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def columns(study):
    cols = ["variant"] + list(study.setting_names)
    cols += ["status", "reused", "error", "suggested_dt", "wall_time_s", "particle_steps_per_s", "steps"]
    for m in study.metrics:
        cols += [m.name, m.name + "_error"]
    return cols + ["run_dir"]


def csv_row(study, row):
    out = {"variant": row["variant"], "status": row["status"], "reused": "true" if row["reused"] else "false",
           "error": row["error"] or "", "suggested_dt": _number(row["suggested_dt"]),
           "wall_time_s": _number(row["wall_time_s"]), "particle_steps_per_s": _number(row["particle_steps_per_s"]),
           "steps": _number(row["steps"]), "run_dir": os.path.join("runs", row["dir"])}
    for name in study.setting_names:
        out[name] = format_value(row["settings"][name]) if name in row["settings"] else ""
    for m in study.metrics:
        entry = row["metrics"].get(m.name, {})
        out[m.name] = _number(entry.get("value"))
        out[m.name + "_error"] = _number(entry.get("error")) if m.has_error else ""
    return out


def write_csv(path, study, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns(study), lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow(csv_row(study, row))
    os.replace(tmp, path)


def _json_safe(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_json_safe(v) for v in value]
    return value


def write_json(path, info, study, rows, charts):
    variants = []
    for row in rows:
        variants.append({
            "variant": row["variant"], "run_dir": os.path.join("runs", row["dir"]), "settings": row["settings"],
            "status": row["status"], "reused": row["reused"], "error": row["error"], "failure": row["failure"],
            "suggested_dt": row["suggested_dt"], "exit_code": row["exit_code"], "wall_time_s": row["wall_time_s"],
            "particle_steps_per_s": row["particle_steps_per_s"], "steps": row["steps"],
            "run_values": row["run_values"],
            "metrics": {m.name: {**row["metrics"].get(m.name, {}), "error_kind": m.error_kind if m.has_error else None}
                        for m in study.metrics}})
    doc = {"study_file": info["study_file"], "study_path": info["study_path"], "base": info["base_path"],
           "granula": info["granula_version"], "reference_variant": study.reference_variant,
           "settings": study.setting_names, "metrics": [m.name for m in study.metrics],
           "variants": variants, "charts": charts, "study": study.doc}
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(_json_safe(doc), f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


def pareto_front(points):
    """The indices of the non-dominated (wall time, error) points, by wall time:
    no other point is at least as fast and as accurate and better in one."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front
