#!/usr/bin/python3
"""SYNTHETIC fixtures for testing the paper's build machinery; NOT data, never read by `make paper`.

    make_fixtures.py OUTDIR

writes, into OUTDIR, the workflow's outputs that the paper's scripts and LaTeX read, in the workflow's own
formats (workflow/scripts/aggregate_*.py, paper_numbers.py): results/tables/points.tsv, results/tables/
global.tsv, figures/fig_cutoffs.tsv, results/tables/stability.tsv, results/paper/numbers.tex and
results/paper/provenance.tex. The numbers come from a made-up model with known answers: sharp changes at
rho = 0.555 and 0.645, k = 5.586 at rho = 0 rising linearly below jamming, a size-independent
sigma_v(N)/sqrt(N), a global k peaking at 0.645, global and local compactivity crossing there. The tests assert
that the claims machinery finds these answers, so that a broken estimator fails. Every file says it is
synthetic, and so does every figure drawn for the fixture build (tests/paper/fixture_figures.sh).
Deterministic (fixed seed): rerunning it rewrites the committed fixtures byte for byte.
"""
import math
import os
import random
import sys

MARK = "# SYNTHETIC FIXTURE for tests/paper only: made-up numbers, not results. Generator: tests/paper/make_fixtures.py"
RLP, RCP = 0.555, 0.645
FIGURES = ("fig1_pq", "fig2_delta", "fig3_sigma", "fig4_k", "fig5_chi", "fig6_sigmaN", "fig7_global", "fig_entropy",
           "fig_cutoffs", "fig_volumes", "fig_stability", "fig_speed")
QUANTITIES = ("rho", "p2", "p3", "p4", "p5", "delta", "sigma_v", "k_moment", "k_mle", "chi_moment")

rng = random.Random(6)


def local_points():
    """(series, point, rho) of the synthetic static points."""
    out = [("poisson", "0", 0.0)]
    out += [("ls_arrested", f"{0.10 + 0.05 * i:.2f}", round(0.10 + 0.05 * i, 3)) for i in range(10)]  # .10-.55
    out += [("ls_arrested", f"{x:.2f}", x) for x in (0.57, 0.59, 0.61)]  # arrested past RLP: a change within it
    out += [("ls_jammed", f"G{i}", round(0.560 + 0.0064 * i, 4)) for i in range(15)]                  # .560-.650
    out += [("jt", f"C{i}", round(0.600 + 0.010 * i, 3)) for i in range(10)]                         # .600-.690
    out += [("experiment", "finney1970", 0.637)]
    return out


def model(quantity, rho):
    """Piecewise-linear model with jumps at RLP and RCP (the fixture's known answers)."""
    below, mid, above = rho < RLP, RLP <= rho < RCP, rho >= RCP
    if quantity == "p2":
        return 0.20 - 0.10 * rho if below else 0.12 - 0.9 * (rho - RLP) if mid else 0.04 + 0.5 * (rho - RCP)
    if quantity == "p3":
        return 0.30 - 0.05 * rho if below else 0.47 - 0.30 * rho if mid else 0.30 - 3.0 * (rho - RCP)
    if quantity == "p4":
        return 0.20 + 0.30 * rho if below else 0.42 + 1.0 * (rho - RLP) if mid else 0.51 + 3.0 * (rho - RCP)
    if quantity == "p5":
        return 0.05 + 0.15 * rho if not above else 0.15 - 1.5 * (rho - RCP)
    if quantity == "k_moment":
        return 5.586 + 40.0 * rho if below else 13.0 + 10.0 * (rho - RLP) if mid else 10.0 - 100 * (rho - RCP)
    if quantity == "sigma_v":
        return 0.30 - 0.40 * rho if below else 0.060 - 0.25 * (rho - RLP) if mid else 0.030 - 0.5 * (rho - RCP)
    if quantity == "chi_moment":
        return 0.05 - 0.06 * rho if below else 0.012 - 0.08 * (rho - RLP) if mid else 0.0030 - 0.2 * (rho - RCP)
    raise KeyError(quantity)


SE = dict(rho=0.0005, p2=0.002, p3=0.002, p4=0.002, p5=0.002, delta=0.004, sigma_v=0.0008, k_moment=0.15,
          k_mle=0.15, chi_moment=0.0002)


