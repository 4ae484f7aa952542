"""Unit tests of the workflow's aggregation scripts (standard library unittest, run by Debian's
/usr/bin/python3 through tests/cli/workflow_scripts.sh). Each asserts a number against an exact or
statistical reference with its tolerance justified."""
import math
import os
import random
import re
import sys
import tempfile
import types
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "workflow", "scripts"))
import aggregate_global  # noqa: E402
import identity  # noqa: E402
import aggregate_static  # noqa: E402
import aggregate_volumes  # noqa: E402
import compare_manifest  # noqa: E402
import lattice  # noqa: E402
import paper_numbers  # noqa: E402
import precision  # noqa: E402
import wf  # noqa: E402

ROOT = os.path.join(HERE, "..", "..")


class Bootstrap(unittest.TestCase):
    def test_se_of_mean(self):
        # The bootstrap SE of a mean converges to s sqrt((n-1)/n)/sqrt(n); with B = 4000 resamples its Monte
        # Carlo error is ~1/sqrt(2B) = 1.1% relative, so 4% is a 3.5-sigma bound.
        rng = random.Random(5)
        xs = [rng.gauss(3.0, 2.0) for _ in range(50)]
        n, s = len(xs), wf.std(xs)
        se = wf.bootstrap(xs, wf.mean, 4000, wf.rng_for(1, "t"))
        self.assertAlmostEqual(se / (s * math.sqrt((n - 1) / n) / math.sqrt(n)), 1.0, delta=0.04)

    def test_deterministic_and_single_sample(self):
        xs = [1.0, 2.0, 4.0]
        a = wf.bootstrap(xs, wf.mean, 100, wf.rng_for(7, "x"))
        b = wf.bootstrap(xs, wf.mean, 100, wf.rng_for(7, "x"))
        self.assertEqual(a, b)  # same seed and label: the same resamples, bit for bit
        self.assertTrue(math.isnan(wf.bootstrap([1.0], wf.mean, 100, wf.rng_for(7, "x"))))


class WithinSampleErrors(unittest.TestCase):
    def test_kgamma_formulas_against_simulation(self):
        # se(k)/k = sqrt((2 + 2/k)/n), se(sigma)/sigma = sqrt((2 + 6/k)/n)/2 and se(chi)/chi = sqrt((2 + 3/k)/n)
        # for n independent k-gamma cells (delta method). 300 simulated samples estimate each spread to
        # ~1/sqrt(2 * 300) = 4%; 15% allows for that and the delta method's O(1/n) terms.
        k, n, vmin, chi = 12.0, 2000, 0.693786, 0.01
        rng = random.Random(11)
        ks, sigmas, chis = [], [], []
        for _ in range(300):
            v = [vmin + rng.gammavariate(k, chi) for _ in range(n)]
            m, s = wf.mean(v), wf.std(v)
            ks.append((m - vmin) ** 2 / s ** 2)
            sigmas.append(s)
            chis.append(s * s / (m - vmin))
        row = dict(cells=n, k_moment=k, k_mle=k, sigma_v=math.sqrt(k) * chi, chi_moment=chi, chi_mle=chi,
                   mean_volume=vmin + k * chi, rho=math.pi / 6 / (vmin + k * chi), pairs=0)
        se = aggregate_static.within_sample_se(row)
        self.assertAlmostEqual(wf.std(ks) / wf.mean(ks) / (se["k_moment"] / k), 1.0, delta=0.15)
        self.assertAlmostEqual(wf.std(sigmas) / wf.mean(sigmas) / (se["sigma_v"] / row["sigma_v"]), 1.0, delta=0.15)
        self.assertAlmostEqual(wf.std(chis) / wf.mean(chis) / (se["chi_moment"] / chi), 1.0, delta=0.15)

    def test_delta_error_against_multinomial_simulation(self):
        # se(ln Delta)^2 = sum_q 1/(n p_q) for multinomial pair counts; 400 simulated samples: ~3.5% scatter.
        p = {2: 0.1, 3: 0.3, 4: 0.45, 5: 0.15}
        n = 3000
        rng = random.Random(3)
        logs = []
        for _ in range(400):
            c = {q: 0 for q in p}
            for _ in range(n):
                u, acc = rng.random(), 0.0
                for q, pq in p.items():
                    acc += pq
                    if u < acc:
                        c[q] += 1
                        break
            logs.append(math.log(c[3] * c[5] / (c[2] * c[4])))
        row = dict(cells=0, k_moment=0, sigma_v=0, pairs=n, p2=p[2], p3=p[3], p4=p[4], p5=p[5],
                   delta=p[3] * p[5] / (p[2] * p[4]))
        se = aggregate_static.within_sample_se(row)
        self.assertAlmostEqual(wf.std(logs) / (se["delta"] / row["delta"]), 1.0, delta=0.12)


