"""Voronoi-volume distributions with their k-gamma fits (the registry's volumes view). For each selected
packing: the histogram of x = (V - Vmin)/(Vbar - Vmin) as a probability density, with its counting error
(sqrt of the count), and the k-gamma density f(x) = k^k x^(k-1) exp(-k x) / Gamma(k) at the moment k and at
the maximum-likelihood k (from granpack voronoi's JSON). Cells granpack flags as not counted (non-finite
or non-positive volumes: bounded samples' boundary grains) are left out. Run by aggregate_volumes."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402

def kgamma(x, k):
    if not (k > 0) or x <= 0:
        return wf.NAN if not k > 0 else 0.0
    return math.exp(k * math.log(k) + (k - 1) * math.log(x) - k * x - math.lgamma(k))


def values(path):
    with open(path, encoding="utf-8") as f:
        out = []
        for t in f.read().replace(",", " ").split():
            v = float(t)
            if math.isfinite(v) and v > 0:
                out.append(v)
        return out


def main(sm):
    wf.check(sm.input.sums)
    fig, = sm.params.figures  # this rule's one figure in the registry: its histogram's bins on [0, xmax)
    bins, xmax = fig["bins"], fig["xmax"]
    vmin = sm.params.vmin
    rows = []
    for sel, vol_path, vor_path in zip(sm.params.selected, sm.input.volumes, sm.input.voronoi):
        vs = values(vol_path)
        vor = wf.read_json(vor_path)
        vbar = sum(vs) / len(vs)
        km = float(vor["k_moment"]) if vor.get("k_moment") is not None else wf.NAN
        kl = float(vor["k_mle"]) if vor.get("k_mle") is not None else wf.NAN
        width = xmax / bins
        counts = [0] * bins
        for v in vs:
            x = (v - vmin) / (vbar - vmin)
            if 0 <= x < xmax:
                counts[int(x / width)] += 1
        for i, c in enumerate(counts):
            x = (i + 0.5) * width
            rows.append(dict(selector=sel["selector"], label=sel["label"], cells=len(vs), x=x,
                             density=c / (len(vs) * width), density_se=math.sqrt(c) / (len(vs) * width),
                             fit_moment=kgamma(x, km), fit_mle=kgamma(x, kl), k_moment=km, k_mle=kl,
                             ks_distance=vor.get("ks_distance")))
    for m in sm.params.missing:
        rows.append(dict(selector=f"exp:{m['point']}", label=m["label"], cells=0, x=wf.NAN,
                         density=wf.NAN, status=f"missing: {m['path']} not found"))
    for r in rows:
        r.setdefault("status", "ok")
    cols = [("selector", "-", "series:point (the first replicate packing of that point)"), ("label", "-", "legend text"),
            ("status", "-", "ok, or why there are no numbers"), ("cells", "1", "Voronoi cells counted"),
            ("x", "1", "bin centre of (V - Vmin)/(Vbar - Vmin)"), ("density", "1", "probability density of x"),
            ("density_se", "1", "counting error of density (sqrt of the bin count)"),
            ("fit_moment", "1", "k-gamma density at the moment k"), ("fit_mle", "1", "k-gamma density at the ML k"),
            ("k_moment", "1", "(Vbar - Vmin)^2 / sigma_v^2"), ("k_mle", "1", "maximum-likelihood k (Vmin fixed)"),
            ("ks_distance", "1", "Kolmogorov-Smirnov distance to the fitted k-gamma (granpack)")]
    wf.write_text(sm.output[fig["id"]], wf.tsv(f"Voronoi-volume distributions and k-gamma fits (profile "
                                               f"{sm.params.profile}; Vmin {vmin} d^3; {bins} bins on [0, {xmax}))",
                                               cols, rows))
    wf.seal(fig["sidecar"], [sm.output[fig["id"]]])


if __name__ == "__main__":
    main(wf.snakemake_args())
