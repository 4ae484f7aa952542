#!/usr/bin/python3
"""The statistics of tests/generate/ls_equivalence.py, without granpack runs.

    /usr/bin/python3 tests/generate/test_ls_equivalence.py      (standard library unittest; ctest label fast)

The exact two-sample KS p-value against brute-force enumeration of every label assignment (small samples, with
and without ties), against the Gnedenko-Korolyuk closed form (m = n, no ties) and loosely against Kolmogorov's
limit; z, the pass rule and the zero-variance cases on constructed samples; z's normal p, Holm's step-down
procedure and the two verdicts on hand-computed cases.
"""
import itertools
import math
import os
import random
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ls_equivalence as eq  # noqa: E402


def ks_d_int(x, y):
    """m n D from the two empirical CDFs at every pooled value (independent of the harness's tie blocks)."""
    m, n = len(x), len(y)
    return max(abs(sum(v <= t for v in x) * n - sum(v <= t for v in y) * m) for t in list(x) + list(y))


def ks_brute_p(x, y):
    """P(D' >= D) over all C(m+n, m) ways of labelling the pooled values as x: the permutation distribution."""
    pooled, m = list(x) + list(y), len(x)
    d_obs = ks_d_int(x, y)
    hits = total = 0
    for chosen in itertools.combinations(range(len(pooled)), m):
        xs = [pooled[k] for k in chosen]
        ys = [pooled[k] for k in range(len(pooled)) if k not in set(chosen)]
        hits += ks_d_int(xs, ys) >= d_obs
        total += 1
    return hits / total


