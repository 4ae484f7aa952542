#!/usr/bin/python3
"""Tests of the claims machinery (workflow/scripts/paper_stats.py, paper_claims.py, paper_tsv.py).

    /usr/bin/python3 tests/paper/test_paper_claims.py      (standard library unittest; run by
                                                             tests/cli/paper_machinery.sh under ctest)

The estimators are checked against exact answers (noise-free data), against their own stated error bars
(calibration over many noise draws), and on the SYNTHETIC fixture tables, whose planted transitions at 0.555 and
0.645 the claims must find, while a curve without a change must never be judged "reproduced".
"""
import math
import os
import random
import shutil
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "workflow", "scripts"))
import paper_branches as br  # noqa: E402
import paper_calibration as pcal  # noqa: E402
import paper_calibration_values as pcv  # noqa: E402
import paper_claims as pc  # noqa: E402
import paper_rules  # noqa: E402
import paper_latex as tex  # noqa: E402
import paper_stats as st  # noqa: E402
from paper_tsv import TableError, read_table  # noqa: E402

FIXTURE_TREE = os.path.join(ROOT, "tests", "paper", "fixtures")
FIXTURES = {"points": os.path.join(FIXTURE_TREE, "results", "tables", "points.tsv"),
            "global": os.path.join(FIXTURE_TREE, "results", "tables", "global.tsv"),
            "cutoffs": os.path.join(FIXTURE_TREE, "figures", "fig_cutoffs.tsv")}


def copy_fixtures(d):
    """The fixture tables in directory d, to be altered by a test: {name: path}."""
    out = {}
    for name, path in FIXTURES.items():
        out[name] = os.path.join(d, os.path.basename(path))
        shutil.copy(path, out[name])
    return out


def piecewise(xs, at, left, right):
    """y = left(x) below `at`, right(x) above: two lines (intercept, slope) meeting or not."""
    (l0, l1), (r0, r1) = left, right
    return [(l0 + l1 * x) if x < at else (r0 + r1 * x) for x in xs]


class TwoLineFit(unittest.TestCase):
    xs = [0.40, 0.45, 0.50, 0.55, 0.56, 0.57, 0.58, 0.59, 0.60]

    def test_exact_jump_and_slopes(self):
        ys = piecewise(self.xs, 0.555, (0.1, 0.2), (0.5, -0.3))
        fit = st.two_line_fit(self.xs, ys, [1.0] * len(ys), min_side=3, reach=5)
        self.assertEqual(fit["location"], 0.555)
        self.assertEqual(fit["bracket"], (0.55, 0.56))
        # Exact data: the lines are recovered to round-off (values O(1), a handful of sums: 1e-12 is generous).
        self.assertAlmostEqual(fit["jump"], (0.5 - 0.3 * 0.555) - (0.1 + 0.2 * 0.555), delta=1e-12)
        self.assertAlmostEqual(fit["slope_change"], -0.5, delta=1e-9)

    def test_curvature_far_from_the_gap_does_not_move_the_break(self):
        # A parabola on the right plus a jump at 0.555: with reach the break stays at the jump.
        xs = [0.40, 0.45, 0.50, 0.55] + [0.56 + 0.01 * i for i in range(10)]
        ys = [0.2 + 0.1 * x for x in xs[:4]] + [0.4 + 40 * (x - 0.56) ** 2 for x in xs[4:]]
        fit = st.two_line_fit(xs, ys, [1e4] * len(xs), min_side=3, reach=5)
        self.assertEqual(fit["location"], 0.555)

    def test_too_few_points(self):
        self.assertIsNone(st.two_line_fit([0.1, 0.2, 0.3, 0.4, 0.5], [1, 2, 3, 4, 5], [1] * 5, min_side=3))

    def test_jump_error_is_calibrated(self):
        # With the split fixed by a large jump, the scatter of the fitted jump over noise draws must match the
        # stated jump_se. 600 draws estimate a standard deviation to 1/sqrt(2*599) = 2.9%; allow 10% (3.5 sigma).
        se = 0.01
        truth = piecewise(self.xs, 0.555, (0.1, 0.2), (0.8, -0.3))
        rng = random.Random(1)
        jumps, stated = [], []
        for _ in range(600):
            ys = [y + rng.gauss(0, se) for y in truth]
            fit = st.two_line_fit(self.xs, ys, [1 / se ** 2] * len(ys), 3, 5, known_errors=True)
            self.assertEqual(fit["location"], 0.555)
            jumps.append(fit["jump"])
            stated.append(fit["jump_se"])
        mean = sum(jumps) / len(jumps)
        spread = math.sqrt(sum((j - mean) ** 2 for j in jumps) / (len(jumps) - 1))
        # The error-bar value of jump_se is that of the noise-free fit (no residual to inflate it); a noisy fit
        # states at least that.
        exact = st.two_line_fit(self.xs, truth, [1 / se ** 2] * len(truth), 3, 5, known_errors=True)["jump_se"]
        self.assertLess(abs(spread / exact - 1), 0.10)
        self.assertGreaterEqual(min(stated), exact * (1 - 1e-12))


