#!/usr/bin/python3
"""SYNTHETIC fixture tables for testing the paper's build machinery; NOT data, never read by `make paper`.

    make_fixtures.py OUTDIR

writes, into OUTDIR/results/tables/, tables with the columns the paper's scripts read (workflow/scripts/
paper_claims.py, TABLES), drawn from a made-up model with known answers: sharp changes at rho = 0.555 and 0.645,
k = 5.586 at rho = 0 rising linearly below jamming, a size-independent sigma_v(N)/sqrt(N), a global k peaking at
0.645, and global and local compactivity crossing there. The tests assert that the claims machinery finds these
answers, so a broken estimator fails. Every table starts with a comment line saying it is synthetic, and the
figures drawn from them (tests/paper/fixture_figures.sh) say so on the plot. Deterministic (fixed seed).
"""
import math
import os
import random
import sys

MARK = "# SYNTHETIC FIXTURE for tests/paper only: made-up numbers, not results. Generator: tests/paper/make_fixtures.py"
RLP, RCP = 0.555, 0.645

rng = random.Random(6)


def noisy(value, se):
    return value + rng.gauss(0.0, se), se


def rows_local():
    """(series, rho, rho_se) of the synthetic local samples: arrested LS, jammed LS, JT, Poisson, one experiment."""
    out = [("poisson", 0.0, 0.0)]
    out += [("ls_arrested", round(0.10 + 0.05 * i, 3), 0.0) for i in range(10)]       # 0.10 .. 0.55
    out += [("ls_jammed", round(0.560 + 0.0064 * i, 4), 0.0005) for i in range(15)]  # 0.560 .. 0.650
    out += [("jt", round(0.600 + 0.010 * i, 3), 0.0005) for i in range(8)]           # 0.600 .. 0.670
    out += [("experimental", 0.637, 0.003)]
    return out


def model(quantity, rho):
    """Piecewise-linear model with jumps at RLP and RCP (the fixture's known answers)."""
    below, mid, above = rho < RLP, RLP <= rho < RCP, rho >= RCP
    if quantity == "p2":
        return 0.20 - 0.10 * rho if below else 0.12 - 0.9 * (rho - RLP) if mid else 0.04 + 0.5 * (rho - RCP)
    if quantity == "p3":
        return 0.25 + 0.05 * rho if below else 0.29 + 0.05 * rho if mid else 0.30 - 3.0 * (rho - RCP)
    if quantity == "p4":
        return 0.20 + 0.30 * rho if below else 0.42 + 1.0 * (rho - RLP) if mid else 0.51 + 3.0 * (rho - RCP)
    if quantity == "p5":
        return 0.05 + 0.15 * rho if not above else 0.15 - 1.5 * (rho - RCP)
    if quantity == "k":
        return 5.586 + 40.0 * rho if below else 13.0 + 10.0 * (rho - RLP) if mid else 10.0 - 100 * (rho - RCP)
    if quantity == "sigma_v":
        return 0.30 - 0.40 * rho if below else 0.060 - 0.25 * (rho - RLP) if mid else 0.030 - 0.5 * (rho - RCP)
    if quantity == "chi":
        return 0.05 - 0.06 * rho if below else 0.012 - 0.08 * (rho - RLP) if mid else 0.0030 - 0.2 * (rho - RCP)
    raise KeyError(quantity)


def delta(p):
    return p["p3"] * p["p5"] / (p["p2"] * p["p4"])


def write(path, header, rows):
    with open(path, "w", encoding="utf-8") as f:
        f.write(MARK + "\n")
        f.write("\t".join(header) + "\n")
        for r in rows:
            f.write("\t".join(fmt(v) for v in r) + "\n")


def fmt(v):
    if v is None:
        return "NA"
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    return f"{v:.6g}"


