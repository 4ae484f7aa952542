# Stage 2: per-packing analyses. Each reads one packing (after checking its sidecar) and writes the
# deterministic JSON of one granpack subcommand beside a sidecar of its own; timings go to results/timing/.
# Bounded samples (experiments) get the margin rule; periodic packings need none.


rule voronoi:
    """Voronoi volumes: sigma_v, k (moment and ML), chi, local packing fraction (granpack voronoi)."""
    input:
        granpack=GRANPACK,
        h5="results/packings/{stem}.h5",
        sums="results/sha256/packings/{stem}.sha256",
    output:
        json="results/analysis/{stem}.voronoi.json",
        volumes="results/analysis/{stem}.volumes.h5",
        sums="results/sha256/voronoi/{stem}.sha256",
        timing="results/timing/voronoi/{stem}.json",
        rusage="results/timing/rusage/voronoi/{stem}.tsv",
    log:
        "results/logs/voronoi/{stem}.log",
    benchmark:
        "results/timing/benchmarks/voronoi/{stem}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        margin=lambda w: margin_option(w.stem),
    resources:
        mem_mb=lambda w: memory_mb("voronoi", grains(w.stem)),
        runtime=lambda w: runtime_min("voronoi", grains(w.stem)),
    shell:
        "{params.job} --check {input.sums} --stdout {output.json} --timing {output.timing}"
        " --rusage {output.rusage} --seal {output.sums} --sealed {output.json} --sealed {output.volumes} --"
        " {input.granpack} voronoi {input.h5} {params.margin} --out {output.volumes} --json --timing {output.timing} 2> {log}"


rule cna:
    """Common neighbours at every cutoff of the sweep (1.05..1.4 d, the paper's 1.255 among them), in one
    pass: p(q), Delta (granpack cna)."""
    input:
        granpack=GRANPACK,
        h5="results/packings/{stem}.h5",
        sums="results/sha256/packings/{stem}.sha256",
    output:
        json="results/analysis/{stem}.cna.json",
        sums="results/sha256/cna/{stem}.sha256",
        timing="results/timing/cna/{stem}.json",
        rusage="results/timing/rusage/cna/{stem}.tsv",
    log:
        "results/logs/cna/{stem}.log",
    benchmark:
        "results/timing/benchmarks/cna/{stem}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        cutoffs=",".join(fmt(c) for c in cna_cutoffs()),
        margin=lambda w: margin_option(w.stem),
    resources:
        mem_mb=lambda w: memory_mb("cna", grains(w.stem)),
        runtime=lambda w: runtime_min("cna", grains(w.stem)),
    shell:
        "{params.job} --check {input.sums} --stdout {output.json} --timing {output.timing}"
        " --rusage {output.rusage} --seal {output.sums} --sealed {output.json} --"
        " {input.granpack} cna {input.h5} --cutoff {params.cutoffs} {params.margin} --json --timing {output.timing} 2> {log}"