class GlobalFluctuations(unittest.TestCase):
    def test_stats_exact(self):
        n, vmin = 100, 0.693786
        vt = [130.0, 131.0, 129.5, 130.5]
        s = aggregate_global.stats(vt, n, vmin)
        m = sum(vt) / 4
        var = sum((x - m) ** 2 for x in vt) / 3
        self.assertAlmostEqual(s["sigma_vn"], math.sqrt(var), places=12)
        self.assertAlmostEqual(s["k_glob"], (m - n * vmin) ** 2 / var, places=9)
        self.assertAlmostEqual(s["chi_glob"], var / (m - n * vmin), places=12)
        self.assertAlmostEqual(s["k_glob_per_grain"] * n, s["k_glob"], places=9)
        self.assertAlmostEqual(s["rho"], n * math.pi / 6 / m, places=14)


class KGamma(unittest.TestCase):
    def test_density_normalised_with_unit_mean(self):
        # Simpson's rule on [0, 12] with 6000 intervals: error far below 1e-8 for these smooth densities.
        for k in (5.586, 12.0, 25.0):
            h = 12.0 / 6000
            xs = [i * h for i in range(6001)]
            w = [1 if i in (0, 6000) else (4 if i % 2 else 2) for i in range(6001)]
            area = sum(wi * aggregate_volumes.kgamma(x, k) for wi, x in zip(w, xs)) * h / 3
            mean = sum(wi * x * aggregate_volumes.kgamma(x, k) for wi, x in zip(w, xs)) * h / 3
            self.assertAlmostEqual(area, 1.0, delta=1e-8)
            self.assertAlmostEqual(mean, 1.0, delta=1e-8)


class Lattice(unittest.TestCase):
    def test_fcc_geometry(self):
        pts, side = lattice.lattice(3, 0.0, random.Random(1))
        self.assertEqual(len(pts), 108)
        self.assertAlmostEqual(side, 3 * math.sqrt(2), places=14)
        self.assertTrue(all(0 < c < side for p in pts for c in p))
        dmin = min(math.dist(a, b) for i, a in enumerate(pts) for b in pts[i + 1:])
        self.assertAlmostEqual(dmin, 1.0, places=12)  # nearest neighbours at d = 1 (inside the box)
        self.assertAlmostEqual(side ** 3 / len(pts), 1 / math.sqrt(2), places=12)  # = the FCC cell volume


class PaperNumbers(unittest.TestCase):
    def test_macro_names_are_letters(self):
        self.assertEqual(paper_numbers.macro_name("exp_finney1970_rho"), "gpExpFinneyOneNineSevenZeroRho")


