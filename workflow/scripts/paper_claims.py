#!/usr/bin/python3
"""The claims table: each claim of Aste & Di Matteo against what this run's tables show, with a verdict by rule.

    paper_claims.py --points results/tables/points.tsv --global results/tables/global.tsv
                    --cutoffs CUTOFFS.tsv [--rules workflow/config/claims.yaml]
                    [--calibration results/tables/claims_calibration.tsv] --out-dir results/paper/claims

reads the workflow's tables (the columns named in TABLES) and writes, into the output directory, `claims.tsv`
(every claim with its estimate, interval, method, verdict, reason and calibration), `table.tex` (the rows of the
table the paper prints), `calibration.tex` (the calibration table's rows), `nots.tex` (why each "not") and
`macros.tex` (what the paper's text quotes about each claim, and the rules, so that text and rules cannot drift).

Every threshold is in workflow/config/claims.yaml (use_rules). Transition locations come from the two-line
breakpoint fit of paper_stats, each branch apart (paper_branches), never from a figure; with a calibration
(paper_calibration.py) a rule that misses its targets on this run's layout is capped at "partly". A claim whose
data the run does not have gets the verdict "not" with that reason: it is never skipped.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paper_branches as br  # noqa: E402
import paper_latex as tex  # noqa: E402
import paper_rules  # noqa: E402
import paper_stats as st  # noqa: E402
import wf  # noqa: E402
from paper_tsv import TableError, die, read_table  # noqa: E402

# The workflow's tables this script reads, and the columns it needs from each.
POINT_STATS = ("rho", "p2", "p3", "p4", "p5", "delta", "sigma_v", "k_moment", "k_mle", "chi_moment")
TABLES = {
    "points": ("series", "point", "label", "status", "replicates", "crystalline_fraction")
    + tuple(c for k in POINT_STATS for c in (k, k + "_se")),
    "global": ("n", "rate", "runs", "rho", "rho_se", "sigma_over_sqrt_n", "sigma_over_sqrt_n_se",
               "k_glob_per_grain", "k_glob_per_grain_se", "chi_glob", "chi_glob_se"),
    "cutoffs": ("series", "point", "status", "cutoff", "rho", "rho_se", "delta", "delta_se"),
}
NON_NUMERIC = {"series", "point", "label", "status", "se_method", "stem"}

# Verdict rules: workflow/config/claims.yaml (frozen, quoted in the paper through the claims macros).
SIMULATED = ("ls_arrested", "ls_jammed", "jt")
BRANCHES = ("ls_arrested", "ls_jammed", "jt_disordered", "jt_crystallised")


def use_rules(rules):
    """Set the module's rule constants from a rules mapping (paper_rules.load())."""
    global RULES, RLP, RLP_P2P4, RCP, KAUZMANN, WINDOW_RLP, WINDOW_RCP, MIN_SIDE, REACH, SHARP_Z, STUDENT_T
    global POISSON_K, POISSON_REL_TOL, Z_AGREE, Z_NEAR, LINEAR_R2, JAMMED_K, K_RANGE, KS_MAX, COLLAPSE_P
    global SHARE_REPRODUCED, SHARE_PARTLY, DENSE_FROM, EXPERIMENT_Z, FCC, LS_RANGE, RANGE_TOL, CRYSTALLINE
    global TRANSITIONS, DRAWS, SEED, PARTLY_Z, COLLAPSE_DRIFT
    RULES = rules
    iv, win, fit, val = rules["intervals"], rules["windows"], rules["fit"], rules["values"]
    RLP, RLP_P2P4, RCP, KAUZMANN = (tuple(iv[k]) for k in ("rlp", "rlp_pq", "rcp", "kauzmann"))
    WINDOW_RLP, WINDOW_RCP = tuple(win["rlp"]), tuple(win["rcp"])
    MIN_SIDE, REACH, SHARP_Z, STUDENT_T = fit["min_side"], fit["reach"], float(fit["sharp_z"]), fit["student_t"]
    DRAWS, SEED, PARTLY_Z = fit["draws"], fit["seed"], float(fit["partly_z"])
    POISSON_K, POISSON_REL_TOL = val["poisson_k"], val["poisson_rel_tol"]
    Z_AGREE, Z_NEAR, LINEAR_R2 = val["z_agree"], val["z_near"], val["linear_r2"]
    JAMMED_K, K_RANGE, KS_MAX = tuple(val["jammed_k"]), tuple(val["k_range"]), val["ks_max"]
    COLLAPSE_P, SHARE_REPRODUCED, SHARE_PARTLY = val["collapse_p"], val["share_reproduced"], val["share_partly"]
    COLLAPSE_DRIFT = val["collapse_drift"]
    DENSE_FROM, EXPERIMENT_Z, FCC = val["dense_from"], val["experiment_z"], val["fcc"]
    LS_RANGE, RANGE_TOL = tuple(val["ls_range"]), val["range_tol"]
    CRYSTALLINE = rules["branches"]["crystalline_threshold"]
    TRANSITIONS = rules["transitions"]


use_rules(paper_rules.load())

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not"
Z90 = 1.6448536269514722  # the normal's 95th percentile: a two-sided 90% interval, two one-sided 5% tests


class Data:
    """The workflow's tables, read once each with the columns the claims need checked; only rows whose status
    is "ok" take part (a missing experiment is a row with another status and no numbers)."""

    def __init__(self, paths):
        self.paths = paths
        self.tables = {}
        self._crystal = None

    def rows(self, name):
        if name not in self.tables:
            path = self.paths[name]
            numeric = [c for c in _header(path) if c not in NON_NUMERIC]
            rows = read_table(path, TABLES[name], numeric)
            self.tables[name] = [r for r in rows if r.get("status", "ok") == "ok"]
        return self.tables[name]

    def curve(self, name, column, series=SIMULATED, window=(-math.inf, math.inf), where=None):
        """The points (rho, value, error) of a table's rows; a mean over replicates gets its Student t error
        (paper_branches.point_error)."""
        pts = []
        for r in self.rows(name):
            if r["series"] in series and (where is None or where(r)) and r["rho"] is not None \
                    and r[column] is not None and st.in_window(r["rho"], window):
                se = br.point_error(r.get(column + "_se"), r.get("replicates"), r.get("se_method"), STUDENT_T)
                pts.append((r["rho"], r[column], se))
        return st.Curve(pts)

    def crystalline(self, row):
        """A point's mean crystalline fraction (the cutoff table's rows take their point's)."""
        if "crystalline_fraction" in row:
            return row["crystalline_fraction"]
        if self._crystal is None:
            self._crystal = {(r["series"], r["point"]): r.get("crystalline_fraction") for r in self.rows("points")}
        return self._crystal.get((row["series"], row["point"]))

    def branch(self, row):
        return br.branch_of(row["series"], self.crystalline(row), CRYSTALLINE)

    def branch_curves(self, name, column, window, where=None):
        """{branch: Curve} of the simulated points in the window, each branch apart (BRANCHES order)."""
        out = {}
        for b in BRANCHES:
            c = self.curve(name, column, window=window,
                           where=lambda r, b=b: self.branch(r) == b and (where is None or where(r)))
            if len(c):
                out[b] = c
        return out


def _header(path):
    return wf.parse_tsv(path)[0]


class Result:
    """One row of the claims table. `testable` is False when the run lacks the data the test needs (too few
    points, none beyond a transition): the verdict is then "not", and the paper counts these apart."""

    def __init__(self, cid, group, claim, original, verdict, reproduced, method, reason, numbers=None,
                 testable=True):
        self.id, self.group, self.claim, self.original = cid, group, claim, original
        self.verdict, self.reproduced, self.method, self.reason = verdict, reproduced, method, reason
        self.numbers = numbers or {}
        self.testable = testable
        self.qualifier = ""          # "between protocols": a change seen only between branches
        self.calibration = None      # the rule's calibration summary (paper_calibration.Summary), if any
        self.capped = None           # why the verdict is capped at "partly" (the calibration missed a target)


