"""Unit tests of the cost model (workflow/scripts/cost_model.py), its fit (tests/bench/fit_cost.py) and the
limits check (check_limits.py), on small hand-made records whose fitted values are exact arithmetic.
Standard library unittest + yaml, run by Debian's /usr/bin/python3 through tests/cli/cost_model.sh."""
import os
import subprocess
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow", "scripts"))
import check_limits  # noqa: E402
import cost_model  # noqa: E402

ROWS = """kind\tn\tparam\tphi\twall_s\tcpu_s\tmax_rss_kb\tload_average
ls_jammed\t1000\t500\t-\t1\t0.30\t15000\t1
ls_jammed\t1000\t0.001\t-\t1\t13.0\t15100\t1
ls_jammed\t10000\t500\t-\t1\t3.1\t24000\t1
ls_arrested\t1000\t0.001\t0.3\t1\t1.0\t15000\t1
jt\t1000\t0.01\t-\t1\t0.04\t14000\t1
jt\t1000\t0.000001\t-\t1\t5.5\t14000\t1
jt\t10000\t0.01\t-\t1\t0.4\t23000\t1
jt_annealed\t1000\t0.00001\t0.85\t1\t4.0\t14000\t1
poisson\t100000\t-\t-\t1\t0.10\t20000\t1
voronoi\t1000\t-\t-\t1\t0.05\t18000\t1
voronoi\t3000\t-\t-\t1\t0.09\t22000\t1
cna\t1000\t-\t-\t1\t0.02\t15000\t1
cna\t3000\t-\t-\t1\t0.04\t15000\t1
"""
MACHINE = "key\tvalue\ncommit\tabc1234\nhost_cpu\tTest CPU\ncores\t2\ndate\t2026-01-01T00:00:00Z\n"


class Fit(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        for name, text in (("cost.tsv", ROWS), ("machine.tsv", MACHINE)):
            with open(os.path.join(self.dir, name), "w") as f:
                f.write(text)
        out = os.path.join(self.dir, "model.yaml")
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tests", "bench", "fit_cost.py"),
                        os.path.join(self.dir, "cost.tsv"), os.path.join(self.dir, "machine.tsv"), out], check=True)
        with open(out) as f:
            self.text = f.read()
        self.table = yaml.safe_load(self.text)

    def test_generators_per_grain_at_the_main_size(self):
        cpu = self.table["cpu"]
        # cpu_s / N at N = 1000 (the N = 10000 row only feeds the memory slope).
        self.assertEqual(cpu["ls_jammed"], {"rates": [0.001, 500.0], "seconds_per_grain": [0.013, 0.0003]})
        self.assertEqual(cpu["ls_arrested"], {"rate": 0.001, "fractions": [0.3], "seconds_per_grain": [0.001]})
        self.assertEqual(cpu["jt"]["seconds_per_grain"], [5.5e-3, 4e-5])
        self.assertEqual(cpu["jt_annealed"]["initial_fraction"], 0.85)

    def test_analyses_startup_plus_per_grain(self):
        # Two sizes: the line through them, exactly (0.05 = a + 1000 b, 0.09 = a + 3000 b).
        self.assertAlmostEqual(self.table["cpu"]["voronoi"]["startup_s"], 0.03, places=12)
        self.assertAlmostEqual(self.table["cpu"]["voronoi"]["seconds_per_grain"], 2e-5, places=15)
        # One size: no slope, all start-up.
        self.assertEqual(self.table["cpu"]["poisson"], {"startup_s": 0.1, "seconds_per_grain": 0.0})

    def test_memory_line_per_family(self):
        # ls: (1000, 15000), (1000, 15100), (1000, 15000), (10000, 24000): slope 8983.3/9000 kB per grain.
        m = self.table["memory_kb"]["ls"]
        xs, ys = [1000, 1000, 10000, 1000], [15000, 15100, 24000, 15000]
        mx, my = sum(xs) / 4, sum(ys) / 4
        b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        self.assertAlmostEqual(m["per_grain"], float(f"{b:.3g}"), places=12)
        self.assertEqual(m["base"], round(my - b * mx))

    def test_provenance_has_no_date(self):
        self.assertEqual(self.table["provenance"]["commit"], "abc1234")
        self.assertNotIn("2026", self.text)