class Files(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.old = os.getcwd()
        os.chdir(self.dir)

    def tearDown(self):
        os.chdir(self.old)

    def test_seal_and_check_catch_a_flipped_byte(self):
        wf.write_text("a.txt", "some data\n")
        wf.seal("a.sha256", ["a.txt"])
        wf.check(["a.sha256"])
        with open("a.txt", "r+b") as f:
            f.seek(3)
            f.write(b"E")
        with self.assertRaises(SystemExit) as e:
            wf.check(["a.sha256"])
        self.assertIn("a.txt: MISMATCH", str(e.exception))

    def test_precision_rows_apart_above_rcp(self):
        # Three disordered points and three polycrystalline (rho > 0.655). RCP level of k: the mean of the two
        # points with rho in [0.635, 0.655], (13 + 14) / 2 = 13.5, its se sqrt(0.2^2 + 0.4^2) / 2 = 0.2236;
        # the figure's change above RCP: the median of |2 - 13.5|, |12.5 - 13.5|, |4 - 13.5| = 9.5; the worst
        # error / change: hypot(1.0, 0.2236) / 9.5 (k 12.5 +- 1.0: its own change of 1 would give 1.02); the main
        # row must not see those points (worst disordered relative se of k: 0.4 / 14 = 0.02857).
        stats = ["p2", "p3", "p4", "p5", "delta", "sigma_v", "k_moment", "chi_moment"]
        cols = ["series", "point", "replicates", "status", "rho"] + [c for q in stats for c in (q, q + "_se")]
        pts = [("ls_jammed", "0.05", 3, 0.62, 12.0, 0.1), ("ls_jammed", "0.001", 5, 0.645, 13.0, 0.2),
               ("jt", "1e-06", 4, 0.65, 14.0, 0.4), ("jt", "2e-06@0.85", 4, 0.69, 2.0, 0.5),
               ("jt", "3e-06@0.85", 5, 0.68, 12.5, 1.0), ("jt", "4e-06@0.85", 3, 0.66, 4.0, 0.3)]
        with open("points.tsv", "w") as f:
            f.write("\t".join(cols) + "\n")
            for series, point, reps, rho, k, kse in pts:
                vals = {q: (1.0, 0.001) for q in stats}
                vals["k_moment"] = (k, kse)
                f.write("\t".join([series, point, str(reps), "ok", str(rho)]
                                  + [str(v) for q in stats for v in vals[q]]) + "\n")
        with open("global.tsv", "w") as f:
            f.write("n\trate\truns\tsigma_over_sqrt_n\tsigma_over_sqrt_n_se\tk_glob_per_grain\t"
                    "k_glob_per_grain_se\n200\t0.001\t60\t0.1\t0.01\t1.0\t0.2\n")
        wf.seal("in.sha256", ["points.tsv", "global.tsv"])

        class Input(dict):  # snakemake's input: attributes, and ["global"] (a keyword in Python)
            __getattr__ = dict.__getitem__
        sm = types.SimpleNamespace(
            input=Input(points="points.tsv", sums=["in.sha256"], **{"global": "global.tsv"}),
            output=types.SimpleNamespace(table="precision.tsv", sidecar="precision.sha256"),
            params=types.SimpleNamespace(
                profile="test", precision={"fig4_k": {"quantity": "k_moment", "se": 0.03, "relative": True}},
                measures={"fig4_k": {"table": "points", "measures": [["k_moment", "k_moment_se"]], "skip": []}},
                above_rcp={"from": 0.655, "level": [0.635, 0.655], "se_of_change": 0.33}))
        precision.main(sm)
        rows = wf.read_tsv("precision.tsv")
        self.assertEqual([r["figure"] for r in rows], ["fig4_k", "fig4_k above RCP"])
        self.assertEqual(rows[0]["points"], "3")
        self.assertAlmostEqual(float(rows[0]["worst"]), 0.4 / 14, places=12)
        self.assertEqual(rows[1]["worst_point"], "jt:3e-06@0.85")
        self.assertAlmostEqual(float(rows[1]["worst"]), math.hypot(1.0, math.sqrt(0.2 ** 2 + 0.4 ** 2) / 2) / 9.5,
                               places=12)
        self.assertEqual((rows[1]["points"], rows[1]["replicates"], rows[1]["met"]), ("3", "5", "1"))

    def test_tolerant_comparison(self):
        with open("r.tsv", "w") as f:
            f.write("a\tb\n1.0\tNaN\n")
        with open("s.tsv", "w") as f:
            f.write("a\tb\n1.0000000000001\tNaN\n")
        self.assertTrue(compare_manifest.numbers_close("r.tsv", "s.tsv", 1e-9)[0])
        with open("s.tsv", "w") as f:
            f.write("a\tb\n1.001\tNaN\n")
        self.assertFalse(compare_manifest.numbers_close("r.tsv", "s.tsv", 1e-9)[0])


class Identity(unittest.TestCase):
    def test_every_kind_of_name(self):
        self.assertEqual(identity.parse("ls/n2000/g0.05/r3"), dict(kind="ls", n="2000", rate="0.05", replicate="3"))
        self.assertEqual(identity.parse("lsa/n2000/g0.001/phi0.6/r1"),
                         dict(kind="lsa", n="2000", rate="0.001", fraction="0.6", replicate="1"))
        self.assertEqual(identity.parse("jt/n2000/f0.85/c3e-06/r2"),
                         dict(kind="jt", n="2000", initial_fraction="0.85", contraction="3e-06", replicate="2"))
        self.assertEqual(identity.parse("ls/n200/g0.05/p1e+12")["pressure"], "1e+12")
        self.assertEqual(identity.parse("exp/finney1970"), dict(kind="exp", name="finney1970"))
        self.assertEqual(identity.parse("fcc/c10/eps1e-08"), dict(kind="fcc", cells="10", jitter="1e-08"))
        self.assertEqual([identity.grains(s) for s in ("poisson/n500/r1", "fcc/c3/eps0", "exp/finney1970")],
                         [500, 108, None])
        with self.assertRaises(ValueError):
            identity.parse("ls/n2000/x0.05/r1")


class FigureRegistry(unittest.TestCase):
    """One place per figure: workflow/config/figures.yaml. Outside it, within workflow/rules and
    workflow/scripts, no file spells a figure's id; every entry names a script, a rule and a view that exist."""

    def setUp(self):
        import yaml  # Debian's python3-yaml (snakemake's dependency): the registry is YAML
        with open(os.path.join(ROOT, "workflow", "config", "figures.yaml"), encoding="utf-8") as f:
            self.figs = yaml.safe_load(f)

    def test_ids_only_in_the_registry(self):
        found = []
        for folder in ("rules", "scripts"):
            base = os.path.join(ROOT, "workflow", folder)
            for name in sorted(os.listdir(base)):
                if not os.path.isfile(os.path.join(base, name)):
                    continue  # __pycache__, left by any run of the scripts
                with open(os.path.join(base, name), encoding="utf-8", errors="replace") as f:
                    text = f.read()
                found += [f"{folder}/{name}: {fig}" for fig in self.figs
                          if re.search(rf"\b{re.escape(fig)}\b", text)]
        self.assertEqual(found, [])

    def test_entries_name_what_exists(self):
        rules = set()
        for name in os.listdir(os.path.join(ROOT, "workflow", "rules")):
            with open(os.path.join(ROOT, "workflow", "rules", name), encoding="utf-8") as f:
                rules |= set(re.findall(r"^rule (\w+):", f.read(), re.M))
        for fig, e in self.figs.items():
            self.assertTrue(os.path.isfile(os.path.join(ROOT, e["script"])), fig)
            self.assertEqual(os.path.basename(e["script"]), f"{fig}.gp")
            self.assertIn(e["rule"], rules, fig)
            if "precision" in e:
                self.assertIn(e["precision"]["table"], ("points", "global"), fig)


if __name__ == "__main__":
    unittest.main(verbosity=1)
