# Stage 6: the paper (issue 6; paper/README.md). From the workflow's tables: the claims table with a verdict on
# each claim of the original (paper_claims.py: estimators and verdict rules), the workflow's tables the paper
# prints (paper_table.py), and what made each figure (paper_provenance.py: profile, sizes, seeds, CPU time).
# `rule paper` is everything paper/paper.tex reads; `make paper` runs it and then latexmk (paper/Makefile).


include: "paper_common.smk"


rule paper:
    """Everything paper/paper.tex reads (make -C paper then builds paper/paper.pdf)."""
    input:
        [f"figures/{f}.pdf" for f in PAPER_FIGURES],
        PAPER_CLAIMS,
        "results/paper/numbers.tex",
        "results/paper/provenance.tex",
        [f"results/paper/{t}-table.tex" for t in PAPER_TABLES],


rule claims_calibration:
    """How often each claim rule says "reproduced" when its claim is false (smooth nulls, stated margins), and
    when it holds, on this run's own points and errors (paper_calibration.py; a table like every table: in the
    manifest)."""
    input:
        points=rules.aggregate_static.output.points,
        glob=rules.aggregate_global.output.table,
        sums=[sums("tables", "points"), sums("tables", "global")],
        rules=CLAIM_RULES,
        code=[f"workflow/scripts/{m}.py" for m in ("paper_calibration", "paper_calibration_values", "paper_claims",
                                                   "paper_branches", "paper_stats", "paper_rules", "paper_latex",
                                                   "paper_tsv")],
    output:
        table="results/tables/claims_calibration.tsv",
        sidecar=sums("tables", "claims_calibration"),
    log:
        "results/logs/claims_calibration.log",
    params:
        python=PYTHON,
    shell:
        "(workflow/scripts/sums.sh check {input.sums}"
        " && {params.python} {input.code[0]} --points {input.points} --global {input.glob} --rules {input.rules}"
        " --out {output.table}"
        " && workflow/scripts/sums.sh seal {output.sidecar} {output.table}) 2> {log}"


rule paper_claims:
    """Each claim of the original against this run, with a verdict by the rules of paper_claims.py."""
    input:
        points=rules.aggregate_static.output.points,
        **{"global": rules.aggregate_global.output.table},
        # the figure tables the claims read, under the option the registry names (figures.yaml: claims)
        **{FIGS[f]["claims"]: figure_table(f) for f in FIGURES if "claims" in FIGS[f]},
        calibration=rules.claims_calibration.output.table,
        sums=[sums("tables", "points"), sums("tables", "global"), sums("tables", "claims_calibration")]
        + [s for f in FIGURES if "claims" in FIGS[f] for s in figure_sums(f)],
        # A shell rule: snakemake reruns it on a changed estimator or verdict rule only if the code is an input.
        code=[f"workflow/scripts/{m}.py" for m in ("paper_claims", "paper_stats", "paper_latex", "paper_tsv",
                                                   "paper_rules", "paper_branches", "paper_calibration",
                                                   "paper_calibration_values")],
        rules=CLAIM_RULES,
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
        " && {params.python} {input.code[0]} --points {input.points} --global {input.global}"
        " --cutoffs {input.cutoffs} --rules {input.rules} --calibration {input.calibration} --out-dir {params.out}"
        " && workflow/scripts/sums.sh seal {output.sidecar} {params.sealed}) 2> {log}"


rule paper_table:
    """A workflow table as the paper prints it (results/tables/<name>.tsv -> results/paper/<name>-table.tex)."""
    input:
        table="results/tables/{name}.tsv",
        sums=sums("tables", "{name}"),
        code=[f"workflow/scripts/{m}.py" for m in ("paper_table", "paper_latex", "paper_tsv")],
    output:
        tex="results/paper/{name}-table.tex",
        sidecar=sums("paper", "{name}-table"),
    log:
        "results/logs/paper_table/{name}.log",
    wildcard_constraints:
        name="|".join(PAPER_TABLES),
    params:
        python=PYTHON,
        label=lambda w: PAPER_TABLES[w.name]["label"],
        caption=lambda w: PAPER_TABLES[w.name]["caption"],
        options=lambda w: PAPER_TABLES[w.name]["options"],
    shell:
        "(workflow/scripts/sums.sh check {input.sums}"
        " && {params.python} {input.code[0]} {input.table} {output.tex}"
        " --label {params.label} --caption-macro {params.caption} {params.options}"
        " && workflow/scripts/sums.sh seal {output.sidecar} {output.tex}) 2> {log}"


rule paper_provenance:
    """Profile, sizes, seeds and CPU time of each figure (timings: outside the manifest, like their records)."""
    input:
        records=sorted({r for f in PAPER_PROVENANCE["figures"].values() for r in f["records"]}),
        packings=rules.aggregate_static.output.packings,
        sums=sums("tables", "packings"),
    output:
        tex="results/paper/provenance.tex",
    log:
        "results/logs/paper_provenance.log",
    params:
        spec=json.dumps(PAPER_PROVENANCE, sort_keys=True),
    script:
        "../scripts/paper_provenance.py"


# The sizes the paper quotes (numbers.tex): from the configuration, so they need no table.


rule paper_numbers:
    output:
        tex="results/paper/numbers.tex",
        sidecar=sums("paper", "numbers"),
    log:
        "results/logs/paper_numbers.log",
    params:
        profile=PROFILE,
        sizes=paper_sizes(),
    script:
        "../scripts/paper_numbers.py"
