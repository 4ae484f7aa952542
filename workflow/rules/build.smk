# Stage 0: the executable. A clean clone has no build/: this configures and builds granpack (Release), and
# rebuilds it when a source changes; every job that runs granpack takes the binary as an input, so results
# made by older code are remade.


rule build_granpack:
    input:
        sources=granpack_sources(),
    output:
        GRANPACK,
    log:
        "results/logs/build_granpack.log",
    params:
        build=lambda w, output: str(Path(output[0]).parents[1]),
    threads: 2
    resources:
        # A cold build is 2.5 min on 2 idle cores and ~1 GB per compiler; a loaded node may take 10x.
        mem_mb=4000,
        runtime=60,
    shell:
        "(cmake -S . -B {params.build} -DCMAKE_BUILD_TYPE=Release"
        " && cmake --build {params.build} --target granpack -j {threads}"
        " && touch {output}) > {log} 2>&1"
