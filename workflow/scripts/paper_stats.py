"""Estimators behind the paper's claims table: where a curve changes sharply, how sure we are, how well a line fits.

Every transition location in the paper comes from `breakpoint`, never from reading a figure:
- A two-line fit. The points of a curve y(rho) inside a window are split in two at a gap between adjacent rho
  values; each side gets its own weighted least-squares line (weights 1/se^2) through at most `reach` points next
  to the gap, and the gap with the largest Chow F statistic (two lines against one) wins. Its
  location is the midpoint of the gap; the data cannot place it more finely than the gap (`bracket`). The two
  lines need not meet: `jump` is the right line minus the left one at the break, `slope_change` the right slope
  minus the left one.
- Monte Carlo error propagation. Each point is redrawn from a normal distribution with its mean and standard error
  and the fit repeated; the 2.5 and 97.5 percentiles of the refitted locations are the 95% interval, and the
  standard deviations of the refitted jump and slope change are their errors. A point without a standard error
  gets the residual scatter of the best fit.
Draws use Python's Mersenne Twister with a fixed seed, so the same tables always give the same numbers.
"""
import math
import random

DRAWS = 2000
SEED = 20080101


# A window's edges hold the points within this of them: design densities (an arrest at phi = 0.1) sit on the
# edges, and their measured rho equals them only to round-off, whose last bit must not decide the claim.
WINDOW_EDGE_TOLERANCE = 1e-9


def in_window(x, window):
    """lo <= x <= hi for window (lo, hi), the edges widened by WINDOW_EDGE_TOLERANCE."""
    return window[0] - WINDOW_EDGE_TOLERANCE <= x <= window[1] + WINDOW_EDGE_TOLERANCE


class Curve:
    """Points (x, y, se) sorted by x; se may be None where the table has no error bar."""

    def __init__(self, points):
        self.points = sorted((float(x), float(y), se) for x, y, se in points)

    def __len__(self):
        return len(self.points)

    def xs(self):
        return [p[0] for p in self.points]

    def ys(self):
        return [p[1] for p in self.points]

    def ses(self):
        return [p[2] for p in self.points]

    def window(self, lo, hi):
        return Curve([p for p in self.points if in_window(p[0], (lo, hi))])

    def has_errors(self):
        return all(se is not None and se > 0 for se in self.ses())


class _Sums:
    """Prefix sums of w, wx, wy, wxx, wxy, wyy: the weighted line through any run of points in O(1)."""

    def __init__(self, xs, ys, ws):
        self.x0 = sum(xs) / len(xs)  # centring keeps the prefix sums well conditioned
        self.y0 = sum(ys) / len(ys)
        acc = [0.0] * 6
        self.prefix = [tuple(acc)]
        for x, y, w in zip(xs, ys, ws):
            x -= self.x0
            y -= self.y0
            for i, v in enumerate((w, w * x, w * y, w * x * x, w * x * y, w * y * y)):
                acc[i] += v
            self.prefix.append(tuple(acc))

    def line(self, a, b):
        """The weighted line through points a..b-1 (original coordinates)."""
        w, wx, wy, wxx, wxy, wyy = (hi - lo for hi, lo in zip(self.prefix[b], self.prefix[a]))
        sxx = wxx - wx * wx / w
        sxy = wxy - wx * wy / w
        syy = wyy - wy * wy / w
        slope = sxy / sxx if sxx > 1e-300 else 0.0
        xbar = wx / w
        return Line(slope=slope, value_at_mean=wy / w + self.y0, x_mean=xbar + self.x0, weight=w, sxx=sxx,
                    sse=max(syy - slope * sxy, 0.0))


class Line:
    """A weighted least-squares line y = value_at_mean + slope (x - x_mean) with its sums of weights.

    With weights 1/se^2 its variances are var(slope) = 1/sxx and var(y(x)) = 1/weight + (x - x_mean)^2/sxx."""

    def __init__(self, slope, value_at_mean, x_mean, weight, sxx, sse):
        self.slope, self.value_at_mean, self.x_mean = slope, value_at_mean, x_mean
        self.weight, self.sxx, self.sse = weight, sxx, sse

    def at(self, x):
        return self.value_at_mean + self.slope * (x - self.x_mean)

    def var_at(self, x):
        return 1.0 / self.weight + ((x - self.x_mean) ** 2 / self.sxx if self.sxx > 1e-300 else math.inf)

    def var_slope(self):
        return 1.0 / self.sxx if self.sxx > 1e-300 else math.inf

    @property
    def intercept(self):
        return self.at(0.0)


