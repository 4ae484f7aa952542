"""The paper's numbers, from the tables: results/paper/claims.tsv (each claim of the original paper against
the value reproduced here, with its uncertainty and how it was estimated) and results/paper/numbers.tex
(one LaTeX macro per number the reproduction paper quotes). Transition locations are estimated from the
data: the packing fraction of the steepest change of ln(Delta) or ln(sigma_v) between adjacent points of the
LS series (arrested and jammed, sorted by rho), searched below and above the midpoint of the RLP and RCP
lines, with a bootstrap interval from resampling each point's replicate packings. Everything here is
deterministic (seeded resampling): CPU times go to results/timing/ by their own rule. Run by paper_numbers."""
import math
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402

WINDOW_LOW = (0.45, None)  # upper bound: midpoint of the RLP and RCP lines (set in main)


def steepest(points, key, lo, hi):
    """rho at the midpoint of the adjacent pair with the largest |d ln Y / d rho| inside [lo, hi]."""
    pts = sorted((r, y) for r, y in points if lo <= r <= hi and y > 0 and math.isfinite(y))
    best, where = -1.0, wf.NAN
    for (r0, y0), (r1, y1) in zip(pts, pts[1:]):
        if r1 > r0:
            s = abs(math.log(y1) - math.log(y0)) / (r1 - r0)
            if s > best:
                best, where = s, 0.5 * (r0 + r1)
    return where


def transition(per_point, key, lo, hi, boot, label):
    """Location and 68% bootstrap interval of the steepest change of `key`."""
    def locate(sample):
        return steepest([(wf.mean([p["rho"] for p in reps]), wf.mean([p[key] for p in reps])) for reps in sample],
                        key, lo, hi)
    groups = list(per_point.values())
    value = locate(groups)
    rng = wf.rng_for(boot["seed"], f"transition/{label}")
    locs = []
    for _ in range(boot["resamples"]):
        sample = [[g[rng.randrange(len(g))] for _ in g] for g in groups]
        x = locate(sample)
        if math.isfinite(x):
            locs.append(x)
    locs.sort()
    return value, wf.quantile(locs, 0.16), wf.quantile(locs, 0.84)


def fmt_err(v, se):
    """v with as many decimals as two significant digits of se give."""
    if not math.isfinite(v):
        return "n/a"
    if not (math.isfinite(se) and se > 0):
        return f"{v:.4g}"
    digits = max(0, 1 - math.floor(math.log10(se)))
    return f"{v:.{digits}f}"


DIGITS = ["Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine"]


def macro_name(ident):
    """A LaTeX macro name (letters only): exp_finney1970_rho -> gpExpFinneyOneNineSevenZeroRho."""
    word = "".join(part.capitalize() for part in ident.replace("-", "_").split("_"))
    return "gp" + "".join(DIGITS[int(ch)] if ch.isdigit() else ch for ch in word)