def noisy(value, se):
    return value + rng.gauss(0.0, se)


def fmt(v):
    if v is None:
        return "NaN"
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    return f"{v:.6g}"


def write(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(MARK + "\n")
        f.write("\t".join(header) + "\n")
        for r in rows:
            f.write("\t".join(fmt(r.get(c)) for c in header) + "\n")


def point_row(series, point, rho):
    r = dict(series=series, point=point, label=f"{series} {point}", replicates=3, status="ok",
             se_method="SYNTHETIC", rho=rho, rho_se=0.0 if series == "poisson" else SE["rho"])
    if series != "poisson":
        p = {q: model(q, rho) for q in ("p2", "p3", "p4", "p5")}
        for q, v in p.items():
            r[q], r[q + "_se"] = noisy(v, SE[q]), SE[q]
        r["delta"], r["delta_se"] = noisy(p["p3"] * p["p5"] / (p["p2"] * p["p4"]), SE["delta"]), SE["delta"]
        for q in ("sigma_v", "chi_moment"):
            r[q], r[q + "_se"] = noisy(model(q, rho), SE[q]), SE[q]
    k_se = 0.01 if series == "poisson" else SE["k_moment"]  # shows 1% agreement at 2 degrees of freedom
    r["k_moment"], r["k_moment_se"] = noisy(model("k_moment", rho), k_se), k_se
    r["k_mle"], r["k_mle_se"] = r["k_moment"] * 1.03, k_se
    # JT above 0.685 crystallised (its own branch); the rest disordered, so the RCP change lies within JT.
    r["crystalline_fraction"] = 0.4 if series == "jt" and rho > 0.685 else 0.02 if series != "poisson" else 0.0
    r["crystalline_fraction_se"] = 0.01
    return r


def main():
    out = sys.argv[1]
    points = [point_row(*p) for p in local_points()]
    points.append(dict(series="experiment", point="anu_a", label="ANU sample A", replicates=0,
                       status="missing: data/experiments/anu/A.txt not found", se_method="-"))
    cols = ["series", "point", "label", "replicates", "status"] + [c for q in QUANTITIES + ("crystalline_fraction",)
                                                                   for c in (q, q + "_se")]
    write(os.path.join(out, "results/tables/points.tsv"), cols + ["se_method"], points)

    # Global fluctuations: sigma_1 independent of N; chi_global = chi_local * exp(60 (rho - RCP)) crosses at RCP.
    glob = []
    rates = ["500", "5", "0.5", "0.05", "0.02", "0.005", "0.002", "0.0005"]
    rhos = [0.562, 0.575, 0.590, 0.612, 0.625, 0.635, 0.6432, 0.6496]  # at jammed LS points (local chi)
    for n in (200, 1000, 10000):
        for rate, rho in zip(rates, rhos):
            chi = model("chi_moment", rho) * math.exp(60.0 * (rho - RCP))
            sigma1 = math.sqrt(chi * (math.pi / 6 / rho - 0.693786))
            kpg = 0.5 + 10.0 * (rho - 0.56) if rho <= RCP else 0.5 + 10.0 * (RCP - 0.56) - 40 * (rho - RCP)
            rel = 1 / math.sqrt(2 * (1000 - 1))
            glob.append(dict(series="global", label=f"N={n}", n=n, rate=rate, runs=1000, rho=rho, rho_se=0.0005,
                             sigma_over_sqrt_n=noisy(sigma1, sigma1 * rel), sigma_over_sqrt_n_se=sigma1 * rel,
                             k_glob_per_grain=noisy(kpg, 2 * rel * kpg), k_glob_per_grain_se=2 * rel * kpg,
                             chi_glob=noisy(chi, 2 * rel * chi), chi_glob_se=2 * rel * chi))
    gcols = ["series", "label", "n", "rate", "runs", "rho", "rho_se", "sigma_over_sqrt_n", "sigma_over_sqrt_n_se",
             "k_glob_per_grain", "k_glob_per_grain_se", "chi_glob", "chi_glob_se"]
    write(os.path.join(out, "results/tables/global.tsv"), gcols, glob)

    cut = []
    for c in (1.05, 1.1, 1.2, 1.255, 1.3, 1.4):
        for series, point, rho in local_points():
            if series in ("ls_arrested", "ls_jammed", "jt"):
                p = {q: model(q, rho) * (1 + 0.1 * (c - 1.255)) for q in ("p2", "p3", "p4", "p5")}
                cut.append(dict(series=series, point=point, status="ok", cutoff=c, rho=rho, rho_se=SE["rho"],
                                delta=noisy(p["p3"] * p["p5"] / (p["p2"] * p["p4"]), SE["delta"]),
                                delta_se=SE["delta"]))
    write(os.path.join(out, "figures/fig_cutoffs.tsv"),
          ["series", "point", "status", "cutoff", "rho", "rho_se", "delta", "delta_se"], cut)

    write(os.path.join(out, "results/tables/stability.tsv"), ["method", "condition", "measured", "outcome", "remedy"], [
        dict(method="synthetic engine A", condition="FCC jittered by 1e-12", measured="0 of 4000 cells wrong",
             outcome="exact", remedy="nothing needed"),
        dict(method="synthetic engine B", condition="FCC jittered by 1e-12", measured="32 of 4000 cells wrong",
             outcome="FAILS", remedy="not used"),
    ])
    os.makedirs(os.path.join(out, "results/paper"), exist_ok=True)
    write(os.path.join(out, "results/tables/precision.tsv"),
          ["figure", "quantity", "relative", "target", "points", "worst", "worst_point", "median", "replicates",
           "replicates_needed", "met", "no_error_bar", "experimental_worst"], [
        dict(figure="fig4_k", quantity="k_moment", relative=1, target=0.03, points=33, worst=0.0123456789012345,
             worst_point="ls_jammed:G3", median=0.01, replicates=3, replicates_needed=1, met=1, no_error_bar="-",
             experimental_worst=None)])
    write_numbers(os.path.join(out, "results/paper/numbers.tex"))
    write_provenance(os.path.join(out, "results/paper/provenance.tex"))


def write_numbers(path):
    """The workflow's numbers.tex (its \\newcommand format), profile marked synthetic."""
    macros = dict(gpProfile="synthetic-fixture", gpStaticN="1000", gpJammedRates="15", gpJammedReplicates="1", gpArrestedReplicates="1",
                  gpJtN="1000", gpJtPackings="8", gpPoissonN="100000", gpPoissonSamples="1", gpGlobalRuns="200",
                  gpCutoffMin="1.05", gpCutoffMax="1.4")
    with open(path, "w", encoding="utf-8") as f:
        f.write("%" + MARK[1:] + "\n")
        for k, v in macros.items():
            f.write(f"\\newcommand{{\\{k}}}{{{v}}}\n")


def write_provenance(path):
    """paper_provenance.py's output (\\gpset keys), every value marked synthetic where it shows."""
    values = {"run/profile": "synthetic-fixture", "run/cpu": "0\\,s", "run/packings": "0",
              "static/jammed_rates": "500,\\ldots,10^{-5}", "static/arrested_fractions": "0.10,\\ldots,0.55",
              "static/jt_contractions": "10^{-2},\\ldots,10^{-5}", "static/arrested_rate": "10^{-3}",
              "global/sizes": "200, 1000, 10^{4}", "global/rates": "500,\\ldots,5\\times10^{-4}",
              "cna/sweep": "1.05,\\ldots,1.4", "finney/margin": "2", "finney/interior": "1000",
              "finney/grains": "2000", "finney/overlap_percent": "1.0",
              "seed": "0",
              # Sentences a profile adds only when it has annealed JT points or above-RCP precision rows
              # (empty here, as in the smoke profile).
              "static/jt_annealed": "", "precision/above_rcp": ""}
    for f in FIGURES:
        values.update({f"fig/{f}/profile": "synthetic-fixture", f"fig/{f}/sizes": "no packings (synthetic)",
                       f"fig/{f}/seeds": "none", f"fig/{f}/cpu": "0\\,s"})
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("%" + MARK[1:] + "\n")
        for k, v in values.items():
            fh.write(f"\\gpset{{{k}}}{{{v}}}\n")


if __name__ == "__main__":
    main()