def main():
    out = os.path.join(sys.argv[1], "results", "tables")
    os.makedirs(out, exist_ok=True)
    local = rows_local()
    pq, dl, sg, kk, ch = [], [], [], [], []
    for series, rho, rho_se in local:
        sample = "finney1970" if series == "experimental" else ""
        if series != "poisson":
            p = {q: model(q, rho) for q in ("p2", "p3", "p4", "p5")}
            pn = {q: noisy(v, 0.002) for q, v in p.items()}
            pq.append([series, sample, rho, rho_se] + [x for q in ("p2", "p3", "p4", "p5") for x in pn[q]])
            dl.append([series, sample, rho, rho_se, *noisy(delta(p), 0.004)])
            sg.append([series, sample, rho, rho_se, *noisy(model("sigma_v", rho), 0.0008)])
            ch.append([series, sample, rho, rho_se, *noisy(model("chi", rho), 0.0002)])
        k = noisy(model("k", rho), 0.03 if series == "poisson" else 0.15)
        kk.append([series, sample, rho, rho_se, *k, k[0] * 1.03, k[1]])
    common = ["series", "sample", "rho", "rho_se"]
    write(os.path.join(out, "fig1_pq.tsv"), common + ["p2", "p2_se", "p3", "p3_se", "p4", "p4_se", "p5", "p5_se"], pq)
    write(os.path.join(out, "fig2_delta.tsv"), common + ["delta", "delta_se"], dl)
    write(os.path.join(out, "fig3_sigma.tsv"), common + ["sigma_v", "sigma_v_se"], sg)
    write(os.path.join(out, "fig4_k.tsv"), common + ["k_moment", "k_moment_se", "k_mle", "k_mle_se"], kk)
    write(os.path.join(out, "fig5_chi.tsv"), common + ["chi", "chi_se"], ch)

    # Global fluctuations: sigma_1 independent of N; chi_global = chi_local * exp(20 (rho - RCP)) crosses at RCP.
    glob_s, glob_k = [], []
    rates = [500, 5, 0.5, 0.05, 0.02, 0.005, 0.002, 0.0005]
    rhos = [0.562, 0.575, 0.590, 0.612, 0.625, 0.638, 0.645, 0.650]
    for n in (200, 1000, 10000):
        for rate, rho in zip(rates, rhos):
            chi_local = model("chi", rho)
            chi_global = chi_local * math.exp(20.0 * (rho - RCP))
            v_free = math.pi / 6 / rho - 0.693786           # per grain, d^3
            sigma1 = math.sqrt(chi_global * v_free)
            k_global = n * (0.5 + 10.0 * (rho - 0.56)) if rho <= RCP else n * (0.5 + 10.0 * (RCP - 0.56) - 40 *
                                                                               (rho - RCP))
            runs = 200
            rel = 1 / math.sqrt(2 * (runs - 1))
            glob_s.append([n, rate, runs, rho, 0.0005, *noisy(sigma1, sigma1 * rel)])
            glob_k.append([n, rate, runs, rho, 0.0005, *noisy(k_global, 2 * rel * k_global),
                           *noisy(chi_global, 2 * rel * chi_global)])
    gcols = ["n", "growth_rate", "runs", "rho", "rho_se"]
    write(os.path.join(out, "fig6_global_sigma.tsv"), gcols + ["sigma_n_over_sqrt_n", "sigma_n_over_sqrt_n_se"], glob_s)
    write(os.path.join(out, "fig7_global_k_chi.tsv"), gcols + ["k_global", "k_global_se", "chi_global",
                                                               "chi_global_se"], glob_k)

    cut = []
    for c in (1.05, 1.1, 1.2, 1.255, 1.3, 1.4):
        for series, rho, rho_se in local:
            if series in ("ls_arrested", "ls_jammed", "jt"):
                p = {q: model(q, rho) * (1 + 0.1 * (c - 1.255)) for q in ("p2", "p3", "p4", "p5")}
                cut.append([series, c, rho, rho_se, *noisy(delta(p), 0.004)])
    write(os.path.join(out, "cutoffs_pq.tsv"), ["series", "cutoff", "rho", "rho_se", "delta", "delta_se"], cut)

    write(os.path.join(out, "stability.tsv"), ["method", "input", "failure", "what the project does"], [
        ["synthetic engine A", "FCC jittered by 1e-12", "0 of 4000 cells wrong", "nothing needed"],
        ["synthetic engine B", "FCC jittered by 1e-12", "32 of 4000 cells wrong", "not used"],
    ])
    write_numbers(os.path.join(sys.argv[1], "results", "paper", "numbers.tex"))


FIGURES = ("fig1_pq", "fig2_delta", "fig3_sigma", "fig4_k", "fig5_chi", "fig6_global_sigma", "fig7_global_k_chi",
           "kgamma", "cutoffs_pq", "entropy", "stability", "speed_accuracy")


def write_numbers(path):
    """The run's numbers as the workflow would write them, all marked synthetic where they show in the PDF."""
    numbers = {
        "run/profile": "synthetic-fixture", "run/cpu_hours": "0", "run/paper_cpu_hours": "0",
        "ls/n": "1000", "ls/rates": "500,\\ldots,10^{-5}", "ls/rate_count": "15", "ls/replicates": "1",
        "ls/arrested_fractions": "0.10,\\ldots,0.55", "ls/arrested_rate": "10^{-3}", "ls/max_pressure": "10^{12}",
        "ls/events_per_cycle": "20", "jt/n": "1000", "jt/count": "8", "jt/contractions": "10^{-2},\\ldots,10^{-5}",
        "jt/initial_fraction": "0.74", "poisson/n": "10^5", "poisson/samples": "1", "finney/n": "4021",
        "finney/interior": "1000", "finney/margin": "2", "cna/cutoffs": "1.05,\\ldots,1.4",
        "global/sizes": "200,1000,10^4", "global/runs": "200", "global/rates": "500,\\ldots,5\\times10^{-4}",
    }
    for f in FIGURES:
        numbers.update({f"fig/{f}/profile": "synthetic-fixture", f"fig/{f}/sizes": "$N=$ none (synthetic)",
                        f"fig/{f}/seeds": "none", f"fig/{f}/cpu": "0\\,s"})
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("% " + MARK[2:] + "\n")
        for k, v in numbers.items():
            fh.write(f"\\gpset{{{k}}}{{{v}}}\n")


if __name__ == "__main__":
    main()
