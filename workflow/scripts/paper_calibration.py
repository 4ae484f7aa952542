#!/usr/bin/python3
"""How often each rule of the claims table is right, measured on this run's own points and errors.

    paper_calibration.py --points results/tables/points.tsv --global results/tables/global.tsv
                         --rules workflow/config/claims.yaml --out results/tables/claims_calibration.tsv

The value and shape rules (a value, a range, the collapse, the global peak) are calibrated by
paper_calibration_values.py; the transition rules here:

For every transition rule (claims.yaml: transitions) the run's points in the rule's window, each branch apart,
keep their densities and error bars; their values are replaced by a smooth curve with no change anywhere (a
null) or by one with the change the original shows (an alternative), plus noise of the points' own size, and
the rule (paper_branches.Rule.judge, the one the claims table uses) judges each draw:
- nulls, by weighted least squares: a line, a quadratic and a + b / rho through all branches' points together
  (one curve: no change anywhere, not even between protocols), and for each branch a cubic through its own
  points with its own best two-line step removed (the run's curves without their changes, protocol differences
  kept);
- the alternative: the cubic plus the original's change at the middle of the claimed interval (a jump of `size`
  times the level there, or a kink taking the level to zero at the crystal's density, times `size`), and the
  same at `scan_factors` times that size, for the smallest change the rule finds with the target power.
A point that is a mean over n replicates gets its mean redrawn with the usual error s / sqrt(n) and its error
bar redrawn as a sample standard deviation of n values (chi^2 with n - 1 degrees of freedom), then widened by
the Student t factor as the claims table widens it: the error bars are as noisy as the run's.
Rates carry Wilson 95% intervals. Seeded (claims.yaml calibration.seed and the rule's name): same table, same
bytes.
"""
import argparse
import math
import os
import random
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paper_branches as br  # noqa: E402
import paper_calibration_values as pcv  # noqa: E402
import paper_claims as pc  # noqa: E402
import paper_latex as tex  # noqa: E402
import paper_rules  # noqa: E402
import paper_stats as st  # noqa: E402
from paper_tsv import TableError, die  # noqa: E402

NULLS = ("line", "quadratic", "inverse", "smooth")
COLUMNS = ("rule", "family", "factor", "simulations", "reproduced", "reproduced_lo", "reproduced_hi", "partly",
           "partly_lo", "partly_hi", "between", "branches_fitted", "points")


def wilson(k, n, z=br.Z95):
    """Wilson score 95% interval of a binomial rate k / n."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def solve(a, b):
    """Solve the small dense system a x = b (Gauss-Jordan with partial pivoting); None if singular."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(m[r][c]))
        if abs(m[piv][c]) < 1e-300:
            return None
        m[c], m[piv] = m[piv], m[c]
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                for j in range(c, n + 1):
                    m[r][j] -= f * m[c][j]
    return [m[i][n] / m[i][i] for i in range(n)]


def basis(family, x, x0):
    u = x - x0  # centred: keeps the normal equations well conditioned
    if family == "line":
        return [1.0, u]
    if family == "quadratic":
        return [1.0, u, u * u]
    if family == "inverse":
        return [1.0, 1.0 / x]
    if family == "smooth":
        return [1.0, u, u * u, u * u * u]
    raise KeyError(family)


def fit_family(family, points):
    """Weighted least-squares fit of a null family to (x, y, w) points: a function of x. A family with more
    parameters than the points allow falls back to fewer (cubic -> quadratic -> line -> constant)."""
    x0 = sum(p[0] for p in points) / len(points)
    order = {"smooth": ["smooth", "quadratic", "line"], "quadratic": ["quadratic", "line"],
             "inverse": ["inverse", "line"], "line": ["line"]}[family]
    for f in order:
        k = len(basis(f, 1.0, 0.0))
        if len(points) < k + 1 and f != "line" or len(points) < 2:
            continue
        a = [[0.0] * k for _ in range(k)]
        b = [0.0] * k
        for x, y, w in points:
            phi = basis(f, x, x0)
            for i in range(k):
                b[i] += w * phi[i] * y
                for j in range(k):
                    a[i][j] += w * phi[i] * phi[j]
        c = solve(a, b)
        if c is not None:
            return lambda x, f=f, c=c: sum(ci * pi for ci, pi in zip(c, basis(f, x, x0)))
    mean = sum(p[1] for p in points) / len(points)
    return lambda x: mean


