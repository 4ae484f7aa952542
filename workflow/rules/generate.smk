# Stage 1: packings. Every packing is results/packings/<kind>/<identity>.h5 with the deterministic part of
# its maker's JSON beside it (.json) and one sidecar of both (results/sha256/packings/...); the maker's
# timings go to results/timing/. Seeds come from the identity (naming.smk: seed), so the same packing is
# made once whichever figure needs it.


rule generate_ls:
    """Jammed LS packing: grown at rate G until the reduced pressure exceeds 1e12."""
    input:
        granpack=GRANPACK,
    output:
        h5="results/packings/ls/n{n}/g{g}/r{rep}.h5",
        json="results/packings/ls/n{n}/g{g}/r{rep}.json",
        sums="results/sha256/packings/ls/n{n}/g{g}/r{rep}.sha256",
        timing="results/timing/generate/ls/n{n}/g{g}/r{rep}.json",
        rusage="results/timing/rusage/ls/n{n}/g{g}/r{rep}.tsv",
    log:
        "results/logs/packings/ls/n{n}/g{g}/r{rep}.log",
    benchmark:
        "results/timing/benchmarks/packings/ls/n{n}/g{g}/r{rep}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=packing_seed,
    resources:
        mem_mb=lambda w: memory_mb("ls", int(w.n)),
        runtime=lambda w: runtime_min("ls", int(w.n), float(w.g)),
    shell:
        "{params.job} --stdout {output.json} --timing {output.timing} --rusage {output.rusage}"
        " --seal {output.sums} --sealed {output.h5} --sealed {output.json} --"
        " {input.granpack} generate ls --n {wildcards.n} --seed {params.seed} --growth-rate {wildcards.g}"
        " --out {output.h5} --json --timing {output.timing} 2> {log}"


rule generate_ls_arrested:
    """Arrested LS packing: grown at rate G and stopped when the packing fraction reaches phi."""
    input:
        granpack=GRANPACK,
    output:
        h5="results/packings/lsa/n{n}/g{g}/phi{phi}/r{rep}.h5",
        json="results/packings/lsa/n{n}/g{g}/phi{phi}/r{rep}.json",
        sums="results/sha256/packings/lsa/n{n}/g{g}/phi{phi}/r{rep}.sha256",
        timing="results/timing/generate/lsa/n{n}/g{g}/phi{phi}/r{rep}.json",
        rusage="results/timing/rusage/lsa/n{n}/g{g}/phi{phi}/r{rep}.tsv",
    log:
        "results/logs/packings/lsa/n{n}/g{g}/phi{phi}/r{rep}.log",
    benchmark:
        "results/timing/benchmarks/packings/lsa/n{n}/g{g}/phi{phi}/r{rep}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=packing_seed,
    resources:
        mem_mb=lambda w: memory_mb("ls", int(w.n)),
        runtime=lambda w: runtime_min("lsa", int(w.n), float(w.g), float(w.phi)),
    shell:
        "{params.job} --stdout {output.json} --timing {output.timing} --rusage {output.rusage}"
        " --seal {output.sums} --sealed {output.h5} --sealed {output.json} --"
        " {input.granpack} generate ls --n {wildcards.n} --seed {params.seed} --growth-rate {wildcards.g}"
        " --target-fraction {wildcards.phi} --out {output.h5} --json --timing {output.timing} 2> {log}"


rule generate_jt:
    """Modified Jodrey-Tory packing at contraction rate C."""
    input:
        granpack=GRANPACK,
    output:
        h5="results/packings/jt/n{n}/c{c}/r{rep}.h5",
        json="results/packings/jt/n{n}/c{c}/r{rep}.json",
        sums="results/sha256/packings/jt/n{n}/c{c}/r{rep}.sha256",
        timing="results/timing/generate/jt/n{n}/c{c}/r{rep}.json",
        rusage="results/timing/rusage/jt/n{n}/c{c}/r{rep}.tsv",
    log:
        "results/logs/packings/jt/n{n}/c{c}/r{rep}.log",
    benchmark:
        "results/timing/benchmarks/packings/jt/n{n}/c{c}/r{rep}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=packing_seed,
    resources:
        mem_mb=lambda w: memory_mb("jt", int(w.n)),
        runtime=lambda w: runtime_min("jt", int(w.n), float(w.c)),
    shell:
        "{params.job} --stdout {output.json} --timing {output.timing} --rusage {output.rusage}"
        " --seal {output.sums} --sealed {output.h5} --sealed {output.json} --"
        " {input.granpack} generate jt --n {wildcards.n} --seed {params.seed} --contraction {wildcards.c}"
        " --out {output.h5} --json --timing {output.timing} 2> {log}"