class Breakpoint(unittest.TestCase):
    def test_interval_covers_a_noisy_jump(self):
        xs = [0.40, 0.45, 0.50, 0.55, 0.562, 0.57, 0.58, 0.59, 0.60, 0.61]
        truth = piecewise(xs, 0.556, (0.1, 0.2), (0.4, 0.1))
        rng = random.Random(2)
        curve = st.Curve([(x, y + rng.gauss(0, 0.01), 0.01) for x, y in zip(xs, truth)])
        fit = st.breakpoint(curve, 3, 5, draws=500)
        self.assertEqual(fit["location"], 0.556)
        self.assertLessEqual(fit["ci"][0], 0.556)
        self.assertGreaterEqual(fit["ci"][1], 0.556)
        z, sign = pc.change_z(fit)
        # The jump is 0.4+0.0556-0.1-0.1112 = 0.244, its error ~0.01: far above the 3-sigma threshold.
        self.assertGreater(z, 10)
        self.assertEqual(sign, 1)

    def test_same_input_same_answer(self):
        curve = st.Curve([(0.1 * i, math.sin(i), 0.05) for i in range(10)])
        self.assertEqual(st.breakpoint(curve, 3, 5, draws=200), st.breakpoint(curve, 3, 5, draws=200))


class Lines(unittest.TestCase):
    def test_exact_line(self):
        line = st.weighted_line(st.Curve([(x, 2 - 3 * x, 0.1) for x in (0.1, 0.2, 0.4, 0.7)]))
        self.assertAlmostEqual(line["slope"], -3, delta=1e-12)
        self.assertAlmostEqual(line["intercept"], 2, delta=1e-12)
        self.assertAlmostEqual(line["r2"], 1, delta=1e-12)
        # Known errors, perfect fit: slope_se = se / sqrt(sum (x - mean)^2), no inflation.
        xs = (0.1, 0.2, 0.4, 0.7)
        m = sum(xs) / 4
        self.assertAlmostEqual(line["slope_se"], 0.1 / math.sqrt(sum((x - m) ** 2 for x in xs)), delta=1e-12)

    def test_interpolate_and_crossings(self):
        c = st.Curve([(0.0, -1.0, 0.1), (1.0, 1.0, 0.1), (2.0, 3.0, 0.3)])
        y, se, slope = st.interpolate(c, 0.25)
        self.assertAlmostEqual(y, -0.5, delta=1e-15)
        self.assertAlmostEqual(se, math.hypot(0.75 * 0.1, 0.25 * 0.1), delta=1e-15)
        self.assertEqual(slope, 2.0)
        self.assertIsNone(st.interpolate(c, 2.5))
        self.assertEqual(st.zero_crossings(c), [0.5])


class ChiSquare(unittest.TestCase):
    def test_known_quantiles(self):
        # Tabulated 5% and 95% points of chi^2 (to the digits given, 16 significant): the tail must be exact
        # to 1e-10.
        self.assertAlmostEqual(st.chi2_sf(3.841458820694124, 1), 0.05, delta=1e-10)
        self.assertAlmostEqual(st.chi2_sf(18.307038053275146, 10), 0.05, delta=1e-10)
        self.assertAlmostEqual(st.chi2_sf(0.10258658877510107, 2), 0.95, delta=1e-10)
        for x in (0.5, 2.0, 7.0, 30.0):  # two degrees of freedom: exactly exp(-x/2)
            self.assertAlmostEqual(st.chi2_sf(x, 2), math.exp(-x / 2), delta=1e-13)

    def test_consistency(self):
        mean, chi2, dof, p = st.consistency([(1.0, 0.1), (1.2, 0.1), (1.1, 0.2)])
        self.assertAlmostEqual(mean, (100 * 1.0 + 100 * 1.2 + 25 * 1.1) / 225, delta=1e-12)  # weights 1/se^2
        self.assertEqual(dof, 2)
        self.assertAlmostEqual(p, math.exp(-chi2 / 2), delta=1e-13)


