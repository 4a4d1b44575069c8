# SPDX-License-Identifier: MIT
"""`granula study` end to end through the real executable: a time-step study
on three binary Hertz impacts (restitution 0.9, no gravity) with one step far
past the stable limit, and a list study that swaps the contact plugin. Checks
study.csv, the charts (decoded, not blank), reuse and --rerun, --dry-run,
the refusals of a bad study file, and the run without matplotlib.

Environment: GRANULA_EXECUTABLE, GRANULA_SOURCE_DIR, GRANULA_TEST_SCRATCH."""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
GRANULA = os.environ.get("GRANULA_EXECUTABLE", "")
SOURCE = os.environ.get("GRANULA_SOURCE_DIR", os.path.join(HERE, "..", ".."))
SCRATCH = os.environ.get("GRANULA_TEST_SCRATCH", os.path.join(HERE, "scratch"))
PNG_STATS = os.path.join(SOURCE, "tests", "plot", "png_stats.py")
# A chart must decode and show data: grey_std (spread of the grey level,
# 0 for a blank page, about 0.1 for empty axes with titles) above 0.02, and
# some pixels in colour (markers, lines, cells; the frame and text are grey).
# The same bounds as tests/plot/plot_test.cpp.
MIN_GREY_STD = 0.02
MIN_COLORED = 0.001
# At dt = 1e-7 s a contact of about 60 us takes 600 steps; velocity Verlet's
# error in the restitution is then below 1e-4 (measured 3e-5). 0.2 % leaves
# room and still tells e = 0.9 from anything a broken law would give.
RESTITUTION_TOLERANCE = 0.002


def run(args, cwd, env=None):
    r = subprocess.run([GRANULA] + args, cwd=cwd, capture_output=True, text=True, env=env, timeout=300)
    return r.returncode, r.stdout, r.stderr


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text != "" else math.nan


