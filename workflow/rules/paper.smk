# Stage 5: the paper's numbers (issue 6 builds the paper from them): claims.tsv compares each claim of the
# original paper with its reproduced value; numbers.tex holds one macro per number the paper quotes.


rule paper_numbers:
    input:
        packings="results/tables/packings.tsv",
        points="results/tables/points.tsv",
        **{"global": "results/tables/global.tsv"},
        sums=[sums("tables", t) for t in ("packings", "points", "global")],
    output:
        claims="results/paper/claims.tsv",
        tex="results/paper/numbers.tex",
        sidecar=sums("paper", "numbers"),
    log:
        "results/logs/paper_numbers.log",
    params:
        lines=config["lines"],
        bootstrap=config["bootstrap"],
        profile=PROFILE,
        sizes=paper_sizes(),
    script:
        "../scripts/paper_numbers.py"
