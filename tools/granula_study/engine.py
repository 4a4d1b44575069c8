# SPDX-License-Identifier: MIT
"""The study from start to end: check the study and every variant's config,
run what is not reused, classify each run, compute the metrics, write
study.csv, study.json and the charts. `granula study` runs this with the
study it validated against kernel/config/study_schema.json."""
import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

from . import metrics as metrics_mod
from . import results, reuse
from .runner import Finished, Job, Started, default_jobs, make_runner
from .spec import Study, StudyError


def log(message):
    print(message, file=sys.stderr, flush=True)


def format_duration(seconds):
    if seconds is None or not math.isfinite(seconds) or seconds < 0:
        return "--:--:--"
    total = int(seconds + 0.5)
    return f"{total // 3600:02d}:{total // 60 % 60:02d}:{total % 60:02d}"


def config_text(base_path, operations):
    """A variant's config.json: the study's base, its relative paths kept
    relative to the base's folder, and the variant's operations."""
    return json.dumps({"base": base_path, "relative_paths": "base", "patch": operations}, indent=2) + "\n"


def granula_version(granula):
    try:
        return subprocess.run([granula, "--version"], capture_output=True, text=True, timeout=60).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def plugin_files(granula):
    """id -> library file of every plugin on granula's plugin path."""
    try:
        out = subprocess.run([granula, "plugins", "--json"], capture_output=True, text=True, timeout=120).stdout
        return {p["id"]: p["file"] for p in json.loads(out) if isinstance(p, dict) and "id" in p and "file" in p}
    except (OSError, subprocess.SubprocessError, ValueError):
        return {}


def last_error(log_path, limit=400):
    """The last error of a run's log: an `error:` line (with the indented
    problem lines under it) or a `[error]` log line."""
    try:
        with open(log_path, errors="replace") as f:
            lines = f.read().splitlines()
    except OSError:
        return ""
    for i in range(len(lines) - 1, -1, -1):
        if lines[i].startswith("error:") or lines[i].startswith("[error]") or lines[i].startswith("terminate called"):
            text = [lines[i].strip()]
            for follow in lines[i + 1:]:
                if not follow.startswith("  "):
                    break
                text.append(follow.strip())
            joined = "; ".join(text)
            return joined if len(joined) <= limit else joined[:limit] + "..."
    return ""


def read_summary(run_dir):
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = json.load(f)
        return s if isinstance(s, dict) else None
    except (OSError, ValueError):
        return None


def classify(exit_code, run_dir, log_path):
    """(status, error, failure) of a finished run: completed (exit 0, a
    summary and a time series), unstable (the stability guard stopped it:
    summary status "failed" with a failure of kind "stability"), or failed
    (anything else), with the error text of the summary or the log."""
    summary = read_summary(run_dir)
    failure = summary.get("failure") if summary else None
    if not isinstance(failure, dict):
        failure = None
    if summary and summary.get("status") == "failed" and failure and failure.get("kind") == "stability":
        return "unstable", one_line(summary.get("error") or f"stability check {failure.get('check')} failed"), failure
    if exit_code == 0 and summary is not None and summary.get("status", "completed") == "completed":
        if not os.path.isfile(os.path.join(run_dir, "timeseries.csv")):
            return "failed", "the run wrote no timeseries.csv", None
        return "completed", "", None
    if exit_code == 0 and summary is None:
        return "failed", "granula run exited with 0 but wrote no summary.json", None
    error = (summary or {}).get("error") or last_error(log_path)
    if not error:
        error = f"granula run exited with status {exit_code}" + (
            f" (signal {exit_code - 128})" if exit_code > 128 else "") + "; see run.log"
    return "failed", one_line(error), failure


def one_line(text):
    return " ".join(str(text).split())