def _weights(ses):
    if all(se is not None and se > 0 for se in ses):
        return [1.0 / (se * se) for se in ses]
    return [1.0] * len(ses)


def _splits(xs, min_side):
    """Indices i (left side = points before i) that fall in a gap between distinct x, min_side points each side."""
    return [i for i in range(min_side, len(xs) - min_side + 1) if xs[i - 1] < xs[i]]


def two_line_fit(xs, ys, ws, min_side=3, reach=None, known_errors=True):
    """Best split of the sorted points into two weighted lines; None if no split leaves min_side a side.

    Each candidate gap is scored by Chow's F statistic: how much two lines, one each side, lower the weighted
    squared residual of one line through the same points, per parameter added, relative to the residual the two
    lines leave per degree of freedom. The gap with the largest F wins (the Quandt-Andrews sup-F breakpoint). With
    `reach` set, only the `reach` points nearest the gap on each side take part, so that smooth curvature far from
    the gap cannot pull the break towards itself.

    The errors of the jump and of the slope change at the chosen gap come from the two lines' covariances. With
    known errors (weights 1/se^2) they are scaled up by the residual per degree of freedom when the lines fit worse
    than the error bars allow (never down); without, the residual per degree of freedom sets the scale.
    """
    sums = _Sums(xs, ys, ws)
    n = len(xs)
    best = None
    for i in _splits(xs, min_side):
        a = 0 if reach is None else max(0, i - reach)
        b = n if reach is None else min(n, i + reach)
        left, right, one = sums.line(a, i), sums.line(i, b), sums.line(a, b)
        two = left.sse + right.sse
        dof = b - a - 4
        residual = max(two / dof, 1e-12 * one.sse / dof)  # an exact two-line fit is a large F, not a division by 0
        f = 0.5 * (one.sse - two) / residual if residual > 0 else 0.0  # (one exact line: no break at all)
        if best is None or f > best[0]:
            best = (f, i, a, b, left, right, two / dof)
    if best is None:
        return None
    f, i, a, b, left, right, residual = best
    scale = max(1.0, residual) if known_errors else residual
    at = 0.5 * (xs[i - 1] + xs[i])
    # How much better the two lines fit than one smooth bend (a quadratic) through the same points: curvature
    # alone is not a sharp change. Its square is chi^2-like in the errors, scaled as the jump's error is.
    quad = quadratic_sse(xs[a:b], ys[a:b], ws[a:b])
    gain = max(0.0, quad - (left.sse + right.sse)) if quad is not None else 0.0
    beyond = math.sqrt(gain / scale) if scale > 0 else math.inf
    return {
        "split": i,
        "location": at,
        "bracket": (xs[i - 1], xs[i]),
        "jump": right.at(at) - left.at(at),
        "jump_se": math.sqrt(scale * (left.var_at(at) + right.var_at(at))),
        "slope_change": right.slope - left.slope,
        "slope_change_se": math.sqrt(scale * (left.var_slope() + right.var_slope())),
        "left_slope": left.slope,
        "right_slope": right.slope,
        "chow_f": f,
        "sse": left.sse + right.sse,
        "residual_per_dof": residual,
        "n_left": i - a,
        "n_right": b - i,
        "beyond_quadratic_z": beyond,
    }


