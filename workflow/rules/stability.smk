# Where each method fails, as workflow jobs (the stability table and figure): Voronoi cells of a jittered
# FCC lattice by granpack and by Debian's voro++, LS stopped at increasing pressure up to and past 1e12,
# JT at contraction rates up to far too fast. A failing command is a result here (job.sh --allow-failure):
# its exit status and message go into the table.


rule fcc_lattice:
    output:
        txt="results/stability/fcc/c{cells}/eps{eps}.txt",
        side="results/stability/fcc/c{cells}/eps{eps}.side",
        sums="results/sha256/stability/fcc/c{cells}/eps{eps}.sha256",
    log:
        "results/logs/stability/fcc/c{cells}/eps{eps}.log",
    wildcard_constraints:
        **WILDCARDS,
    params:
        cells=lambda w: int(w.cells),
        eps=lambda w: float(w.eps),
        seed=ST["fcc"]["seed"],
    script:
        "../scripts/lattice.py"


rule fcc_import:
    input:
        granpack=GRANPACK,
        txt=rules.fcc_lattice.output.txt,
        side=rules.fcc_lattice.output.side,
        sums=rules.fcc_lattice.output.sums,
    output:
        h5="results/packings/fcc/c{cells}/eps{eps}.h5",
        json="results/packings/fcc/c{cells}/eps{eps}.json",
        sums="results/sha256/packings/fcc/c{cells}/eps{eps}.sha256",
    log:
        "results/logs/packings/fcc/c{cells}/eps{eps}.log",
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
    shell:
        "{params.job} --check {input.sums} --stdout {output.json} --seal {output.sums} --sealed {output.h5}"
        " --sealed {output.json} -- {input.granpack} import {input.txt} --periodic \"$(cat {input.side})\""
        " --out {output.h5} --json 2> {log}"


rule fcc_voropp:
    """Debian's voro++ command line on the same points: periodic, output in input order (-o)."""
    input:
        txt=rules.fcc_lattice.output.txt,
        side=rules.fcc_lattice.output.side,
        sums=rules.fcc_lattice.output.sums,
    output:
        vol="results/stability/fcc/c{cells}/eps{eps}.voropp.txt",
        sums="results/sha256/stability/fcc/c{cells}/eps{eps}.voropp.sha256",
        rusage="results/timing/rusage/stability/fcc/c{cells}/eps{eps}.voropp.tsv",
    log:
        "results/logs/stability/fcc/c{cells}/eps{eps}.voropp.log",
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        voropp="workflow/scripts/voropp.sh",
    shell:
        "{params.job} --check {input.sums} --rusage {output.rusage} --seal {output.sums} --sealed {output.vol} --"
        " {params.voropp} {input.txt} \"$(cat {input.side})\" {output.vol} 2> {log}"


rule volumes_text:
    """Per-cell Voronoi volumes as text (h5dump), for the stability count and the distribution figure."""
    input:
        volumes=rules.voronoi.output.volumes,
        sums=rules.voronoi.output.sums,
    output:
        txt="results/analysis/{stem}.volumes.txt",
        sums="results/sha256/volumes/{stem}.sha256",
    log:
        "results/logs/volumes/{stem}.log",
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        dump="workflow/scripts/h5volumes.sh",
        dataset=VOLUMES_DATASET,
    shell:
        "{params.job} --check {input.sums} --seal {output.sums} --sealed {output.txt} --"
        " {params.dump} {input.volumes} {params.dataset} {output.txt} 2> {log}"


rule fcc_voronoi:
    """granpack voronoi on the jittered lattice; a failure is a stability result (its message is kept)."""
    input:
        granpack=GRANPACK,
        h5=rules.fcc_import.output.h5,
        sums=rules.fcc_import.output.sums,
    output:
        json="results/stability/fcc/c{cells}/eps{eps}.voronoi.json",
        status="results/stability/fcc/c{cells}/eps{eps}.voronoi_status.json",
        txt="results/stability/fcc/c{cells}/eps{eps}.volumes.txt",
        sums="results/sha256/stability/fcc/c{cells}/eps{eps}.voronoi.sha256",
        timing="results/timing/stability/fcc/c{cells}/eps{eps}.voronoi.json",
        rusage="results/timing/rusage/stability/fcc/c{cells}/eps{eps}.voronoi.tsv",
    log:
        "results/logs/stability/fcc/c{cells}/eps{eps}.voronoi.log",
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        dump="workflow/scripts/h5volumes.sh",
        seal="workflow/scripts/sums.sh",
        dataset=VOLUMES_DATASET,
        h5=lambda w: f"results/stability/fcc/c{w.cells}/eps{w.eps}.volumes.h5",
    shell:
        "(rm -f {params.h5}"
        " && {params.job} --check {input.sums} --allow-failure {output.status} --stdout {output.json}"
        " --timing {output.timing} --rusage {output.rusage} --"
        " {input.granpack} voronoi {input.h5} --out {params.h5} --json --timing {output.timing}"
        " && if [ -e {params.h5} ]; then {params.dump} {params.h5} {params.dataset} {output.txt};"
        " else : > {output.txt}; fi"
        " && {params.seal} seal {output.sums} {output.json} {output.status} {output.txt}"
        " $(test -e {params.h5} && echo {params.h5})) 2> {log}"


