"""Global volume fluctuations (figs 6 and 7): for each N and growth rate, M independent jammed LS runs.
Each run's total volume is V_tot = N (pi/6) / phi (d = 1; the periodic box volume). Over the runs:
sigma_v(N) = standard deviation of V_tot, sigma_v(N)/sqrt(N) (should not depend on N), the global
k_glob = (mean V_tot - N Vmin)^2 / sigma_v(N)^2 (it grows as N; k_glob/N is the intensive one) and
chi_glob = sigma_v(N)^2 / (mean V_tot - N Vmin). Standard errors by bootstrap over the runs. The local
sigma_v, k and chi of the same series (points.tsv, ls_jammed) go into the figure tables beside them."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402


def stats(vtots, n, vmin):
    m = wf.mean(vtots)
    s = wf.std(vtots)
    free = m - n * vmin
    out = dict(vtot_mean=m, sigma_vn=s, sigma_over_sqrt_n=s / math.sqrt(n),
               rho=n * math.pi / 6 / m)
    out["k_glob"] = free * free / (s * s) if s > 0 else wf.NAN
    out["k_glob_per_grain"] = out["k_glob"] / n
    out["chi_glob"] = s * s / free if free > 0 else wf.NAN
    return out


KEYS = ["rho", "vtot_mean", "sigma_vn", "sigma_over_sqrt_n", "k_glob", "k_glob_per_grain", "chi_glob"]


def main(sm):
    wf.check(sm.input.sums)
    vmin, boot = sm.params.vmin, sm.params.bootstrap
    rows = []
    for p in sm.params.points:
        n = p["n"]
        vt = []
        for stem in p["stems"]:
            phi = float(wf.read_json(f"results/packings/{stem}.json")["packing_fraction"])
            vt.append(n * math.pi / 6 / phi)
        r = dict(n=n, rate=p["rate"], runs=len(vt), **stats(vt, n, vmin))
        for key in KEYS:
            rng = wf.rng_for(boot["seed"], f"global/{n}/{p['rate']}/{key}")
            r[f"{key}_se"] = wf.bootstrap(vt, lambda xs: stats(xs, n, vmin)[key], boot["resamples"], rng)
        r["series"], r["label"] = "global", f"N={n}"
        rows.append(r)

    cols = [("series", "-", "global"), ("label", "-", "legend text"), ("n", "1", "grains per run"),
            ("rate", "box sides per unit time", "LS growth rate G"), ("runs", "1", "independent runs M")]
    meaning = dict(rho="mean packing fraction N (pi/6) / mean V_tot", vtot_mean="mean total volume V_tot",
                   sigma_vn="sigma_v(N): standard deviation of V_tot over the runs",
                   sigma_over_sqrt_n="sigma_v(N) / sqrt(N)",
                   k_glob="(mean V_tot - N Vmin)^2 / sigma_v(N)^2", k_glob_per_grain="k_glob / N",
                   chi_glob="sigma_v(N)^2 / (mean V_tot - N Vmin)")
    unit = dict(rho="1", vtot_mean="d^3", sigma_vn="d^3", sigma_over_sqrt_n="d^3", k_glob="1",
                k_glob_per_grain="1", chi_glob="d^3")
    for key in KEYS:
        cols += [(key, unit[key], meaning[key]), (f"{key}_se", unit[key], f"standard error of {key} (bootstrap over runs)")]
    title = f"profile {sm.params.profile}; Vmin {vmin} d^3"
    wf.write_text(sm.output.table, wf.tsv(f"Global volume fluctuations per N and growth rate ({title})", cols, rows))

    local = [r for r in wf.read_tsv(sm.input.points) if r["series"] == "ls_jammed"]
    fcols = [("series", "-", "global (sigma_v(N)/sqrt(N) over runs) or local (Voronoi cells, ls_jammed)"),
             ("label", "-", "legend text"), ("n", "1", "grains per packing"),
             ("rate", "box sides per unit time", "LS growth rate G"), ("rho", "1", "packing fraction"),
             ("rho_se", "1", "standard error of rho")]
    views = {}
    views["global_sigma"] = (
        [dict(series="global", label=r["label"], n=r["n"], rate=r["rate"], rho=r["rho"], rho_se=r["rho_se"],
              sigma=r["sigma_over_sqrt_n"], sigma_se=r["sigma_over_sqrt_n_se"]) for r in rows]
        + [dict(series="local", label="local sigma_v", n=int(l["n"]), rate=l["point"], rho=wf.to_float(l["rho"]),
                rho_se=wf.to_float(l["rho_se"]), sigma=wf.to_float(l["sigma_v"]),
                sigma_se=wf.to_float(l["sigma_v_se"])) for l in local],
        fcols + [("sigma", "d^3", "global: sigma_v(N)/sqrt(N); local: sigma_v of the Voronoi cells"),
                 ("sigma_se", "d^3", "standard error of sigma")])
    views["global_k"] = (
        [dict(series="global", label=r["label"], n=r["n"], rate=r["rate"], rho=r["rho"], rho_se=r["rho_se"],
              k=r["k_glob_per_grain"], k_se=r["k_glob_per_grain_se"], chi=r["chi_glob"], chi_se=r["chi_glob_se"])
         for r in rows]
        + [dict(series="local", label="local", n=int(l["n"]), rate=l["point"], rho=wf.to_float(l["rho"]),
                rho_se=wf.to_float(l["rho_se"]), k=wf.to_float(l["k_moment"]), k_se=wf.to_float(l["k_moment_se"]),
                chi=wf.to_float(l["chi_moment"]), chi_se=wf.to_float(l["chi_moment_se"])) for l in local],
        fcols + [("k", "1", "global: k_glob/N; local: k of the Voronoi cells"), ("k_se", "1", "standard error of k"),
                 ("chi", "d^3", "global: sigma_v(N)^2/(mean V_tot - N Vmin); local: (Vbar - Vmin)/k"),
                 ("chi_se", "d^3", "standard error of chi")])
    sealed = [(sm.output.table, sm.output.sidecars[0])]
    for fig in sm.params.figures:  # the registry's figures of this rule (workflow/config/figures.yaml)
        if fig["view"] not in views:
            wf.fail(f"figure {fig['id']}: aggregate_global makes no {fig['view']} view")
        frows, cols = views[fig["view"]]
        wf.write_text(sm.output[fig["id"]], wf.tsv(f"{fig['title']} ({title})", cols, frows))
        sealed.append((sm.output[fig["id"]], fig["sidecar"]))
    for path, sidecar in sealed:
        wf.seal(sidecar, [path])

if __name__ == "__main__":
    main(wf.snakemake_args())