def main(sm):
    wf.check(sm.input.sums)
    boot = sm.params.bootstrap
    rlp, rcp = sm.params.lines["rlp"], sm.params.lines["rcp"]
    mid = 0.5 * (rlp + rcp)
    packings = wf.read_tsv(sm.input.packings)
    points = {(r["series"], r["point"]): r for r in wf.read_tsv(sm.input.points)}
    glob = wf.read_tsv(sm.input["global"])
    f = wf.to_float

    per_point = defaultdict(list)
    for r in packings:
        if r["series"] in ("ls_arrested", "ls_jammed"):
            per_point[(r["series"], r["point"])].append(dict(rho=f(r["rho"]), delta=f(r["delta"]), sigma_v=f(r["sigma_v"])))
    claims = []

    def claim(ident, statement, paper, value, lo=wf.NAN, hi=wf.NAN, se=wf.NAN, unit="1", method="", verdict=""):
        claims.append(dict(id=ident, claim=statement, paper=paper, value=value, se=se, low=lo, high=hi, unit=unit,
                           method=method, verdict=verdict))

    def pt(series, point):
        return points.get((series, point), {})

    pois = [r for r in points.values() if r["series"] == "poisson"]
    if pois:
        k, se = f(pois[0]["k_moment"]), f(pois[0]["k_moment_se"])
        claim("poisson_k", "k of Poisson points (rho -> 0) is 5.586 (Gilbert 1962)", 5.586, k, se=se,
              method=f"mean over {pois[0]['replicates']} Poisson samples, bootstrap se",
              verdict="consistent" if abs(k - 5.586) <= 2 * se else f"differs by {(k - 5.586) / se:.1f} se")
    for key, name in (("delta", "Delta"), ("sigma_v", "sigma_v")):
        for ident, lo, hi, where, ref in (("rlp", 0.45, mid, "RLP", rlp), ("rcp", mid, 0.75, "RCP", rcp)):
            v, a, b = transition(per_point, key, lo, hi, boot, f"{key}/{ident}")
            inside = math.isfinite(a) and a <= ref <= b
            claim(f"{ident}_{key}", f"{name} changes sharply at {where} (rho ~ {ref})", ref, v, lo=a, hi=b,
                  method=f"steepest |d ln {name}/d rho| between adjacent LS points in [{lo:.3g}, {hi:.3g}]; "
                         "68% bootstrap interval over replicates",
                  verdict="consistent" if inside else ("interval excludes the paper's value" if math.isfinite(a) else "n/a"))
    jam = [r for r in points.values() if r["series"] == "ls_jammed" and r["status"] == "ok"]
    if jam:
        ks = sorted(jam, key=lambda r: f(r["k_moment"]))
        claim("k_jammed_min", "k of jammed packings lies between 11 and 15 (lower end)", 11, f(ks[0]["k_moment"]),
              se=f(ks[0]["k_moment_se"]), method=f"smallest point mean (G = {ks[0]['point']})",
              verdict="consistent" if 10 <= f(ks[0]["k_moment"]) <= 16 else "outside")
        claim("k_jammed_max", "k of jammed packings lies between 11 and 15 (upper end)", 15, f(ks[-1]["k_moment"]),
              se=f(ks[-1]["k_moment_se"]), method=f"largest point mean (G = {ks[-1]['point']})",
              verdict="consistent" if 10 <= f(ks[-1]["k_moment"]) <= 16 else "outside")
        rhos = sorted(jam, key=lambda r: f(r["rho"]))
        claim("rho_jammed_min", "the fastest LS rates jam at rho ~ 0.56 (RLP)", 0.56, f(rhos[0]["rho"]),
              se=f(rhos[0]["rho_se"]), method=f"G = {rhos[0]['point']}")
        claim("rho_jammed_max", "the slowest LS rates jam at rho ~ 0.65 (RCP)", 0.65, f(rhos[-1]["rho"]),
              se=f(rhos[-1]["rho_se"]), method=f"G = {rhos[-1]['point']}")
    arr = [r for r in points.values() if r["series"] == "ls_arrested" and r["status"] == "ok"]
    if len(arr) >= 3:
        xs, ys = [f(r["rho"]) for r in arr], [f(r["k_moment"]) for r in arr]
        mx, my = wf.mean(xs), wf.mean(ys)
        sxx = sum((x - mx) ** 2 for x in xs)
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
        resid = sum((y - my - slope * (x - mx)) ** 2 for x, y in zip(xs, ys))
        r2 = 1 - resid / sum((y - my) ** 2 for y in ys)
        claim("k_linear_arrested", "k grows almost linearly with rho below jamming", wf.NAN, slope,
              method=f"least-squares slope dk/drho over {len(arr)} arrested points; R^2 = {r2:.3f}",
              verdict="linear" if r2 > 0.95 else f"R^2 = {r2:.2f}")
    jts = [r for r in points.values() if r["series"] == "jt" and r["status"] == "ok"]
    if jts:
        top = max(jts, key=lambda r: f(r["rho"]))
        claim("rho_jt_max", "JT packings reach above RCP (partly crystalline)", rcp, f(top["rho"]), se=f(top["rho_se"]),
              method=f"densest JT point (C = {top['point']})", verdict="above RCP" if f(top["rho"]) > rcp else "below RCP")
        if jam:
            kmax = max(f(r["k_moment"]) for r in jam)
            claim("k_drop_above_rcp", "k drops sharply above RCP", wf.NAN, f(top["k_moment"]) / kmax,
                  method="k of the densest JT point over the largest jammed-LS k",
                  verdict="drop" if f(top["k_moment"]) < kmax else "no drop")
    for r in points.values():
        if r["series"] == "experiment" and r["status"] == "ok":
            claim(f"exp_{r['point']}_rho", f"{r['label']}: packing fraction (interior cells)", wf.NAN, f(r["rho"]),
                  se=f(r["rho_se"]), method=r["se_method"])
            claim(f"exp_{r['point']}_k", f"{r['label']}: k", wf.NAN, f(r["k_moment"]), se=f(r["k_moment_se"]),
                  method=r["se_method"])
        elif r["series"] == "experiment":
            claim(f"exp_{r['point']}_rho", f"{r['label']}: packing fraction", wf.NAN, wf.NAN, method=r["status"],
                  verdict="missing")
    if glob:
        sizes = sorted({int(g["n"]) for g in glob})
        by_rate = defaultdict(list)
        for g in glob:
            by_rate[g["rate"]].append(g)
        spread = []
        for rate, gs in by_rate.items():
            vals = [(f(g["sigma_over_sqrt_n"]), f(g["sigma_over_sqrt_n_se"])) for g in gs]
            m = wf.mean([v for v, _ in vals])
            chi2 = sum(((v - m) / s) ** 2 for v, s in vals if s > 0)
            spread.append((max(v for v, _ in vals) / min(v for v, _ in vals) - 1, chi2, len(vals) - 1, rate))
        worst = max(spread)
        claim("sigma_collapse", f"sigma_v(N)/sqrt(N) is the same for every N ({sizes[0]}..{sizes[-1]})", 0.0, worst[0],
              method=f"largest relative spread over N at one rate (G = {worst[3]}); chi^2 = {worst[1]:.1f} "
                     f"for {worst[2]} degrees of freedom",
              verdict="collapse" if worst[1] <= 2 * worst[2] + 3 * math.sqrt(2 * worst[2]) else "spread beyond errors")
        big = [g for g in glob if int(g["n"]) == sizes[-1]]
        ratios, chis = [], []
        for g in big:
            loc = pt("ls_jammed", g["rate"])
            if loc and loc.get("status") == "ok":
                ratios.append((f(g["rho"]), f(g["sigma_over_sqrt_n"]) / f(loc["sigma_v"])))
                chis.append((f(g["rho"]), f(g["chi_glob"]) / f(loc["chi_moment"])))
        if ratios:
            lo_r, hi_r = min(r for _, r in ratios), max(r for _, r in ratios)
            claim("sigma1_over_local", "sigma_1 = sigma_v(N)/sqrt(N) differs from the local sigma_v", 1.0,
                  wf.mean([r for _, r in ratios]), lo=lo_r, hi=hi_r,
                  method=f"ratio at N = {sizes[-1]} over the rates shared with the static series (range in low/high)",
                  verdict="differs" if hi_r < 0.9 or lo_r > 1.1 else "close to 1")
        if chis:
            chis.sort()
            dense_rho, dense_ratio = chis[-1]
            claim("chi_global_over_local_at_densest", "local and global compactivity coincide at RCP", 1.0, dense_ratio,
                  method=f"chi_glob / chi_local at the densest shared rate (rho {dense_rho:.4f}, N = {sizes[-1]})",
                  verdict="coincide" if abs(dense_ratio - 1) < 0.15 else "differ")
        kg = sorted(((f(g["rho"]), f(g["k_glob_per_grain"]), f(g["k_glob_per_grain_se"])) for g in big))
        if len(kg) >= 2:
            rng = wf.rng_for(boot["seed"], "kglob_peak")
            peak = max(kg, key=lambda t: t[1])[0]
            locs = sorted(max(((r, k + s * rng.gauss(0.0, 1.0)) for r, k, s in kg), key=lambda t: t[1])[0]
                          for _ in range(boot["resamples"]))
            a, b = wf.quantile(locs, 0.16), wf.quantile(locs, 0.84)
            claim("kglob_peak_rho", "the global k peaks at RCP", rcp, peak, lo=a, hi=b,
                  method=f"rho of the largest k_glob/N at N = {sizes[-1]}; 68% interval from resampling each point "
                         "within its standard error",
                  verdict="consistent" if a <= rcp <= b or abs(peak - rcp) < 0.01 else "elsewhere")

    cols = [("id", "-", "claim identifier (macro \\gp<Id>...)"), ("claim", "-", "what the original paper says"),
            ("paper", "-", "the paper's value (NaN: qualitative)"), ("value", "-", "reproduced here"),
            ("se", "-", "its standard error (NaN: see low/high)"), ("low", "-", "68% interval, lower end"),
            ("high", "-", "68% interval, upper end"), ("unit", "-", "unit"), ("method", "-", "how it was estimated"),
            ("verdict", "-", "consistent, differs, ...")]
    wf.write_text(sm.output.claims, wf.tsv(f"The paper's claims against this reproduction (profile {sm.params.profile})",
                                           cols, claims))

    tex = ["% Generated by workflow/scripts/paper_numbers.py from the workflow's tables: do not edit.",
           f"% Profile: {sm.params.profile}."]

    def macro(name, text):
        tex.append(f"\\newcommand{{\\{name}}}{{{text}}}")

    macro("gpProfile", sm.params.profile)
    for key, value in sm.params.sizes.items():
        macro(macro_name(key), value)
    for c in claims:
        base = macro_name(c["id"])
        v, se = c["value"], c["se"]
        macro(base + "Value", fmt_err(v, se if math.isfinite(se) else (c["high"] - c["low"]) / 2))
        if math.isfinite(se):
            macro(base + "Err", fmt_err(se, se))
        if math.isfinite(c["low"]):
            macro(base + "Low", fmt_err(c["low"], (c["high"] - c["low"]) / 2))
            macro(base + "High", fmt_err(c["high"], (c["high"] - c["low"]) / 2))
    wf.write_text(sm.output.tex, "\n".join(tex) + "\n")
    wf.seal(sm.output.sidecar, [sm.output.claims, sm.output.tex])


if __name__ == "__main__":
    main(wf.snakemake_args())