def gnedenko_korolyuk_p(n, k):
    """P(D >= k/n) for two continuous samples of size n: 2 sum_j (-1)^(j+1) C(2n, n - j k) / C(2n, n)."""
    count = 2 * sum((-1) ** (j + 1) * math.comb(2 * n, n - j * k) for j in range(1, n // k + 1))
    return count / math.comb(2 * n, n)


def kolmogorov_q(lam):
    """Kolmogorov's limit P(sqrt(m n / (m + n)) D >= lam) = 2 sum_j (-1)^(j-1) exp(-2 j^2 lam^2)."""
    return 2 * sum((-1) ** (j - 1) * math.exp(-2 * j * j * lam * lam) for j in range(1, 101))


class ExactKS(unittest.TestCase):
    def test_brute_force_continuous(self):
        # Exact equality: both sides are the same ratio of integers, each rounded once (int / int).
        rng = random.Random(1)
        for m, n in [(4, 4), (4, 7), (5, 6), (6, 6), (7, 5), (7, 7)]:
            for _ in range(4):
                x = [rng.random() for _ in range(m)]
                y = [rng.random() + rng.choice([0, 0.3]) for _ in range(n)]
                d, p = eq.ks_exact(x, y)
                self.assertEqual(d, ks_d_int(x, y) / (m * n))
                self.assertEqual(p, ks_brute_p(x, y), (x, y))

    def test_brute_force_ties(self):
        # Values from a set of 3 or 4: ties within and between the samples; exact equality as above.
        rng = random.Random(2)
        for m, n in [(4, 5), (5, 5), (6, 4), (6, 7), (7, 7)]:
            for levels in (3, 4):
                for _ in range(3):
                    x = [rng.randrange(levels) for _ in range(m)]
                    y = [rng.randrange(levels) + rng.choice([0, 1]) for _ in range(n)]
                    self.assertEqual(eq.ks_exact(x, y)[1], ks_brute_p(x, y), (x, y))

    def test_gnedenko_korolyuk_at_n_20(self):
        # The harness's own size: x = 0..19 against y shifted by s + 0.5 gives D = (s + 1)/20 for every s;
        # exact equality (the same rational, rounded once on either side).
        n = 20
        x = list(range(n))
        for s in range(n):
            d, p = eq.ks_exact(x, [v + s + 0.5 for v in x])
            k = round(d * n)
            self.assertEqual(k, s + 1)
            self.assertEqual(p, gnedenko_korolyuk_p(n, k))

    def test_kolmogorov_limit(self):
        # Loose: the limit is approached at rate O(n_e^-1/2), n_e = m n / (m + n) ~ 200 here (~0.07). With
        # m = n the lattice of D matches the limit's variable and the approach is much faster: 2 % of p for
        # p >= 0.01 (where relative error means something; such p fail the rule anyway below). With m != n
        # it is irregular (Hodges 1957): 0.03 absolute, under the rate's 0.07.
        rng = random.Random(3)
        for m, n, rel, absolute in [(400, 400, 0.02, None), (300, 500, None, 0.03)]:
            for shift in (0.0, 0.05, 0.1, 0.15, 0.2):
                x = [rng.gauss(0, 1) for _ in range(m)]
                y = [rng.gauss(shift, 1) for _ in range(n)]
                d, p = eq.ks_exact(x, y)
                q = kolmogorov_q(math.sqrt(m * n / (m + n)) * d)
                if absolute is not None:
                    self.assertLess(abs(p - q), absolute, (m, n, shift, d, p, q))
                elif q >= 0.01:
                    self.assertLess(abs(p / q - 1), rel, (m, n, shift, d, p, q))

    def test_symmetric_and_bounds(self):
        x, y = [0.1, 0.4, 0.4, 0.9], [0.2, 0.4, 0.5, 0.7, 1.3]
        self.assertEqual(eq.ks_exact(x, y), eq.ks_exact(y, x))
        self.assertEqual(eq.ks_exact(x, x), (0.0, 1.0))
        self.assertEqual(eq.ks_exact([0, 1], [2, 3, 4]), (1.0, 2 / math.comb(5, 2)))  # both extreme labellings

    def test_refuses_non_finite(self):
        with self.assertRaises(ValueError):
            eq.ks_exact([1.0, math.nan], [1.0, 2.0])


class ZAndRule(unittest.TestCase):
    def test_z_by_hand(self):
        # old 1..4, new 3..6: means 2.5 and 4.5, each sd^2 = 5/3 and se^2 = 5/12, z = 2 / sqrt(5/6);
        # 1e-12 relative: a handful of roundings of numbers of order 1.
        old, new = [1.0, 2.0, 3.0, 4.0], [3.0, 4.0, 5.0, 6.0]
        mean, se = eq.mean_se(old)
        self.assertEqual(mean, 2.5)  # exact: small integers
        self.assertAlmostEqual(se, math.sqrt(5 / 3) / 2, delta=1e-15)  # a few ulps (1.1e-16 each) at 0.65
        self.assertAlmostEqual(eq.z_score(old, new), 2 / math.sqrt(5 / 6), delta=1e-12)
        self.assertAlmostEqual(eq.z_score(new, old), -2 / math.sqrt(5 / 6), delta=1e-12)

    def test_rule_is_strict(self):
        self.assertTrue(eq.passes(1.999, 0.5))
        self.assertFalse(eq.passes(2.0, 0.5))
        self.assertFalse(eq.passes(-2.0, 0.5))
        self.assertFalse(eq.passes(0.0, 0.01))
        self.assertTrue(eq.passes(0.0, 0.0101))

    def test_compare_rows(self):
        close = eq.compare([1.0, 2.0, 3.0, 4.0, 5.0], [1.5, 2.5, 3.5, 4.5, 5.5])
        self.assertTrue(close["pass"])  # z = 0.5 / sqrt(2 * 2.5 / 5) = 0.5, D = 0.2
        far = eq.compare([float(v) for v in range(10)], [v + 20.0 for v in range(10)])
        self.assertFalse(far["pass"])
        self.assertEqual((far["ks_D"], far["ks_p"]), (1.0, 2 / math.comb(20, 10)))
        # z passes but KS fails: same mean, different spread (D = 1/2, p from the permutation count).
        wide = eq.compare([0.0] * 10 + [10.0] * 10, [5.0] * 20)
        self.assertEqual(wide["z"], 0.0)
        self.assertFalse(wide["pass"])

    def test_zero_variance(self):
        same = eq.compare([0.25] * 20, [0.25] * 19)  # sizes differ: the means need not share the last bit
        self.assertEqual((same["z"], same["ks_D"], same["ks_p"], same["pass"]), (0.0, 0.0, 1.0, True))
        apart = eq.compare([0.25] * 20, [0.5] * 20)
        self.assertEqual(apart["z"], math.inf)
        self.assertFalse(apart["pass"])
        self.assertEqual(eq.z_score([0.5] * 20, [0.25] * 20), -math.inf)
        one_constant = eq.z_score([1.0] * 4, [1.0, 2.0, 3.0, 4.0])  # se from the varying sample only
        self.assertAlmostEqual(one_constant, 1.5 / (math.sqrt(5 / 3) / 2), delta=1e-12)

    def test_standard_error_needs_two(self):
        with self.assertRaises(ValueError):
            eq.mean_se([1.0])


class Holm(unittest.TestCase):
    def test_z_p(self):
        self.assertEqual(eq.z_p_value(0.0), 1.0)
        self.assertAlmostEqual(eq.z_p_value(1.959963984540054), 0.05, delta=1e-15)
        self.assertEqual(eq.z_p_value(-2.5), eq.z_p_value(2.5))
        self.assertEqual((eq.z_p_value(math.inf), eq.z_p_value(-math.inf)), (0.0, 0.0))

    def test_step_down_by_hand(self):
        # m = 4, alpha 0.05: thresholds 0.0125, 0.05/3 = 0.01667, 0.025, 0.05 for the sorted p.
        # Sorted 0.001 <= 0.0125, 0.012 <= 0.01667, 0.03 > 0.025: stop; 0.04 < 0.05 is accepted all the same.
        self.assertEqual(eq.holm_rejects([0.03, 0.001, 0.04, 0.012]), [False, True, False, True])
        # Bonferroni would reject only 0.001 (0.013 > 0.0125); Holm's second step rejects 0.013 too.
        self.assertEqual(eq.holm_rejects([0.013, 0.001, 0.5, 0.5]), [True, True, False, False])
        # The smallest p above alpha / m: nothing is rejected, however small the others are relative to theirs.
        self.assertEqual(eq.holm_rejects([0.0126, 0.0126, 0.0126, 0.0126]), [False] * 4)
        # At the threshold itself (0.05 / 4 = 0.0125 exactly in binary too: a power-of-2 scaling): rejected.
        self.assertEqual(eq.holm_rejects([0.0125, 0.9, 0.9, 0.9]), [True, False, False, False])
        # Every hypothesis rejected when all pass their steps; alpha is a parameter.
        self.assertEqual(eq.holm_rejects([0.01, 0.02, 0.03, 0.04], alpha=0.2), [True] * 4)

    def test_ties(self):
        # m = 5: thresholds 0.01, 0.0125, 0.01667, 0.025, 0.05. Three tied at 0.011: the first of them meets the
        # second step's 0.0125, so all three are rejected (the thresholds only rise); 0.06 > 0.05 is not.
        p = [0.011, 0.06, 0.011, 0.002, 0.011]
        self.assertEqual(eq.holm_rejects(p), [True, False, True, True, True])
        # The tie above its first threshold (0.0101 > 0.01): none of the tie is rejected, in any order.
        for order in itertools.permutations([0.0101, 0.0101, 0.0101, 0.9, 0.9]):
            self.assertEqual(eq.holm_rejects(list(order)), [False] * 5)
        # Two tied at zero (infinite z) with m = 2: both rejected.
        self.assertEqual(eq.holm_rejects([0.0, 0.0]), [True, True])

    def test_adjusted_p_form(self):
        # The same procedure written as adjusted p-values, max over j <= k of (m - j) p_(j), rejected at <= alpha;
        # p on a coarse grid, so that ties and values at the thresholds (0.01 at m - k = 5, 0.025 at 2, 0.05 at
        # 1) are frequent; those are rejections (0.05 / 5 == 0.01 in binary too), which the 1e-12 grants the
        # reference whatever the rounding of (m - k) p.
        rng = random.Random(4)
        for _ in range(500):
            m = rng.randint(1, 8)
            p = [rng.randint(0, 60) / 1000 for _ in range(m)]
            order = sorted(range(m), key=lambda i: p[i])
            adjusted, running = [0.0] * m, 0.0
            for k, i in enumerate(order):
                running = max(running, (m - k) * p[i])
                adjusted[i] = running
            self.assertEqual(eq.holm_rejects(p), [a <= 0.05 + 1e-12 for a in adjusted], p)

    def test_all_pass_and_empty(self):
        self.assertEqual(eq.holm_rejects([0.5, 0.2, 1.0, 0.9, 0.051]), [False] * 5)
        self.assertEqual(eq.holm_rejects([]), [])

    def test_rows_and_verdicts(self):
        # 3 rows, 6 hypotheses: thresholds 0.00833, 0.01, 0.0125, 0.01667, 0.025, 0.05.
        # Row b's ks_p 0.005 (first step) and row c's z_p 0.009 (second) are rejected; row a's 0.02 > 0.0125
        # stops. Row a fails the literal rule (|z| = 2.1) but no Holm test; row c passes it but fails Holm.
        rows = [{"G": "500", "quantity": "phi_J", "z_p": 0.02, "ks_p": 0.3, "pass": False},
                {"G": "500", "quantity": "k", "z_p": 0.5, "ks_p": 0.005, "pass": False},
                {"G": "0.05", "quantity": "Delta", "z_p": 0.009, "ks_p": 0.9, "pass": True}]
        eq.mark_holm(rows)
        self.assertEqual([r["holm_reject"] for r in rows], [False, True, True])
        self.assertEqual(eq.verdicts(rows), {"family_wise_holm": ["500/k", "0.05/Delta"],
                                             "literal_rule": ["500/phi_J", "500/k"]})
        self.assertEqual(eq.verdict_text([]), "PASS")
        self.assertEqual(eq.verdict_text(["500/k", "0.05/Delta"]), "FAIL (500/k, 0.05/Delta)")

    def test_compare_feeds_holm(self):
        # A far-apart pair: z = inf, z_p = 0 and ks_p = 2 / C(20, 10) = 1.1e-5, both under 0.05 / 4; the
        # identical pair (p = 1) is never rejected: the family fails on the first row only.
        rows = eq.mark_holm([{"G": "500", "quantity": "far", **eq.compare([0.0] * 10, [1.0] * 10)},
                             {"G": "500", "quantity": "same", **eq.compare([0.25] * 10, [0.25] * 10)}])
        self.assertEqual((rows[0]["z_p"], rows[1]["z_p"]), (0.0, 1.0))
        self.assertEqual(eq.verdicts(rows)["family_wise_holm"], ["500/far"])


class QuantitySelection(unittest.TestCase):
    def record(self, p):
        return {"seed": 1, "growth_rate": "500", "generate": {"packing_fraction": 0.6},
                "voronoi": {"k_moment": 13.0, "sigma_v": 0.05}, "cna": {"p": p, "delta": 0.2}}

    def test_rare_q_dropped_and_absent_q_zero(self):
        recs = [self.record({"2": 0.3, "3": 0.4, "4": 0.2, "5": 0.0995, "6": 0.0005}),
                self.record({"1": 0.0015, "2": 0.3, "3": 0.4, "4": 0.2, "5": 0.0985})]
        # Pooled means (absent = 0): q = 1 0.00075 and q = 6 0.00025, both below 1e-3: dropped.
        self.assertEqual(eq.compared_q(recs), [2, 3, 4, 5])
        # A third record lifts q = 1 to (0.0015 + 0.002) / 3 = 0.0012: kept; q = 5 is kept although absent there.
        self.assertEqual(eq.compared_q(recs + [self.record({"1": 0.002, "2": 0.998})]), [1, 2, 3, 4, 5])
        self.assertEqual(eq.quantities(recs[0], [1, 2])["p1"], 0.0)


if __name__ == "__main__":
    unittest.main()
