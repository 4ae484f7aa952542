# Stage 6: the paper (issue 6; paper/README.md). From the workflow's tables: the claims table with a verdict on
# each claim of the original (paper_claims.py: estimators and verdict rules), the stability table as LaTeX, and
# what made each figure (paper_provenance.py: profile, sizes, seeds, CPU time). `rule paper` is everything
# paper/paper.tex reads; `make paper` runs it and then latexmk (paper/Makefile). The figures the paper shows are
# the \gpfigure{...} of its sources, and they must be exactly the workflow's FIGURES.
import re as _re


def _paper_figures():
    ids = []
    for tex in sorted(Path("paper").glob("*.tex")) + sorted(Path("paper", "sections").glob("*.tex")):
        text = _re.sub(r"(?<!\\)%.*", "", tex.read_text(encoding="utf-8"))
        ids += _re.findall(r"\\gpfigure\{([^}]+)\}", text)
    return ids


PAPER_FIGURES = _paper_figures()
if sorted(PAPER_FIGURES) != sorted(FIGURES):
    sys.exit("granpack workflow: the paper shows figures " + " ".join(sorted(PAPER_FIGURES))
             + " but the workflow makes " + " ".join(sorted(FIGURES)))
PAPER_CLAIMS = ["results/paper/claims/claims.tsv", "results/paper/claims/table.tex",
                "results/paper/claims/macros.tex"]


rule paper:
    """Everything paper/paper.tex reads (make -C paper then builds paper/paper.pdf)."""
    input:
        [f"figures/{f}.pdf" for f in PAPER_FIGURES],
        PAPER_CLAIMS,
        "results/paper/numbers.tex",
        "results/paper/provenance.tex",
        "results/paper/stability-table.tex",


rule paper_claims:
    """Each claim of the original against this run, with a verdict by the rules of paper_claims.py."""
    input:
        points="results/tables/points.tsv",
        **{"global": "results/tables/global.tsv"},
        cutoffs="figures/fig_cutoffs.tsv",
        sums=[sums("tables", "points"), sums("tables", "global"), sums("figures", "fig_cutoffs")],
    output:
        PAPER_CLAIMS,
        sidecar=sums("paper", "claims"),
    log:
        "results/logs/paper_claims.log",
    params:
        python=PYTHON,
        out=lambda w, output: str(Path(output[0]).parent),
        sealed=" ".join(PAPER_CLAIMS),
    shell:
        "(workflow/scripts/sums.sh check {input.sums}"
        " && {params.python} workflow/scripts/paper_claims.py --points {input.points} --global {input.global}"
        " --cutoffs {input.cutoffs} --out-dir {params.out}"
        " && workflow/scripts/sums.sh seal {output.sidecar} {params.sealed}) 2> {log}"


rule paper_stability_table:
    """The stability table as the paper prints it (every row and column, escaped)."""
    input:
        table="results/tables/stability.tsv",
        sums=sums("tables", "stability"),
    output:
        tex="results/paper/stability-table.tex",
        sidecar=sums("paper", "stability-table"),
    log:
        "results/logs/paper_stability_table.log",
    params:
        python=PYTHON,
    shell:
        "(workflow/scripts/sums.sh check {input.sums}"
        " && {params.python} workflow/scripts/paper_table.py {input.table} {output.tex}"
        " --label tab:stability --caption-macro stabilitycaption"
        " && workflow/scripts/sums.sh seal {output.sidecar} {output.tex}) 2> {log}"


def _records(stems, analyses=()):
    """The GNU time records of the jobs that made these packings and ran these analyses on them."""
    return [f"results/timing/rusage/{s}.tsv" for s in stems] + [
        f"results/timing/rusage/{a}/{s}.tsv" for a in analyses for s in stems]


def _provenance_spec():
    """What paper_provenance.py needs: per figure its packings and timing records; the run's lists."""
    static, with_cna = all_static_stems(), cna_stems()
    jammed = [s for p in static_points() if p["series"] == "ls_jammed" for s in p["stems"]]
    labels = [EXPERIMENTS[n]["label"] for n in PRESENT]
    dist = distribution_stems()
    dist_stems = [d["stem"] for d in dist]
    speed = sorted({s for x in speed_sets() for s in x["stems"]})
    glob = all_global_stems()
    stab = stability_ls_stems() + stability_jt_stems()

    def fig(stems, records, experiments=(), seeds=None):
        f = dict(stems=sorted(set(stems)), records=sorted(set(records)), experiments=list(experiments))
        if seeds:
            f["seeds"] = seeds
        return f

    figures = {
        "fig1_pq": fig(with_cna, _records(with_cna, ("voronoi", "cna")), labels),
        "fig2_delta": fig(with_cna, _records(with_cna, ("voronoi", "cna")), labels),
        "fig3_sigma": fig(with_cna, _records(with_cna, ("voronoi",)), labels),
        "fig4_k": fig(static, _records(static, ("voronoi",)), labels),
        "fig5_chi": fig(with_cna, _records(with_cna, ("voronoi",)), labels),
        "fig_entropy": fig(with_cna, _records(with_cna, ("voronoi",)), labels),
        "fig_cutoffs": fig(with_cna, _records(with_cna, ("voronoi", "cna")), labels),
        "fig6_sigmaN": fig(glob + jammed, _records(glob) + _records(jammed, ("voronoi",))),
        "fig7_global": fig(glob + jammed, _records(glob) + _records(jammed, ("voronoi",))),
        "fig_volumes": fig(dist_stems, _records(dist_stems, ("voronoi",)),
                           [EXPERIMENTS[d["point"]]["label"] for d in dist if d["series"] == "experiment"]),
        "fig_speed": fig(speed, _records(speed) + _records(speed_analysed_stems(), ("voronoi",))),
        "fig_stability": fig(stab + fcc_stems(),
                             [f"results/timing/rusage/stability/{s}.tsv" for s in stab]
                             + [f"results/timing/rusage/voronoi/{s}.tsv" for s in fcc_stems()],
                             seeds=f"LS and JT from base seed {config['seed']} and each run's name; lattice jitter"
                                   f" seed {ST['fcc']['seed']}"),
    }
    unknown = set(FIGURES) - set(figures)
    if unknown:
        sys.exit("granpack workflow: paper.smk does not know what makes figure(s) " + " ".join(sorted(unknown)))
    a = S["ls_arrested"]
    lists = {"static/jammed_rates": sorted(S["ls_jammed"]["rates"], reverse=True),
             "static/arrested_fractions": sorted(a["fractions"]), "static/arrested_rate": [a["rate"]],
             "static/jt_contractions": sorted(S["jt"]["contractions"], reverse=True),
             "global/sizes": sorted(GL["sizes"]), "global/rates": sorted(GL["rates"], reverse=True),
             "cna/sweep": sorted(config["cna"]["sweep"]), "finney/margin": [config["voronoi"]["margin"]]}
    return dict(profile=PROFILE, seed=config["seed"], lists=lists, values={}, figures=figures)


PAPER_PROVENANCE = _provenance_spec()


rule paper_provenance:
    """Profile, sizes, seeds and CPU time of each figure (timings: outside the manifest, like their records)."""
    input:
        records=sorted({r for f in PAPER_PROVENANCE["figures"].values() for r in f["records"]}),
        packings="results/tables/packings.tsv",
        sums=sums("tables", "packings"),
    output:
        tex="results/paper/provenance.tex",
    log:
        "results/logs/paper_provenance.log",
    params:
        spec=json.dumps(PAPER_PROVENANCE, sort_keys=True),
    script:
        "../scripts/paper_provenance.py"
