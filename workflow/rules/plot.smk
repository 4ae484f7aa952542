# Stage 4: figures. One gnuplot script per figure (figures/<fig>.gp, sharing figures/style.gp) draws
# figures/<fig>.pdf and .png from its one table, after checking the table's sidecar. Then the manifest: the
# union of every sidecar this profile made, rehashed (results/MANIFEST.sha256; make verify).

FIGURES = ["fig1_pq", "fig2_delta", "fig3_sigma", "fig4_k", "fig5_chi", "fig6_sigmaN", "fig7_global",
           "fig_entropy", "fig_cutoffs"]
FIGURE_FILES = [f"figures/{f}.{ext}" for f in FIGURES for ext in ("pdf", "png")]
SIDECARS = sorted(
    {sums("packings", s) for s in all_static_stems() + all_global_stems() + speed_analysed_stems()}
    | {sums("voronoi", s) for s in voronoi_stems()}
    | {sums("cna", s) for s in cna_stems()}
    | {sums("tables", t) for t in ("packings", "points", "global")}
    | {sums("figures", f) for f in FIGURES}
)


rule plot:
    input:
        script="figures/{fig}.gp",
        style="figures/style.gp",
        table="figures/{fig}.tsv",
        sums="results/sha256/figures/{fig}.sha256",
    output:
        pdf="figures/{fig}.pdf",
        png="figures/{fig}.png",
    log:
        "results/logs/plot/{fig}.log",
    wildcard_constraints:
        fig="fig[A-Za-z0-9_]+",
    params:
        job=JOB,
        vars=lambda w: plot_vars(w.fig),
    shell:
        "({params.job} --check {input.sums} -- gnuplot -e \"table='{input.table}'; out='{output.pdf}';"
        " term='pdf'; {params.vars}\" {input.script}"
        " && gnuplot -e \"table='{input.table}'; out='{output.png}'; term='png'; {params.vars}\""
        " {input.script}) 2> {log}"


rule manifest:
    input:
        SIDECARS,
    output:
        "results/MANIFEST.sha256",
    log:
        "results/logs/manifest.log",
    script:
        "../scripts/manifest.py"