def untestable(cid, group, original, method, short, reason, numbers=None):
    """A claim this run cannot test for want of data: verdict "not", with what is missing."""
    return Result(cid, group, None, original, NOT, f"not testable: {short}", method, reason, numbers,
                  testable=False)


sides = br.sides  # points below and above a claimed interval


def packings(count):
    return f"{count} packing{'' if count == 1 else 's'}"


# ---------------------------------------------------------------- verdict rules

def verdict_location(fit, claimed, sign=0):
    """The location rule (paper_branches.verdict_location) at this file's sharpness threshold."""
    return br.verdict_location(fit, claimed, SHARP_Z, sign, partly_z=PARTLY_Z)


def verdict_value(z, rel=None, rel_tol=None):
    """A value against a claimed one: |z| <= Z_AGREE reproduced, <= Z_NEAR partly (or a relative difference
    within rel_tol), else not."""
    if z is None:
        return NOT
    if abs(z) <= Z_AGREE:
        return REPRODUCED
    if abs(z) <= Z_NEAR or (rel is not None and rel_tol is not None and abs(rel) <= rel_tol):
        return PARTLY
    return NOT


def verdict_share(passed, total):
    """A claim about many points: the share that pass, >= SHARE_REPRODUCED reproduced, >= SHARE_PARTLY partly."""
    if total == 0:
        return NOT
    share = passed / total
    return REPRODUCED if share >= SHARE_REPRODUCED else PARTLY if share >= SHARE_PARTLY else NOT


change_z = br.change_z


# ---------------------------------------------------------------- claims

BRANCH_LABEL = {"ls_arrested": "LS arrested", "ls_jammed": "LS jammed", "jt_disordered": "JT disordered",
                "jt_crystallised": "JT crystallised", "pooled": "pooled"}


def transition_rule(cid, claimed=None, sign=None):
    """The branch-aware rule of a transition claim (paper_branches.Rule) from claims.yaml."""
    t = TRANSITIONS[cid]
    pairs = RULES["branches"]["equal_density"].get(t["interval"], [])
    return br.Rule(claimed or RULES["intervals"][t["interval"]], t["sign"] if sign is None else sign, MIN_SIDE,
                   REACH, SHARP_Z, RULES["branches"]["between_min_points"],
                   RULES["calibration"]["interval_draws"], PARTLY_Z, pairs)


def deciding_fit(judged):
    """The fit the table reports: the best branch fit (verdict, then |z|), else the pooled one."""
    best = None
    for name, (fit, v) in judged["fits"].items():
        key = (br.RANK[v], change_z(fit)[0] or 0.0)
        if best is None or key > best[0]:
            best = (key, name, fit)
    if best is not None and (best[0][0] == 2 or judged["pooled"] is None or not judged["between"]):
        return best[1], best[2]
    return ("pooled", judged["pooled"]) if judged["pooled"] is not None else (best[1], best[2]) if best else \
        (None, None)


def describe_fit(name, fit, verdict):
    z, _ = change_z(fit)
    return (f"{BRANCH_LABEL[name]}: break {fit['location']:.4f} (between {fit['bracket'][0]:.4f} and "
            f"{fit['bracket'][1]:.4f}), jump {fit['jump']:.4g} +- {fit['jump_se'] or 0:.2g}, slope change "
            f"{fit['slope_change']:.4g} +- {fit['slope_change_se'] or 0:.2g}, z {z if z is not None else 0:.1f}: "
            f"{verdict}")


def transition(data, cid, group, label, original, table="points", where=None):
    """A sharp change claimed inside an interval, judged with the branches apart (paper_branches.Rule.judge)."""
    spec = TRANSITIONS[cid]
    column, window = spec["column"], RULES["windows"][spec["window"]]
    claimed = RULES["intervals"][spec["interval"]]
    rule = transition_rule(cid)
    curves = data.branch_curves(table, spec["column"] if table == "points" else column, window, where)
    method = f"two-line fit of {label} per branch, $\\rho\\in[{window[0]:.2f},{window[1]:.2f}]$"
    pooled = st.Curve([p for c in curves.values() for p in c.points])
    below, above = sides(pooled, claimed)
    judged = rule.judge(curves, DRAWS, SEED)
    if not judged["testable"]:
        return untestable(cid, group, original, method, f"{below} below, {above} above",
                          f"{packings(below)} below and {above} above the claimed interval in the window; the "
                          f"test needs {MIN_SIDE} on each side", {"points": len(pooled)})
    name, fit = deciding_fit(judged)
    # The interval the table reports, of the deciding fit only (the judgement computes one only if it needs it).
    fit = st.breakpoint(curves[name] if name != "pooled" else pooled, MIN_SIDE, REACH, DRAWS, SEED)
    verdict = judged["verdict"]
    z, direction = change_z(fit)
    jump = st.largest_jump(pooled)
    places = 3
    where_found = BRANCH_LABEL[name]
    reproduced = (f"${tex.number(fit['location'], places)}$ "
                  f"${tex.interval(fit['ci'][0], fit['ci'][1], places)}$, "
                  f"$z={tex.number(z, 1) if z is not None else 'n/a'}$ ({where_found})")
    parts = []
    for b, c in curves.items():
        if b in judged["fits"]:
            parts.append(describe_fit(b, *judged["fits"][b]))
        else:
            lo, hi = sides(c, claimed)
            parts.append(f"{BRANCH_LABEL[b]}: {lo} below, {hi} above: not fitted")
    if judged["pooled"] is not None:
        parts.append(describe_fit("pooled", judged["pooled"], judged["pooled_verdict"]))
    compared, differ, worst, pair = judged["compared"]
    if pair:
        parts.append(f"equal density: {differ} of {compared} {BRANCH_LABEL[pair[0]]} points off the "
                     f"{BRANCH_LABEL[pair[1]]} curve by >= {SHARP_Z:g} errors (largest {worst:.1f})")
    if not judged["fits"]:
        parts.append(f"no branch has {MIN_SIDE} points on each side of the interval: a change within one branch "
                     "cannot be located")
    if sign_of(cid) and direction != sign_of(cid):
        parts.append("the change has the opposite sign to the claim")
    numbers = {"location": tex.number(fit["location"], places), "ci_lo": tex.number(fit["ci"][0], places),
               "ci_hi": tex.number(fit["ci"][1], places), "z": tex.number(z, 1) if z is not None else "n/a",
               "bracket_lo": tex.number(fit["bracket"][0], 4), "bracket_hi": tex.number(fit["bracket"][1], 4),
               "jump_lo": tex.number(jump[0], 3), "jump_hi": tex.number(jump[1], 3), "points": len(pooled),
               "branch": where_found, "branches_fitted": len(judged["fits"]), "between": int(judged["between"]),
               "compared": compared, "differ": differ}
    r = Result(cid, group, None, original, verdict, reproduced, method, "; ".join(parts), numbers)
    r.qualifier = "between protocols" if judged["between"] else ""
    r.branches_fitted = len(judged["fits"])
    return r


def sign_of(cid):
    return TRANSITIONS[cid]["sign"] if cid in TRANSITIONS else 0


