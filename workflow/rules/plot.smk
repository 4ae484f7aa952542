# Stage 4: figures. One gnuplot script per figure (the registry's script, sharing figures/style.gp) draws
# figures/<fig>.pdf and .png from its one table, after checking the table's sidecar, and the same PNG without
# key and labels for the overlap check (tests/figures/check_overlap.py). Then the manifest: the
# union of every sidecar this profile made, rehashed (results/MANIFEST.sha256; make verify).

TABLES = ["packings", "points", "global", "stability", "precision", "claims_calibration"]
FIGURE_FILES = [f"figures/{f}.{ext}" for f in FIGURES for ext in ("pdf", "png")]
SIDECARS = sorted(
    {sums("packings", s) for s in all_static_stems() + all_global_stems() + speed_analysed_stems() + fcc_stems()}
    | {sums("voronoi", s) for s in voronoi_stems()}
    | {sums("cna", s) for s in cna_stems()}
    | {sums("volumes", d["stem"]) for d in distribution_stems()}
    | set(stability_sums())
    | {sums("stability", s) for s in fcc_stems()}
    | {sums("tables", t) for t in TABLES}
    | {sums("figures", f) for f in CHECKSUMMED_FIGURES}
    | {sums("paper", "numbers")}
)


rule plot:
    input:
        script=lambda w: FIGS[w.fig]["script"],
        style="figures/style.gp",
        table=lambda w: figure_table(w.fig),
        sums=lambda w: figure_sums(w.fig),
    output:
        pdf="figures/{fig}.pdf",
        png="figures/{fig}.png",
        dataonly="results/checks/figures/{fig}.dataonly.png",
    log:
        "results/logs/plot/{fig}.log",
    wildcard_constraints:
        fig="|".join(FIGURES),
    params:
        job=JOB,
        check=lambda w, input: " ".join(f"--check {s}" for s in input.sums),
        vars=lambda w: plot_vars(w.fig),
    shell:
        "({params.job} {params.check} -- gnuplot -e \"table='{input.table}'; out='{output.pdf}';"
        " term='pdf'; {params.vars}\" {input.script}"
        " && gnuplot -e \"table='{input.table}'; out='{output.png}'; term='png'; {params.vars}\""
        " {input.script}"
        " && gnuplot -e \"table='{input.table}'; out='{output.dataonly}'; term='png'; dataonly=1; {params.vars}\""
        " {input.script}) 2> {log}"


rule manifest:
    input:
        SIDECARS,
    output:
        "results/MANIFEST.sha256",
        run="results/RUN.tsv",
    log:
        "results/logs/manifest.log",
    params:
        profile=PROFILE,
    script:
        "../scripts/manifest.py"


rule check_outputs:
    """Every figure file is a real PDF/PNG and every table has the rows the configuration implies."""
    input:
        figures=FIGURE_FILES,
        tables=list(expected_rows()),
        sums=[sums("tables", t) for t in TABLES] + [sums("figures", f) for f in CHECKSUMMED_FIGURES],
    output:
        table="results/tables/check.tsv",
        sidecar=sums("tables", "check"),
    log:
        "results/logs/check_outputs.log",
    params:
        expected=expected_rows(),
        profile=PROFILE,
    script:
        "../scripts/check_outputs.py"