rule stability_ls:
    """LS at a given --max-pressure: density, closest pair, pressure reached, or how it failed."""
    input:
        granpack=GRANPACK,
    output:
        json="results/stability/ls/n{n}/g{g}/p{p}.json",
        status="results/stability/ls/n{n}/g{g}/p{p}.status.json",
        info="results/stability/ls/n{n}/g{g}/p{p}.info.json",
        info_status="results/stability/ls/n{n}/g{g}/p{p}.info_status.json",
        sums="results/sha256/stability/ls/n{n}/g{g}/p{p}.sha256",
        rusage="results/timing/rusage/stability/ls/n{n}/g{g}/p{p}.tsv",
        timing="results/timing/stability/ls/n{n}/g{g}/p{p}.json",
    log:
        "results/logs/stability/ls/n{n}/g{g}/p{p}.log",
    benchmark:
        "results/timing/benchmarks/stability/ls/n{n}/g{g}/p{p}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=lambda w: seed(f"stability/ls/n{w.n}/g{w.g}"),  # one trajectory, stopped at each pressure
        h5=lambda w: f"results/stability/ls/n{w.n}/g{w.g}/p{w.p}.h5",
    resources:
        mem_mb=lambda w: memory_mb("ls", int(w.n)),
        runtime=lambda w: runtime_min("ls", int(w.n), float(w.g)),
    shell:
        "(rm -f {params.h5}"
        " && {params.job} --allow-failure {output.status} --stdout {output.json} --timing {output.timing}"
        " --rusage {output.rusage} -- {input.granpack} generate ls --n {wildcards.n} --seed {params.seed} --growth-rate {wildcards.g}"
        " --max-pressure {wildcards.p} --out {params.h5} --json --timing {output.timing}"
        " && {params.job} --allow-failure {output.info_status} --stdout {output.info}"
        " --seal {output.sums} --sealed {params.h5} --sealed {output.json} --sealed {output.status}"
        " --sealed {output.info} --sealed {output.info_status} --"
        " {input.granpack} info {params.h5} --json) 2> {log}"


rule stability_jt:
    """JT at a given contraction rate: final density and whether it contracted, or how it failed."""
    input:
        granpack=GRANPACK,
    output:
        json="results/stability/jt/n{n}/c{c}.json",
        status="results/stability/jt/n{n}/c{c}.status.json",
        sums="results/sha256/stability/jt/n{n}/c{c}.sha256",
        rusage="results/timing/rusage/stability/jt/n{n}/c{c}.tsv",
        timing="results/timing/stability/jt/n{n}/c{c}.json",
    log:
        "results/logs/stability/jt/n{n}/c{c}.log",
    benchmark:
        "results/timing/benchmarks/stability/jt/n{n}/c{c}.tsv"
    wildcard_constraints:
        **WILDCARDS,
    params:
        job=JOB,
        seed=lambda w: seed(f"stability/jt/n{w.n}/c{w.c}"),
        h5=lambda w: f"results/stability/jt/n{w.n}/c{w.c}.h5",
    resources:
        mem_mb=lambda w: memory_mb("jt", int(w.n)),
        runtime=lambda w: runtime_min("jt", int(w.n), float(w.c)),
    shell:
        "(rm -f {params.h5}"
        " && {params.job} --allow-failure {output.status} --stdout {output.json} --timing {output.timing}"
        " --rusage {output.rusage} --seal {output.sums} --sealed {params.h5} --sealed {output.json} --sealed {output.status} --"
        " {input.granpack} generate jt --n {wildcards.n} --seed {params.seed} --contraction {wildcards.c}"
        " --out {params.h5} --json --timing {output.timing}) 2> {log}"


rule aggregate_stability:
    input:
        fcc_volumes=[f"results/stability/{s}.volumes.txt" for s in fcc_stems()],
        fcc_voropp=[f"results/stability/{s}.voropp.txt" for s in fcc_stems()],
        ls=[f"results/stability/{s}.json" for s in stability_ls_stems()],
        jt=[f"results/stability/{s}.json" for s in stability_jt_stems()],
        points=rules.aggregate_static.output.points,
        packings=rules.aggregate_static.output.packings,
        sums=stability_sums(),
    output:
        table="results/tables/stability.tsv",
        fig=figure_of("aggregate_stability")["table"],
        sidecars=[sums("tables", "stability")] + figure_sums(figure_of("aggregate_stability")["id"]),
    log:
        "results/logs/aggregate_stability.log",
    params:
        fcc=ST["fcc"],
        fcc_stems=fcc_stems(),
        ls=[dict(stem=s, pressure=p) for s, p in zip(stability_ls_stems(), ST["ls_pressure"]["pressures"])],
        jt=[dict(stem=s, contraction=c) for s, c in zip(stability_jt_stems(), ST["jt_contraction"]["contractions"])],
        ls_rate=ST["ls_pressure"]["rate"],
        profile=PROFILE,
    script:
        "../scripts/aggregate_stability.py"