def claim_pq_trends(data):
    """"Opposite trends for p(2), p(3) and p(4), p(5)": weighted lines through every simulated point of the
    disordered branches (crystallised JT apart) between RLP and RCP, rho in [RLP bottom, RCP top], where the
    original's jammed simulations and experiments lie (below RLP the arrested p(3) rises as p(2) falls)."""
    window = (RLP[0], RCP[1])
    method = (f"weighted lines of $p(2)$--$p(5)$ (disordered branches), $\\rho\\in[{window[0]:.2f},{window[1]:.3f}]$;"
              f" signs $p(2),p(3)$ against $p(4),p(5)$, each $|z|\\ge{SHARP_Z:g}$")
    original = "opposite trends"
    slopes = {}
    for q in (2, 3, 4, 5):
        curve = data.curve("points", f"p{q}", window=window,
                           where=lambda r: data.branch(r) in ("ls_arrested", "ls_jammed", "jt_disordered"))
        line = st.weighted_line(curve)
        if line is None:
            return untestable("pq_trends", "geometry", original, method, f"{len(curve)} points",
                              f"{len(curve)} points for p({q}); a line needs 3")
        slopes[q] = (line["slope"], line["slope"] / line["slope_se"] if line["slope_se"] else math.inf)
    sign = {q: 1 if v[0] > 0 else -1 for q, v in slopes.items()}
    pattern = sign[2] == sign[3] == -sign[4] == -sign[5]
    significant = all(abs(z) >= SHARP_Z for _, z in slopes.values())
    verdict = REPRODUCED if pattern and significant else PARTLY if pattern else NOT
    reproduced = ", ".join(f"$p({q})$ ${'+' if sign[q] > 0 else '-'}$" for q in (2, 3, 4, 5))
    reason = "; ".join(f"p({q}) slope {v[0]:.4g} (z {v[1]:.1f})" for q, v in slopes.items())
    return Result("pq_trends", "geometry", None, original, verdict, reproduced, method, reason,
                  {f"z{q}": tex.number(v[1], 1) for q, v in slopes.items()})


def claim_ls_range(data):
    """"Growth rates 500 to 1e-5 give jammed packings between 0.56 and 0.65": the loosest and densest jammed LS
    points against each end, within RANGE_TOL; a run whose slowest rate is faster than the original's can only
    partly test the dense end."""
    rows = [r for r in data.rows("points") if r["series"] == "ls_jammed" and r["rho"] is not None]
    method = f"loosest and densest jammed LS points against $[{LS_RANGE[0]:g},{LS_RANGE[1]:g}]$, $\\pm{RANGE_TOL:g}$"
    original = f"${LS_RANGE[0]:g}$--${LS_RANGE[1]:g}$"
    if len(rows) < 2:
        return untestable("ls_range", "geometry", original, method, f"{len(rows)} jammed points",
                          "a range needs two jammed LS points")
    def rate(point):
        try:
            return float(point)
        except ValueError:  # a point named otherwise (the synthetic fixtures): no rate to report
            return math.nan
    rates = {r["rho"]: rate(r["point"]) for r in rows}
    lo, hi = min(rates), max(rates)
    slowest = min(rates.values())
    low_ok, high_ok = abs(lo - LS_RANGE[0]) <= RANGE_TOL, abs(hi - LS_RANGE[1]) <= RANGE_TOL
    verdict = REPRODUCED if low_ok and high_ok else PARTLY if low_ok and hi < LS_RANGE[1] and slowest > 1e-5 \
        else NOT
    reason = f"loosest {lo:.4f} at G={rates[lo]:g}, densest {hi:.4f} at G={rates[hi]:g}; slowest rate {slowest:g}"
    if not high_ok and slowest > 1e-5:
        reason += " (the original's slowest is 1e-5: the dense end needs slower rates, e.g. the paper profile)"
    return Result("ls_range", "geometry", None, original, verdict, f"${tex.number(lo, 3)}$--${tex.number(hi, 3)}$",
                  method, reason, {"lo": tex.number(lo, 3), "hi": tex.number(hi, 3)})


def claim_k_poisson(data):
    rows = [r for r in data.rows("points") if r["series"] == "poisson" and r["k_moment"] is not None]
    method = "moment $k$ of Poisson points against Gilbert's value"
    if not rows:
        return untestable("k_poisson", "voronoi", "$5.586$", method, "no Poisson points",
                          "points.tsv has no series=poisson row", {"k": "n/a", "k_mle": "n/a", "z": "n/a"})
    vals = [(r["k_moment"], r["k_moment_se"]) for r in rows]
    dof = None
    if len(vals) == 1:
        k, se, dof = replicate_mean(rows[0], "k_moment")
    else:
        c = st.consistency(vals)
        k, se = (c[0], 1 / math.sqrt(sum(1 / s ** 2 for _, s in vals))) if c else (vals[0][0], vals[0][1])
    t = (k - POISSON_K) / se if se else None
    # A mean over a few replicates is t-distributed: its |t| is turned into the normal z of equal probability,
    # so that the thresholds Z_AGREE and Z_NEAR keep their meaning at any number of replicates.
    z = None if t is None else t if dof is None else math.copysign(st.normal_z(st.t_two_sided(t, dof)), t)
    # "Reproduced" needs the value shown within POISSON_REL_TOL of Gilbert's (its 90% interval inside: two
    # one-sided 5% tests); agreement within Z_AGREE errors only fails to tell them apart, which large errors
    # give for free, so it is "partly" (the rule before 2026-12-18).
    half = None if se is None else se * (br.t_quantile(dof, 0.10) if dof else Z90)
    shown = half is not None and abs(k - POISSON_K) + half <= POISSON_REL_TOL * POISSON_K
    consistent = verdict_value(z, (k - POISSON_K) / POISSON_K, POISSON_REL_TOL)
    verdict = REPRODUCED if shown else PARTLY if consistent != NOT else NOT
    mle = [(r["k_mle"], r["k_mle_se"]) for r in rows if r["k_mle"] is not None]
    numbers = {"k": tex.value_pm(k, se), "z": tex.number(z, 1) if z is not None else "n/a",
               "k_mle": tex.value_pm(*replicate_mean(rows[0], "k_mle")[:2]) if len(rows) == 1 and mle
               else tex.value_pm(*mle[0]) if mle else "n/a"}
    if t is None:
        reason = "no standard error"
    elif dof is None:
        reason = f"z = {z:.2f}"
    else:
        reason = f"t = {t:.2f} with {dof} degree(s) of freedom, as likely as normal z = {z:.2f}"
    if half is not None:
        reason += (f"; 90% interval [{k - half:.4f}, {k + half:.4f}] "
                   f"{'inside' if shown else 'not inside'} +-{100 * POISSON_REL_TOL:g}% of {POISSON_K:g}")
        # At Gilbert's value the interval stays inside in 80% of runs when its error is at most
        # tol / (1.645 + 1.2816) (normal; with few replicates the t quantile asks for more).
        needed = POISSON_REL_TOL * POISSON_K / (Z90 + 1.2815515655446004)
        if not shown and se > needed:
            reason += (f"; showing it needs se <= {needed:.4f} (here {se:.4f}): about {(se / needed) ** 2:.0f} "
                       "times the points (replicates, or larger samples)")
    return Result("k_poisson", "voronoi", None, "$5.586$", verdict, f"${tex.value_pm(k, se)}$", method,
                  reason, numbers)


def replicate_mean(row, column):
    """A point's mean, its standard error and the degrees of freedom of that error (None: treat as normal).

    The workflow's bootstrap over n replicate packings resamples the n values themselves, so its standard error
    is sqrt((n - 1) / n) times the usual s / sqrt(n); the usual one, with n - 1 degrees of freedom, is returned.
    """
    value, se, n = row[column], row[column + "_se"], row.get("replicates")
    method = row.get("se_method") or ""
    if se is None or n is None or n < 2:
        return value, se, None
    n = int(n)
    if method.startswith("bootstrap over"):
        se *= math.sqrt(n / (n - 1))
    return value, se, n - 1


def claim_k_linear(data):
    curve = data.curve("points", "k_moment", series=("poisson", "ls_arrested"), window=(0.0, 0.555))
    line = st.weighted_line(curve)
    method = "weighted line of $k$ for Poisson points and arrested LS packings, $\\rho\\le0.555$"
    if line is None:
        return untestable("k_linear", "voronoi", "rises linearly", method, f"{len(curve)} points",
                          f"{len(curve)} points; a line needs 3")
    z = line["slope"] / line["slope_se"]
    rising = line["slope"] > 0 and z >= SHARP_Z
    verdict = REPRODUCED if rising and line["r2"] >= LINEAR_R2 else PARTLY if rising else NOT
    d = tex.decimals_for(line["slope_se"])
    reproduced = f"slope ${tex.value_pm(line['slope'], line['slope_se'])}$, $R^2={tex.number(line['r2'], 3)}$"
    numbers = {"slope": tex.value_pm(line["slope"], line["slope_se"]), "r2": tex.number(line["r2"], 3),
               "points": line["n"], "slope_places": d if d is not None else "n/a"}
    return Result("k_linear", "voronoi", None, "rises linearly", verdict, reproduced, method,
                  f"slope z = {z:.1f}; R^2 = {line['r2']:.4f}; reduced chi2 = {line['red_chi2']:.2f}", numbers)


