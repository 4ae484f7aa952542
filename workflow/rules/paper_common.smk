# What the paper's rules (paper.smk) need to know: the figures the paper shows (the \gpfigure{...} of its
# sources, which must be exactly the registry's FIGURES), the claims and tables it prints, and, for each figure,
# the packings and timing records behind it (paper_provenance.py). Functions and constants only: the rules are
# in paper.smk, which includes this file.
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
# The claims' frozen rules: one file, checked here against its schema before any rule runs.
CLAIM_RULES = "workflow/config/claims.yaml"
validate(yaml.safe_load(Path(CLAIM_RULES).read_text(encoding="utf-8")), "../schemas/claims.schema.yaml")
PAPER_CLAIMS = ["results/paper/claims/claims.tsv", "results/paper/claims/table.tex",
                "results/paper/claims/macros.tex", "results/paper/claims/calibration.tex",
                "results/paper/claims/nots.tex"]
# The workflow's tables the paper prints whole (paper_table.py: every row, escaped; columns and digits chosen
# only for width). Caption macros are defined in the paper's sources.
PAPER_TABLES = {
    "stability": dict(label="tab:stability", caption="stabilitycaption", options="--widths 1.1,1.3,2.4,0.75,1.6"),
    "precision": dict(label="tab:precision", caption="precisioncaption",
                      options="--columns figure,quantity,relative,target,worst,worst_point,replicates,"
                              "replicates_needed,met --digits 3 --widths 1.1,1.2,0.9,0.7,0.7,1.4,1.15,1.15,0.5"),
}


def _records(stems, analyses=()):
    """The GNU time records of the jobs that made these packings and ran these analyses on them."""
    return [f"results/timing/rusage/{s}.tsv" for s in stems] + [
        f"results/timing/rusage/{a}/{s}.tsv" for a in analyses for s in stems]


def _provenance_spec():
    """What paper_provenance.py needs: per figure its packings and timing records (from the registry's
    inputs: workflow/config/figures.yaml); the run's lists."""
    labels = {"present": lambda: [EXPERIMENTS[n]["label"] for n in PRESENT],
              "distributions": lambda: [EXPERIMENTS[d["point"]]["label"] for d in distribution_stems()
                                        if d["series"] == "experiment"]}
    stability_seeds = (f"LS and JT from base seed {config['seed']} and each run's name; lattice jitter"
                       f" seed {ST['fcc']['seed']}")

    def records(group):
        stems = packing_set(group["packings"])
        if group["packings"] == "stability":  # the stability runs keep their records apart
            stab = stability_ls_stems() + stability_jt_stems()
            return ([f"results/timing/rusage/stability/{s}.tsv" for s in stab]
                    + [f"results/timing/rusage/stability/{s}.{m}.tsv" for s in fcc_stems() for m in ("voronoi", "voropp")])
        return _records(stems, group.get("analyses", ()))

    figures = {}
    for fig in FIGURES:
        inputs = FIGS[fig]["inputs"]
        groups = inputs["groups"]
        f = dict(stems=sorted({s for g in groups for s in packing_set(g["packings"])}),
                 records=sorted({r for g in groups for r in records(g)}),
                 experiments=labels[inputs["experiments"]]() if "experiments" in inputs else [])
        if any(g["packings"] == "stability" for g in groups):
            f["seeds"] = stability_seeds
        figures[fig] = f
    a = S["ls_arrested"]
    lists = {"static/jammed_rates": sorted(S["ls_jammed"]["rates"], reverse=True),
             "static/arrested_fractions": sorted(a["fractions"]), "static/arrested_rate": [a["rate"]],
             "static/jt_contractions": sorted(S["jt"]["contractions"], reverse=True),
             "global/sizes": sorted(GL["sizes"]), "global/rates": sorted(GL["rates"], reverse=True),
             "cna/sweep": sorted(config["cna"]["sweep"]), "finney/margin": [config["voronoi"]["margin"]]}
    values = {"static/jt_annealed": ""}
    if "annealed" in S["jt"]:
        an = S["jt"]["annealed"]
        lists["static/jt_annealed_contractions"] = sorted(an["contractions"], reverse=True)
        values["static/jt_annealed"] = (
            " The slowest, at $C=\\gpm{static/jt_annealed_contractions}$, started from $\\phi_{\\rm out}="
            + fmt(an["initial_fraction"]) + "$ instead: longer in the overjammed phase, where the stirring anneals"
            " the pack, they end polycrystalline, above RCP, with a crystal content that differs from seed to seed"
            " (Section~\\ref{sec:speed}).")
    values["precision/above_rcp"] = ""
    if "precision_above_rcp" in config:
        pa = config["precision_above_rcp"]
        values["precision/above_rcp"] = (
            " Above RCP the packings are polycrystalline, and at the static $N$ their crystal content is a matter"
            " of nucleation: replicates of one setting differ by more than the disordered packings differ across"
            " the whole jammed range. There a figure needs to resolve its change from the RCP level (the mean"
            f" of the points with $\\rho\\in[{pa['level'][0]:g},{pa['level'][1]:g}]$), not the fine resolution"
            " of the disordered range: the rows \\emph{above RCP} of the table ask, for the points with"
            f" $\\rho>{pa['from']:g}$, for an error of at most ${pa['se_of_change']:.3g}$ of the figure's change"
            " there, the median over those points of their distance from the RCP level (a change of three errors"
            " is what the claims call sharp; the median, because a quantity need not move the same way in every"
            " polycrystal).")
    return dict(profile=PROFILE, seed=config["seed"], lists=lists, values=values, figures=figures)


PAPER_PROVENANCE = _provenance_spec()