class StudentT(unittest.TestCase):
    def test_known_quantiles(self):
        # Tabulated two-sided 5% points of Student's t (to the 9 digits given): the tail must be 0.05 to 1e-8.
        for t, dof in ((12.7062047, 1), (4.30265273, 2), (3.18244631, 3), (2.57058184, 5), (2.22813885, 10)):
            self.assertAlmostEqual(st.t_two_sided(t, dof), 0.05, delta=1e-8, msg=dof)
        self.assertAlmostEqual(st.t_two_sided(1.0, 1), 0.5, delta=1e-15)  # Cauchy: P(|T| > 1) = 1/2 exactly
        self.assertEqual(st.t_two_sided(0.0, 4), 1.0)
        # The normal z of equal tail probability: 1.959963984540054 for 5% (to the 16 digits of the table).
        self.assertAlmostEqual(st.normal_z(0.05), 1.959963984540054, delta=1e-12)
        self.assertAlmostEqual(st.normal_z(st.t_two_sided(4.30265273, 2)), 1.959963984540054, delta=1e-6)

    def test_replicate_mean(self):
        # The bootstrap over n values gives sqrt((n-1)/n) times the usual s/sqrt(n): undone, with n-1 dof.
        row = {"k": 5.7, "k_se": 0.05, "replicates": 2.0, "se_method": "bootstrap over 2 replicate packings"}
        value, se, dof = pc.replicate_mean(row, "k")
        self.assertEqual((value, dof), (5.7, 1))
        self.assertAlmostEqual(se, 0.05 * math.sqrt(2), delta=1e-15)
        row.update(se_method="SYNTHETIC")
        self.assertEqual(pc.replicate_mean(row, "k"), (5.7, 0.05, 1))
        row.update(replicates=1.0)
        self.assertEqual(pc.replicate_mean(row, "k"), (5.7, 0.05, None))


class Verdicts(unittest.TestCase):
    def fit(self, location, jump, jump_se, ci=None):
        return {"location": location, "jump": jump, "jump_se": jump_se, "slope_change": 0.0,
                "slope_change_se": 1.0, "ci": ci or (location, location)}

    def test_location_rules(self):
        rlp = pc.RLP
        self.assertEqual(pc.verdict_location(self.fit(0.556, 1.0, 0.1), rlp), pc.REPRODUCED)
        self.assertEqual(pc.verdict_location(self.fit(0.556, 0.25, 0.1), rlp), pc.PARTLY)    # inside, z = 2.5
        self.assertEqual(pc.verdict_location(self.fit(0.556, 0.1, 0.1), rlp), pc.NOT)        # inside, z = 1: a
        # break that only lands in the interval is what any layout's widest gap can make a null do
        self.assertEqual(pc.verdict_location(self.fit(0.575, 1.0, 0.1), rlp), pc.PARTLY)     # sharp, one width out
        self.assertEqual(pc.verdict_location(self.fit(0.60, 1.0, 0.1), rlp), pc.NOT)
        self.assertEqual(pc.verdict_location(self.fit(0.60, 1.0, 0.1, (0.55, 0.61)), rlp), pc.PARTLY)
        self.assertEqual(pc.verdict_location(self.fit(0.556, 1.0, 0.1), rlp, sign=-1), pc.NOT)  # wrong sign
        self.assertEqual(pc.verdict_location(None, rlp), pc.NOT)

    def test_value_and_share_rules(self):
        self.assertEqual(pc.verdict_value(1.9), pc.REPRODUCED)
        self.assertEqual(pc.verdict_value(-3.9), pc.PARTLY)
        self.assertEqual(pc.verdict_value(10, rel=0.005, rel_tol=0.01), pc.PARTLY)
        self.assertEqual(pc.verdict_value(10), pc.NOT)
        self.assertEqual(pc.verdict_share(8, 10), pc.REPRODUCED)
        self.assertEqual(pc.verdict_share(5, 10), pc.PARTLY)
        self.assertEqual(pc.verdict_share(4, 10), pc.NOT)
        self.assertEqual(pc.verdict_share(0, 0), pc.NOT)