def claim_k_jammed_range(data):
    rows = [r for r in data.rows("points") if r["series"] == "ls_jammed" and r["k_moment"] is not None]
    method = f"share of jammed LS points with $k$ within $2\\sigma$ of $[{JAMMED_K[0]:g},{JAMMED_K[1]:g}]$"
    if not rows:
        return untestable("k_jammed_range", "voronoi", "$11$--$15$", method, "no jammed packings",
                          "no ls_jammed rows")
    inside = 0
    for r in rows:
        se = r["k_moment_se"] or 0.0
        if r["k_moment"] + Z_AGREE * se >= JAMMED_K[0] and r["k_moment"] - Z_AGREE * se <= JAMMED_K[1]:
            inside += 1
    ks = [r["k_moment"] for r in rows]
    verdict = verdict_share(inside, len(rows))
    lo, hi = min(ks), max(ks)
    reproduced = f"${tex.number(lo, 1)}$--${tex.number(hi, 1)}$ ({inside}/{len(rows)} inside)"
    return Result("k_jammed_range", "voronoi", None, "$11$--$15$", verdict, reproduced, method,
                  f"{inside} of {len(rows)} jammed points consistent with [11, 15]",
                  {"min": tex.number(lo, 1), "max": tex.number(hi, 1), "inside": inside, "points": len(rows)})


def claim_chi_trend(data):
    curve = data.curve("points", "chi_moment", window=(0.1, 0.75))
    line = st.weighted_line(curve)
    method = "weighted line of $\\chi$ (all simulated series), $\\rho\\ge0.1$"
    if line is None:
        return untestable("chi_trend", "compactivity", "decreasing", method, f"{len(curve)} points",
                          f"{len(curve)} points; a line needs 3")
    z = line["slope"] / line["slope_se"]
    verdict = REPRODUCED if z <= -SHARP_Z else PARTLY if line["slope"] < 0 else NOT
    reproduced = f"slope ${tex.value_pm(line['slope'], line['slope_se'])}$"
    r = Result("chi_trend", "compactivity", None, "decreasing", verdict, reproduced, method,
               f"slope z = {z:.1f}", {"slope": tex.value_pm(line["slope"], line["slope_se"])})
    # A limit of the test: chi = (Vbar - Vmin) / k falls with rho by geometry alone (the free volume per grain
    # pi/6/rho - Vmin shrinks while k rises below jamming), so a falling line cannot tell the original's trend,
    # "sharp peaks within an overall decreasing trend", from any packing's.
    if r.verdict == REPRODUCED:
        r.verdict = PARTLY
        r.capped = ("capped at partly: chi falls with rho by geometry alone (the free volume pi/6/rho - Vmin "
                    "shrinks), so the line cannot fail for any packing")
        r.reason += "; " + r.capped
    return r


def claim_kauzmann(data):
    """Declared not testable (2026-12-18, before the default run was read): the original's rho_K is where the
    entropy S = k [1 + ln(chi / Lambda^3)] of the disordered packings reaches "the order of one" configuration,
    and where S vanishes moves with the undetermined constant Lambda (S changes by -3 k ln(Lambda / d)): over
    Lambda in [0.5, 2] d the zero of S along the dense branch sweeps the whole jammed range and beyond. The
    estimator of Anikeenko et al. that the original cites needs the configurational entropy of the Delaunay
    simplices' shapes, which this project does not compute. The Lambda-free bound tried before (the zero of a
    line through chi of the dense branch) lies near 0.70-0.73 for any k like the original's, so it could not
    pass either."""
    method = "entropy zero of the dense branch (depends on $\\Lambda$)"
    return untestable("kauzmann", "compactivity", "$\\approx0.66$", method, "declared before any run",
                      "the zero of S = k[1 + ln(chi/Lambda^3)] moves with the undetermined Lambda (S shifts by "
                      "-3k ln(Lambda/d)), so any rho_K is reached by some Lambda; the Anikeenko et al. estimator "
                      "needs the Delaunay simplices' configurational entropy, not computed here; a Lambda-free "
                      "bound (zero of a line through chi) lies at 0.70-0.73 and cannot pass")


def _largest_n(rows):
    n = max(r["n"] for r in rows)
    return n, [r for r in rows if r["n"] == n]


def drift_exponent(group):
    """The exponent a of sigma_v(N)/sqrt(N) ~ N^a at one rate and its standard error: the weighted line of
    ln(value) on ln N (paper_stats.weighted_line, from three sizes); from two, the slope between them. None
    for fewer than two sizes."""
    pts = sorted((math.log(r["n"]), math.log(r["sigma_over_sqrt_n"]), r["sigma_over_sqrt_n_se"] / r["sigma_over_sqrt_n"])
                 for r in group if r["sigma_over_sqrt_n"] > 0 and r["sigma_over_sqrt_n_se"])
    if len({p[0] for p in pts}) < 2:
        return None
    if len(pts) == 2:
        (x1, y1, s1), (x2, y2, s2) = pts
        return (y2 - y1) / (x2 - x1), math.hypot(s1, s2) / (x2 - x1)
    line = st.weighted_line(st.Curve(pts))
    return line["slope"], line["slope_se"]


