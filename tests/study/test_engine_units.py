# SPDX-License-Identifier: MIT
"""granula study's engine without granula: the expression evaluator, the
distribution distances and the reductions against values computed by hand,
the variants a study makes, and the study checks' messages."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

from granula_study.expr import Expr, ExprError  # noqa: E402
from granula_study.metrics import (error_of, ks_distance, reduce, relative_wasserstein,  # noqa: E402
                                   wasserstein_distance)
from granula_study.spec import Study, StudyError, format_value  # noqa: E402
from granula_study.results import pareto_front  # noqa: E402


class ExprTest(unittest.TestCase):
    def test_arithmetic_and_functions(self):
        env = {"ke_end": 0.81, "ke_start": 1.0, "viscosity": 2.0, "t_end": 0.5}
        self.assertAlmostEqual(Expr("sqrt(ke_end / ke_start)").evaluate(env), 0.9, places=15)
        self.assertAlmostEqual(Expr("1e-3*exp(-viscosity*t_end)").evaluate(env), 1e-3 * math.exp(-1.0), places=18)
        self.assertEqual(Expr("2 ** 3 ** 2").evaluate({}), 512.0)  # right-associative, as in Python
        self.assertEqual(Expr("-2 ** 2").evaluate({}), -4.0)
        self.assertEqual(Expr("(1 + 2) * 3 - 4 / 8").evaluate({}), 8.5)
        self.assertEqual(Expr("+5 - -3").evaluate({}), 8.0)
        self.assertEqual(Expr("min(3, 1, 2) + max(4, 6) + abs(-2)").evaluate({}), 9.0)
        self.assertAlmostEqual(Expr("log(exp(2)) + log10(1000)").evaluate({}), 5.0, places=14)
        self.assertAlmostEqual(Expr("pi / 2").evaluate({}), math.pi / 2, places=15)
        # cos(60 deg) = 1/2, sin(30 deg) = 1/2, tan(45 deg) = 1
        self.assertAlmostEqual(Expr("cos(60 * pi / 180) + sin(30 * pi / 180) + tan(pi / 4)").evaluate({}), 2.0, places=14)
        self.assertEqual(Expr("a * b").names, {"a", "b"})
        self.assertEqual(Expr("sqrt(pi * x)").names, {"x"})

    def test_ieee_results_instead_of_exceptions(self):
        self.assertEqual(Expr("1 / 0").evaluate({}), math.inf)
        self.assertEqual(Expr("-1 / 0").evaluate({}), -math.inf)
        self.assertTrue(math.isnan(Expr("0 / 0").evaluate({})))
        self.assertTrue(math.isnan(Expr("sqrt(-1)").evaluate({})))
        self.assertEqual(Expr("log(0)").evaluate({}), -math.inf)
        self.assertTrue(math.isnan(Expr("(-8) ** 0.5").evaluate({})))
        self.assertEqual(Expr("exp(1000)").evaluate({}), math.inf)

    def test_refuses_what_is_not_arithmetic(self):
        for text in ("__import__('os')", "a.b", "a[0]", "lambda: 1", "x if y else z", "a < b", "'text'",
                     "open('f')", "sqrt(x, y)", "min()", "sqrt(x=1)", "7 % 2", "a and b", "True", "f(x)",
                     "sqrt", "1 +"):
            with self.assertRaises(ExprError, msg=text):
                Expr(text)

    def test_unknown_and_non_numeric_names(self):
        with self.assertRaisesRegex(ExprError, "unknown name b"):
            Expr("a + b").evaluate({"a": 1})
        with self.assertRaisesRegex(ExprError, "not a number"):
            Expr("a + 1").evaluate({"a": "implicit"})


class DistanceTest(unittest.TestCase):
    def test_ks_by_hand(self):
        # F_a, F_b on {1,2,3} and {2,3,4}: at 1: 1/3 vs 0; at 2: 2/3 vs 1/3; at 3: 1 vs 2/3; at 4: 1 vs 1.
        self.assertAlmostEqual(ks_distance([1, 2, 3], [2, 3, 4]), 1 / 3, places=15)
        self.assertEqual(ks_distance([1, 2, 3], [3, 1, 2]), 0.0)
        self.assertEqual(ks_distance([0, 0], [5, 6, 7]), 1.0)  # disjoint supports
        # Unequal sizes: {1, 2} against {1, 1, 1, 4}: at 1: 1/2 vs 3/4 -> 1/4; at 2: 1 vs 3/4 -> 1/4.
        self.assertAlmostEqual(ks_distance([1, 2], [1, 1, 1, 4]), 0.25, places=15)

    def test_wasserstein_by_hand(self):
        # A shift by 1 moves every unit of mass by 1.
        self.assertAlmostEqual(wasserstein_distance([1, 2, 3], [2, 3, 4]), 1.0, places=15)
        # {0} against {0, 2}: half the mass moves by 2 -> 1.
        self.assertAlmostEqual(wasserstein_distance([0], [0, 2]), 1.0, places=15)
        # {0, 0, 3} against {1, 1, 1}: |F| differences 2/3 on [0, 1), 1/3 on [1, 3) -> 2/3 + 2/3.
        self.assertAlmostEqual(wasserstein_distance([0, 0, 3], [1, 1, 1]), 4 / 3, places=15)
        self.assertEqual(wasserstein_distance([5, 1], [1, 5]), 0.0)
        # Relative: over the reference's mean (3 for {2, 3, 4}).
        self.assertAlmostEqual(relative_wasserstein([1, 2, 3], [2, 3, 4]), 1 / 3, places=15)


class ReduceAndErrorTest(unittest.TestCase):
    def test_reductions(self):
        v = [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]  # mean 5, population std 2
        self.assertEqual(reduce(v, "first"), 2.0)
        self.assertEqual(reduce(v, "last"), 9.0)
        self.assertEqual(reduce(v, "mean"), 5.0)
        self.assertEqual(reduce(v, "std"), 2.0)
        self.assertEqual(reduce(v, "cv"), 0.4)
        self.assertEqual(reduce(v, "median"), 4.5)
        self.assertEqual(reduce([3.0, 1.0, 2.0], "median"), 2.0)
        self.assertEqual(reduce(v, "min"), 2.0)
        self.assertEqual(reduce(v, "max"), 9.0)
        self.assertEqual(reduce(v, "count"), 8.0)
        self.assertEqual(reduce(v, "sum"), 40.0)

    def test_errors(self):
        self.assertAlmostEqual(error_of(0.88, 0.9, "relative"), 0.02 / 0.9, places=15)
        self.assertAlmostEqual(error_of(0.88, 0.9, "absolute"), 0.02, places=15)
        self.assertEqual(error_of(0.0, 0.0, "relative"), 0.0)
        self.assertEqual(error_of(1.0, 0.0, "relative"), math.inf)
        self.assertTrue(math.isnan(error_of(1.0, None, "relative")))


def study(**over):
    doc = {"base": "b.json",
           "variants": {"grid": [{"name": "dt", "pointer": "/time/dt", "values": [1e-6, 2e-6]},
                                 {"name": "scheme", "pointer": "/pipeline/1/params/scheme",
                                  "values": ["explicit", "implicit"]}]},
           "metrics": {"ke": {"timeseries": "kinetic_energy", "reduce": "last"}}}
    doc.update(over)
    return doc


class StudyTest(unittest.TestCase):
    def test_grid_variants_names_and_operations(self):
        s = Study(study(set={"/time/duration": 0.05, "/pipeline/3": {"plugin": "process.spray_zone"}}))
        self.assertEqual([v.name for v in s.variants],
                         ["dt=1e-06,scheme=explicit", "dt=1e-06,scheme=implicit",
                          "dt=2e-06,scheme=explicit", "dt=2e-06,scheme=implicit"])
        ops = s.variants[1].operations
        self.assertEqual(ops[0], {"op": "add", "path": "/time/duration", "value": 0.05})
        self.assertEqual(ops[1], {"op": "replace", "path": "/pipeline/3", "value": {"plugin": "process.spray_zone"}})
        self.assertEqual(ops[-1], {"op": "add", "path": "/pipeline/1/params/scheme", "value": "implicit"})
        self.assertEqual(s.variants[0].settings, {"dt": 1e-6, "scheme": "explicit"})
        self.assertEqual(s.setting_names, ["dt", "scheme"])
        self.assertEqual(format_value(1e-4), "0.0001")
        self.assertEqual(format_value(True), "true")
        # Default charts: no metric has a reference, so no pareto; a sweep over the first axis.
        self.assertEqual([c["type"] for c in s.charts], ["sweep"])

    def test_list_variants_folders(self):
        s = Study(study(variants={"list": [
            {"name": "E/10", "settings": {"stiffness_factor": 0.1}, "set": {"/materials/0/youngs_modulus": 5e8},
             "patch": [{"op": "remove", "path": "/pipeline/3"}]},
            {"name": "E:10"}]}))
        self.assertEqual([v.dir for v in s.variants], ["E_10", "E_10-2"])
        self.assertEqual(s.variants[0].operations, [
            {"op": "add", "path": "/materials/0/youngs_modulus", "value": 5e8},
            {"op": "remove", "path": "/pipeline/3"}])
        self.assertEqual([c["type"] for c in s.charts], ["bars"])

    def test_problems_at_their_pointers(self):
        doc = study(reference_variant="dt=1e-6,scheme=explicit",
                    set={"time/dt": 1},
                    metrics={"ke_end": {"timeseries": "kinetic_energy", "reduce": "last"},
                             "r": {"expr": "sqrt(ke_ned)", "reference": {"value": 1}},
                             "w": {"timeseries": "kinetic_energy", "window": [0.2, 0.1]},
                             "s": {"summary": "/steps", "reduce": "mean"},
                             "a": {"expr": "b"}, "b": {"expr": "a + 1"}},
                    charts=[{"type": "sweep", "x": "dtt", "metrics": ["rr"]},
                            {"type": "pareto", "metrics": ["ke_end"]}])
        with self.assertRaises(StudyError) as c:
            Study(doc, "s.json")
        text = str(c.exception)
        self.assertTrue(text.startswith("error: s.json: "), text)
        for expected in ('/reference_variant: no variant named "dt=1e-6,scheme=explicit"; did you mean '
                         '"dt=1e-06,scheme=explicit"?',
                         "/set/time~1dt: expected a JSON pointer",
                         '/metrics/r/expr: unknown name ke_ned; did you mean "ke_end"?',
                         '/metrics/w: a timeseries metric needs "reduce"',
                         "/metrics/w/window: expected [t0, t1] with t0 <= t1",
                         '/metrics/s/reduce: not used by a summary metric',
                         "the expressions form a cycle",
                         '/charts/0/x: no setting named "dtt"; did you mean "dt"?',
                         '/charts/0/metrics/0: no metric named "rr"',
                         '/charts/1/metrics/0: "ke_end" has no reference'):
            self.assertIn(expected, text)


class MatchReferenceTest(unittest.TestCase):
    """{"reference": {"match": {...}}}: a reference per group of variants."""

    def doc(self, match):
        return study(metrics={"f": {"expr": "dt * 1e6 + scheme_index",
                                    "reference": {"match": match}}},
                     variants={"list": [
                         {"name": f"{scheme} dt={dt:g}", "settings": {"dt": dt, "scheme": scheme,
                                                                         "scheme_index": k}}
                         for k, scheme in enumerate(["explicit", "implicit"]) for dt in (1e-6, 2e-6)]})

    def test_each_variant_gets_the_one_with_the_matched_settings(self):
        s = Study(self.doc({"dt": 1e-6}))
        self.assertEqual(s.metric("f").match_reference,
                         {"explicit dt=1e-06": "explicit dt=1e-06", "explicit dt=2e-06": "explicit dt=1e-06",
                          "implicit dt=1e-06": "implicit dt=1e-06", "implicit dt=2e-06": "implicit dt=1e-06"})
        # Values f = dt/1e-6 + scheme_index: explicit 1, 2; implicit 2, 3. Errors
        # against the same scheme's dt = 1e-6: 0, 1/1; 0, 1/2.
        from granula_study.metrics import compute_all
        rows = [{"variant": v.name, "status": "completed", "settings": v.settings, "run_values": {}}
                for v in s.variants]
        compute_all(s, rows, {r["variant"]: None for r in rows})
        errors = {r["variant"]: r["metrics"]["f"]["error"] for r in rows}
        self.assertEqual(errors["explicit dt=1e-06"], 0.0)
        self.assertAlmostEqual(errors["explicit dt=2e-06"], 1.0, places=12)
        self.assertEqual(errors["implicit dt=1e-06"], 0.0)
        self.assertAlmostEqual(errors["implicit dt=2e-06"], 0.5, places=12)
        # An unstable reference leaves its group without an error, saying why.
        rows[2]["status"] = "unstable"
        compute_all(s, rows, {r["variant"]: None for r in rows})
        self.assertTrue(math.isnan(rows[3]["metrics"]["f"]["error"]))
        self.assertIn("is unstable", rows[3]["metrics"]["f"]["problem"])

    def test_unknown_settings_and_missing_groups_are_refused(self):
        with self.assertRaises(StudyError) as c:
            Study(self.doc({"dtt": 1e-6}), "s.json")
        self.assertIn('/metrics/f/reference/match/dtt: no setting named "dtt"; did you mean "dt"?', str(c.exception))
        with self.assertRaises(StudyError) as c:
            Study(self.doc({"dt": 5e-6}), "s.json")
        self.assertIn('/metrics/f/reference/match: variant "explicit dt=1e-06" has no reference: '
                      'no variant has its settings with dt=5e-06', str(c.exception))


class ParetoTest(unittest.TestCase):
    def test_front(self):
        # (wall time, error): 1 and 3 are dominated by 0 and 2.
        pts = [(1.0, 0.5), (2.0, 0.6), (3.0, 0.1), (4.0, 0.1), (5.0, 0.01)]
        self.assertEqual(pareto_front(pts), [0, 2, 4])


if __name__ == "__main__":
    unittest.main()