rule generate_jt_annealed:
    """Modified Jodrey-Tory packing at contraction rate C from the initial nominal fraction f (above the
    generator's 0.74): longer in the overjammed phase, where the pack anneals and crystallites form."""
    input:
        granpack=GRANPACK,
    output:
        h5="results/packings/jt/n{n}/f{phi}/c{c}/r{rep}.h5",
        json="results/packings/jt/n{n}/f{phi}/c{c}/r{rep}.json",
        sums="results/sha256/packings/jt/n{n}/f{phi}/c{c}/r{rep}.sha256",
        timing="results/timing/generate/jt/n{n}/f{phi}/c{c}/r{rep}.json",
        rusage="results/timing/rusage/jt/n{n}/f{phi}/c{c}/r{rep}.tsv",
    log:
        "results/logs/packings/jt/n{n}/f{phi}/c{c}/r{rep}.log",
    benchmark:
        "results/timing/benchmarks/packings/jt/n{n}/f{phi}/c{c}/r{rep}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=packing_seed,
    resources:
        mem_mb=lambda w: memory_mb("jt", int(w.n)),
        runtime=lambda w: runtime_min("jt", int(w.n), float(w.c), float(w.phi)),
    shell:
        "{params.job} --stdout {output.json} --timing {output.timing} --rusage {output.rusage}"
        " --seal {output.sums} --sealed {output.h5} --sealed {output.json} --"
        " {input.granpack} generate jt --n {wildcards.n} --seed {params.seed} --contraction {wildcards.c}"
        " --initial-fraction {wildcards.phi} --out {output.h5} --json --timing {output.timing} 2> {log}"


rule generate_poisson:
    """Poisson points: the rho -> 0 limit of k (Gilbert 1962: 5.586)."""
    input:
        granpack=GRANPACK,
    output:
        h5="results/packings/poisson/n{n}/r{rep}.h5",
        json="results/packings/poisson/n{n}/r{rep}.json",
        sums="results/sha256/packings/poisson/n{n}/r{rep}.sha256",
        timing="results/timing/generate/poisson/n{n}/r{rep}.json",
        rusage="results/timing/rusage/poisson/n{n}/r{rep}.tsv",
    log:
        "results/logs/packings/poisson/n{n}/r{rep}.log",
    benchmark:
        "results/timing/benchmarks/packings/poisson/n{n}/r{rep}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=packing_seed,
    resources:
        mem_mb=lambda w: memory_mb("poisson", int(w.n)),
        runtime=lambda w: runtime_min("poisson", int(w.n)),
    shell:
        "{params.job} --stdout {output.json} --timing {output.timing} --rusage {output.rusage}"
        " --seal {output.sums} --sealed {output.h5} --sealed {output.json} --"
        " {input.granpack} generate poisson --n {wildcards.n} --seed {params.seed} --out {output.h5} --json"
        " --timing {output.timing} 2> {log}"


rule import_experiment:
    """An experimental sample: its file is checked against the configured sha256 (and its SHA256SUMS)
    before granpack reads it."""
    input:
        granpack=GRANPACK,
        source=lambda w: EXPERIMENTS[w.name]["path"],
    output:
        h5="results/packings/exp/{name}.h5",
        json="results/packings/exp/{name}.json",
        sums="results/sha256/packings/exp/{name}.sha256",
        rusage="results/timing/rusage/exp/{name}.tsv",
    log:
        "results/logs/packings/exp/{name}.log",
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        check="workflow/scripts/check_source.sh",
        sha256=lambda w: EXPERIMENTS[w.name]["sha256"] or "unknown",
        sumsfile=lambda w: EXPERIMENTS[w.name].get("sums", ""),
        geometry=lambda w: import_options(EXPERIMENTS[w.name]),
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "({params.check} {input.source} {params.sha256} {params.sumsfile}"
        " && {params.job} --stdout {output.json} --rusage {output.rusage}"
        " --seal {output.sums} --sealed {output.h5} --sealed {output.json} --"
        " {input.granpack} import {input.source} {params.geometry} --out {output.h5} --json) 2> {log}"
