"""How often the claims table's value and shape rules are right, on this run's own points and errors.

The transition rules have their calibration in paper_calibration.py; this module does the same for the rules
that test a value, a range, a scaling or a peak (claims.yaml: calibration.claims). For each, synthetic runs
keep the run's rows (densities, sizes, replicate and run counts, error bars) and replace the tested column by
a truth plus noise of the row's own size, its error bar redrawn as a standard deviation of that many values
scatters; the claim's own function (paper_claims.claim_*) then judges each synthetic run, so the calibration
measures the rule the table applies, not a copy of it.
- nulls ("off:<name>"): the claim false by the stated margin; "reproduced" there is a false positive;
- alternatives ("holds:<name>"): the claim true; "reproduced" there is the power (the smallest over them).
"""
import math

import paper_claims as pc
import paper_stats as st

RULES = ("k_poisson", "k_jammed_range", "collapse", "kglob_peak", "chi_coincide_rcp")


class Synthetic(pc.Data):
    """A Data whose tables are given rows (copies of the run's, values redrawn)."""

    def __init__(self, tables):
        super().__init__({})
        self.tables = tables


def _scaled_chi(rng, dof):
    """sqrt(chi^2_dof / dof): how a standard deviation estimated from dof + 1 values scatters around the true."""
    return math.sqrt(sum(rng.gauss(0.0, 1.0) ** 2 for _ in range(dof)) / dof)


def redraw_point(row, column, truth, rng):
    """A points row's mean over its replicates redrawn around truth, its bootstrap error bar redrawn too."""
    se, n, method = row.get(column + "_se"), row.get("replicates"), row.get("se_method") or ""
    out = dict(row)
    if se is None or se <= 0:
        out[column] = truth
        return out
    if n is not None and n >= 2 and method.startswith("bootstrap over"):
        n = int(n)
        sigma = se * math.sqrt(n / (n - 1))  # the usual s / sqrt(n); the bootstrap is sqrt((n-1)/n) of it
        out[column] = truth + rng.gauss(0.0, sigma)
        out[column + "_se"] = sigma * _scaled_chi(rng, n - 1) * math.sqrt((n - 1) / n)
    else:
        out[column] = truth + rng.gauss(0.0, se)
    return out


def redraw_global(row, column, truth, rng):
    """A global row's value (a statistic over `runs` runs) redrawn around truth, its error bar too."""
    out = dict(row)
    se, runs = row.get(column + "_se"), row.get("runs")
    out[column] = truth + rng.gauss(0.0, se or 0.0)
    if se and runs and runs >= 3:
        out[column + "_se"] = se * _scaled_chi(rng, int(runs) - 1)
    return out


def _weighted_mean(rows, column):
    vals = [(r[column], r[column + "_se"]) for r in rows if r[column] is not None and r.get(column + "_se")]
    if not vals:
        return None
    w = [1 / s ** 2 for _, s in vals]
    return sum(wi * v for wi, (v, _) in zip(w, vals)) / sum(w)


