"""Transition verdicts with the branches apart: one rule, used by the claims table and by its calibration.

A transition is "reproduced" only where one branch (LS arrested, LS jammed, JT disordered, JT crystallised) bends
inside the claimed interval with enough points of its own on each side: pooled series can show a break at the
seam between two protocols whether or not either changes there. A change seen only between branches (the pooled
fit breaks sharply inside the interval, or two branches differ at equal density) is "partly (between
protocols)". The verdict of each branch fit is the location rule of verdict_location.
"""
import math
import random

import paper_stats as st

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not"
RANK = {NOT: 0, PARTLY: 1, REPRODUCED: 2}
Z95 = 1.959963984540054


def t_quantile(dof, p=0.05):
    """The |t| of Student's T with `dof` degrees of freedom and two-sided tail p (bisection on t_two_sided)."""
    lo, hi = 0.0, 1e3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if st.t_two_sided(mid, dof) > p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


_T_FACTOR = {}


def t_factor(n):
    """t(0.975, n - 1) / z(0.975): how much wider a 95% interval on a mean of n normal values is than the normal
    one (n = 3: 2.20; n = 10: 1.15)."""
    if n not in _T_FACTOR:
        _T_FACTOR[n] = t_quantile(n - 1) / Z95
    return _T_FACTOR[n]


def point_error(se, n, se_method, student_t=True):
    """A point's error bar for the fits: the bootstrap error over n replicates turned into the usual s / sqrt(n)
    (the bootstrap resamples the n values themselves: it is sqrt((n - 1) / n) times that), then widened by the
    Student t factor, so that +-1.96 of it is the t interval of the mean."""
    if se is None or n is None or n < 2 or not (se_method or "").startswith("bootstrap over"):
        return se
    n = int(n)
    se *= math.sqrt(n / (n - 1))
    return se * t_factor(n) if student_t else se


def branch_of(series, crystalline, threshold):
    """The branch a simulated point belongs to, or None (Poisson points, experiments)."""
    if series in ("ls_arrested", "ls_jammed"):
        return series
    if series == "jt":
        return "jt_crystallised" if crystalline is not None and crystalline > threshold else "jt_disordered"
    return None


def sides(curve, claimed):
    return sum(x < claimed[0] for x in curve.xs()), sum(x > claimed[1] for x in curve.xs())


def change_z(fit):
    """Significance and sign of the change at a breakpoint: the larger of |jump|/se and |slope change|/se."""
    best, sign = None, 0
    for value, se in ((fit["jump"], fit["jump_se"]), (fit["slope_change"], fit["slope_change_se"])):
        if se is not None and se > 0:
            z = abs(value) / se
            if best is None or z > best:
                best, sign = z, (1 if value > 0 else -1)
    return best, sign


def verdict_location(fit, claimed, sharp_z, sign=0, ci=None, partly_z=2.0):
    """A sharp change claimed inside `claimed` (lo, hi).

    reproduced: the breakpoint lies in the claimed interval and the change there is sharp: its jump or slope change
    is sharp_z errors from zero (with the claimed sign if any), and the two lines fit better than one quadratic by
    as much (beyond_quadratic_z >= sharp_z), so that smooth curvature does not pass for a change. partly: it lies in the interval but is not sharp, or it is sharp and either within one
    interval width of it or with a 95% interval that overlaps it. not: anything else, or too few points. The
    interval is fit["ci"], or ci() when the fit has none (asked for only when the verdict depends on it).
    """
    if fit is None:
        return NOT
    lo, hi = claimed
    w = hi - lo
    z, direction = change_z(fit)
    sharp = z is not None and z >= sharp_z and (sign == 0 or direction == sign) \
        and fit.get("beyond_quadratic_z", math.inf) >= sharp_z
    inside = lo <= fit["location"] <= hi
    if inside:
        if sharp:
            return REPRODUCED
        some = z is not None and z >= partly_z and (sign == 0 or direction == sign) \
            and fit.get("beyond_quadratic_z", math.inf) >= partly_z
        return PARTLY if some else NOT
    if not sharp:
        return NOT
    if lo - w <= fit["location"] <= hi + w:
        return PARTLY
    interval = fit.get("ci") or (ci() if ci else (fit["location"], fit["location"]))
    return PARTLY if interval[0] <= hi and interval[1] >= lo else NOT


