#!/usr/bin/python3
"""What made each figure, for the paper: results/paper/provenance.tex.

For every figure: the profile, the packings behind it (how many, their sizes, the experiments among them), how
their seeds were chosen, and the CPU time (user + system, GNU time) of the granpack jobs that made and analysed
them, summed from the workflow's own timing records (results/timing/rusage/). A packing shared by several
figures counts in each. Also the run's totals and the parameter lists the methods section quotes, formatted for
LaTeX. Timings are not results: this file is outside the manifest, like the records it sums.

Run by the paper_provenance rule (a `script:` directive: the spec comes from the workflow's configuration), or
standalone for tests:  paper_provenance.py SPEC.json OUT.tex  with the same spec as JSON.
Spec: {"profile", "seed", "lists": {key: [numbers]}, "values": {key: text},
       "figures": {id: {"stems": [...], "records": [...], "experiments": [labels], "seeds": text}},
       "packings": results/tables/packings.tsv, "packings_sums": its sha256 sidecar}
(the packings table gives Finney's sample: its grains, interior grains and closest pair, finney/...).
"""
import hashlib
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import identity  # noqa: E402
import paper_latex as tex  # noqa: E402
from paper_tsv import TableError, die, read_table  # noqa: E402


def cpu_seconds(record):
    """user + system seconds of one GNU time record (a TSV: wall_s user_s sys_s max_rss_kb)."""
    rows = read_table(record, ("user_s", "sys_s"), ("user_s", "sys_s"))
    if len(rows) != 1 or rows[0]["user_s"] is None or rows[0]["sys_s"] is None:
        raise TableError(f"{record}: not one complete timing record")
    return rows[0]["user_s"] + rows[0]["sys_s"]


def duration(seconds):
    """CPU time for the text: seconds, minutes or hours, two or three significant digits."""
    if seconds < 100:
        return f"{tex.number(seconds, significant=2)}\\,s"
    if seconds < 6000:
        return f"{tex.number(seconds / 60, significant=2)}\\,min"
    return f"{tex.number(seconds / 3600, significant=3)}\\,h"


def grains(stem):
    """N of a generated packing from its name, None for experiments and lattices (described apart)."""
    n = identity.parse(stem).get("n")
    return None if n is None else int(n)


def number_list(values, show=lambda v: tex.scientific(v, significant=3)):
    """A list of numbers for the text: all of them up to five, else the first two, dots and the last."""
    shown = [show(v) for v in values]
    if len(shown) > 5:
        shown = shown[:2] + ["\\ldots"] + shown[-1:]
    return ",\\ ".join(shown)


def count_list(values):
    """Numbers of grains for the text: integers as they are, 10^4 and up with a power of ten."""
    return number_list(values, lambda n: str(n) if n < 10000 else tex.scientific(n, significant=3))


def sizes_text(stems, experiments):
    ns = sorted({n for n in map(grains, stems) if n is not None})
    parts = []
    if ns:
        parts.append(f"$N={count_list(ns)}$")
    parts += [tex.escape(e) for e in experiments]
    count = f"{len(stems)} packing{'s' if len(stems) != 1 else ''}"
    return f"{count} ({'; '.join(parts)})" if parts else count


def check_sidecar(sidecar):
    """Rehash the files a sha256 sidecar lists (the workflow's rule: never read an unchecked intermediate)."""
    with open(sidecar, encoding="utf-8") as f:
        for line in f:
            digest, _, path = line.rstrip("\n").partition("  ")
            with open(path, "rb") as g:
                if hashlib.sha256(g.read()).hexdigest() != digest:
                    raise TableError(f"{path}: MISMATCH against {sidecar} (changed after it was made)")


def sample_facts(packings, sample):
    """An experimental sample as the methods describe it: its grains, the interior grains that get a Voronoi
    cell, and its largest apparent overlap (1 - closest pair, per cent of d); n/a when it is missing."""
    rows = [r for r in read_table(packings, ("series", "point", "n", "cells", "min_distance"), ("min_distance",))
            if r["series"] == "experiment" and r["point"] == sample]
    if not rows:
        return {"grains": "n/a", "interior": "n/a", "overlap_percent": "n/a"}
    r = rows[0]
    overlap = "n/a" if r["min_distance"] is None else tex.number(100 * max(0.0, 1 - r["min_distance"]), 1)
    return {"grains": r["n"], "interior": r["cells"], "overlap_percent": overlap}


def build(spec):
    m = tex.Macros("workflow/scripts/paper_provenance.py")
    check_sidecar(spec["packings_sums"])
    for key, value in sample_facts(spec["packings"], "finney1970").items():
        m.set(f"finney/{key}", value)
    m.set("run/profile", tex.escape(spec["profile"]))
    m.set("seed", spec["seed"])
    for key, values in spec["lists"].items():
        m.set(key, number_list(values))
    for key, value in spec["values"].items():
        m.set(key, value)
    cpu = {}
    all_stems = set()
    for fig, f in spec["figures"].items():
        total = sum(cpu.setdefault(r, cpu_seconds(r)) for r in f["records"])
        all_stems.update(f["stems"])
        m.set(f"fig/{fig}/profile", tex.escape(spec["profile"]))
        m.set(f"fig/{fig}/sizes", sizes_text(f["stems"], f.get("experiments", [])))
        m.set(f"fig/{fig}/seeds", f.get("seeds", f"from base seed {spec['seed']} and each packing's name"))
        m.set(f"fig/{fig}/cpu", duration(total))
    m.set("run/cpu", duration(sum(cpu.values())))
    m.set("run/packings", len(all_stems))
    return m


def main():
    sm = globals().get("snakemake")
    if sm is not None:
        spec, out = json.loads(sm.params.spec), sm.output.tex
        spec.update(packings=sm.input.packings, packings_sums=sm.input.sums)
        if sm.log:
            sys.stderr = open(sm.log[0], "w", encoding="utf-8")
    elif len(sys.argv) == 3:
        with open(sys.argv[1], encoding="utf-8") as f:
            spec = json.load(f)
        out = sys.argv[2]
    else:
        die("usage: paper_provenance.py SPEC.json OUT.tex (or as a snakemake script)")
    try:
        macros = build(spec)
    except TableError as e:
        die(str(e))
    macros.write(out)


if __name__ == "__main__":
    main()