class Model(unittest.TestCase):
    def setUp(self):
        table = {"cpu": {"ls_jammed": {"rates": [0.001, 0.1], "seconds_per_grain": [1e-2, 1e-4]},
                         "ls_arrested": {"rate": 0.001, "fractions": [0.1, 0.5], "seconds_per_grain": [1e-4, 1e-3]},
                         "jt": {"contractions": [0.01], "seconds_per_grain": [4e-5]},
                         "jt_annealed": {"contractions": [1e-5, 1e-6], "seconds_per_grain": [1e-3, 1e-2]},
                         "voronoi": {"startup_s": 0.03, "seconds_per_grain": 2e-5}},
                 "memory_kb": {"ls": {"base": 15000, "per_grain": 1.024}}}
        self.m = dict(table=table, time_margin=3, memory_margin=2, job_overhead_s=30, job_overhead_mb=100)

    def test_loglog_interpolation(self):
        # Halfway in log G between 0.001 and 0.1 (G = 0.01): the geometric mean of 1e-2 and 1e-4 per grain.
        self.assertAlmostEqual(cost_model.cpu_seconds(self.m, "ls", 1000, 0.01), 1000 * 1e-3, places=9)
        # Beyond the end: the end segment extended (slope -1 in log-log): G = 1 -> 1e-5 per grain.
        self.assertAlmostEqual(cost_model.cpu_seconds(self.m, "ls", 1000, 1.0), 1000 * 1e-5, places=9)
        # Arrested at another rate scales with rate / G; a single-point table is flat.
        self.assertAlmostEqual(cost_model.cpu_seconds(self.m, "lsa", 1000, 0.01, 0.5), 0.1, places=12)
        self.assertAlmostEqual(cost_model.cpu_seconds(self.m, "jt", 1000, 1e-4), 0.04, places=12)
        self.assertAlmostEqual(cost_model.cpu_seconds(self.m, "jt", 1000, 3.1622776601683795e-6, 0.85),
                               1000 * 10 ** -2.5, places=9)
        self.assertAlmostEqual(cost_model.cpu_seconds(self.m, "voronoi", 2000), 0.07, places=12)

    def test_limits(self):
        # 9.9 s estimated: 3 x 9.9 + 30 = 59.7 s -> 1 minute; 10.1 s -> 60.3 s -> 2 minutes.
        self.m["table"]["cpu"]["ls_jammed"]["seconds_per_grain"][0] = 9.9e-3
        self.assertEqual(cost_model.runtime_min(self.m, "ls", 1000, 0.001), 1)
        self.m["table"]["cpu"]["ls_jammed"]["seconds_per_grain"][0] = 1.01e-2
        self.assertEqual(cost_model.runtime_min(self.m, "ls", 1000, 0.001), 2)
        # (15000 + 1.024 x 1000) kB = 15.6484 MB; 2 x that + 100 = 131.3 -> 132 MB (lsa shares ls's line).
        self.assertEqual(cost_model.memory_mb(self.m, "lsa", 1000), 132)

    def test_identities(self):
        self.assertEqual(cost_model.job_of("ls/n2000/g0.05/r3"), ("ls", 2000, 0.05, None))
        self.assertEqual(cost_model.job_of("lsa/n2000/g0.001/phi0.45/r1"), ("lsa", 2000, 0.001, 0.45))
        self.assertEqual(cost_model.job_of("jt/n2000/c1e-06/r2"), ("jt", 2000, 1e-6, None))
        self.assertEqual(cost_model.job_of("jt/n2000/f0.85/c3e-06/r1"), ("jt", 2000, 3e-6, 0.85))
        self.assertEqual(cost_model.job_of("poisson/n100000/r1"), ("poisson", 100000, None, None))
        self.assertIsNone(cost_model.job_of("exp/finney1970"))
        self.assertEqual(check_limits.job_kind("voronoi/ls/n250/g500/r1"), ("voronoi", "voronoi", 250, None, None))
        self.assertEqual(check_limits.job_kind("stability/ls/n64/g0.05/p1e+06"), ("stability ls", "ls", 64, 0.05, None))
        self.assertEqual(check_limits.job_kind("jt/n250/f0.85/c3e-06/r1")[0], "generate jt (annealed)")
        self.assertIsNone(check_limits.job_kind("stability/fcc/c6/eps1e-08.voronoi"))


if __name__ == "__main__":
    unittest.main(verbosity=1)