class Fixtures(unittest.TestCase):
    """The synthetic fixtures plant every claim; the machinery must find each one."""

    @classmethod
    def setUpClass(cls):
        cls.results = {r.id: r for r in pc.evaluate(pc.Data(FIXTURES))}

    def test_every_planted_claim_is_found(self):
        wrong = {cid: (r.verdict, r.reason) for cid, r in self.results.items()
                 if r.verdict != pc.REPRODUCED and cid not in ("kauzmann", "chi_trend")}
        # Kauzmann is declared not testable; a falling chi is geometry, capped at partly with its reason.
        self.assertEqual(self.results["chi_trend"].verdict, pc.PARTLY)
        self.assertIn("geometry", self.results["chi_trend"].capped)
        self.assertEqual(wrong, {})

    def test_planted_locations(self):
        # The fixture's RLP change lies within the arrested branch, in its gap between 0.55 and 0.57 (location
        # 0.560), and at 0.645 within the disordered JT branch (points 0.01 apart): noise may pick a neighbouring
        # gap, one spacing of that series (0.01) away.
        for cid in ("p2_rlp", "p4_rlp", "delta_rlp", "sigma_rlp", "k_rlp", "chi_rlp"):
            self.assertEqual(self.results[cid].numbers["location"], "0.560", cid)
            self.assertEqual(self.results[cid].numbers["branch"], "LS arrested", cid)
        for cid in ("p3_rcp", "p5_rcp", "delta_rcp", "sigma_rcp", "k_rcp", "chi_rcp"):
            self.assertLessEqual(abs(float(self.results[cid].numbers["location"]) - 0.645), 0.0101, cid)

    def test_no_change_is_never_reproduced(self):
        with tempfile.TemporaryDirectory() as d:
            paths = copy_fixtures(d)
            rows = read_table(FIXTURES["points"])
            header = list(rows[0].keys())
            with open(paths["points"], "w") as out:
                out.write("\t".join(header) + "\n")
                for r in rows:  # sigma_v on a straight line: no change anywhere
                    if r["status"] == "ok" and r["series"] != "poisson":
                        r["sigma_v"] = f"{0.3 - 0.4 * float(r['rho']):.6f}"
                    out.write("\t".join(r[h] for h in header) + "\n")
            res = {r.id: r for r in pc.evaluate(pc.Data(paths))}
        self.assertNotEqual(res["sigma_rlp"].verdict, pc.REPRODUCED)
        self.assertNotEqual(res["sigma_rcp"].verdict, pc.REPRODUCED)
        self.assertEqual(res["delta_rlp"].verdict, pc.REPRODUCED)  # the rest of the table is untouched

    def test_no_points_beyond_a_transition_is_not_testable(self):
        with tempfile.TemporaryDirectory() as d:
            paths = copy_fixtures(d)
            rows = read_table(FIXTURES["points"])
            header = list(rows[0].keys())
            with open(paths["points"], "w") as out:
                out.write("\t".join(header) + "\n")
                for r in rows:  # drop every packing above 0.672: only two remain above the RCP interval
                    if r["status"] != "ok" or float(r["rho"]) <= 0.672:
                        out.write("\t".join(r[h] for h in header) + "\n")
            res = {r.id: r for r in pc.evaluate(pc.Data(paths))}
        for cid in ("p3_rcp", "delta_rcp", "sigma_rcp", "k_rcp", "chi_rcp"):
            self.assertEqual(res[cid].verdict, pc.NOT, cid)
            self.assertIn("2 above the claimed interval", res[cid].reason, cid)
        self.assertEqual(res["delta_rlp"].verdict, pc.REPRODUCED)

    def rewrite(self, d, name, change):
        """Copy the fixtures into d with the rows of table `name` changed (change(row) -> row or None)."""
        paths = copy_fixtures(d)
        rows = read_table(FIXTURES[name])
        header = list(rows[0].keys())
        with open(paths[name], "w") as out:
            out.write("\t".join(header) + "\n")
            for r in rows:
                r = change(r)
                if r is not None:
                    out.write("\t".join(r[h] for h in header) + "\n")
        return paths

    def test_cutoffs_apply_the_delta_rule_with_its_sides(self):
        # Without packings below RLP the Delta claim cannot be tested, and neither can it at any cutoff (it used
        # to be judged at each cutoff without that check, contradicting the Delta claim's own verdict).
        def above_rlp(r):
            return r if r["status"] != "ok" or r["series"] == "poisson" or float(r["rho"]) >= 0.50 else None
        with tempfile.TemporaryDirectory() as d:
            paths = self.rewrite(d, "points", above_rlp)
            rows = read_table(FIXTURES["cutoffs"])
            header = list(rows[0].keys())
            with open(paths["cutoffs"], "w") as out:
                out.write("\t".join(header) + "\n")
                for r in rows:
                    if r["status"] != "ok" or float(r["rho"]) >= 0.50:
                        out.write("\t".join(r[h] for h in header) + "\n")
            res = {r.id: r for r in pc.evaluate(pc.Data(paths))}
        for cid in ("delta_rlp", "cutoffs"):
            self.assertEqual(res[cid].verdict, pc.NOT, cid)
            self.assertFalse(res[cid].testable, cid)
            self.assertTrue(res[cid].reproduced.startswith("not testable"), cid)
        self.assertTrue(res["delta_rcp"].testable)
        self.assertTrue(self.results["cutoffs"].testable)

    def test_kauzmann_is_declared_not_testable(self):
        # The entropy's zero moves with the undetermined Lambda: declared not testable before any run, whatever
        # the tables hold (the fixture plants a compactivity that would have passed the old Lambda-free bound).
        k = self.results["kauzmann"]
        self.assertEqual(k.verdict, pc.NOT)
        self.assertFalse(k.testable)
        self.assertIn("Lambda", k.reason)

    def test_poisson_with_two_replicates_uses_student_t(self):
        # k = 5.753 from two replicates whose bootstrap se is 0.038 (this project's smoke run): t = 3.1 with one
        # degree of freedom is as likely as z = 1.3, which agrees; the naive z = 4.4 would have said "not". Agreeing
        # is only "partly": its 90% t interval, 5.753 +- 6.31 * 0.054, is far wider than 1% of 5.586.
        def two(r):
            if r["series"] == "poisson":
                r.update(k_moment="5.7525", k_moment_se="0.0379", replicates="2",
                         se_method="bootstrap over 2 replicate packings")
            return r
        with tempfile.TemporaryDirectory() as d:
            res = {r.id: r for r in pc.evaluate(pc.Data(self.rewrite(d, "points", two)))}
        self.assertEqual(res["k_poisson"].verdict, pc.PARTLY)
        self.assertEqual(res["k_poisson"].numbers["z"], "1.3")
        self.assertIn("not inside +-1%", res["k_poisson"].reason)

    def test_a_point_on_a_window_edge_is_in_whatever_its_last_bit(self):
        # The arrest at phi = 0.1 measures rho = 0.1 to round-off, either side of it: both are in rho >= 0.1.
        for rho in (0.1, 0.10000000000000002, 0.099999999999999992):
            self.assertTrue(st.in_window(rho, (0.1, 0.75)))
        self.assertFalse(st.in_window(0.0999999, (0.1, 0.75)))
        self.assertFalse(st.in_window(0.7500001, (0.1, 0.75)))
        curve = st.Curve([(0.099999999999999992, 1.0, None), (0.2, 2.0, None), (0.09, 0.0, None)])
        self.assertEqual(curve.window(0.1, 0.75).xs(), [0.099999999999999992, 0.2])
        # and the claims read the same table alike either side of the edge
        verdicts = []
        for rho in ("0.10000000000000002", "0.099999999999999992"):
            def nudge(r, rho=rho):
                if r["status"] == "ok" and abs(float(r["rho"]) - 0.1) < 1e-6:
                    r.update(rho=rho)
                return r
            with tempfile.TemporaryDirectory() as d:
                verdicts.append({r.id: (r.verdict, r.reproduced) for r in pc.evaluate(pc.Data(self.rewrite(d, "points", nudge)))})
        self.assertEqual(verdicts[0], verdicts[1])

    def test_untestable_claims_are_counted(self):
        with tempfile.TemporaryDirectory() as d:
            paths = self.rewrite(d, "points", lambda r: r if r["status"] != "ok" or float(r["rho"]) <= 0.672
                                 else None)
            data = pc.Data(paths)
            results = pc.evaluate(data)
            pc.write_macros(results, os.path.join(d, "m.tex"), data)
            with open(os.path.join(d, "m.tex"), encoding="utf-8") as f:
                macros = f.read()
        untestable = sum(not r.testable for r in results)
        self.assertGreaterEqual(untestable, 5)  # the five RCP changes (test above)
        self.assertIn(f"\\gpset{{claims/count/untestable}}{{{untestable}}}", macros)
        self.assertIn("\\gpset{data/jt/rho_max}{0.670}", macros)
        self.assertIn("\\gpset{data/simulated/beyond_rcp}{", macros)

    def test_missing_column_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            paths = copy_fixtures(d)
            with open(paths["cutoffs"], "w") as out:
                out.write("series\tpoint\tstatus\tcutoff\trho\trho_se\tdelta\nls_jammed\tG1\tok\t1.255\t0.6\t0\t1.0\n")
            with self.assertRaises(TableError) as e:
                pc.evaluate(pc.Data(paths))
        self.assertIn("delta_se", str(e.exception))

    def test_missing_experiments_are_not_numbers(self):
        # The fixture lists ANU sample A as missing: it must not enter any comparison.
        self.assertNotIn("ANU", self.results["exp_pq"].reproduced)

    def test_non_number_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.tsv")
            with open(path, "w") as out:
                out.write("rho\tk\n0.5\tabc\n")
            with self.assertRaises(TableError) as e:
                read_table(path, ("rho", "k"), ("rho", "k"))
        self.assertIn("t.tsv:2", str(e.exception))


