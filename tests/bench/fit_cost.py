#!/usr/bin/python3
"""Fit the cost model from make bench's cost section: results/timing/bench/cost.tsv (bench_cost.sh) and the
machine record beside it -> the table the workflow reads (workflow/config/cost_model.yaml; cost_model.py).
Generators: CPU seconds per grain at each measured setting, at the section's main N (interpolated log-log by
the reader); Poisson and the analyses: start-up plus seconds per grain, least squares over their sizes;
memory: base plus kB per grain, least squares per family. Provenance without a date: the commit measured,
the machine, its calibration and load. usage: fit_cost.py COST.tsv MACHINE.tsv OUT.yaml"""
import csv
import os
import sys
from collections import defaultdict

import yaml


def line_fit(xs, ys):
    """Least-squares y = a + b x (b >= 0; a single size gives b = 0)."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = max(0.0, sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx) if sxx > 0 else 0.0
    return my - b * mx, b


def sig(x):
    return float(f"{x:.3g}")


def main(cost_tsv, machine_tsv, out):
    with open(cost_tsv, encoding="utf-8") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    with open(machine_tsv, encoding="utf-8") as f:
        machine = {r["key"]: r["value"] for r in csv.DictReader(f, delimiter="\t")}
    if not rows:
        sys.exit(f"granpack fit_cost: no rows in {cost_tsv}")
    main_n = min(int(r["n"]) for r in rows if r["kind"] == "ls_jammed")

    def per_grain(kind, key):
        acc = defaultdict(list)
        for r in rows:
            if r["kind"] == kind and int(r["n"]) == main_n:
                acc[float(r[key])].append(float(r["cpu_s"]) / main_n)
        xs = sorted(acc)
        return xs, [sig(max(sum(acc[x]) / len(acc[x]), 1e-7)) for x in xs]

    cpu = {}
    rates, spg = per_grain("ls_jammed", "param")
    cpu["ls_jammed"] = dict(rates=rates, seconds_per_grain=spg)
    lsa_rates = {float(r["param"]) for r in rows if r["kind"] == "ls_arrested"}
    fractions, spg = per_grain("ls_arrested", "phi")
    cpu["ls_arrested"] = dict(rate=lsa_rates.pop(), fractions=fractions, seconds_per_grain=spg)
    contractions, spg = per_grain("jt", "param")
    cpu["jt"] = dict(contractions=contractions, seconds_per_grain=spg)
    annealed = [r for r in rows if r["kind"] == "jt_annealed"]
    if annealed:
        contractions, spg = per_grain("jt_annealed", "param")
        cpu["jt_annealed"] = dict(initial_fraction=float(annealed[0]["phi"]), contractions=contractions,
                                  seconds_per_grain=spg)
    for kind in ("poisson", "voronoi", "cna"):
        mine = [r for r in rows if r["kind"] == kind]
        a, b = line_fit([int(r["n"]) for r in mine], [float(r["cpu_s"]) for r in mine])
        cpu[kind] = dict(startup_s=sig(max(a, 0.0)), seconds_per_grain=sig(b))
    memory = {}
    family = {"ls_jammed": "ls", "ls_arrested": "ls", "jt": "jt", "jt_annealed": "jt"}
    for fam in ("ls", "jt", "poisson", "voronoi", "cna"):
        mine = [r for r in rows if family.get(r["kind"], r["kind"]) == fam]
        a, b = line_fit([int(r["n"]) for r in mine], [float(r["max_rss_kb"]) for r in mine])
        memory[fam] = dict(base=round(a), per_grain=sig(b))
    loads = [float(r["load_average"]) for r in rows]
    provenance = dict(
        source="make bench, section cost (tests/bench/bench_cost.sh), fitted by tests/bench/fit_cost.py",
        commit=machine.get("commit", "unknown"), host_cpu=machine.get("host_cpu", "unknown"),
        cores=int(machine.get("cores", 0)), calibration_loop=machine.get("calibration_loop", "unknown"),
        load_average_range=f"{min(loads):g}-{max(loads):g}", main_n=main_n, rows=len(rows),
        cpu="user + system seconds of the whole command (GNU time), one seed per setting")
    text = ("# The cost model the workflow reads (workflow/scripts/cost_model.py): written by make bench\n"
            "# (tests/bench/fit_cost.py from results/timing/bench/cost.tsv); refit it, do not edit it.\n"
            + yaml.safe_dump(dict(provenance=provenance, cpu=cpu, memory_kb=memory), sort_keys=False,
                             default_flow_style=None, width=110))
    tmp = f"{out}.tmp.{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, out)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: fit_cost.py COST.tsv MACHINE.tsv OUT.yaml")
    main(*sys.argv[1:])