class TimeStepStudy(unittest.TestCase):
    """One run of the study shared by the checks; reuse and --rerun last."""

    @classmethod
    def setUpClass(cls):
        cls.dir = os.path.join(SCRATCH, "time_step")
        shutil.rmtree(cls.dir, ignore_errors=True)
        os.makedirs(cls.dir)
        for name in ("impacts.json", "impacts_particles.csv", "time_step_study.json", "contact_law_study.json"):
            shutil.copy(os.path.join(HERE, name), cls.dir)
        cls.code, cls.out, cls.err = run(["study", "time_step_study.json"], cls.dir)
        cls.out_dir = os.path.join(cls.dir, "time_step_study-out")

    def rows(self):
        return {r["variant"]: r for r in read_csv(os.path.join(self.out_dir, "study.csv"))}

    def test_1_csv(self):
        self.assertEqual(self.code, 0, self.err)
        rows = self.rows()
        names = ["dt=1e-07,e_in=0.9", "dt=5e-07,e_in=0.9", "dt=2e-06,e_in=0.9", "dt=0.0001,e_in=0.9"]
        self.assertEqual(list(rows), names)
        header = list(next(iter(rows.values())).keys())
        for column in ("variant", "dt", "e_in", "status", "reused", "error", "suggested_dt", "wall_time_s",
                       "particle_steps_per_s", "steps", "restitution", "restitution_error", "contact_time",
                       "contact_time_error", "overlap", "overlap_error", "run_dir"):
            self.assertIn(column, header)
        self.assertEqual([rows[n]["status"] for n in names], ["completed"] * 3 + ["unstable"], self.err)
        for n in names[:3]:
            r = rows[n]
            self.assertEqual(r["error"], "")
            self.assertGreater(number(r["wall_time_s"]), 0)
            self.assertGreater(number(r["particle_steps_per_s"]), 0)
            self.assertEqual(int(r["steps"]), round(1.2e-4 / float(r["dt"])))
            # The error column is |m - ref| / |ref| with ref = e_in = 0.9 (an expression of the settings).
            e = number(r["restitution"])
            self.assertAlmostEqual(number(r["restitution_error"]), abs(e - 0.9) / 0.9, delta=1e-12)
            # contact time of the same ended contacts, from two columns: the same numbers
            self.assertAlmostEqual(number(r["contact_time_from_ends"]), number(r["contact_time"]), delta=1e-15)
            # ke_late: a window mean with an absolute error against 0
            self.assertAlmostEqual(number(r["ke_late_error"]), abs(number(r["ke_late"])), delta=1e-18)
        fine = rows[names[0]]
        self.assertAlmostEqual(number(fine["restitution"]), 0.9, delta=RESTITUTION_TOLERANCE * 0.9)
        # Elastic Hertz theory for these pellets at 1 m/s: 59 us; damping lengthens it a little.
        self.assertGreater(number(fine["contact_time"]), 5.5e-5)
        self.assertLess(number(fine["contact_time"]), 6.5e-5)
        # The reference variant against itself: no error, also for the distribution.
        self.assertEqual(number(fine["contact_time_error"]), 0.0)
        self.assertEqual(number(fine["overlap_error"]), 0.0)
        ct_ref = number(fine["contact_time"])
        for n in names[1:3]:
            r = rows[n]
            self.assertAlmostEqual(number(r["contact_time_error"]), abs(number(r["contact_time"]) - ct_ref) / ct_ref,
                                   delta=1e-12)
            self.assertGreaterEqual(number(r["overlap_error"]), 0.0)
        # Past the stable step: the guard stops the run, with its error and a smaller step.
        bad = rows[names[3]]
        self.assertIn("stability", bad["error"].lower() + json.dumps(self.failure(names[3])))
        self.assertGreater(number(bad["suggested_dt"]), 0)
        self.assertLess(number(bad["suggested_dt"]), 1e-4)
        self.assertIn("unstable", self.err)  # the progress line
        self.assertIn("[4/4]", self.err)
        with open(os.path.join(self.out_dir, "study.json")) as f:
            doc = json.load(f)
        self.assertEqual([v["variant"] for v in doc["variants"]], names)
        self.assertEqual(doc["study"]["reference_variant"], names[0])
        self.assertEqual(doc["variants"][3]["failure"]["kind"], "stability")

    def failure(self, name):
        with open(os.path.join(self.out_dir, "study.json")) as f:
            doc = json.load(f)
        return next(v for v in doc["variants"] if v["variant"] == name)["failure"]

    def test_2_charts(self):
        self.assertEqual(self.code, 0, self.err)
        charts = sorted(os.listdir(os.path.join(self.out_dir, "charts")))
        self.assertEqual(charts, ["pareto.png", "stability_map_dt_e_in.png", "sweep_dt.png"])
        check_pngs(self, [os.path.join(self.out_dir, "charts", c) for c in charts])

    def test_3_reuse_then_rerun(self):
        self.assertEqual(self.code, 0, self.err)
        summaries = {}
        for name in os.listdir(os.path.join(self.out_dir, "runs")):
            path = os.path.join(self.out_dir, "runs", name, "summary.json")
            summaries[path] = os.stat(path).st_mtime_ns
        self.assertEqual(len(summaries), 4)
        code, _, err = run(["study", "time_step_study.json"], self.dir)
        self.assertEqual(code, 0, err)
        self.assertEqual({r["reused"] for r in self.rows().values()}, {"true"}, err)
        self.assertIn("4 reused, 0 to run", err)
        for path, mtime in summaries.items():
            self.assertEqual(os.stat(path).st_mtime_ns, mtime, path)
        # The statuses and values of reused runs are those of the first invocation.
        self.assertEqual([r["status"] for r in self.rows().values()], ["completed"] * 3 + ["unstable"])
        code, _, err = run(["study", "time_step_study.json", "--rerun", "--jobs", "2"], self.dir)
        self.assertEqual(code, 0, err)
        self.assertEqual({r["reused"] for r in self.rows().values()}, {"false"}, err)
        for path, mtime in summaries.items():
            self.assertGreater(os.stat(path).st_mtime_ns, mtime, path)

    def test_4_dry_run_runs_nothing(self):
        out = os.path.join(self.dir, "dry")
        code, stdout, err = run(["study", "time_step_study.json", "--dry-run", "--out", out], self.dir)
        self.assertEqual(code, 0, err)
        self.assertIn("4 variants, all valid", err)
        self.assertEqual(len([line for line in stdout.splitlines() if line.startswith("run ")]), 4, stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "runs")))

    def test_5_list_study_swaps_a_plugin_and_records_failures(self):
        code, _, err = run(["study", "contact_law_study.json"], self.dir)
        self.assertEqual(code, 0, err)
        out = os.path.join(self.dir, "contact_law_study-out")
        rows = read_csv(os.path.join(out, "study.csv"))
        self.assertEqual([r["variant"] for r in rows], ["hertz", "linear/spring", "hertz, no contacts.csv"])
        self.assertEqual([r["law"] for r in rows], ["hertz", "linear", "hertz"])
        self.assertEqual([r["status"] for r in rows], ["completed", "completed", "failed"])
        self.assertIn("no contacts.csv", rows[2]["error"])
        with open(os.path.join(out, "runs", "linear_spring", "resolved_config.json")) as f:
            self.assertEqual(json.load(f)["pipeline"][0]["plugin"], "contact.linear_spring_dashpot")
        for r in rows[:2]:  # both laws were given e = 0.9; each gives it within 1 %
            self.assertAlmostEqual(number(r["restitution"]), 0.9, delta=0.009)
        charts = sorted(os.listdir(os.path.join(out, "charts")))
        self.assertEqual(charts, ["bars.png", "pareto.png"])
        check_pngs(self, [os.path.join(out, "charts", c) for c in charts])