class Layout:
    """One rule's points in its window, branch by branch: density, value, the error of the mean, replicates."""

    def __init__(self, data, spec):
        window = pc.RULES["windows"][spec["window"]]
        column = spec["column"]
        self.branches = {}
        for r in data.rows("points"):
            b = data.branch(r)
            if b is None or r["rho"] is None or r[column] is None or not st.in_window(r["rho"], window):
                continue
            se, n, method = r.get(column + "_se"), r.get("replicates"), r.get("se_method") or ""
            if se is None or se <= 0:
                continue
            replicated = n is not None and n >= 2 and method.startswith("bootstrap over")
            sigma = se * math.sqrt(n / (n - 1)) if replicated else se  # the usual s / sqrt(n)
            self.branches.setdefault(b, []).append((r["rho"], r[column], sigma, int(n) if replicated else None))
        for b in self.branches:
            self.branches[b].sort()

    def points(self):
        return sum(len(v) for v in self.branches.values())

    def means(self, family):
        """{branch: f(x)}: a line, quadratic or a + b / rho is one curve fitted to all branches' points together
        (no change anywhere, between protocols neither); "smooth" is each branch's own curve with its own step
        removed (where its best two-line fit breaks, the points beyond are moved by minus the jump and slope
        change, then a cubic is fitted), which keeps the differences between protocols."""
        if family != "smooth":
            one = fit_family(family, [(x, y, 1 / s ** 2) for pts in self.branches.values() for x, y, s, _ in pts])
            return {b: one for b in self.branches}
        out = {}
        for b, pts in self.branches.items():
            pts = [(x, y, 1 / s ** 2) for x, y, s, _ in pts]
            if family == "smooth":
                fit = st.two_line_fit([p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts],
                                      pc.MIN_SIDE, pc.REACH)
                if fit is not None:
                    at = fit["location"]
                    pts = [(x, y - (fit["jump"] + fit["slope_change"] * (x - at)) if x > at else y, w)
                           for x, y, w in pts]
            out[b] = fit_family(family, pts)
        return out

    def draw(self, means, rng, extra=lambda x, f: 0.0):
        """One synthetic run: {branch: Curve} with values f(x) + extra + noise and redrawn error bars."""
        out = {}
        for b, pts in self.branches.items():
            f = means[b]
            cps = []
            for x, _, s, n in pts:
                y = f(x) + extra(x, f) + rng.gauss(0.0, s)
                if n is None:
                    se = s
                else:
                    chi2 = sum(rng.gauss(0.0, 1.0) ** 2 for _ in range(n - 1))
                    se = s * math.sqrt(chi2 / (n - 1))
                    se = se * br.t_factor(n) if pc.STUDENT_T else se
                cps.append((x, y, se))
            out[b] = st.Curve(cps)
        return out


def change(spec, claimed, factor):
    """The planted change at the middle of the claimed interval, as a function of (x, base curve)."""
    x0 = 0.5 * (claimed[0] + claimed[1])
    size = spec["size"] * factor
    if spec["kind"] == "jump":
        return lambda x, f: size * abs(f(x0)) if x > x0 else 0.0
    return lambda x, f: -size * f(x0) / (pc.FCC - x0) * (x - x0) if x > x0 else 0.0