class StudentTErrors(unittest.TestCase):
    def test_t_quantiles_and_factor(self):
        # Tabulated t(0.975, dof) to the 6 digits given: 12.7062 (1), 4.30265 (2), 2.26216 (9).
        for dof, t in ((1, 12.7062047), (2, 4.30265273), (9, 2.26215716)):
            self.assertAlmostEqual(br.t_quantile(dof), t, delta=1e-6, msg=dof)
        self.assertAlmostEqual(br.t_factor(3), 4.30265273 / 1.959963985, delta=1e-6)

    def test_point_error_of_a_bootstrap_mean(self):
        # 3 replicates: the bootstrap se times sqrt(3/2) (the usual s/sqrt(n)) times t(0.975, 2)/1.96.
        se = br.point_error(0.01, 3, "bootstrap over 3 replicate packings")
        self.assertAlmostEqual(se, 0.01 * math.sqrt(1.5) * 4.30265273 / 1.959963985, delta=1e-9)
        self.assertEqual(br.point_error(0.01, 3, "SYNTHETIC"), 0.01)          # stated errors stay
        self.assertEqual(br.point_error(0.01, 1, "bootstrap over 1"), 0.01)   # no replicates, no t
        self.assertAlmostEqual(br.point_error(0.01, 3, "bootstrap over 3", student_t=False),
                               0.01 * math.sqrt(1.5), delta=1e-12)


