#!/usr/bin/python3
"""The claims table: each claim of Aste & Di Matteo against what this run's tables show, with a verdict by rule.

    paper_claims.py --points results/tables/points.tsv --global results/tables/global.tsv
                    --cutoffs CUTOFFS.tsv --out-dir results/paper/claims

reads the workflow's tables (the columns named in TABLES) and writes, into the output directory, `claims.tsv`
(every claim with its estimate, interval, method, verdict and reason), `table.tex` (the rows of the table the
paper prints) and `macros.tex` (what the paper's text quotes about each claim, and the thresholds of the
verdict rules, so that the text and the rules cannot drift apart).

Transition locations come from the two-line breakpoint fit of paper_stats (a claim's window, Monte Carlo 95%
interval), never from a figure. The verdict rules are the functions `verdict_*` below; the paper states them by
quoting the constants through the macros file. A claim whose data the run does not have (e.g. no packings above
random close packing in a small profile) gets the verdict "not" with that reason: it is never skipped.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paper_latex as tex  # noqa: E402
import paper_stats as st  # noqa: E402
import wf  # noqa: E402
from paper_tsv import TableError, die, read_table  # noqa: E402

# The workflow's tables this script reads, and the columns it needs from each.
POINT_STATS = ("rho", "p2", "p3", "p4", "p5", "delta", "sigma_v", "k_moment", "k_mle", "chi_moment")
TABLES = {
    "points": ("series", "point", "label", "status") + tuple(c for k in POINT_STATS for c in (k, k + "_se")),
    "global": ("n", "rate", "runs", "rho", "rho_se", "sigma_over_sqrt_n", "sigma_over_sqrt_n_se",
               "k_glob_per_grain", "k_glob_per_grain_se", "chi_glob", "chi_glob_se"),
    "cutoffs": ("series", "point", "status", "cutoff", "rho", "rho_se", "delta", "delta_se"),
}
NON_NUMERIC = {"series", "point", "label", "status", "se_method", "stem"}

# Verdict rules (quoted in the paper through claims-macros.tex).
SIMULATED = ("ls_arrested", "ls_jammed", "jt")
RLP = (0.545, 0.565)          # "rho ~ 0.555": the claimed location, to the precision the original quotes it
RLP_P2P4 = (0.55, 0.56)       # "between rho = 0.55 and 0.56"
RCP = (0.635, 0.655)          # "rho ~ 0.645"
WINDOW_RLP = (0.40, 0.62)     # points a breakpoint fit near RLP sees
WINDOW_RCP = (0.58, 0.75)     # ... near RCP
MIN_SIDE = 3                  # points on each side of a breakpoint, at least
REACH = 5                     # ... and at most (the nearest ones to the gap)
SHARP_Z = 3.0                 # a change is sharp when its jump or slope change is this many errors from zero
POISSON_K = 5.586             # Gilbert (1962), the original's value at rho = 0
Z_AGREE = 2.0                 # a value agrees with a claimed one within this many standard errors
Z_NEAR = 4.0                  # ... and is close (partly) within this many
LINEAR_R2 = 0.97              # "about linearly": weighted R^2 of a line at least this
JAMMED_K = (11.0, 15.0)       # "between 11 and 15 when jammed"
COLLAPSE_P = 0.01             # sigma_v(N)/sqrt(N) collapses at a rate when the chi^2 test across N gives p >= this
SHARE_REPRODUCED = 0.8        # share of points (rates, cutoffs, samples) that must pass for "reproduced"
SHARE_PARTLY = 0.5            # ... for "partly"
KAUZMANN = (0.65, 0.67)       # "rho_K ~ 0.66"
DENSE_FROM = 0.60             # the dense branch whose compactivity is extrapolated to zero
EXPERIMENT_Z = 3.0            # an experiment lies on the simulated curve within this many combined errors
FCC = 0.7405                  # pi/sqrt(18): no packing of equal spheres is denser, so no bound above it says anything

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not"


class Data:
    """The workflow's tables, read once each with the columns the claims need checked; only rows whose status
    is "ok" take part (a missing experiment is a row with another status and no numbers)."""

    def __init__(self, paths):
        self.paths = paths
        self.tables = {}

    def rows(self, name):
        if name not in self.tables:
            path = self.paths[name]
            numeric = [c for c in _header(path) if c not in NON_NUMERIC]
            rows = read_table(path, TABLES[name], numeric)
            self.tables[name] = [r for r in rows if r.get("status", "ok") == "ok"]
        return self.tables[name]

    def curve(self, name, column, series=SIMULATED, window=(-math.inf, math.inf), where=None):
        pts = []
        for r in self.rows(name):
            if r["series"] in series and (where is None or where(r)) and r["rho"] is not None \
                    and r[column] is not None and window[0] <= r["rho"] <= window[1]:
                pts.append((r["rho"], r[column], r.get(column + "_se")))
        return st.Curve(pts)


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


def untestable(cid, group, original, method, short, reason, numbers=None):
    """A claim this run cannot test for want of data: verdict "not", with what is missing."""
    return Result(cid, group, None, original, NOT, f"not testable: {short}", method, reason, numbers,
                  testable=False)


def sides(curve, claimed):
    """Points of a curve below and above a claimed interval: a change there can only be located with at least
    MIN_SIDE on each side."""
    return sum(x < claimed[0] for x in curve.xs()), sum(x > claimed[1] for x in curve.xs())


def packings(count):
    return f"{count} packing{'' if count == 1 else 's'}"


# ---------------------------------------------------------------- verdict rules

def verdict_location(fit, claimed, sign=0):
    """A sharp change claimed inside `claimed` (lo, hi).

    reproduced: the breakpoint lies in the claimed interval and the change there is sharp (|z| >= SHARP_Z), with
    the claimed sign if any. partly: it lies in the interval but is not sharp, or it is sharp and either within one
    interval width of it or with a 95% interval that overlaps it. not: anything else, or too few points.
    """
    if fit is None:
        return NOT
    lo, hi = claimed
    w = hi - lo
    z, direction = change_z(fit)
    sharp = z is not None and z >= SHARP_Z and (sign == 0 or direction == sign)
    inside = lo <= fit["location"] <= hi
    near = lo - w <= fit["location"] <= hi + w or (fit["ci"][0] <= hi and fit["ci"][1] >= lo)
    if inside and sharp:
        return REPRODUCED
    if inside or (near and sharp):
        return PARTLY
    return NOT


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


def change_z(fit):
    """Significance and sign of the change at a breakpoint: the larger of |jump|/se and |slope change|/se."""
    best, sign = None, 0
    for value, se in ((fit["jump"], fit["jump_se"]), (fit["slope_change"], fit["slope_change_se"])):
        if se is not None and se > 0:
            z = abs(value) / se
            if best is None or z > best:
                best, sign = z, (1 if value > 0 else -1)
    return best, sign


# ---------------------------------------------------------------- claims

def transition(data, cid, group, column, label, claimed, window, original, sign=0):
    curve = data.curve("points", column, window=window)
    method = f"two-line fit of {label}, $\\rho\\in[{window[0]:.2f},{window[1]:.2f}]$"
    # A change can only be located where the run has packings on both sides of the claimed interval.
    below, above = sides(curve, claimed)
    if below < MIN_SIDE or above < MIN_SIDE:
        return untestable(cid, group, original, method, f"{below} below, {above} above",
                          f"{packings(below)} below and {above} above the claimed interval in the window; the "
                          f"test needs {MIN_SIDE} on each side", {"points": len(curve)})
    fit = st.breakpoint(curve, MIN_SIDE, REACH)
    verdict = verdict_location(fit, claimed, sign)
    z, direction = change_z(fit)
    jump = st.largest_jump(curve)
    places = 3
    reproduced = (f"${tex.number(fit['location'], places)}$ "
                  f"${tex.interval(fit['ci'][0], fit['ci'][1], places)}$, "
                  f"$z={tex.number(z, 1) if z is not None else 'n/a'}$")
    reason = (f"break between rho={fit['bracket'][0]:.4f} and {fit['bracket'][1]:.4f}; jump {fit['jump']:.4g}"
              f" +- {fit['jump_se'] or 0:.2g}; slope change {fit['slope_change']:.4g} +- "
              f"{fit['slope_change_se'] or 0:.2g}; errors from {fit['error_source']}; largest adjacent jump "
              f"between {jump[0]:.4f} and {jump[1]:.4f}")
    if sign and direction != sign:
        reason += "; the change has the opposite sign to the claim"
    numbers = {"location": tex.number(fit["location"], places), "ci_lo": tex.number(fit["ci"][0], places),
               "ci_hi": tex.number(fit["ci"][1], places), "z": tex.number(z, 1) if z is not None else "n/a",
               "bracket_lo": tex.number(fit["bracket"][0], 4), "bracket_hi": tex.number(fit["bracket"][1], 4),
               "jump_lo": tex.number(jump[0], 3), "jump_hi": tex.number(jump[1], 3), "points": len(curve)}
    return Result(cid, group, None, original, verdict, reproduced, method, reason, numbers)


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
    verdict = verdict_value(z, (k - POISSON_K) / POISSON_K, 0.01)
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
    return Result("chi_trend", "compactivity", None, "decreasing", verdict, reproduced, method,
                  f"slope z = {z:.1f}", {"slope": tex.value_pm(line["slope"], line["slope_se"])})


def claim_kauzmann(data):
    curve = data.curve("points", "chi_moment", series=("ls_jammed", "jt"), window=(DENSE_FROM, 0.75))
    method = (f"zero of a weighted line through $\\chi$ of jammed LS and JT packings, $\\rho\\ge{DENSE_FROM:.2f}$"
              " (a $\\Lambda$-free bound)")
    original = "$\\approx0.66$"

    def zero(c):
        line = st.weighted_line(c)
        if line is None or line["slope"] >= 0:
            return None
        return -line["intercept"] / line["slope"]

    est = zero(curve)
    sig = st.error_bars(curve, 2)
    if sig is None:
        return untestable("kauzmann", "compactivity", original, method, f"{len(curve)} dense points",
                          f"{len(curve)} dense points; a line with a residual needs 3")
    if est is None:
        return Result("kauzmann", "compactivity", None, original, NOT, "no decreasing dense branch", method,
                      f"{len(curve)} dense points; their compactivity does not fall")
    draws = st.monte_carlo(curve, zero, sig)
    lo, hi = st.percentile(draws, 2.5), st.percentile(draws, 97.5)
    overlaps = lo <= KAUZMANN[1] and hi >= KAUZMANN[0]
    # A bound above the crystal's density constrains nothing: no packing of equal spheres gets there.
    verdict = REPRODUCED if KAUZMANN[0] <= est <= KAUZMANN[1] else \
        NOT if est > FCC else PARTLY if est > RCP[1] or overlaps else NOT
    reproduced = f"${tex.number(est, 3)}$ ${tex.interval(lo, hi, 3)}$"
    reason = f"{len(curve)} points; {len(draws)} of {st.DRAWS} draws had a falling line"
    if est > FCC:  # uninformative rather than contradicted: counted with the claims the run cannot test
        reason += f"; the bound lies above the crystal's {FCC}, so it says nothing"
        reproduced += ", above any packing: no bound"
    return Result("kauzmann", "compactivity", None, original, verdict, reproduced, method, reason,
                  {"estimate": tex.number(est, 3), "ci_lo": tex.number(lo, 3), "ci_hi": tex.number(hi, 3),
                   "points": len(curve)}, testable=est <= FCC)


def _largest_n(rows):
    n = max(r["n"] for r in rows)
    return n, [r for r in rows if r["n"] == n]


def claim_collapse(data):
    rows = [r for r in data.rows("global") if r["sigma_over_sqrt_n"] is not None]
    method = f"$\\chi^2$ test across $N$ at each growth rate, pass at $p\\ge{COLLAPSE_P:g}$"
    by_rate = {}
    for r in rows:
        by_rate.setdefault(r["rate"], []).append(r)
    tested = passed = 0
    worst = 0.0
    for rate, group in sorted(by_rate.items()):
        c = st.consistency([(r["sigma_over_sqrt_n"], r["sigma_over_sqrt_n_se"]) for r in group])
        if c is None:
            continue
        tested += 1
        passed += c[3] >= COLLAPSE_P
        worst = max(worst, max(abs(r["sigma_over_sqrt_n"] / c[0] - 1) for r in group))
    ns = sorted({int(r["n"]) for r in rows})
    original = "collapse, $N=200$--$10^4$"
    if tested == 0:
        return untestable("collapse", "global", original, method, "fewer than two sizes per rate",
                          f"sizes present: {ns}")
    verdict = verdict_share(passed, tested)
    reproduced = f"{passed}/{tested} rates, $N={ns[0]}$--${tex.scientific(ns[-1])}$"
    return Result("collapse", "global", None, original, verdict, reproduced, method,
                  f"{passed} of {tested} rates consistent across N = {ns}; largest deviation from the common "
                  f"value {100 * worst:.1f}%",
                  {"passed": passed, "tested": tested, "n_min": ns[0], "n_max": tex.scientific(ns[-1]),
                   "worst_percent": tex.number(100 * worst, 1)})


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
        draws = st.monte_carlo(ratio, nearest_crossing, sig)
        if draws:
            lo, hi = st.percentile(draws, 2.5), st.percentile(draws, 97.5)
            reproduced += f" ${tex.interval(lo, hi, 3)}$"
            numbers.update(ci_lo=tex.number(lo, 3), ci_hi=tex.number(hi, 3))
            reason += f"; {len(draws)} of {st.DRAWS} draws cross"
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
        draws = st.monte_carlo(curve, argmax, sig)
        lo, hi = st.percentile(draws, 2.5), st.percentile(draws, 97.5)
        reproduced += f" ${tex.interval(lo, hi, 3)}$"
        numbers.update(ci_lo=tex.number(lo, 3), ci_hi=tex.number(hi, 3))
    w = RCP[1] - RCP[0]
    inside = RCP[0] <= est <= RCP[1]
    verdict = REPRODUCED if inside and interior else PARTLY if inside or (
        interior and RCP[0] - w <= est <= RCP[1] + w) else NOT
    reason = "interior maximum" if interior else "maximum at the edge of the sampled range"
    return Result("kglob_peak", "global", None, original, verdict, reproduced, method, reason, numbers)


def claim_cutoffs(data):
    rows = data.rows("cutoffs")
    cutoffs = sorted({r["cutoff"] for r in rows})
    method = "the $\\Delta$ RLP rule at each cutoff"
    passed = 0
    locations = []
    short = []
    for c in cutoffs:
        curve = data.curve("cutoffs", "delta", window=WINDOW_RLP, where=lambda r, c=c: r["cutoff"] == c)
        # The same test as the Delta claim at RLP (transition()), sides included: a cutoff whose curve lacks
        # points on either side of RLP cannot pass, and when none has them the claim is not testable.
        below, above = sides(curve, RLP)
        if below < MIN_SIDE or above < MIN_SIDE:
            short.append(f"{c:g} ({below} below, {above} above)")
            continue
        fit = st.breakpoint(curve, MIN_SIDE, REACH)
        v = verdict_location(fit, RLP)
        passed += v == REPRODUCED
        if fit is not None:
            locations.append(fit["location"])
    original = "cutoffs $1.05$--$1.4$"
    if not cutoffs:
        return untestable("cutoffs", "geometry", original, method, "no cutoff sweep", "empty table")
    numbers = {"passed": passed, "tested": len(cutoffs), "min": tex.number(cutoffs[0], 2),
               "max": tex.number(cutoffs[-1], 2)}
    if len(short) == len(cutoffs):
        return untestable("cutoffs", "geometry", original, method, "too few points at every cutoff",
                          f"the test needs {MIN_SIDE} packings on each side of RLP; cutoffs: {'; '.join(short)}",
                          numbers)
    verdict = verdict_share(passed, len(cutoffs))
    span = f", breaks ${tex.number(min(locations), 3)}$--${tex.number(max(locations), 3)}$" if locations else ""
    reproduced = f"{passed}/{len(cutoffs)} cutoffs{span}"
    reason = f"cutoffs {', '.join(f'{c:g}' for c in cutoffs)}; {passed} reproduce the RLP break of Delta"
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


def evaluate(data):
    t = transition
    out = {
        "p2_rlp": t(data, "p2_rlp", "geometry", "p2", "$p(2)$", RLP_P2P4, WINDOW_RLP, "$0.55$--$0.56$"),
        "p4_rlp": t(data, "p4_rlp", "geometry", "p4", "$p(4)$", RLP_P2P4, WINDOW_RLP, "$0.55$--$0.56$"),
        "p3_rcp": t(data, "p3_rcp", "geometry", "p3", "$p(3)$", RCP, WINDOW_RCP, ORIG_RCP),
        "p5_rcp": t(data, "p5_rcp", "geometry", "p5", "$p(5)$", RCP, WINDOW_RCP, ORIG_RCP),
        "delta_rlp": t(data, "delta_rlp", "geometry", "delta", "$\\Delta$", RLP, WINDOW_RLP, ORIG_RLP),
        "delta_rcp": t(data, "delta_rcp", "geometry", "delta", "$\\Delta$", RCP, WINDOW_RCP, ORIG_RCP),
        "cutoffs": claim_cutoffs(data),
        "exp_pq": claim_experiments(data, "exp_pq", ("p2", "p3", "p4", "p5"), "$p(2)$--$p(5)$"),
        "sigma_rlp": t(data, "sigma_rlp", "voronoi", "sigma_v", "$\\sigma_v$", RLP, WINDOW_RLP, ORIG_RLP),
        "sigma_rcp": t(data, "sigma_rcp", "voronoi", "sigma_v", "$\\sigma_v$", RCP, WINDOW_RCP, ORIG_RCP),
        "k_poisson": claim_k_poisson(data),
        "k_linear": claim_k_linear(data),
        "k_rlp": t(data, "k_rlp", "voronoi", "k_moment", "$k$", RLP, WINDOW_RLP, ORIG_RLP, sign=-1),
        "k_jammed_range": claim_k_jammed_range(data),
        "k_rcp": t(data, "k_rcp", "voronoi", "k_moment", "$k$", RCP, WINDOW_RCP, ORIG_RCP, sign=-1),
        "exp_k": claim_experiments(data, "exp_k", ("k_moment",), "$k$"),
        "chi_trend": claim_chi_trend(data),
        "chi_rlp": t(data, "chi_rlp", "compactivity", "chi_moment", "$\\chi$", RLP, WINDOW_RLP, ORIG_RLP),
        "chi_rcp": t(data, "chi_rcp", "compactivity", "chi_moment", "$\\chi$", RCP, WINDOW_RCP, ORIG_RCP),
        "kauzmann": claim_kauzmann(data),
        "collapse": claim_collapse(data),
        "sigma1_differs": claim_sigma1_differs(data),
        "kglob_peak": claim_kglob_peak(data),
        "chi_coincide_rcp": claim_chi_coincide(data),
    }
    results = []
    for cid, text in CLAIMS:
        r = out.pop(cid)
        r.claim = text
        results.append(r)
    assert not out, f"claims without a statement: {sorted(out)}"
    return results


# ---------------------------------------------------------------- output

def write_tsv(results, path):
    cols = ("id", "group", "verdict", "original", "reproduced", "method", "reason")
    lines = ["\t".join(cols)]
    for r in results:
        lines.append("\t".join(str(getattr(r, c)).replace("\t", " ") for c in cols))
    tex.write_atomic(path, "\n".join(lines) + "\n")


def write_table(results, path):
    """The claims table's rows (the paper wraps them in its longtable environment).

    Each row's method cell starts with the claim's id, so that it shares a line with the verdict in the PDF's
    text (tests/paper/check_pdf.sh matches them)."""
    out = ["% Generated by workflow/scripts/paper_claims.py; do not edit.\n"]
    for i, r in enumerate(results, 1):
        out.append(f"{i} & {r.claim} & {r.original} & {r.reproduced} & [\\texttt{{\\detokenize{{{r.id}}}}}]"
                   f" {r.method} & \\verdict{{{r.verdict}}} \\\\\n")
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
    for k, v in counts.items():
        m.set(f"claims/count/{k}", v)
    m.set("claims/count/untestable", sum(not r.testable for r in results))
    m.set("claims/count/tested_not", sum(r.testable and r.verdict == NOT for r in results))
    rules = {"rlp_lo": RLP[0], "rlp_hi": RLP[1], "rlp_pp_lo": RLP_P2P4[0], "rlp_pp_hi": RLP_P2P4[1],
             "rcp_lo": RCP[0], "rcp_hi": RCP[1], "window_rlp_lo": WINDOW_RLP[0], "window_rlp_hi": WINDOW_RLP[1],
             "window_rcp_lo": WINDOW_RCP[0], "min_side": MIN_SIDE, "reach": REACH, "sharp_z": SHARP_Z, "z_agree": Z_AGREE,
             "z_near": Z_NEAR, "linear_r2": LINEAR_R2, "jammed_k_lo": JAMMED_K[0], "jammed_k_hi": JAMMED_K[1],
             "collapse_p": COLLAPSE_P, "share_reproduced": SHARE_REPRODUCED, "share_partly": SHARE_PARTLY,
             "kauzmann_lo": KAUZMANN[0], "kauzmann_hi": KAUZMANN[1], "dense_from": DENSE_FROM,
             "experiment_z": EXPERIMENT_Z, "draws": st.DRAWS, "seed": st.SEED, "poisson_k": POISSON_K,
             "fcc": FCC}
    for k, v in rules.items():
        m.set(f"rules/{k}", f"{v:g}" if isinstance(v, float) else v)
    m.write(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", required=True, help="results/tables/points.tsv (every static point)")
    ap.add_argument("--global", dest="global_", required=True, help="results/tables/global.tsv")
    ap.add_argument("--cutoffs", required=True, help="p(q) and Delta at every cutoff (figures.yaml: claims)")
    ap.add_argument("--out-dir", required=True, help="where claims.tsv, table.tex and macros.tex go")
    a = ap.parse_args()
    try:
        data = Data({"points": a.points, "global": a.global_, "cutoffs": a.cutoffs})
        results = evaluate(data)
    except TableError as e:
        die(str(e))
    write_tsv(results, os.path.join(a.out_dir, "claims.tsv"))
    write_table(results, os.path.join(a.out_dir, "table.tex"))
    write_macros(results, os.path.join(a.out_dir, "macros.tex"), data)


if __name__ == "__main__":
    main()
