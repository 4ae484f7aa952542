"""The cost model: CPU seconds and peak memory of one granpack job, from the fitted table
workflow/config/cost_model.yaml (tests/bench/fit_cost.py writes it from make bench's cost section), and the
SLURM limits that follow from it with the configured margins (workflow/config/config.yaml: cost). Read by
the workflow's resource functions, the cost estimate, check_limits.py and spot_check.py."""
import math
import re

import yaml


def load(settings):
    """The table named by config['cost']['model'], with the margins of config['cost'] beside it."""
    with open(settings["model"], encoding="utf-8") as f:
        table = yaml.safe_load(f)
    return dict(table=table, **{k: v for k, v in settings.items() if k != "model"})


def _loglog(xs, ys, x):
    """Interpolate log y against log x through the tabulated points, extrapolating the end segments."""
    pts = sorted(zip(map(math.log, xs), map(math.log, ys)))
    if len(pts) == 1:
        return math.exp(pts[0][1])
    lx = math.log(x)
    i = 1
    while i < len(pts) - 1 and lx > pts[i][0]:
        i += 1
    (x0, y0), (x1, y1) = pts[i - 1], pts[i]
    return math.exp(y0 + (y1 - y0) * (lx - x0) / (x1 - x0))


def cpu_seconds(model, kind, n, param=None, phi=None):
    """CPU seconds of one job; kind ls, lsa, jt (phi: the annealed start), poisson, voronoi or cna."""
    t = model["table"]["cpu"]
    if kind == "ls":
        return n * _loglog(t["ls_jammed"]["rates"], t["ls_jammed"]["seconds_per_grain"], param)
    if kind == "lsa":
        a = t["ls_arrested"]
        return n * _loglog(a["fractions"], a["seconds_per_grain"], phi) * a["rate"] / param
    if kind == "jt":
        j = t["jt_annealed"] if phi is not None else t["jt"]
        return n * _loglog(j["contractions"], j["seconds_per_grain"], param)
    if kind in ("poisson", "voronoi", "cna"):
        return t[kind]["startup_s"] + n * t[kind]["seconds_per_grain"]
    raise ValueError(f"granpack cost model: no job kind '{kind}'")


def peak_mb(model, kind, n):
    """Peak resident memory of the command alone (MB)."""
    family = {"lsa": "ls"}.get(kind, kind)
    m = model["table"]["memory_kb"][family]
    return (m["base"] + n * m["per_grain"]) / 1024


def runtime_min(model, kind, n, param=None, phi=None):
    """SLURM time limit (minutes): margin x estimate plus snakemake's own start in the job, at least 1."""
    est = model["time_margin"] * cpu_seconds(model, kind, n, param, phi) + model["job_overhead_s"]
    return max(1, math.ceil(est / 60))


def memory_mb(model, kind, n):
    """SLURM memory (MB): margin x the command's fitted peak plus snakemake's own in the job."""
    return math.ceil(model["memory_margin"] * peak_mb(model, kind, n) + model["job_overhead_mb"])


_STEM = re.compile(r"^(?P<kind>ls|lsa|jt|poisson)/n(?P<n>[0-9]+)(?:/g(?P<g>[^/]+))?(?:/f(?P<f>[^/]+))?"
                   r"(?:/phi(?P<phi>[^/]+))?(?:/c(?P<c>[^/]+))?/r[0-9]+$")


def job_of(stem):
    """(kind, n, param, phi) of a generated packing's identity (ls/n2000/g0.05/r1, jt/n2000/f0.85/c3e-06/r1,
    ...), or None for other packings (experiments, stability, lattices)."""
    m = _STEM.match(stem)
    if not m:
        return None
    kind, n = m["kind"], int(m["n"])
    if kind == "ls":
        return kind, n, float(m["g"]), None
    if kind == "lsa":
        return kind, n, float(m["g"]), float(m["phi"])
    if kind == "jt":
        return kind, n, float(m["c"]), float(m["f"]) if m["f"] else None
    return kind, n, None, None