class Branches(unittest.TestCase):
    """The verdict of a transition needs a change within one branch; a seam between protocols is 'partly'."""

    def rule(self):
        return br.Rule(pc.RLP, 0, pc.MIN_SIDE, pc.REACH, pc.SHARP_Z, 2, 50, pc.PARTLY_Z)

    def test_seam_between_protocols_is_partly(self):
        # Arrested points flat up to 0.55, jammed ones flat from 0.562 at another level: pooled, a sharp jump
        # at 0.556 (the old rule's "reproduced"); apart, neither branch changes.
        arrested = st.Curve([(x, 1.0, 0.01) for x in (0.40, 0.45, 0.50, 0.53, 0.55)])
        jammed = st.Curve([(x, 1.5, 0.01) for x in (0.562, 0.58, 0.60, 0.62)])
        j = self.rule().judge({"ls_arrested": arrested, "ls_jammed": jammed}, 200, 1)
        self.assertEqual(j["pooled_verdict"], pc.REPRODUCED)
        self.assertEqual(j["fits"], {})
        self.assertEqual((j["verdict"], j["between"]), (pc.PARTLY, True))

    def test_branches_apart_at_equal_density(self):
        # Arrested packings on one smooth line past RLP, jammed ones 0.1 (10 errors) above it at the same
        # densities: neither branch bends, but at equal density they differ, which is "partly (between protocols)".
        arrested = st.Curve([(x, 2.0 - x, 0.01) for x in (0.40, 0.45, 0.50, 0.53, 0.55, 0.57, 0.59, 0.61)])
        jammed = st.Curve([(x, 2.1 - x, 0.01) for x in (0.562, 0.575, 0.59, 0.605, 0.62)])
        rule = br.Rule(pc.RLP, 0, pc.MIN_SIDE, pc.REACH, pc.SHARP_Z, 2, 50, pc.PARTLY_Z,
                       [("ls_arrested", "ls_jammed")])
        j = rule.judge({"ls_arrested": arrested, "ls_jammed": jammed}, 200, 1)
        self.assertNotEqual(j["fits"]["ls_arrested"][1], pc.REPRODUCED)
        compared, differ, worst, pair = j["compared"]
        # The jammed points inside the arrested range (0.562-0.605; 0.62 lies beyond it) against the arrested
        # curve interpolated between neighbours (error hypot((1-t) 0.01, t 0.01)): z = 0.1 / sqrt(0.01^2 + that),
        # between 0.1 / (0.01 sqrt 2) = 7.07 (on a point) and 0.1 / (0.01 sqrt 1.5) = 8.16 (midway).
        self.assertEqual((compared, differ, pair), (4, 4, ("ls_jammed", "ls_arrested")))
        self.assertGreaterEqual(worst, 0.1 / (0.01 * math.sqrt(2)) - 1e-9)
        self.assertLessEqual(worst, 0.1 / (0.01 * math.sqrt(1.5)) + 1e-9)
        self.assertEqual((j["verdict"], j["between"]), (pc.PARTLY, True))

    def test_change_within_one_branch_is_reproduced(self):
        xs = (0.40, 0.45, 0.50, 0.53, 0.55, 0.57, 0.59, 0.61)
        arrested = st.Curve([(x, 1.0 if x < 0.555 else 1.5, 0.01) for x in xs])
        j = self.rule().judge({"ls_arrested": arrested}, 200, 1)
        self.assertEqual(j["verdict"], pc.REPRODUCED)
        self.assertFalse(j["between"])

    def test_curvature_is_not_a_change(self):
        # A smooth parabola with tiny errors: its best two lines differ in slope by many errors, but one
        # quadratic fits it exactly, so the change is not sharper than a bend.
        xs = (0.40, 0.45, 0.50, 0.53, 0.55, 0.57, 0.59, 0.61)
        c = st.Curve([(x, 40 * (x - 0.4) ** 2, 1e-4) for x in xs])
        fit, verdict = self.rule().fit(c, 200, 1)
        self.assertGreater(pc.change_z(fit)[0], pc.SHARP_Z)
        self.assertLess(fit["beyond_quadratic_z"], 1e-3)
        self.assertEqual(verdict, pc.NOT)

    def test_crystallised_jt_is_its_own_branch(self):
        self.assertEqual(br.branch_of("jt", 0.4, 0.1), "jt_crystallised")
        self.assertEqual(br.branch_of("jt", 0.05, 0.1), "jt_disordered")
        self.assertEqual(br.branch_of("ls_jammed", 0.4, 0.1), "ls_jammed")
        self.assertIsNone(br.branch_of("experiment", 0.0, 0.1))