class Rule:
    """The constants of one transition rule (claims.yaml) and its judgement of a set of branch curves."""

    def __init__(self, claimed, sign, min_side, reach, sharp_z, between_min_points, interval_draws=100,
                 partly_z=2.0, pairs=()):
        self.claimed, self.sign, self.partly_z = tuple(claimed), sign, partly_z
        self.pairs = [tuple(p) for p in pairs]  # the branches compared at equal density (none: no comparison)
        self.min_side, self.reach, self.sharp_z = min_side, reach, sharp_z
        self.between_min_points = between_min_points
        self.interval_draws = interval_draws

    def fit(self, curve, draws, seed):
        """Two-line fit of one curve and its verdict. The 95% interval, which the verdict needs only for a sharp
        break just outside the claimed interval, is computed then: by paper_stats.breakpoint's Monte Carlo with
        `draws` draws (the table's), or with the rule's cheaper interval_draws when draws = 0 (calibration)."""
        b, a = sides(curve, self.claimed)
        if b < self.min_side or a < self.min_side:
            return None, None
        xs, ys, ses = curve.xs(), curve.ys(), curve.ses()
        known = curve.has_errors()
        ws = st._weights(ses)
        fit = st.two_line_fit(xs, ys, ws, self.min_side, self.reach, known)
        if fit is None:
            return None, None
        if draws:
            def ci():
                return st.breakpoint(curve, self.min_side, self.reach, draws, seed)["ci"]
        else:
            def ci():
                sig = ses if known else [math.sqrt(fit["residual_per_dof"])] * len(xs)
                rng = random.Random(seed)
                locs = [st.two_line_fit(xs, [rng.gauss(y, s) for y, s in zip(ys, sig)], ws, self.min_side,
                                        self.reach, known)["location"] for _ in range(max(self.interval_draws, 1))]
                return st.percentile(locs, 2.5), st.percentile(locs, 97.5)
        return fit, verdict_location(fit, self.claimed, self.sharp_z, self.sign, ci, self.partly_z)

    def differ(self, curves):
        """The rule's pairs of branches where they overlap in rho: the points of one off the other's interpolated
        curve by sharp_z combined errors. Returns (points compared, points that differ, largest |z|, the pair)."""
        best = (0, 0, 0.0, None)
        for a, b in self.pairs:
            if a not in curves or b not in curves or len(curves[a]) < 2 or len(curves[b]) < 2:
                continue
            for one, other in ((a, b), (b, a)):
                compared = differ = 0
                worst = 0.0
                for x, y, se in curves[one].points:
                    at = st.interpolate(curves[other], x)
                    if at is None or se is None or at[1] is None or se ** 2 + at[1] ** 2 <= 0:
                        continue
                    z = abs(y - at[0]) / math.sqrt(se ** 2 + at[1] ** 2)
                    compared += 1
                    differ += z >= self.sharp_z
                    worst = max(worst, z)
                if (differ, compared) > (best[1], best[0]):
                    best = (compared, differ, worst, (one, other))
        return best

    def judge(self, curves, draws=0, seed=0):
        """The verdict on a set of branch curves {name: Curve} (already cut to the rule's window).

        Returns a dict: verdict, between (the change is seen only between protocols), testable, the fits of each
        branch that has min_side points each side of the interval (`fits`: name -> (fit, verdict)), the pooled
        fit and verdict, and the equal-density comparison."""
        fits = {}
        for name, c in curves.items():
            fit, v = self.fit(c, draws, seed)
            if fit is not None:
                fits[name] = (fit, v)
        pooled_curve = st.Curve([p for c in curves.values() for p in c.points])
        pooled, pooled_v = self.fit(pooled_curve, draws, seed)
        compared = self.differ(curves)
        within = max((v for _, v in fits.values()), key=RANK.get, default=NOT)
        between = False
        if within == REPRODUCED:
            verdict = REPRODUCED
        elif pooled_v == REPRODUCED or compared[1] >= self.between_min_points:
            verdict, between = PARTLY, True
        else:
            verdict = within
        return dict(verdict=verdict, between=between, testable=bool(fits) or pooled is not None, fits=fits,
                    pooled=pooled, pooled_verdict=pooled_v, compared=compared)

