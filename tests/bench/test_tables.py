"""Unit tests of make bench's table generator (tests/bench/tables.py), run by tests/cli/bench_tables.sh with
Debian's /usr/bin/python3 on synthetic records whose speedups and exponents are known exactly."""
import csv
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tables  # noqa: E402


def write_tsv(path, header, rows):
    with open(path, "w") as f:
        f.write("\t".join(header) + "\n")
        for r in rows:
            f.write("\t".join(str(x) for x in r) + "\n")


LS_HEADER = ["section", "n", "growth_rate", "gamma", "calendar", "stop_reason", "packing_fraction", "collisions",
             "events", "cpu_seconds", "collisions_per_second", "events_per_second", "peak_rss_kb",
             "collisions_per_particle", "list_rebuilds", "load_average"]
VORONOI_HEADER = ["case", "n", "engine", "cpu_seconds", "wall_seconds", "cells_per_second", "peak_mib",
                  "ratio_vs_voro", "paired_speedup", "load_average"]


class Tables(unittest.TestCase):
    def test_power_law_exponent_exact(self):
        # cost = 2 N^1.5 exactly: least squares in log-log recovers 1.5 to round-off
        pts = [(n, 2 * n ** 1.5) for n in (1e3, 1e4, 1e5)]
        self.assertAlmostEqual(tables.power_law_exponent(pts), 1.5, places=12)
        self.assertIsNone(tables.power_law_exponent([(1e3, 1.0), (1e3, 2.0)]))  # one size: no exponent

    def run_tables(self, ls_rows, voronoi_rows):
        d = tempfile.mkdtemp()
        write_tsv(os.path.join(d, "ls.tsv"), LS_HEADER, ls_rows)
        write_tsv(os.path.join(d, "voronoi.tsv"), VORONOI_HEADER, voronoi_rows)
        md = os.path.join(d, "t.md")
        self.assertEqual(tables.main(["tables.py", d, md]), 0)
        with open(os.path.join(d, "summary.tsv")) as f:
            summary = list(csv.DictReader(f, delimiter="\t"))
        with open(md) as f:
            return summary, f.read()

    def test_speedups_from_the_same_run(self):
        target = ["target", 10000, 0.0232, 0.0464, "calendar_queue", "speedup_vs_reference=8.000", 0.6288,
                  8e6, "", 5.0, 1.6e6, "", "", "", "", 3.1]
        # As bench_ls.sh writes it: phi and events from the reference's stats.dat, no collision count.
        ref = ["reference", 10000, 0.0232, 0.0464, "skoge_donev_2006", "measured", 0.6290, "", 1.9e7, 40.0, "",
               4.75e5, "", "", "", 3.2]
        vor = [["poisson", 1000, "granpack", 0.02, 0.02, 5e4, 10, 1.5, 1.25, 2],
               ["poisson", 1000, "voro++", 0.03, 0.03, 3.3e4, 3, 1.0, "NA", 2],
               ["poisson", 100000, "granpack", 2.0, 2.0, 5e4, 100, 1.2, 1.1, 2],
               ["poisson", 100000, "voro++", 2.4, 2.4, 4.2e4, 12, 1.0, "NA", 2],
               ["poisson", 100000, "granpack_delaunay", 0.8, 0.8, 1.25e5, 50, 3.0, "NA", 2]]
        summary, md = self.run_tables([target, ref], vor)
        ls = [r for r in summary if r["engine"] == "ls"]
        self.assertEqual(len(ls), 2)
        self.assertAlmostEqual(float(ls[0]["speedup"]), 40.0 / 5.0, places=12)
        self.assertEqual((ls[1]["cpu_seconds"], ls[1]["rate_unit"]), ("40", "events/s"))
        self.assertIn("phi 0.6290; ours 0.6288", ls[1]["case"])
        v = [r for r in summary if r["engine"] == "voronoi"]
        # the paired median, as recorded; then the Delaunay engine: voro++'s 2.4 s over its 0.8 s
        self.assertEqual([float(r["speedup"]) for r in v[:2]], [1.25, 1.1])
        self.assertEqual(len(v), 3)
        self.assertAlmostEqual(float(v[2]["speedup"]), 2.4 / 0.8, places=12)
        self.assertIn("Delaunay engine (the check)", v[2]["case"])
        self.assertIn("b = 1", md)  # 0.02 -> 2.0 s over 1e3 -> 1e5: exponent exactly 1

    def test_reference_not_run_says_not_measured(self):
        target = ["target", 10000, 0.0232, 0.0464, "calendar_queue", "speedup_vs_reference=not_measured",
                  0.6288, 8e6, "", 5.0, 1.6e6, "", "", "", "", 3.1]
        ref = ["reference", 10000, 0.0232, 0.0464, "skoge_donev_2006", "not_measured", "", "", "", "", "",
               "", "", "", "", ""]
        summary, md = self.run_tables([target, ref], [])
        self.assertEqual(summary[0]["speedup"], "not_measured")
        self.assertEqual(summary[0]["peer_cpu_seconds"], "not_measured")
        self.assertIn("not measured", md)


if __name__ == "__main__":
    unittest.main()