class Rules(unittest.TestCase):
    def test_constants_come_from_the_rules_file(self):
        rules = paper_rules.load()
        self.assertEqual(pc.RLP, tuple(rules["intervals"]["rlp"]))
        self.assertEqual(pc.SHARP_Z, rules["fit"]["sharp_z"])
        self.assertEqual(set(pc.TRANSITIONS), {cid for cid, _ in pc.CLAIMS if cid in rules["transitions"]})

    def test_schema_checks_the_rules_file(self):
        # The workflow validates claims.yaml against its schema at start (paper_common.smk): the file passes, a
        # negative threshold or an unknown key does not.
        from snakemake.utils import validate
        schema = os.path.join(ROOT, "workflow", "schemas", "claims.schema.yaml")
        rules = paper_rules.load()
        validate(rules, schema)
        for section, key, value in (("fit", "sharp_z", -1.0), ("values", "unknown", 1.0)):
            bad = paper_rules.load()
            bad[section][key] = value
            with self.assertRaises(Exception, msg=key):
                validate(bad, schema)

    def test_missing_section_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "claims.yaml")
            with open(path, "w") as f:
                f.write("intervals: {}\n")
            with self.assertRaises(paper_rules.RulesError) as e:
                paper_rules.load(path)
        self.assertIn("missing section", str(e.exception))


class Calibration(unittest.TestCase):
    """Every transition rule on the fixture's layout and errors, 200 seeded draws per family: smooth nulls are
    rarely "reproduced", the original's change mostly is, and a rule that misses either target is capped."""

    @classmethod
    def setUpClass(cls):
        data = pc.Data(FIXTURES)
        cls.cal = dict(pc.RULES["calibration"], simulations=200)
        cls.rows = []
        for cid in pc.TRANSITIONS:
            cls.rows += pcal.calibrate_rule(cid, data, cls.cal, scan=False)
        cls.summaries = pcal.summaries(cls.rows, cls.cal)

    def test_every_transition_rule_is_calibrated(self):
        self.assertEqual(set(self.summaries), set(pc.TRANSITIONS))
        for r in self.rows:
            self.assertEqual(r["simulations"], 200)

    def test_one_curve_nulls_are_rarely_reproduced(self):
        for r in self.rows:
            if r["family"] in ("line", "quadratic", "inverse"):
                self.assertLessEqual(r["reproduced"], 0.10, (r["rule"], r["family"]))

    def test_rules_meet_the_targets_or_are_capped(self):
        for cid, s in self.summaries.items():
            if s.cap is None:
                self.assertLessEqual(s.false, 0.10, cid)
                self.assertGreaterEqual(s.power, 0.70, cid)
            else:
                self.assertTrue(s.cap.startswith("capped at partly"), cid)
        # The fixture's planted RLP changes are large against its errors: these rules meet both targets.
        for cid in ("delta_rlp", "k_rlp", "chi_rlp"):
            self.assertIsNone(self.summaries[cid].cap, cid)

    def test_a_capped_rule_never_says_reproduced(self):
        results = pc.evaluate(pc.Data(FIXTURES), self.summaries)
        for r in results:
            s = self.summaries.get(r.id)
            if s is not None and s.cap:
                self.assertNotEqual(r.verdict, pc.REPRODUCED, r.id)
                self.assertEqual(r.capped, s.cap)

    def test_seeded(self):
        # The same table and rules give the same rows (the seed is claims.yaml's and the rule's name).
        data = pc.Data(FIXTURES)
        cal = dict(self.cal, simulations=30, scan_simulations=10)
        self.assertEqual(pcal.calibrate_rule("k_rlp", data, cal), pcal.calibrate_rule("k_rlp", data, cal))

    def test_wilson_interval(self):
        lo, hi = pcal.wilson(0, 200)
        self.assertAlmostEqual(lo, 0.0, delta=1e-15)
        self.assertAlmostEqual(hi, 1.959963985 ** 2 / (200 + 1.959963985 ** 2), delta=1e-9)  # exact for k = 0
        lo, hi = pcal.wilson(100, 200)
        self.assertAlmostEqual(0.5 - lo, hi - 0.5, delta=1e-12)


