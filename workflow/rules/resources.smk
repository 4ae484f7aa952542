# The resources of a job: the cost model (CPU seconds of one job, fitted to the benchmarks; docs/workflow.md,
# "Profiles and sizing"), the SLURM time and memory limits derived from it, and a profile's estimated cost.
import math


def _loglog(xs, ys, x):
    """Interpolate log y against log x through the tabulated points, extrapolating the end segments."""
    pts = sorted(zip(map(math.log, xs), map(math.log, ys)))
    lx = math.log(x)
    i = 1
    while i < len(pts) - 1 and lx > pts[i][0]:
        i += 1
    (x0, y0), (x1, y1) = pts[i - 1], pts[i]
    return math.exp(y0 + (y1 - y0) * (lx - x0) / (x1 - x0))


def cpu_seconds(kind, n, param=None, phi=None):
    """CPU seconds of one job; phi: the arrest fraction (lsa) or the initial fraction (annealed jt)."""
    c = config["cost"]
    if kind == "ls":
        return n * _loglog(c["ls_jammed"]["rates"], c["ls_jammed"]["seconds_per_grain"], param)
    if kind == "lsa":
        a = c["ls_arrested"]
        per = _loglog(a["fractions"], a["seconds_per_grain"], phi)
        return n * per * a["rate"] / param
    if kind == "jt":
        t = c["jt_annealed"] if phi is not None else c["jt"]
        return n * _loglog(t["contractions"], t["seconds_per_grain"], param)
    if kind == "voronoi":
        return n * c["voronoi_seconds_per_grain"]
    if kind == "cna":
        return n * c["cna_seconds_per_grain"]
    return 1.0


def runtime_min(kind, n, param=None, phi=None):
    est = cpu_seconds(kind, n, param, phi) * config["cost"]["runtime_safety"]
    return max(5, math.ceil(est / 60))


def memory_mb(kind, n):
    m = config["cost"]["memory_mb"]
    return math.ceil(m["base"] + n * m["per_grain_kb"] / 1024)


def cost_rows():
    """Estimated CPU seconds of every granpack job of this profile, by kind (the cost model above)."""
    rows = {}

    def add(kind, key, seconds):
        r = rows.setdefault((kind, key), dict(kind=kind, setting=key, jobs=0, cpu_seconds=0.0))
        r["jobs"] += 1
        r["cpu_seconds"] += seconds

    for stem in sorted(set(all_static_stems()) | set(all_global_stems()) | set(speed_analysed_stems())):
        f = identity.parse(stem)
        kind, n = f["kind"], grains(stem)
        if kind == "ls":
            add("generate ls (jammed)", f"N={n} G={f['rate']}", cpu_seconds("ls", n, float(f["rate"])))
        elif kind == "lsa":
            add("generate ls (arrested)", f"N={n} G={f['rate']}",
                cpu_seconds("lsa", n, float(f["rate"]), float(f["fraction"])))
        elif kind == "jt" and "initial_fraction" in f:
            add("generate jt (annealed)", f"N={n} C={f['contraction']} phi0={f['initial_fraction']}",
                cpu_seconds("jt", n, float(f["contraction"]), float(f["initial_fraction"])))
        elif kind == "jt":
            add("generate jt", f"N={n} C={f['contraction']}", cpu_seconds("jt", n, float(f["contraction"])))
    for stem in voronoi_stems():
        add("voronoi", f"N={grains(stem)}", cpu_seconds("voronoi", grains(stem)))
    for stem in cna_stems():
        add("cna", f"N={grains(stem)}", cpu_seconds("cna", grains(stem)))
    s = ST["ls_pressure"]
    for p in s["pressures"]:
        add("stability ls", f"N={s['n']}", cpu_seconds("ls", s["n"], s["rate"]))
    s = ST["jt_contraction"]
    for c in s["contractions"]:
        add("stability jt", f"N={s['n']}", cpu_seconds("jt", s["n"], c))
    return sorted(rows.values(), key=lambda r: (r["kind"], -r["cpu_seconds"]))