def simulate(rule, layout, means, extra, sims, rng):
    counts = {br.REPRODUCED: 0, br.PARTLY: 0, br.NOT: 0}
    between = fitted = 0
    for _ in range(sims):
        judged = rule.judge(layout.draw(means, rng, extra), 0, rng.randrange(2 ** 31))
        counts[judged["verdict"]] += 1
        between += judged["between"]
        fitted = max(fitted, len(judged["fits"]))
    return counts, between, fitted


def row(cid, family, factor, sims, counts, between, fitted, points):
    rep, part = counts[br.REPRODUCED], counts[br.PARTLY]
    r_lo, r_hi = wilson(rep, sims)
    p_lo, p_hi = wilson(part, sims)
    return dict(rule=cid, family=family, factor=factor, simulations=sims, reproduced=rep / sims,
                reproduced_lo=r_lo, reproduced_hi=r_hi, partly=part / sims, partly_lo=p_lo, partly_hi=p_hi,
                between=between / sims, branches_fitted=fitted, points=points)


def rule_rng(cal, cid):
    """Each rule's own random stream: claims.yaml calibration.seed and the rule's name (same table, same bytes)."""
    return random.Random(cal["seed"] * 1000003 + zlib.crc32(cid.encode()))


def calibrate_rule(cid, data, cal, scan=True):
    spec = pc.TRANSITIONS[cid]
    claimed = pc.RULES["intervals"][spec["interval"]]
    rule = pc.transition_rule(cid)
    layout = Layout(data, spec)
    rng = rule_rng(cal, cid)
    rows = []
    if layout.points() == 0:
        return rows
    for family in NULLS:
        means = layout.means(family)
        res = simulate(rule, layout, means, lambda x, f: 0.0, cal["simulations"], rng)
        rows.append(row(cid, family, 0.0, cal["simulations"], *res, layout.points()))
    means = layout.means("smooth")
    res = simulate(rule, layout, means, change(spec, claimed, 1.0), cal["simulations"], rng)
    rows.append(row(cid, "original", 1.0, cal["simulations"], *res, layout.points()))
    if scan:
        for factor in cal["scan_factors"]:
            if factor == 1.0:
                continue
            res = simulate(rule, layout, means, change(spec, claimed, factor), cal["scan_simulations"], rng)
            rows.append(row(cid, "scan", factor, cal["scan_simulations"], *res, layout.points()))
    return rows


def is_null(family):
    return family in NULLS or family.startswith("off:")


def is_alternative(family):
    return family == "original" or family.startswith("holds:")


class Summary:
    """One rule's calibration as the claims table quotes it: the worst false "reproduced" rate over the nulls,
    the smallest power over the alternatives (one for a transition rule: the original's change)."""

    def __init__(self, cid, rows, cal):
        self.cid = cid
        self.transition = cid in pc.TRANSITIONS
        nulls = [r for r in rows if is_null(r["family"])]
        worst = max(nulls, key=lambda r: r["reproduced"])
        self.false, self.false_lo, self.false_hi = worst["reproduced"], worst["reproduced_lo"], worst["reproduced_hi"]
        self.false_family = worst["family"]
        self.false_mean = sum(r["reproduced"] for r in nulls) / len(nulls)
        # "partly" under the one-curve nulls: the smooth null keeps the protocols' real differences, which the
        # rule rightly calls "partly (between protocols)".
        self.partly = max(r["partly"] for r in nulls if r["family"] != "smooth")
        alts = [r for r in rows if is_alternative(r["family"])]
        orig = min(alts, key=lambda r: r["reproduced"])
        self.power, self.power_lo, self.power_hi = orig["reproduced"], orig["reproduced_lo"], orig["reproduced_hi"]
        self.power_family = orig["family"]
        self.power_partly = orig["partly"]
        self.branches_fitted = int(orig["branches_fitted"])
        self.points = int(orig["points"])
        scan = sorted([(r["factor"], r["reproduced"]) for r in rows if r["family"] in ("scan", "original")])
        self.min_factor = None
        for (f0, p0), (f1, p1) in zip([(0.0, self.false)] + scan, scan):
            if p1 >= cal["min_power"]:
                # Interpolated between the last size short of the power and the first that reaches it.
                self.min_factor = f1 if p1 == p0 else f0 + (f1 - f0) * (cal["min_power"] - p0) / (p1 - p0)
                break
        self.max_factor = scan[-1][0] if scan else None
        self.cap = None
        if self.transition and self.branches_fitted == 0:
            self.cap = ("capped at partly: on this layout no branch has points on both sides of the claimed "
                        "interval, so the rule cannot find a change within one branch")
        elif self.false > cal["max_false_reproduced"]:
            self.cap = (f"capped at partly: under a null ({self.false_family}) it says reproduced in "
                        f"{100 * self.false:.1f}% of draws (target at most {100 * cal['max_false_reproduced']:g}%)")
        elif self.power < cal["min_power"]:
            what = "the original's change" if self.transition else f"the claim holding ({self.power_family})"
            self.cap = (f"capped at partly: it finds {what} in {100 * self.power:.1f}% of draws "
                        f"(target at least {100 * cal['min_power']:g}%)")