class ValueRules(unittest.TestCase):
    """The equivalence rules: "reproduced" needs the claim shown within its margin, not only not rejected."""

    @staticmethod
    def glob(rows):
        keys = ("n", "rate", "runs", "rho", "rho_se", "sigma_over_sqrt_n", "sigma_over_sqrt_n_se", "k_glob_per_grain",
                "k_glob_per_grain_se", "chi_glob", "chi_glob_se")
        return pcv.Synthetic({"points": [], "global": [dict(zip(keys, r)) for r in rows]})

    def collapse(self, a, rel_se):
        # sigma_v(N)/sqrt(N) = 0.02 N^a exactly, at two rates, N = 200, 1000, 10^4, relative errors rel_se.
        rows = [(n, g, 100, 0.6, 0.001, 0.02 * n ** a, 0.02 * n ** a * rel_se, None, None, None, None)
                for g in (0.1, 0.01) for n in (200, 1000, 10000)]
        return pc.claim_collapse(self.glob(rows))

    def test_collapse_needs_the_drift_bounded(self):
        self.assertEqual(self.collapse(0.0, 0.01).verdict, pc.REPRODUCED)
        # Exact N^0.05: |a| + 1.645 se = 0.05 + 0.006 lies outside +-0.05, though chi^2 would reject it anyway.
        self.assertEqual(self.collapse(0.05, 0.01).verdict, pc.NOT)
        # With 10% errors no drift is seen (chi^2 = 0) but none is excluded: se(a) = 0.1 * sqrt(2 / Sxx) ~ 0.054.
        loose = self.collapse(0.0, 0.10)
        self.assertEqual(loose.verdict, pc.PARTLY)
        self.assertIn("times the runs", loose.reason)

    def test_drift_exponent_is_exact_on_a_power_law(self):
        rows = [dict(n=n, sigma_over_sqrt_n=3.0 * n ** -0.2, sigma_over_sqrt_n_se=0.03 * n ** -0.2)
                for n in (200, 500, 1000)]
        a, se = pc.drift_exponent(rows)
        self.assertAlmostEqual(a, -0.2, delta=1e-12)
        # se = 0.01 / sqrt(sum (ln N - mean)^2) with equal weights
        xs = [math.log(n) for n in (200, 500, 1000)]
        m = sum(xs) / 3
        self.assertAlmostEqual(se, 0.01 / math.sqrt(sum((x - m) ** 2 for x in xs)), delta=1e-12)

    def test_kglob_peak_must_stand_above_both_ends(self):
        def rows(values, se):
            return [(1000, 0.1, 60, rho, 0.001, None, None, v, se, None, None)
                    for rho, v in zip((0.58, 0.60, 0.62, 0.64, 0.66), values)]
        clear = pc.claim_kglob_peak(self.glob(rows((1.0, 1.1, 1.2, 1.5, 1.1), 0.05)))
        self.assertEqual(clear.verdict, pc.REPRODUCED)
        # The same argmax within noise of the ends: (1.02 - 1.0) / hypot(0.05, 0.05) = 0.3 errors.
        flat = pc.claim_kglob_peak(self.glob(rows((1.0, 1.01, 1.0, 1.02, 1.0), 0.05)))
        self.assertEqual(flat.verdict, pc.PARTLY)
        self.assertIn("a clear peak needs", flat.reason)


class ValueCalibration(unittest.TestCase):
    """The value and shape rules on the fixture's layout and errors, 200 seeded draws per family."""

    @classmethod
    def setUpClass(cls):
        data = pc.Data(FIXTURES)
        cls.cal = dict(pc.RULES["calibration"], simulations=200)
        cls.rows = [r for cid in pcv.RULES for r in pcv.calibrate(cid, data, cls.cal)]
        cls.summaries = pcal.summaries(cls.rows, cls.cal)

    def test_every_value_rule_is_calibrated(self):
        self.assertEqual(set(self.summaries), set(pcv.RULES))
        families = {(r["rule"], r["family"]) for r in self.rows}
        self.assertIn(("collapse", "off:drift_up"), families)
        self.assertIn(("k_jammed_range", "holds:high"), families)
        self.assertIn(("chi_coincide_rcp", "off:below"), families)

    def test_false_claims_are_rarely_reproduced(self):
        for r in self.rows:
            if r["family"].startswith("off:"):
                self.assertLessEqual(r["reproduced"], 0.10, (r["rule"], r["family"]))

    def test_true_claims_are_found_on_the_fixture(self):
        # The fixture's errors are small: each rule but the peak shows its claim when it holds. The peak planted
        # by the calibration (a fifth of the level) is 2-3 fixture errors high, short of a clear one.
        for cid in ("k_poisson", "k_jammed_range", "collapse"):
            self.assertGreaterEqual(self.summaries[cid].power, 0.70, cid)
            self.assertIsNone(self.summaries[cid].cap, cid)
        self.assertTrue(self.summaries["kglob_peak"].cap.startswith("capped at partly"))

    def test_old_collapse_rule_would_fail_its_calibration(self):
        # The chi^2 rule alone (now the "partly" level) says "consistent" under a drift of N^0.05 whenever the
        # errors hide it: at 10% errors per point it passes nearly always.
        rng = __import__("random").Random(3)
        rows = []
        for _ in range(200):
            vals = [(0.02 * n ** 0.05 * (1 + 0.1 * rng.gauss(0, 1)), 0.02 * n ** 0.05 * 0.1) for n in (200, 500, 1000)]
            rows.append(st.consistency(vals)[3] >= pc.COLLAPSE_P)
        self.assertGreater(sum(rows) / len(rows), 0.9)


class Formatting(unittest.TestCase):
    def test_rounding_by_uncertainty(self):
        self.assertEqual(tex.value_pm(5.60123, 0.0301), "5.601 \\pm 0.030")
        self.assertEqual(tex.value_pm(39.877, 0.156), "39.88 \\pm 0.16")
        self.assertEqual(tex.number(-0.00001, 3), "0.000")
        self.assertEqual(tex.scientific(10000), "10^{4}")
        self.assertEqual(tex.scientific(25000), "2.5\\times10^{4}")
        self.assertEqual(tex.scientific(1e-5), "10^{-5}")
        self.assertEqual(tex.scientific(1000), "1000")
        self.assertEqual(tex.escape("a_b%"), "a\\_b\\%")


if __name__ == "__main__":
    unittest.main(verbosity=1)