def check_pngs(test, paths):
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    r = subprocess.run([python, PNG_STATS] + paths, capture_output=True, text=True)
    test.assertEqual(r.returncode, 0, r.stderr)
    stats = json.loads(r.stdout)
    for path in paths:
        s = stats[path]
        test.assertNotIn("error", s, path)
        test.assertGreater(s["width"], 300, path)
        test.assertGreater(s["grey_std"], MIN_GREY_STD, path)
        test.assertGreater(s["colored"], MIN_COLORED, path)


class Refusals(unittest.TestCase):
    def setUp(self):
        self.dir = os.path.join(SCRATCH, "refusals", self._testMethodName)
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)
        for name in ("impacts.json", "impacts_particles.csv"):
            shutil.copy(os.path.join(HERE, name), self.dir)
        with open(os.path.join(HERE, "time_step_study.json")) as f:
            self.study = json.load(f)

    def write(self, doc):
        path = os.path.join(self.dir, "s.json")
        with open(path, "w") as f:
            json.dump(doc, f, indent=2)
        return "s.json"

    def test_unknown_key_is_refused_at_its_pointer(self):
        self.study["metrics"]["restitution"]["refrence"] = self.study["metrics"]["restitution"].pop("reference")
        self.study["runner"]["job"] = 2
        code, _, err = run(["study", self.write(self.study)], self.dir)
        self.assertEqual(code, 1, err)
        self.assertIn("error: s.json: 2 problems", err)
        self.assertIn('/metrics/restitution/refrence: unknown key; did you mean "reference"?', err)
        self.assertIn('/runner/job: unknown key; did you mean "jobs"?', err)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "s-out")))

    def test_bad_pointers_are_refused(self):
        self.study["variants"]["grid"][0]["pointer"] = "time/dt"
        code, _, err = run(["study", self.write(self.study)], self.dir)
        self.assertEqual(code, 1, err)
        self.assertIn('error: s.json: 1 problem\n  /variants/grid/0/pointer: expected a string matching "^/"', err)
        # A pointer that names no key of the run config: the kernel refuses the variant, naming it.
        self.study["variants"]["grid"][0]["pointer"] = "/time/dtt"
        code, _, err = run(["study", self.write(self.study)], self.dir)
        self.assertEqual(code, 1, err)
        self.assertIn('variant "dt=1e-07,e_in=0.9" (/variants/grid) is not a valid run config', err)
        self.assertIn('/time/dtt: unknown key; did you mean "dt"?', err)
        self.assertIn("4 of 4 variants refused; nothing was run", err)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "s-out", "runs")))

    def test_syntax_error_names_line_and_column(self):
        with open(os.path.join(self.dir, "s.json"), "w") as f:
            f.write('{\n  "base": "impacts.json",\n  "variants": {,\n}\n')
        code, _, err = run(["study", "s.json"], self.dir)
        self.assertEqual(code, 1, err)
        self.assertIn("error: s.json: 1 problem\n  line 3, column", err)

    def test_without_matplotlib_the_csv_is_written_and_the_command_fails(self):
        # Debian's matplotlib lives in dist-packages, which `python3 -S` does not see.
        wrapper = os.path.join(self.dir, "python-without-matplotlib")
        python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
        with open(wrapper, "w") as f:
            f.write(f'#!/bin/sh\nexec {python} -S "$@"\n')
        os.chmod(wrapper, 0o755)
        if subprocess.run([wrapper, "-c", "import matplotlib"], capture_output=True).returncode == 0:
            self.skipTest(f"{python} -S still imports matplotlib")
        self.study["variants"]["grid"][0]["values"] = [2e-6]
        self.study["reference_variant"] = "dt=2e-06,e_in=0.9"
        code, _, err = run(["study", self.write(self.study), "--python", wrapper], self.dir)
        self.assertEqual(code, 1, err)
        self.assertIn("python3-matplotlib", err)
        self.assertIn("cannot import matplotlib", err)
        rows = read_csv(os.path.join(self.dir, "s-out", "study.csv"))
        self.assertEqual([r["status"] for r in rows], ["completed"])
        self.assertFalse(os.path.exists(os.path.join(self.dir, "s-out", "charts")))


if __name__ == "__main__":
    if not GRANULA or not os.path.exists(GRANULA):
        sys.exit("GRANULA_EXECUTABLE is not set to the granula executable")
    if subprocess.run(["/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable, "-c",
                       "import matplotlib"], capture_output=True).returncode != 0:
        print("skipped: no Python with matplotlib (python3-matplotlib) for the charts")
        sys.exit(77)
    unittest.main(verbosity=2)