def check_variants(granula, study, texts, out, jobs):
    """granula check on every variant's config (written to a scratch folder
    laid out like OUT/runs). Returns the report of those refused, or ""."""
    scratch = tempfile.mkdtemp(prefix="granula-study-check-")
    try:
        def check(v):
            d = os.path.join(scratch, v.dir)
            os.makedirs(d)
            path = os.path.join(d, "config.json")
            with open(path, "w") as f:
                f.write(texts[v.name])
            r = subprocess.run([granula, "check", path], capture_output=True, text=True,
                               stdin=subprocess.DEVNULL)
            shown = os.path.join(os.path.relpath(out), "runs", v.dir, "config.json")
            return v, r.returncode, (r.stderr or r.stdout).replace(path, shown).strip()
        with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            outcomes = list(pool.map(check, study.variants))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    bad = [(v, text) for v, code, text in outcomes if code != 0]
    if not bad:
        return ""
    lines = []
    for v, text in bad:
        lines.append(f'error: {study.source}: variant "{v.name}" ({v.defined_at}) is not a valid run config:')
        lines.append(text)
    lines.append(f"error: {study.source}: {len(bad)} of {len(study.variants)} variant"
                 f"{'s' if len(study.variants) != 1 else ''} refused; nothing was run")
    return "\n".join(lines)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="granula_study.py", description=__doc__)
    p.add_argument("--input", required=True, help="the validated study, as granula study writes it")
    p.add_argument("--granula", required=True, help="the granula executable")
    p.add_argument("--out", required=True, help="the study's output folder")
    p.add_argument("--jobs", type=int)
    p.add_argument("--threads", type=int)
    p.add_argument("--rerun", action="store_true")
    p.add_argument("--dry-run", action="store_true")
    p.add_argument("--no-charts", action="store_true", help="write study.csv and study.json only")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    # granula study waits with SIGINT ignored, which its children inherit: take it back.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    with open(args.input) as f:
        info = json.load(f)
    try:
        study = Study(info["study"], info["study_file"])
    except StudyError as e:
        log(str(e))
        return 1
    granula = os.path.abspath(args.granula)
    runner_spec = study.doc.get("runner", {})
    threads = args.threads if args.threads is not None else runner_spec.get("threads", 1)
    jobs = default_jobs(args.jobs if args.jobs is not None else runner_spec.get("jobs", 0), threads)
    out = os.path.abspath(args.out)
    runs_dir = os.path.join(out, "runs")
    version = granula_version(granula)
    info["granula_version"] = version
    fingerprints = reuse.Fingerprints(granula, version, plugin_files(granula), info["base_path"])
    texts = {v.name: config_text(info["base_path"], v.operations) for v in study.variants}

    reused, to_run = {}, []
    for v in study.variants:
        stamp, why = (None, "--rerun") if args.rerun else reuse.reusable(
            os.path.join(runs_dir, v.dir), texts[v.name], threads, fingerprints)
        if stamp is not None:
            reused[v.name] = stamp
        else:
            to_run.append((v, why))

    report = check_variants(granula, study, texts, out, jobs)
    if report:
        log(report)
        return 1
    n = len(study.variants)
    log(f"study {study.source}: {n} variant{'s' if n != 1 else ''}, all valid; {len(reused)} reused, "
        f"{len(to_run)} to run")
    if args.dry_run:
        for v in study.variants:
            what = "reuse" if v.name in reused else "run  "
            ops = "; ".join(f"{o['op']} {o['path']}" + (f" = {json.dumps(o['value'])[:60]}" if "value" in o else "")
                            for o in v.operations)
            print(f"{what} {v.name}  ->  runs/{v.dir}  ({ops or 'the base as is'})")
        return 0

    os.makedirs(runs_dir, exist_ok=True)
    finished = run_variants(study, to_run, texts, granula, runs_dir, jobs, threads, fingerprints)
    if finished is None:
        return 130

    rows, runs = [], {}
    for v in study.variants:
        run_dir = os.path.join(runs_dir, v.dir)
        stamp = reused.get(v.name) or finished.get(v.name)
        rows.append(make_row(v, run_dir, stamp, v.name in reused))
        runs[v.name] = metrics_mod.RunData(run_dir)
        rows[-1]["run_values"] = runs[v.name].run_values(rows[-1]["wall_time_s"])
    metrics_mod.compute_all(study, rows, runs)
    for row in rows:
        if row["status"] != "completed":
            continue
        for m in study.metrics:
            entry = row["metrics"][m.name]
            if entry["problem"] and not entry["problem"].startswith("the reference variant"):
                row["status"], row["error"] = "failed", f"metric {m.name}: {entry['problem']}"
            elif math.isnan(entry["value"]):
                row["status"], row["error"] = "failed", f"metric {m.name} is NaN"
            else:
                continue
            log(f"failed {row['variant']}: {row['error']}")
            break

    results.write_csv(os.path.join(out, "study.csv"), study, rows)
    log(f"wrote {os.path.join(os.path.relpath(out), 'study.csv')}")
    chart_files, status = [], 0
    if not args.no_charts:
        from . import charts  # matplotlib only where charts are drawn
        os.makedirs(os.path.join(out, "charts"), exist_ok=True)
        for chart in study.charts:
            path = os.path.join(out, "charts", chart["file"])
            try:
                charts.draw(chart, study, rows, path)
                chart_files.append(os.path.join("charts", chart["file"]))
                log(f"wrote {os.path.relpath(path)}")
            except Exception as e:  # a chart that cannot be drawn fails the command, after the CSV
                log(f"error: chart {chart['file']}: {type(e).__name__}: {e}")
                status = 1
    results.write_json(os.path.join(out, "study.json"), info, study, rows, chart_files)
    counts = {s: sum(1 for r in rows if r["status"] == s) for s in ("completed", "unstable", "failed")}
    log(f"study done: {counts['completed']} completed, {counts['unstable']} unstable, {counts['failed']} failed "
        f"({len(reused)} reused); {os.path.relpath(out)}/study.csv")
    return status


