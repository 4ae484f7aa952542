# Stage 3: tables. Small standard-library scripts (run by snakemake's own Debian python3) turn the
# per-packing JSON into one table per figure (the registry's, workflow/config/figures.yaml: each figure's
# table, view and columns; a header naming each column's unit) and the tables behind them (results/tables/).
# Each checks the sidecars of what it reads and seals what it writes.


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
        **figure_outputs("aggregate_static")[0],
        sidecars=[sums("tables", "packings"), sums("tables", "points")] + figure_outputs("aggregate_static")[1],
    log:
        "results/logs/aggregate_static.log",
    params:
        points={"present": static_points(), "missing": missing_points()},
        labels={name: e["label"] for name, e in EXPERIMENTS.items()},
        vmin=config["vmin"],
        cutoff=config["cna"]["cutoff"],
        sweep=config["cna"]["sweep"],
        bootstrap=config["bootstrap"],
        figures=figure_params("aggregate_static"),
        profile=PROFILE,
    script:
        "../scripts/aggregate_static.py"


rule aggregate_global:
    input:
        gen=[f"results/packings/{s}.json" for s in all_global_stems()],
        points=rules.aggregate_static.output.points,
        sums=[sums("packings", s) for s in all_global_stems()] + [sums("tables", "points")],
    output:
        table="results/tables/global.tsv",
        **figure_outputs("aggregate_global")[0],
        sidecars=[sums("tables", "global")] + figure_outputs("aggregate_global")[1],
    log:
        "results/logs/aggregate_global.log",
    params:
        points=global_points(),
        vmin=config["vmin"],
        bootstrap=config["bootstrap"],
        figures=figure_params("aggregate_global"),
        profile=PROFILE,
    script:
        "../scripts/aggregate_global.py"


rule aggregate_volumes:
    input:
        volumes=[f"results/analysis/{d['stem']}.volumes.txt" for d in distribution_stems()],
        voronoi=[analysis(d["stem"], "voronoi") for d in distribution_stems()],
        sums=[sums("volumes", d["stem"]) for d in distribution_stems()]
        + [sums("voronoi", d["stem"]) for d in distribution_stems()],
    output:
        **figure_outputs("aggregate_volumes")[0],
        sidecars=figure_outputs("aggregate_volumes")[1],
    log:
        "results/logs/aggregate_volumes.log",
    params:
        selected=distribution_stems(),
        missing=[m for m in missing_points() if f"exp:{m['point']}" in S["distributions"]],
        vmin=config["vmin"],
        figures=figure_params("aggregate_volumes"),
        profile=PROFILE,
    script:
        "../scripts/aggregate_volumes.py"


rule aggregate_speed:
    """Timings (this run's own records) against errors: results/timing/, outside the manifest."""
    input:
        gen=[f"results/packings/{s}.json" for x in speed_sets() for s in x["stems"]],
        voronoi=[analysis(s, "voronoi") for s in speed_analysed_stems()],
        rusage=[f"results/timing/rusage/{s}.tsv" for x in speed_sets() for s in x["stems"]]
        + [f"results/timing/rusage/voronoi/{s}.tsv" for s in speed_analysed_stems()],
        sums=sorted({sums("packings", s) for x in speed_sets() for s in x["stems"]}
        | {sums("voronoi", s) for s in speed_analysed_stems()}),
    output:
        table=figure_of("aggregate_speed")["table"],
    log:
        "results/logs/aggregate_speed.log",
    params:
        sets=speed_sets(),
        operating=operating_points(),
        vmin=config["vmin"],
        bootstrap=config["bootstrap"],
        profile=PROFILE,
    script:
        "../scripts/aggregate_speed.py"


rule precision:
    """The sizing check: each figure's standard errors against its profile's target."""
    input:
        points=rules.aggregate_static.output.points,
        **{"global": rules.aggregate_global.output.table},
        sums=[sums("tables", "points"), sums("tables", "global")],
    output:
        table="results/tables/precision.tsv",
        sidecar=sums("tables", "precision"),
    log:
        "results/logs/precision.log",
    params:
        precision=config["precision"],
        measures={f: dict(FIGS[f]["precision"], skip=FIGS[f].get("skip", [])) for f in config["precision"]},
        above_rcp=config.get("precision_above_rcp"),
        profile=PROFILE,
    script:
        "../scripts/precision.py"


rule cost_estimate:
    """The profile's CPU time by job kind, from the cost model (docs/workflow.md, "Profiles and sizing"); not part of figures:
    snakemake cost_estimate --config profile=paper."""
    output:
        table=f"results/timing/cost_{PROFILE}.tsv",
    log:
        f"results/logs/cost_{PROFILE}.log",
    params:
        rows=cost_rows(),
        profile=PROFILE,
    script:
        "../scripts/cost_estimate.py"