def claim_collapse(data):
    """"sigma_v(N)/sqrt(N) for N = 200 to 10^4 all collapse onto a single trend": at each growth rate, an
    equivalence test (the 90% interval of the drift exponent a, N^a, inside +-COLLAPSE_DRIFT: two one-sided 5%
    tests) shows collapse; a chi^2 test across N only shows consistency, which large error bars give for free
    (the rule before 2026-12-18, now the "partly" level)."""
    rows = [r for r in data.rows("global") if r["sigma_over_sqrt_n"] is not None]
    method = (f"drift $N^a$ at each growth rate: collapse when the $90\\%$ interval of $a$ lies within "
              f"$\\pm{COLLAPSE_DRIFT:g}$; consistent when $\\chi^2$ across $N$ gives $p\\ge{COLLAPSE_P:g}$")
    by_rate = {}
    for r in rows:
        by_rate.setdefault(r["rate"], []).append(r)
    tested = consistent = collapsed = 0
    worst = widest = 0.0
    ses = []
    for rate, group in sorted(by_rate.items()):
        c = st.consistency([(r["sigma_over_sqrt_n"], r["sigma_over_sqrt_n_se"]) for r in group])
        d = drift_exponent(group)
        if c is None or d is None:
            continue
        tested += 1
        consistent += c[3] >= COLLAPSE_P
        half = Z90 * d[1]
        collapsed += abs(d[0]) + half <= COLLAPSE_DRIFT
        widest = max(widest, abs(d[0]) + half)
        ses.append(d[1])
        worst = max(worst, max(abs(r["sigma_over_sqrt_n"] / c[0] - 1) for r in group))
    ns = sorted({int(r["n"]) for r in rows})
    original = "collapse, $N=200$--$10^4$"
    if tested == 0:
        return untestable("collapse", "global", original, method, "fewer than two sizes per rate",
                          f"sizes present: {ns}")
    shown = verdict_share(collapsed, tested)
    verdict = REPRODUCED if shown == REPRODUCED else PARTLY if verdict_share(consistent, tested) != NOT else NOT
    reproduced = f"{collapsed}/{tested} rates collapse, {consistent}/{tested} consistent, $N={ns[0]}$--${tex.scientific(ns[-1])}$"
    reason = (f"{collapsed} of {tested} rates show |a| within {COLLAPSE_DRIFT:g} (largest |a| + 1.645 se: "
              f"{widest:.3f}); {consistent} of {tested} consistent across N = {ns} by chi^2; largest deviation "
              f"from the common value {100 * worst:.1f}%")
    # With no drift, |a| + 1.645 se stays within the bound in 80% of runs when se <= bound / (1.645 + 1.2816).
    needed = COLLAPSE_DRIFT / (Z90 + 1.2815515655446004)
    typical = sorted(ses)[len(ses) // 2]
    if collapsed < tested and typical > needed:
        reason += (f"; showing collapse needs the exponent's se <= {needed:.3f} (median over the rates here "
                   f"{typical:.3f}): about {(typical / needed) ** 2:.0f} times the runs per point, or a wider span of N")
    return Result("collapse", "global", None, original, verdict, reproduced, method, reason,
                  {"passed": collapsed, "consistent": consistent, "tested": tested, "n_min": ns[0],
                   "n_max": tex.scientific(ns[-1]), "worst_percent": tex.number(100 * worst, 1),
                   "bound": tex.number(widest, 3)})


def _global_vs_local(data):
    """Largest-N global compactivity against the local one interpolated at the same rho: (rho, ln ratio, se)."""
    n, rows = _largest_n(data.rows("global"))
    local = data.curve("points", "chi_moment", series=("ls_jammed",))
    pts = []
    for r in rows:
        if r["chi_glob"] is None or r["chi_glob"] <= 0:
            continue
        at = st.interpolate(local, r["rho"])
        if at is None or at[0] <= 0:
            continue
        se = None
        if r["chi_glob_se"] is not None and at[1] is not None:
            se = math.hypot(r["chi_glob_se"] / r["chi_glob"], at[1] / at[0])
        pts.append((r["rho"], math.log(r["chi_glob"] / at[0]), se))
    return n, st.Curve(pts)


def claim_sigma1_differs(data):
    n, ratio = _global_vs_local(data)
    method = f"$\\ln(\\chi_{{N}}/\\chi)$ at $N={tex.scientific(n)}$ away from RCP, differs at $|z|\\ge{SHARP_Z:g}$"
    away = [p for p in ratio.points if not RCP[0] <= p[0] <= RCP[1]]
    tested = [p for p in away if p[2]]
    differs = sum(abs(p[1] / p[2]) >= SHARP_Z for p in tested)
    if not tested:
        return untestable("sigma1_differs", "global", "$\\sigma_1\\neq\\sigma_v$", method, "no comparable points",
                          "no global point away from RCP inside the local curve's range",
                          {"differ": 0, "tested": 0, "n": tex.scientific(n)})
    verdict = verdict_share(differs, len(tested))
    reproduced = f"{differs}/{len(tested)} points differ" if tested else "no comparable points"
    return Result("sigma1_differs", "global", None, "$\\sigma_1\\neq\\sigma_v$", verdict, reproduced, method,
                  f"{differs} of {len(tested)} points outside the RCP interval differ",
                  {"differ": differs, "tested": len(tested), "n": tex.scientific(n)})


def claim_chi_coincide(data):
    n, ratio = _global_vs_local(data)
    method = f"zero crossing of $\\ln(\\chi_{{N}}/\\chi)$ against $\\rho$, $N={tex.scientific(n)}$"
    original = "coincide at $\\approx0.645$"
    target = 0.5 * (RCP[0] + RCP[1])

    def nearest_crossing(c):
        xs = st.zero_crossings(c)
        return min(xs, key=lambda x: abs(x - target)) if xs else None

    est = nearest_crossing(ratio)
    sig = st.error_bars(ratio, 2)
    if est is None:
        closest = min(ratio.points, key=lambda p: abs(p[0] - target)) if ratio.points else None
        if closest is not None and closest[2] and abs(closest[1] / closest[2]) <= Z_AGREE:
            return Result("chi_coincide_rcp", "global", None, original, PARTLY, "no crossing; equal at "
                          f"$\\rho={tex.number(closest[0], 3)}$", method,
                          "no sign change, but the point nearest RCP agrees within Z_AGREE", {"points": len(ratio)})
        if len(ratio) < 2:
            return untestable("chi_coincide_rcp", "global", original, method, f"{len(ratio)} comparable points",
                              f"{len(ratio)} global points inside the local curve's range; a crossing needs 2",
                              {"points": len(ratio)})
        return Result("chi_coincide_rcp", "global", None, original, NOT, "no crossing", method,
                      f"{len(ratio)} comparable points, no sign change", {"points": len(ratio)})
    numbers = {"estimate": tex.number(est, 3), "points": len(ratio)}
    reproduced = f"${tex.number(est, 3)}$"
    reason = f"{len(st.zero_crossings(ratio))} crossing(s)"
    if sig is not None:
        draws = st.monte_carlo(ratio, nearest_crossing, sig, DRAWS, SEED)
        if draws:
            lo, hi = st.percentile(draws, 2.5), st.percentile(draws, 97.5)
            reproduced += f" ${tex.interval(lo, hi, 3)}$"
            numbers.update(ci_lo=tex.number(lo, 3), ci_hi=tex.number(hi, 3))
            reason += f"; {len(draws)} of {DRAWS} draws cross"
    w = RCP[1] - RCP[0]
    verdict = REPRODUCED if RCP[0] <= est <= RCP[1] else PARTLY if RCP[0] - w <= est <= RCP[1] + w else NOT
    return Result("chi_coincide_rcp", "global", None, original, verdict, reproduced, method, reason, numbers)


def claim_kglob_peak(data):
    n, rows = _largest_n(data.rows("global"))
    curve = st.Curve([(r["rho"], r["k_glob_per_grain"], r["k_glob_per_grain_se"]) for r in rows
                      if r["k_glob_per_grain"] is not None])
    method = f"maximum of the global $k$ against $\\rho$, $N={tex.scientific(n)}$"
    original = "peak at $\\approx0.645$"
    if len(curve) < 3:
        return untestable("kglob_peak", "global", original, method, f"{len(curve)} points",
                          f"{len(curve)} growth rates at N={n:g}; a maximum needs 3")

    def argmax(c):
        return max(c.points, key=lambda p: p[1])[0]

    est = argmax(curve)
    interior = curve.points[0][0] < est < curve.points[-1][0]
    sig = st.error_bars(curve, 2)
    numbers = {"estimate": tex.number(est, 3), "points": len(curve)}
    reproduced = f"${tex.number(est, 3)}$"
    if sig is not None:
        draws = st.monte_carlo(curve, argmax, sig, DRAWS, SEED)
        lo, hi = st.percentile(draws, 2.5), st.percentile(draws, 97.5)
        reproduced += f" ${tex.interval(lo, hi, 3)}$"
        numbers.update(ci_lo=tex.number(lo, 3), ci_hi=tex.number(hi, 3))
    w = RCP[1] - RCP[0]
    inside = RCP[0] <= est <= RCP[1]
    # "A clear peak": the maximum stands SHARP_Z combined errors above the sampled range's two ends (an argmax
    # alone lands inside the RCP interval by noise on a flat curve: the rule before 2026-12-18, now "partly").
    top = max(curve.points, key=lambda p: p[1])
    ends = (curve.points[0], curve.points[-1])
    clear = interior and all(e[2] is not None and top[2] is not None and
                             top[1] - e[1] >= SHARP_Z * math.hypot(top[2], e[2]) for e in ends)
    height = min((top[1] - e[1]) / math.hypot(top[2], e[2]) if e[2] and top[2] else math.inf for e in ends)
    numbers["height_z"] = tex.number(height, 1) if interior else "n/a"
    verdict = REPRODUCED if inside and clear else PARTLY if inside or (
        interior and RCP[0] - w <= est <= RCP[1] + w) else NOT
    reason = (f"interior maximum, {height:.1f} combined errors above the lower end" if interior
              else "maximum at the edge of the sampled range")
    if interior and not clear:
        reason += f" (a clear peak needs {SHARP_Z:g})"
    # A peak `size` times the level (the calibration's) is clear when the errors are at most
    # size / (SHARP_Z sqrt 2) of the level: each run's k_glob error falls as 1/sqrt(runs).
    size = RULES["calibration"]["claims"]["kglob_peak"]["size"]
    rel = sorted(p[2] / p[1] for p in curve.points if p[2] and p[1] > 0)
    if rel and not clear:
        need = size / (SHARP_Z * math.sqrt(2))
        med = rel[len(rel) // 2]
        if med > need:
            reason += (f"; a clear peak of {size:g} of the level needs errors <= {100 * need:.1f}% (median here "
                       f"{100 * med:.1f}%): about {(med / need) ** 2:.0f} times the runs per point")
    return Result("kglob_peak", "global", None, original, verdict, reproduced, method, reason, numbers)


def claim_cutoffs(data):
    rows = data.rows("cutoffs")
    cutoffs = sorted({r["cutoff"] for r in rows})
    method = "the $\\Delta$ RLP rule (branches apart) at each cutoff"
    passed = 0
    locations = []
    short = []
    rule = transition_rule("delta_rlp")
    for c in cutoffs:
        # The same test as the Delta claim at RLP (transition()): branches apart, sides included. A cutoff none of
        # whose branches has points on both sides of RLP cannot pass; when none has them the claim is not testable.
        curves = data.branch_curves("cutoffs", "delta", WINDOW_RLP, where=lambda r, c=c: r["cutoff"] == c)
        judged = rule.judge(curves, 0, SEED)
        if not judged["fits"]:
            pooled = st.Curve([p for cv in curves.values() for p in cv.points])
            below, above = sides(pooled, RLP)
            short.append(f"{c:g} ({below} below, {above} above; no branch with {MIN_SIDE} each side)")
            continue
        passed += judged["verdict"] == REPRODUCED
        locations += [f["location"] for f, _ in judged["fits"].values()]
    original = "cutoffs $1.05$--$1.4$"
    if not cutoffs:
        return untestable("cutoffs", "geometry", original, method, "no cutoff sweep", "empty table")
    numbers = {"passed": passed, "tested": len(cutoffs), "min": tex.number(cutoffs[0], 2),
               "max": tex.number(cutoffs[-1], 2)}
    if len(short) == len(cutoffs):
        return untestable("cutoffs", "geometry", original, method, "no branch spans RLP at any cutoff",
                          f"the test needs {MIN_SIDE} packings of one branch on each side of RLP; cutoffs: "
                          f"{'; '.join(short)}", numbers)
    verdict = verdict_share(passed, len(cutoffs))
    span = f", breaks ${tex.number(min(locations), 3)}$--${tex.number(max(locations), 3)}$" if locations else ""
    reproduced = f"{passed}/{len(cutoffs)} cutoffs{span}"
    reason = f"cutoffs {', '.join(f'{c:g}' for c in cutoffs)}; {passed} reproduce the RLP break of Delta within a branch"
    if short:
        reason += f"; too few points at {'; '.join(short)}"
    return Result("cutoffs", "geometry", None, original, verdict, reproduced, method, reason, numbers)


def claim_experiments(data, cid, columns, label):
    """Each experimental sample against the jammed LS curve interpolated at its rho, for every listed column."""
    exp = [r for r in data.rows("points") if r["series"] == "experiment"]
    samples = sorted({r["label"] for r in exp})
    method = f"{label} of each experiment against the jammed LS curve at its $\\rho$, $|z|\\le{EXPERIMENT_Z:g}$"
    original = "agree at equal $\\rho$"
    checks = agree = 0
    worst = None
    for r in exp:
        for col in columns:
            if r[col] is None:
                continue
            at = st.interpolate(data.curve("points", col, series=("ls_jammed",)), r["rho"])
            if at is None:
                continue
            var = (r.get(col + "_se") or 0) ** 2 + (at[1] or 0) ** 2 + (at[2] * (r["rho_se"] or 0)) ** 2
            if var <= 0:
                continue
            z = (r[col] - at[0]) / math.sqrt(var)
            checks += 1
            agree += abs(z) <= EXPERIMENT_Z
            worst = z if worst is None or abs(z) > abs(worst) else worst
    if checks == 0:
        return untestable(cid, "experiment", original, method, "no comparable experiment",
                          f"samples: {', '.join(samples) or 'none'}; none inside the jammed LS range")
    verdict = verdict_share(agree, checks)
    reproduced = f"{agree}/{checks} agree (samples: {tex.escape(', '.join(samples))})"
    return Result(cid, "experiment", None, original, verdict, reproduced, method,
                  f"worst z = {worst:.2f}", {"agree": agree, "checks": checks, "worst_z": tex.number(worst, 1),
                                              "samples": tex.escape(", ".join(samples))})


# Short statements of the original's claims (our wording), in the order of the table.
CLAIMS = [
    ("p2_rlp", "$p(2)$ changes sharply between $\\rho=0.55$ and $0.56$"),
    ("p4_rlp", "$p(4)$ changes sharply between $\\rho=0.55$ and $0.56$"),
    ("p3_rcp", "$p(3)$ enters a new regime near RCP"),
    ("p5_rcp", "$p(5)$ enters a new regime near RCP"),
    ("delta_rlp", "$\\Delta$ changes sharply at RLP"),
    ("delta_rcp", "$\\Delta$ changes sharply at RCP"),
    ("cutoffs", "the $p(q)$ features hold for every cutoff in $1.05$--$1.4$"),
    ("pq_trends", "$p(2)$, $p(3)$ and $p(4)$, $p(5)$ follow opposite trends with $\\rho$"),
    ("ls_range", "LS growth rates give jammed packings from $0.56$ to $0.65$"),
    ("exp_pq", "experiments and simulations share $p(q)$ at equal $\\rho$"),
    ("sigma_rlp", "$\\sigma_v$ changes abruptly at $\\rho\\approx0.555$"),
    ("sigma_rcp", "$\\sigma_v$ changes abruptly at $\\rho\\approx0.645$"),
    ("k_poisson", "$k=5.586$ for Poisson points ($\\rho=0$)"),
    ("k_linear", "$k$ rises about linearly with $\\rho$ below jamming"),
    ("k_rlp", "$k$ falls sharply on jamming (RLP)"),
    ("k_jammed_range", "$k$ lies between $11$ and $15$ in jammed packings"),
    ("k_rcp", "$k$ drops sharply above RCP"),
    ("exp_k", "experiments and simulations share $k$ at equal $\\rho$"),
    ("chi_trend", "$\\chi$ decreases overall with $\\rho$"),
    ("chi_rlp", "$\\chi$ changes sharply at RLP"),
    ("chi_rcp", "$\\chi$ changes sharply at RCP"),
    ("kauzmann", "disordered packings run out near $\\rho_K\\approx0.66>\\rho_{\\rm RCP}$"),
    ("collapse", "$\\sigma_v(N)/\\sqrt N$ does not depend on $N$"),
    ("sigma1_differs", "the global $\\sigma_1$ differs from the local $\\sigma_v$"),
    ("kglob_peak", "the global $k$ peaks at RCP"),
    ("chi_coincide_rcp", "local and global compactivity coincide at RCP"),
]

ORIG_RLP, ORIG_RCP = "$\\approx0.555$", "$\\approx0.645$"


def apply_calibration(results, summaries):
    """Attach each rule's calibration; cap at "partly" a rule that misses the false-reproduced or power target.
    The cutoff sweep applies the Delta-at-RLP rule at each cutoff, so it takes that rule's calibration."""
    for r in results:
        s = summaries.get("delta_rlp" if r.id == "cutoffs" else r.id)
        if s is None:
            continue
        r.calibration = s
        if s.cap:
            r.capped = s.cap
            if r.verdict == REPRODUCED:
                r.verdict = PARTLY
                r.reason += f"; {s.cap}"


def evaluate(data, calibration=None):
    t = transition
    out = {
        "p2_rlp": t(data, "p2_rlp", "geometry", "$p(2)$", "$0.55$--$0.56$"),
        "p4_rlp": t(data, "p4_rlp", "geometry", "$p(4)$", "$0.55$--$0.56$"),
        "p3_rcp": t(data, "p3_rcp", "geometry", "$p(3)$", ORIG_RCP),
        "p5_rcp": t(data, "p5_rcp", "geometry", "$p(5)$", ORIG_RCP),
        "delta_rlp": t(data, "delta_rlp", "geometry", "$\\Delta$", ORIG_RLP),
        "delta_rcp": t(data, "delta_rcp", "geometry", "$\\Delta$", ORIG_RCP),
        "cutoffs": claim_cutoffs(data),
        "exp_pq": claim_experiments(data, "exp_pq", ("p2", "p3", "p4", "p5"), "$p(2)$--$p(5)$"),
        "sigma_rlp": t(data, "sigma_rlp", "voronoi", "$\\sigma_v$", ORIG_RLP),
        "sigma_rcp": t(data, "sigma_rcp", "voronoi", "$\\sigma_v$", ORIG_RCP),
        "k_poisson": claim_k_poisson(data),
        "k_linear": claim_k_linear(data),
        "k_rlp": t(data, "k_rlp", "voronoi", "$k$", ORIG_RLP),
        "k_jammed_range": claim_k_jammed_range(data),
        "k_rcp": t(data, "k_rcp", "voronoi", "$k$", ORIG_RCP),
        "exp_k": claim_experiments(data, "exp_k", ("k_moment",), "$k$"),
        "chi_trend": claim_chi_trend(data),
        "chi_rlp": t(data, "chi_rlp", "compactivity", "$\\chi$", ORIG_RLP),
        "chi_rcp": t(data, "chi_rcp", "compactivity", "$\\chi$", ORIG_RCP),
        "kauzmann": claim_kauzmann(data),
        "collapse": claim_collapse(data),
        "sigma1_differs": claim_sigma1_differs(data),
        "kglob_peak": claim_kglob_peak(data),
        "chi_coincide_rcp": claim_chi_coincide(data),
        "pq_trends": claim_pq_trends(data),
        "ls_range": claim_ls_range(data),
    }
    results = []
    for cid, text in CLAIMS:
        r = out.pop(cid)
        r.claim = text
        results.append(r)
    assert not out, f"claims without a statement: {sorted(out)}"
    if calibration is not None:
        apply_calibration(results, calibration)
    return results


# ---------------------------------------------------------------- output

def calibration_cells(r):
    """false reproduced, partly under nulls, power, smallest step with the target power (units of the
    original's change), cap: as the TSV gives them ("-" for a rule without calibration)."""
    c = r.calibration
    if c is None:
        return ["-"] * 5
    step = "-" if c.min_factor is None else f"{c.min_factor:.2f}"
    if c.min_factor is None and c.max_factor is not None:
        step = f">{c.max_factor:g}"
    return [f"{c.false:.4f}", f"{c.partly:.4f}", f"{c.power:.4f}", step, c.cap or "-"]


def write_tsv(results, path):
    cols = ("id", "group", "verdict", "qualifier", "original", "reproduced", "method", "reason")
    extra = ("false_reproduced", "partly_under_nulls", "power", "min_step", "cap")
    lines = ["\t".join(cols + extra)]
    for r in results:
        cells = [str(getattr(r, c) or ("-" if c == "qualifier" else "")).replace("\t", " ") for c in cols]
        lines.append("\t".join(cells + calibration_cells(r)))
    tex.write_atomic(path, "\n".join(lines) + "\n")


def write_table(results, path):
    """The claims table's rows (the paper wraps them in its longtable environment).

    Each row's method cell starts with the claim's id, so that it shares a line with the verdict in the PDF's
    text (tests/paper/check_pdf.sh matches them)."""
    out = ["% Generated by workflow/scripts/paper_claims.py; do not edit.\n"]
    for i, r in enumerate(results, 1):
        c = r.calibration
        cal = "--" if c is None else f"{{\\footnotesize {100 * c.false:.1f}/{100 * c.power:.0f}}}"
        note = ""
        if r.qualifier:
            note += f" {{\\footnotesize({r.qualifier})}}"
        if r.capped:
            note += "$^\\dagger$"
        # The verdict ends the row's first line (tests/paper/check_pdf.sh): the notes come before it.
        out.append(f"{i} & {r.claim} & {r.original} & {r.reproduced} & [\\texttt{{\\detokenize{{{r.id}}}}}]"
                   f" {r.method} & {cal} & {note.strip()}{'~' if note else ''}\\verdict{{{r.verdict}}} \\\\\n")
    tex.write_atomic(path, "".join(out))


def calibration_spec(cid):
    """The calibration table's second column: the planted change of a transition rule, or the margin by which
    a value rule's nulls make the claim false."""
    if cid in TRANSITIONS:
        return f"{TRANSITIONS[cid]['kind']} ${TRANSITIONS[cid]['size']:g}$"
    spec = RULES["calibration"]["claims"][cid]
    if cid == "k_poisson":
        return f"off ${100 * POISSON_REL_TOL:g}\\%$"
    if cid == "k_jammed_range":
        lo, hi = min(spec["nulls"].values()), max(spec["nulls"].values())
        return f"off to ${lo:g}$, ${hi:g}$"
    if cid == "collapse":
        return f"drift $N^{{\\pm{COLLAPSE_DRIFT:g}}}$"
    if cid == "kglob_peak":
        return f"peak ${spec['size']:g}$"
    if cid == "chi_coincide_rcp":
        return f"cross ${spec['offset_widths']:g}$ widths off"
    return "--"


def write_calibration_table(results, path):
    """The calibration of every calibrated rule, as rows of the paper's calibration longtable."""
    out = ["% Generated by workflow/scripts/paper_claims.py from results/tables/claims_calibration.tsv.\n"]
    for r in results:
        c = r.calibration
        if c is None or r.id == "cutoffs":
            continue
        step = f"${c.min_factor:.2f}$" if c.min_factor is not None else \
            f"$>{c.max_factor:g}$" if c.max_factor is not None else "--"
        fitted = c.branches_fitted if c.transition else "--"
        out.append(f"\\texttt{{\\detokenize{{{r.id}}}}} & {calibration_spec(r.id)} & "
                   f"${100 * c.false:.1f}$ $[{100 * c.false_lo:.1f},{100 * c.false_hi:.1f}]$ ({tex.escape(c.false_family.split(':')[-1])}) & "
                   f"${100 * c.partly:.0f}$ & ${100 * c.power:.1f}$ $[{100 * c.power_lo:.1f},{100 * c.power_hi:.1f}]$"
                   f" & {step} & {fitted} & {'capped' if c.cap else 'meets'} \\\\\n")
    tex.write_atomic(path, "".join(out))


def why_not(r):
    """Why a claim is "not": a finding, a limit of size or statistics (with what would decide it), or a limit
    of the test. From the claim's own result and its calibration, so the text cannot contradict the table."""
    c = r.calibration
    if not r.testable:
        if r.id == "kauzmann":
            return "a limit of the test", "Declared not testable before any run: " + tex.escape(r.reason)
        return "a limit of this run's layout", ("The run lacks the points the test needs (" + tex.escape(r.reason)
                                                 + "); a profile with them would decide it")
    if c is not None and c.power < RULES["calibration"]["min_power"] and not c.transition:
        return "a limit of size and statistics", (f"Runs like this one, with the claim true "
                                                  f"({c.power_family[6:]}), reproduce it in {100 * c.power:.0f}\\% "
                                                  "of cases; " + tex.escape(r.reason))
    if c is not None and c.power < RULES["calibration"]["min_power"]:
        if c.min_factor is None:
            more = (f"no change up to {c.max_factor:g} times the original's is found with "
                    f"{100 * RULES['calibration']['min_power']:g}\\% power")
        else:
            f = c.min_factor
            more = (f"the smallest change found with {100 * RULES['calibration']['min_power']:g}\\% power is "
                    f"{f:.2f} times the original's, so errors {f:.1f} times smaller (about {max(f * f, 1):.0f} "
                    "times the replicates, or larger packings) would decide it")
        return "a limit of size and statistics", (f"Runs like this one show the original's change to this rule in "
                                                  f"{100 * c.power:.0f}\\% of cases; {more}")
    if c is not None and not c.transition:
        return "a finding", (f"The rule reproduces the claim, when it holds, in {100 * c.power:.0f}\\% of runs "
                             "like this one, and this run does not: " + tex.escape(r.reason))
    if c is not None:
        return "a finding", (f"The rule finds a change of the original's size in {100 * c.power:.0f}\\% of runs "
                             "like this one, and this run shows none: " + tex.escape(r.reason))
    return "a finding at this run's precision", ("The rule is a stated threshold on values or shares (not "
                                                 "calibrated): " + tex.escape(r.reason))


def write_nots(results, path):
    """The results' discussion of every "not": one item per claim, with its kind and reason."""
    nots = [(i, r) for i, r in enumerate(results, 1) if r.verdict == NOT]
    out = ["% Generated by workflow/scripts/paper_claims.py; do not edit.\n"]
    if not nots:
        out.append("No claim is judged \\emph{not} in this run.\n")
    else:
        out.append("\\begin{itemize}\n")
        for i, r in nots:
            kind, text = why_not(r)
            out.append(f"  \\item Claim {i} ({r.claim}, \\texttt{{\\detokenize{{{r.id}}}}}): {kind}. {text}.\n")
        out.append("\\end{itemize}\n")
    tex.write_atomic(path, "".join(out))


def data_macros(data, m):
    """What the text says about the run's own points: the range of each simulated series and how many of its
    points lie beyond RCP, so that no sentence asserts a coverage the run does not have."""
    rows = [r for r in data.rows("points") if r["rho"] is not None]
    for series in SIMULATED:
        rhos = sorted(r["rho"] for r in rows if r["series"] == series)
        m.set(f"data/{series}/points", len(rhos))
        m.set(f"data/{series}/rho_min", tex.number(rhos[0], 3) if rhos else "n/a")
        m.set(f"data/{series}/rho_max", tex.number(rhos[-1], 3) if rhos else "n/a")
        m.set(f"data/{series}/beyond_rcp", sum(x > RCP[1] for x in rhos))
    m.set("data/simulated/beyond_rcp", sum(r["series"] in SIMULATED and r["rho"] > RCP[1] for r in rows))
    poisson = [r["rho"] for r in rows if r["series"] == "poisson"]
    m.set("data/poisson/rho", tex.scientific(poisson[0], 1) if poisson else "n/a")


def write_macros(results, path, data=None):
    m = tex.Macros("workflow/scripts/paper_claims.py")
    if data is not None:
        data_macros(data, m)
    counts = {REPRODUCED: 0, PARTLY: 0, NOT: 0}
    for i, r in enumerate(results, 1):
        counts[r.verdict] += 1
        m.set(f"claims/{r.id}/number", i)
        m.set(f"claims/{r.id}/verdict", r.verdict)
        m.set(f"claims/{r.id}/reproduced", r.reproduced)
        for k, v in r.numbers.items():
            m.set(f"claims/{r.id}/{k}", v)
    m.set("claims/total", len(results))
    cal = [r for r in results if r.calibration is not None and r.id != "cutoffs"]
    for r in cal:
        c = r.calibration
        m.set(f"claims/{r.id}/false", tex.number(100 * c.false, 1))
        m.set(f"claims/{r.id}/power", tex.number(100 * c.power, 0))
        m.set(f"claims/{r.id}/min_step", tex.number(c.min_factor, 2) if c.min_factor is not None else
              f"more than {c.max_factor:g}" if c.max_factor is not None else "n/a")
    m.set("calibration/rules", len(cal))
    m.set("calibration/capped", sum(r.calibration.cap is not None for r in cal))
    m.set("calibration/expected_false", tex.number(sum(r.calibration.false for r in cal), 2))
    m.set("calibration/expected_false_mean", tex.number(sum(r.calibration.false_mean for r in cal), 2))
    m.set("calibration/meets", ", ".join(f"\\texttt{{\\detokenize{{{r.id}}}}}" for r in cal
                                         if r.calibration.cap is None) or "none")
    m.set("claims/count/between", sum(bool(r.qualifier) for r in results))
    m.set("claims/count/capped", sum(bool(r.capped) for r in results))
    for k, v in counts.items():
        m.set(f"claims/count/{k}", v)
    m.set("claims/count/untestable", sum(not r.testable for r in results))
    m.set("claims/count/tested_not", sum(r.testable and r.verdict == NOT for r in results))
    rules = {"rlp_lo": RLP[0], "rlp_hi": RLP[1], "rlp_pp_lo": RLP_P2P4[0], "rlp_pp_hi": RLP_P2P4[1],
             "rcp_lo": RCP[0], "rcp_hi": RCP[1], "window_rlp_lo": WINDOW_RLP[0], "window_rlp_hi": WINDOW_RLP[1],
             "window_rcp_lo": WINDOW_RCP[0], "min_side": MIN_SIDE, "reach": REACH, "sharp_z": SHARP_Z, "z_agree": Z_AGREE,
             "z_near": Z_NEAR, "linear_r2": LINEAR_R2, "jammed_k_lo": JAMMED_K[0], "jammed_k_hi": JAMMED_K[1],
             "collapse_p": COLLAPSE_P, "collapse_drift": COLLAPSE_DRIFT, "share_reproduced": SHARE_REPRODUCED, "share_partly": SHARE_PARTLY,
             "kauzmann_lo": KAUZMANN[0], "kauzmann_hi": KAUZMANN[1], "dense_from": DENSE_FROM,
             "experiment_z": EXPERIMENT_Z, "draws": DRAWS, "seed": SEED, "poisson_k": POISSON_K,
             "fcc": FCC, "partly_z": PARTLY_Z, "crystalline": CRYSTALLINE,
             "between_min_points": RULES["branches"]["between_min_points"], "k_range_lo": K_RANGE[0],
             "k_range_hi": K_RANGE[1], "ks_max": KS_MAX, "ls_range_lo": LS_RANGE[0], "ls_range_hi": LS_RANGE[1],
             "range_tol": RANGE_TOL}
    cal = RULES["calibration"]
    rules.update({f"calibration_{k}": v for k, v in cal.items() if not isinstance(v, (list, dict))})
    rules["calibration_scan"] = ", ".join(f"{f:g}" for f in cal["scan_factors"])
    rules["calibration_max_false_percent"] = 100 * cal["max_false_reproduced"]
    rules["calibration_min_power_percent"] = 100 * cal["min_power"]
    for cid, t in TRANSITIONS.items():
        rules[f"{cid}_size"] = t["size"]
        rules[f"{cid}_kind"] = t["kind"]
    for k, v in rules.items():
        m.set(f"rules/{k}", f"{v:g}" if isinstance(v, float) else v)
    m.write(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", required=True, help="results/tables/points.tsv (every static point)")
    ap.add_argument("--global", dest="global_", required=True, help="results/tables/global.tsv")
    ap.add_argument("--cutoffs", required=True, help="p(q) and Delta at every cutoff (figures.yaml: claims)")
    ap.add_argument("--out-dir", required=True, help="where claims.tsv, table.tex and macros.tex go")
    ap.add_argument("--rules", default=paper_rules.DEFAULT, help="the frozen rules (workflow/config/claims.yaml)")
    ap.add_argument("--calibration", help="results/tables/claims_calibration.tsv (paper_calibration.py)")
    a = ap.parse_args()
    try:
        use_rules(paper_rules.load(a.rules))
        data = Data({"points": a.points, "global": a.global_, "cutoffs": a.cutoffs})
        summaries = None
        if a.calibration:
            import paper_calibration as pcal
            summaries = pcal.summaries(pcal.read(a.calibration), RULES["calibration"])
        results = evaluate(data, summaries)
    except (TableError, paper_rules.RulesError) as e:
        die(str(e))
    write_tsv(results, os.path.join(a.out_dir, "claims.tsv"))
    write_table(results, os.path.join(a.out_dir, "table.tex"))
    write_calibration_table(results, os.path.join(a.out_dir, "calibration.tex"))
    write_nots(results, os.path.join(a.out_dir, "nots.tex"))
    write_macros(results, os.path.join(a.out_dir, "macros.tex"), data)


if __name__ == "__main__":
    main()
