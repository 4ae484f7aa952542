# Stage 3: tables. Small standard-library scripts (run by snakemake's own Debian python3) turn the
# per-packing JSON into one table per figure (figures/<fig>.tsv, a header naming each column's unit) and
# the tables behind them (results/tables/). Each checks the sidecars of what it reads and seals what it
# writes.

STATIC_FIGS = ["fig1_pq", "fig2_delta", "fig3_sigma", "fig4_k", "fig5_chi", "fig_entropy", "fig_cutoffs"]


rule aggregate_static:
    input:
        gen=[f"results/packings/{s}.json" for s in all_static_stems()],
        voronoi=[analysis(s, "voronoi") for s in all_static_stems()],
        cna=[analysis(s, "cna") for s in cna_stems()],
        sums=[sums("packings", s) for s in all_static_stems()]
        + [sums("voronoi", s) for s in all_static_stems()]
        + [sums("cna", s) for s in cna_stems()],
    output:
        packings="results/tables/packings.tsv",
        points="results/tables/points.tsv",
        fig1="figures/fig1_pq.tsv",
        fig2="figures/fig2_delta.tsv",
        fig3="figures/fig3_sigma.tsv",
        fig4="figures/fig4_k.tsv",
        fig5="figures/fig5_chi.tsv",
        entropy="figures/fig_entropy.tsv",
        cutoffs="figures/fig_cutoffs.tsv",
        sidecars=[sums("tables", "packings"), sums("tables", "points")]
        + [sums("figures", f) for f in STATIC_FIGS],
    log:
        "results/logs/aggregate_static.log",
    params:
        points={"present": static_points(), "missing": missing_points()},
        labels={name: e["label"] for name, e in EXPERIMENTS.items()},
        vmin=config["vmin"],
        cutoff=config["cna"]["cutoff"],
        sweep=config["cna"]["sweep"],
        bootstrap=config["bootstrap"],
        profile=PROFILE,
    script:
        "../scripts/aggregate_static.py"


rule aggregate_global:
    input:
        gen=[f"results/packings/{s}.json" for s in all_global_stems()],
        points="results/tables/points.tsv",
        sums=[sums("packings", s) for s in all_global_stems()] + [sums("tables", "points")],
    output:
        table="results/tables/global.tsv",
        fig6="figures/fig6_sigmaN.tsv",
        fig7="figures/fig7_global.tsv",
        sidecars=[sums("tables", "global"), sums("figures", "fig6_sigmaN"), sums("figures", "fig7_global")],
    log:
        "results/logs/aggregate_global.log",
    params:
        points=global_points(),
        vmin=config["vmin"],
        bootstrap=config["bootstrap"],
        profile=PROFILE,
    script:
        "../scripts/aggregate_global.py"