class Case:
    """One rule's synthetic runs: truths per family, a redraw of the run's tables, and the claim that judges."""

    def __init__(self, cid, data, spec):
        self.cid = cid
        self.points = [r for r in data.rows("points")]
        self.glob = [r for r in data.rows("global")]
        self.families = {}
        self.tested = 0
        getattr(self, "_" + cid)(spec)

    # Each builder fills self.families {family: function(rng) -> Synthetic} and self.tested (rows varied).

    def _levels(self, spec, series, column, judge):
        rows = [i for i, r in enumerate(self.points) if r["series"] == series and r[column] is not None]
        self.tested = len(rows)

        def make(level):
            def draw(rng):
                pts = list(self.points)
                for i in rows:
                    pts[i] = redraw_point(pts[i], column, level, rng)
                return Synthetic({"points": pts, "global": self.glob})
            return draw

        for name, level in spec["nulls"].items():
            self.families["off:" + name] = make(level)
        for name, level in spec["alternatives"].items():
            self.families["holds:" + name] = make(level)
        self.judge = judge

    def _k_poisson(self, spec):
        self._levels(spec, "poisson", "k_moment", pc.claim_k_poisson)

    def _k_jammed_range(self, spec):
        self._levels(spec, "ls_jammed", "k_moment", pc.claim_k_jammed_range)

    def _collapse(self, spec):
        column = "sigma_over_sqrt_n"
        by_rate = {}
        for i, r in enumerate(self.glob):
            if r[column] is not None and r.get(column + "_se"):
                by_rate.setdefault(r["rate"], []).append(i)
        self.tested = sum(len(v) for v in by_rate.values())
        drift = pc.COLLAPSE_DRIFT

        def make(a):
            def draw(rng):
                rows = list(self.glob)
                for idx in by_rate.values():
                    mean = _weighted_mean([self.glob[i] for i in idx], column)
                    ref = math.exp(sum(math.log(self.glob[i]["n"]) for i in idx) / len(idx))
                    for i in idx:
                        rows[i] = redraw_global(rows[i], column, mean * (rows[i]["n"] / ref) ** a, rng)
                return Synthetic({"points": self.points, "global": rows})
            return draw

        self.families["off:drift_up"] = make(drift)
        self.families["off:drift_down"] = make(-drift)
        self.families["holds:collapse"] = make(0.0)
        self.judge = pc.claim_collapse

    def _kglob_peak(self, spec):
        column = "k_glob_per_grain"
        n = max((r["n"] for r in self.glob), default=None)
        idx = [i for i, r in enumerate(self.glob) if r["n"] == n and r[column] is not None and r.get(column + "_se")]
        self.tested = len(idx)
        rows = [self.glob[i] for i in idx]
        flat = _weighted_mean(rows, column) if rows else 0.0
        line = st.weighted_line(st.Curve([(r["rho"], r[column], r[column + "_se"]) for r in rows]))
        top = 0.5 * (pc.RCP[0] + pc.RCP[1])
        xs = [r["rho"] for r in rows] or [top]
        width = max(top - min(xs), max(xs) - top, 1e-9)

        def make(truth):
            def draw(rng):
                out = list(self.glob)
                for i in idx:
                    out[i] = redraw_global(out[i], column, truth(out[i]["rho"]), rng)
                return Synthetic({"points": self.points, "global": out})
            return draw

        self.families["off:flat"] = make(lambda x: flat)
        if line is not None:
            self.families["off:line"] = make(lambda x: line["intercept"] + line["slope"] * x)
        size = spec["size"]
        self.families["holds:peak"] = make(lambda x: flat * (1 + size * max(0.0, 1 - abs(x - top) / width)))
        self.judge = pc.claim_kglob_peak


    def _chi_coincide_rcp(self, spec):
        """ln(chi_N / chi) on the run's own slope, crossing zero at the middle of the RCP interval (the claim) or
        `offset_widths` interval widths below or above it (nulls); the global compactivity at the largest N is
        redrawn around local * exp(that), the local curve kept."""
        n, ratio = pc._global_vs_local(Synthetic({"points": self.points, "global": self.glob}))
        line = st.weighted_line(ratio)
        rows = [i for i, r in enumerate(self.glob) if r["n"] == n and r["chi_glob"] is not None and r["chi_glob_se"]]
        local = Synthetic({"points": self.points, "global": []}).curve("points", "chi_moment", series=("ls_jammed",))
        rows = [i for i in rows if st.interpolate(local, self.glob[i]["rho"]) is not None]
        self.tested = len(rows) if line is not None else 0
        if not self.tested:
            return
        mid, width = 0.5 * (pc.RCP[0] + pc.RCP[1]), pc.RCP[1] - pc.RCP[0]

        def make(x0):
            def draw(rng):
                out = list(self.glob)
                for i in rows:
                    r = out[i]
                    level = st.interpolate(local, r["rho"])[0]
                    out[i] = redraw_global(r, "chi_glob", level * math.exp(line["slope"] * (r["rho"] - x0)), rng)
                return Synthetic({"points": self.points, "global": out})
            return draw

        k = spec["offset_widths"]
        self.families["off:below"] = make(mid - k * width)
        self.families["off:above"] = make(mid + k * width)
        self.families["holds:rcp"] = make(mid)
        self.judge = pc.claim_chi_coincide


def calibrate(cid, data, cal, sims=None):
    """Rows of the calibration table (paper_calibration.COLUMNS) for one value rule, `sims` synthetic runs per
    family (default calibration.simulations); [] without its data. Seeded as the transition rules are."""
    from paper_calibration import row, rule_rng
    rng = rule_rng(cal, cid)
    sims = sims or cal["simulations"]
    case = Case(cid, data, cal["claims"][cid])
    if case.tested == 0:
        return []
    out = []
    draws = pc.DRAWS
    pc.DRAWS = cal["interval_draws"]  # the verdicts do not use the intervals' Monte Carlo: keep it short
    try:
        for family, draw in case.families.items():
            counts = {pc.REPRODUCED: 0, pc.PARTLY: 0, pc.NOT: 0}
            for _ in range(sims):
                counts[case.judge(draw(rng)).verdict] += 1
            out.append(row(cid, family, 0.0, sims, counts, 0, 0, case.tested))
    finally:
        pc.DRAWS = draws
    return out