def make_row(v, run_dir, stamp, was_reused):
    summary = read_summary(run_dir) or {}
    failure = stamp.get("failure")
    row = {"variant": v.name, "dir": v.dir, "settings": v.settings, "status": stamp["status"],
           "reused": was_reused, "error": stamp.get("error", ""), "failure": failure,
           "suggested_dt": failure.get("suggested_dt") if isinstance(failure, dict) else None,
           "exit_code": stamp.get("exit_code"), "wall_time_s": stamp.get("wall_time_s"),
           "particle_steps_per_s": summary.get("particle_steps_per_s"), "steps": summary.get("steps")}
    return row


def run_variants(study, to_run, texts, granula, runs_dir, jobs, threads, fingerprints):
    """Runs the variants; returns {name: stamp} of those that finished, or
    None when interrupted (what finished is stamped and kept)."""
    done = {}
    if not to_run:
        return done
    runner = make_runner(study.doc.get("runner", {}).get("type", "local"), granula, jobs)
    for v, why in to_run:
        run_dir = os.path.join(runs_dir, v.dir)
        if os.path.isdir(run_dir):
            shutil.rmtree(run_dir)
        os.makedirs(run_dir)
        config = os.path.join(run_dir, "config.json")
        with open(config, "w") as f:
            f.write(texts[v.name])
        runner.submit(Job(v.name, run_dir, config, threads, os.path.join(run_dir, "run.log")))
    total = len(to_run)
    log(f"running {total} variant{'s' if total != 1 else ''}: {runner.describe()}, {threads} thread"
        f"{'s' if threads != 1 else ''} each")
    start = time.monotonic()
    try:
        for event in runner.events():
            if isinstance(event, Started):
                log(f"[{len(done)}/{total}] started {event.job.variant}")
                continue
            assert isinstance(event, Finished)
            job = event.job
            if event.interrupted:
                status, failure = "failed", None
                error = f"interrupted (signal {event.exit_code - 128}); runs again next time"
            else:
                status, error, failure = classify(event.exit_code, job.run_dir, job.log)
            stamp = {"variant": job.variant, "status": status, "error": error, "failure": failure,
                     "exit_code": event.exit_code, "wall_time_s": event.wall_time_s,
                     "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                     "fingerprint": fingerprints.of(texts[job.variant], threads, reuse.run_plugins(job.run_dir))}
            if not event.interrupted:
                reuse.write_stamp(job.run_dir, stamp)
            done[job.variant] = stamp
            k = len(done)
            elapsed = time.monotonic() - start
            eta = elapsed / k * (total - k)
            note = f": {error}" if error else ""
            if len(note) > 160:
                note = note[:157] + "..."
            log(f"[{k}/{total}] {status} {job.variant} in {event.wall_time_s:.1f} s{note}; "
                f"ETA {format_duration(eta) if k < total else 'done'}")
    except KeyboardInterrupt:
        runner.cancel()
        log(f"interrupted: {len(done)} of {total} variants finished and are kept; "
            "run the study again to run the others")
        return None
    return done