def quadratic_sse(xs, ys, ws):
    """Weighted squared residual of the least-squares quadratic through the points; None if under-determined."""
    n = len(xs)
    if n < 4:
        return None
    x0 = sum(xs) / n
    s = [0.0] * 5
    t = [0.0] * 3
    for x, y, w in zip(xs, ys, ws):
        u = x - x0
        p = w
        for k in range(5):
            s[k] += p
            if k < 3:
                t[k] += p * y
            p *= u
    a = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]]
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
           + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    if abs(det) < 1e-300:
        return None
    c = []
    for col in range(3):  # Cramer's rule: three unknowns
        m = [row[:] for row in a]
        for r in range(3):
            m[r][col] = t[r]
        c.append((m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                  + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det)
    return sum(w * (y - c[0] - c[1] * (x - x0) - c[2] * (x - x0) ** 2) ** 2 for x, y, w in zip(xs, ys, ws))


def percentile(values, q):
    """Linear-interpolation percentile (q in [0, 100]) of a non-empty list."""
    v = sorted(values)
    pos = (len(v) - 1) * q / 100.0
    lo = math.floor(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def breakpoint(curve, min_side=3, reach=None, draws=DRAWS, seed=SEED):
    """The two-line breakpoint of a curve with its Monte Carlo 95% interval; None if too few points."""
    xs, ys, ses = curve.xs(), curve.ys(), curve.ses()
    known = curve.has_errors()
    ws = _weights(ses)
    fit = two_line_fit(xs, ys, ws, min_side, reach, known)
    if fit is None:
        return None
    if known:
        sig, source = ses, "standard errors"
    else:
        scale = math.sqrt(fit["residual_per_dof"])
        if scale == 0:
            return dict(fit, ci=(fit["location"], fit["location"]), error_source="none (an exact fit)")
        sig, source = [scale] * len(xs), "residual scatter"
    rng = random.Random(seed)
    locations = []
    for _ in range(draws):
        y_draw = [rng.gauss(y, s) for y, s in zip(ys, sig)]
        locations.append(two_line_fit(xs, y_draw, ws, min_side, reach, known)["location"])
    return dict(fit, ci=(percentile(locations, 2.5), percentile(locations, 97.5)), error_source=source)


def largest_jump(curve):
    """The adjacent pair (distinct x) with the largest |y difference|: (x_left, x_right, dy), or None.

    A cross-check on the two-line fit: it needs no model, but it cannot tell a jump from a wide gap in rho.
    """
    best = None
    pts = curve.points
    for (x1, y1, _), (x2, y2, _) in zip(pts, pts[1:]):
        if x2 > x1 and (best is None or abs(y2 - y1) > abs(best[2])):
            best = (x1, x2, y2 - y1)
    return best


def weighted_line(curve):
    """Weighted least-squares line: slope, its standard error, intercept, weighted R^2, reduced chi^2, n.

    With error bars the slope error is 1/sqrt(Sxx), scaled up by the reduced chi^2 when the line fits worse than
    the error bars allow; without error bars the residual scatter sets it. None for fewer than 3 points.
    """
    n = len(curve)
    if n < 3:
        return None
    sums = _Sums(curve.xs(), curve.ys(), _weights(curve.ses()))
    line = sums.line(0, n)
    w, _, wy, _, _, wyy = (hi - lo for hi, lo in zip(sums.prefix[n], sums.prefix[0]))
    syy = wyy - wy * wy / w
    red_chi2 = line.sse / (n - 2)
    scale = max(1.0, red_chi2) if curve.has_errors() else red_chi2
    r2 = 1.0 - line.sse / syy if syy > 0 else 1.0
    return {"slope": line.slope, "slope_se": math.sqrt(scale * line.var_slope()), "intercept": line.intercept,
            "r2": r2, "red_chi2": red_chi2, "n": n}


def interpolate(curve, x):
    """Linear interpolation of y and its standard error at x inside the curve's range; None outside it."""
    pts = curve.points
    if not pts or x < pts[0][0] or x > pts[-1][0]:
        return None
    for (x1, y1, s1), (x2, y2, s2) in zip(pts, pts[1:]):
        if x1 <= x <= x2 and x2 > x1:
            t = (x - x1) / (x2 - x1)
            se = None
            if s1 is not None and s2 is not None:
                se = math.hypot((1 - t) * s1, t * s2)
            return y1 + t * (y2 - y1), se, (y2 - y1) / (x2 - x1)
    for p in pts:
        if p[0] == x:
            return p[1], p[2], 0.0
    return None


def chi2_sf(x, dof):
    """P(X > x) for X ~ chi^2(dof): the regularized upper incomplete gamma Q(dof/2, x/2)."""
    a, z = 0.5 * dof, 0.5 * x
    if z <= 0:
        return 1.0
    if z < a + 1:  # series for P(a, z), then Q = 1 - P
        term = total = 1.0 / a
        k = a
        for _ in range(10000):
            k += 1
            term *= z / k
            total += term
            if abs(term) < abs(total) * 1e-15:
                break
        return max(0.0, 1.0 - total * math.exp(-z + a * math.log(z) - math.lgamma(a)))
    # continued fraction for Q(a, z) (modified Lentz)
    tiny = 1e-300
    b = z + 1 - a
    c = 1 / tiny
    d = 1 / b
    h = d
    for i in range(1, 10000):
        an = -i * (i - a)
        b += 2
        d = an * d + b
        d = tiny if abs(d) < tiny else d
        c = b + an / c
        c = tiny if abs(c) < tiny else c
        d = 1 / d
        delta = d * c
        h *= delta
        if abs(delta - 1) < 1e-15:
            break
    return h * math.exp(-z + a * math.log(z) - math.lgamma(a))


def t_two_sided(t, dof):
    """P(|T| >= |t|) for Student's T with an integer number of degrees of freedom (Abramowitz & Stegun 26.7.3-4:
    finite sums in cos(theta), theta = atan(|t| / sqrt(dof)))."""
    if dof < 1 or dof != int(dof):
        raise ValueError(f"t_two_sided: dof must be a positive integer, not {dof}")
    theta = math.atan(abs(t) / math.sqrt(dof))
    c2 = math.cos(theta) ** 2
    if dof % 2 == 1:
        term = total = 0.0
        if dof > 1:
            term = total = math.cos(theta)
            for j in range(3, dof - 1, 2):  # cos + (2/3) cos^3 + (2*4)/(3*5) cos^5 + ... up to cos^(dof-2)
                term *= c2 * (j - 1) / j
                total += term
        inside = 2.0 / math.pi * (theta + math.sin(theta) * total)
    else:
        term = total = 1.0
        for j in range(2, dof - 1, 2):  # 1 + (1/2) cos^2 + (1*3)/(2*4) cos^4 + ... up to cos^(dof-2)
            term *= c2 * (j - 1) / j
            total += term
        inside = math.sin(theta) * total
    return min(1.0, max(0.0, 1.0 - inside))


def normal_z(p):
    """The |z| of a standard normal with the two-sided tail probability p (bisection on erfc; p in (0, 1])."""
    if p >= 1.0:
        return 0.0
    if p <= 0.0:
        return math.inf
    lo, hi = 0.0, 40.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if math.erfc(mid / math.sqrt(2.0)) > p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def consistency(values):
    """Chi^2 test that values (y, se) share one mean: (weighted mean, chi2, dof, p-value), or None."""
    vals = [(y, se) for y, se in values if se is not None and se > 0]
    if len(vals) < 2:
        return None
    w = [1 / se ** 2 for _, se in vals]
    mean = sum(wi * y for wi, (y, _) in zip(w, vals)) / sum(w)
    chi2 = sum(((y - mean) / se) ** 2 for y, se in vals)
    dof = len(vals) - 1
    return mean, chi2, dof, chi2_sf(chi2, dof)


def zero_crossings(curve):
    """Where a curve crosses y = 0 by linear interpolation between adjacent points: list of x."""
    out = []
    pts = curve.points
    for (x1, y1, _), (x2, y2, _) in zip(pts, pts[1:]):
        if y1 == 0:
            out.append(x1)
        elif y1 * y2 < 0:
            out.append(x1 + (x2 - x1) * y1 / (y1 - y2))
    if pts and pts[-1][1] == 0:
        out.append(pts[-1][0])
    return out


def error_bars(curve, parameters):
    """Per-point standard errors to redraw from: the table's, or the residual scatter of a weighted line."""
    if curve.has_errors():
        return curve.ses()
    line = weighted_line(curve)
    if line is None or line["n"] <= parameters:
        return None
    return [math.sqrt(line["red_chi2"])] * len(curve)


def monte_carlo(curve, statistic, sig, draws=DRAWS, seed=SEED):
    """statistic(redrawn curve) over draws in which each y is redrawn from N(y, sig); None results dropped."""
    rng = random.Random(seed)
    out = []
    for _ in range(draws):
        drawn = Curve([(x, rng.gauss(y, s), se) for (x, y, se), s in zip(curve.points, sig)])
        value = statistic(drawn)
        if value is not None:
            out.append(value)
    return out