def summaries(rows, cal):
    by = {}
    for r in rows:
        by.setdefault(r["rule"], []).append(r)
    return {cid: Summary(cid, rs, cal) for cid, rs in by.items()}


def read(path):
    """The calibration table's rows (numbers parsed)."""
    from paper_tsv import read_table
    return read_table(path, COLUMNS, [c for c in COLUMNS if c not in ("rule", "family")])


def write(rows, path, title):
    lines = [f"# {title}",
             "# rule: the claim's id; family: a smooth null (line, quadratic, inverse = a + b/rho, smooth = cubic),",
             "#   original = the original's change planted on the smooth null, scan = the same at factor times it;",
             "#   value rules (paper_calibration_values.py): off:NAME = the claim false by the stated margin,",
             "#   holds:NAME = the claim true (claims.yaml: calibration.claims)",
             "# factor: size of the planted change in units of the original's (0 for nulls)",
             "# simulations: synthetic runs judged; reproduced, partly: share of them with that verdict, with",
             "#   Wilson 95% intervals (_lo, _hi); between: share judged partly (between protocols)",
             "# branches_fitted: the most branches with enough points each side in any draw; points: in the window",
             "\t".join(COLUMNS)]
    for r in rows:
        lines.append("\t".join(f"{r[c]:.4f}" if isinstance(r[c], float) and c != "factor" else
                               f"{r[c]:g}" if isinstance(r[c], float) else str(r[c]) for c in COLUMNS))
    tex.write_atomic(path, "\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", required=True, help="results/tables/points.tsv")
    ap.add_argument("--global", dest="glob", required=True, help="results/tables/global.tsv")
    ap.add_argument("--rules", default=paper_rules.DEFAULT, help="workflow/config/claims.yaml")
    ap.add_argument("--out", required=True, help="results/tables/claims_calibration.tsv")
    ap.add_argument("--simulations", type=int, help="override calibration.simulations (tests)")
    ap.add_argument("--scan-simulations", type=int, help="override calibration.scan_simulations (tests)")
    a = ap.parse_args()
    try:
        pc.use_rules(paper_rules.load(a.rules))
        cal = dict(pc.RULES["calibration"])
        if a.simulations:
            cal["simulations"] = a.simulations
        if a.scan_simulations:
            cal["scan_simulations"] = a.scan_simulations
        data = pc.Data({"points": a.points, "global": a.glob})
        rows = []
        for cid in pc.TRANSITIONS:
            rows += calibrate_rule(cid, data, cal)
        for cid in pcv.RULES:
            rows += pcv.calibrate(cid, data, cal)
    except (TableError, paper_rules.RulesError) as e:
        die(str(e))
    write(rows, a.out, f"Calibration of the claims' rules on the layout and errors of {a.points} and {a.glob} "
                       f"(seed {cal['seed']}; workflow/scripts/paper_calibration.py)")


if __name__ == "__main__":
    main()
