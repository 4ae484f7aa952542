"""make bench's current tables: one per engine, from the section TSVs of the last run of each section.

Usage: /usr/bin/python3 tests/bench/tables.py BENCH_DIR OUT.md
Reads BENCH_DIR/{machine,sections,ls,voronoi,cna,jt,workflow}.tsv (whichever exist), writes BENCH_DIR/summary.tsv
(machine-readable: one row per engine, case and size, with the peer measured in the same run) and OUT.md
(the same as Markdown tables, with the machine, the load and how cost grows with N). Speedup = the peer's
CPU seconds / granpack's for the same work; "not measured" where no peer ran. Standard library only.
"""
import csv
import math
import os
import sys

JT_PEER = "packing-generation (no runner: not run)"
SUMMARY_COLUMNS = ["engine", "case", "n", "cpu_seconds", "rate", "rate_unit", "peer", "peer_cpu_seconds",
                   "speedup", "load_average"]


def read_tsv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f, delimiter="\t"))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def power_law_exponent(points):
    """Least-squares b of cost = a N^b in log-log over (n, cost) pairs; None with fewer than 2 sizes."""
    pts = [(math.log(n), math.log(c)) for n, c in points if n and c and n > 0 and c > 0]
    if len({x for x, _ in pts}) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx


def fmt(x, digits=3):
    if x is None:
        return "not measured"
    if isinstance(x, str):
        return x
    return f"{x:.{digits}g}"


def cell(key, value, peer):
    """A summary.tsv field: peer columns say not_measured where a peer exists but did not run, and stay
    empty where the row has no peer."""
    if value is None:
        return "not_measured" if key in ("peer_cpu_seconds", "speedup") and peer else ""
    return fmt(value, 4) if isinstance(value, float) else value


def row(engine, case, n, cpu, rate, unit, peer="", peer_cpu=None, speedup=None, load=""):
    return {"engine": engine, "case": case, "n": n, "cpu_seconds": cpu, "rate": rate, "rate_unit": unit,
            "peer": peer, "peer_cpu_seconds": peer_cpu, "speedup": speedup, "load_average": load}


def ls_rows(rows):
    out = []
    for r in rows:
        if r["section"] == "rate":
            out.append(row("ls", f"jam G={r['growth_rate']}", int(r["n"]), num(r["cpu_seconds"]),
                           num(r["collisions_per_second"]), "collisions/s", load=r["load_average"]))
    target = next((r for r in rows if r["section"] == "target"), None)
    ref = next((r for r in rows if r["section"] == "reference"), None)
    if target:
        measured = ref is not None and ref["stop_reason"] == "measured"
        ref_cpu = num(ref["cpu_seconds"]) if measured else None
        cpu = num(target["cpu_seconds"])
        out.append(row("ls", f"target jam G={target['growth_rate']}", int(target["n"]), cpu,
                       num(target["collisions_per_second"]), "collisions/s", "Skoge et al. 2006 (REFERENCE_LS)",
                       ref_cpu, ref_cpu / cpu if ref_cpu and cpu else None, target["load_average"]))
        if measured:  # the reference itself: its phi says it made the same jam; it counts events, not collisions
            out.append(row("ls", f"reference code, same jam (phi {float(ref['packing_fraction']):.4f}; ours "
                           f"{float(target['packing_fraction']):.4f})", int(ref["n"]), ref_cpu, num(ref["events_per_second"]),
                           "events/s", load=ref["load_average"]))
    return out


def voronoi_rows(rows):
    out = []
    by_key = {(r["case"], r["n"], r["engine"]): r for r in rows}
    for r in rows:
        if r["engine"] != "granpack":
            continue
        peer = by_key.get((r["case"], r["n"], "voro++"))
        paired = num(r.get("paired_speedup"))
        out.append(row("voronoi", r["case"], int(r["n"]), num(r["cpu_seconds"]), num(r["cells_per_second"]),
                       "cells/s", "voro++ command line" if peer else "", num(peer["cpu_seconds"]) if peer else None,
                       paired if paired is not None else (num(r["ratio_vs_voro"]) if peer else None),
                       r["load_average"]))
    # The Delaunay engine in-process (the clipping engine's independent check): its speed beside voro++'s
    # (a row per size, after the command's rows).
    for r in rows:
        if r["engine"] != "granpack_delaunay":
            continue
        peer = by_key.get((r["case"], r["n"], "voro++"))
        cpu, pcpu = num(r["cpu_seconds"]), num(peer["cpu_seconds"]) if peer else None
        out.append(row("voronoi", f"{r['case']}: Delaunay engine (the check), in-process", int(r["n"]), cpu,
                       num(r["cells_per_second"]), "cells/s", "voro++ command line" if peer else "", pcpu,
                       pcpu / cpu if pcpu and cpu else None, r["load_average"]))
    return out


def cna_rows(rows):
    """The whole command (no peer), and the engine in-process against the obvious method in-process."""
    out = []
    by_key = {(r["case"], r["n"], r["cutoffs"]): r for r in rows}
    for r in rows:
        if r["case"].startswith("cli_"):
            kind = r["case"][4:]
            out.append(row("cna", f"{kind}, {r['cutoffs']} cutoff(s), whole command", int(r["n"]), num(r["seconds"]),
                           num(r["pairs_per_second"]), "pairs/s", load=r["load"]))
        elif r["case"].startswith("engine_"):
            kind = r["case"][7:]
            base = by_key.get((f"baseline_{kind}", r["n"], r["cutoffs"]))
            cpu, bcpu = num(r["seconds"]), num(base["seconds"]) if base else None
            out.append(row("cna", f"{kind}, {r['cutoffs']} cutoff(s), engine", int(r["n"]), cpu,
                           num(r["pairs_per_second"]), "pairs/s", "sorted-list baseline (in-process)" if base else "",
                           bcpu, bcpu / cpu if bcpu and cpu else None, r["load"]))
    return out


def jt_rows(rows):
    out = []
    for r in rows:
        n, cpu, it = int(r["n"]), num(r["seconds"]), num(r["iterations"])
        out.append(row("jt", f"{r['case']} C={r['contraction']} seed {r['seed']}", n, cpu,
                       n * it / cpu if cpu and it else None, "sphere-sweeps/s", JT_PEER, load=r["load"]))
    return out


def workflow_rows(rows):
    """The workflow's cost per job: job.sh against the bare command, the greedy job selector against the ILP
    one (the "peer": snakemake's default); speedup = the peer's CPU per job over ours."""
    out = []
    by = {(r["case"], r["variant"]): r for r in rows}
    r, bare = by.get(("wrapper", "job.sh")), by.get(("wrapper", "bare"))
    if r is not None:
        cpu = num(r["cpu_s"]) - (num(bare["cpu_s"]) if bare else 0.0)  # what job.sh adds to the command
        out.append(row("workflow", "job.sh around a command, over the bare command", int(r["calls"]), cpu,
                       1 / cpu if cpu and cpu > 0 else None, "jobs/CPU s", load=r["load"]))
    r, ilp = by.get(("scheduler", "greedy")), by.get(("scheduler", "ilp"))
    if r is not None:
        cpu, pcpu = num(r["cpu_s"]), num(ilp["cpu_s"]) if ilp else None
        out.append(row("workflow", "snakemake per trivial job, greedy selector", int(r["calls"]), cpu,
                       1 / cpu if cpu else None, "jobs/CPU s", "snakemake's ILP selector", pcpu,
                       pcpu / cpu if pcpu and cpu else None, r["load"]))
    return out


def scaling(rows, engine):
    """Per case: the exponent b of CPU seconds ~ N^b over the sizes measured."""
    cases = {}
    for r in rows:
        if r["engine"] == engine:
            cases.setdefault(r["case"], []).append((r["n"], r["cpu_seconds"]))
    return {c: power_law_exponent(p) for c, p in cases.items() if len({n for n, _ in p}) > 1}


def markdown(machine, sections, tables):
    m = {r["key"]: r["value"] for r in machine}
    lines = ["# Performance tables", "",
             "Generated by `make bench` (tests/bench/run.sh, then tests/bench/tables.py) from the records in",
             "`results/timing/bench/`; do not edit by hand: the next `make bench` rewrites it. The machine-readable",
             "table is `results/timing/bench/summary.tsv`. Times are CPU seconds (user + system) of the whole",
             "command, the least of interleaved repeats where the section repeats; speedup = the peer's CPU",
             "seconds / granpack's on the same input in the same run.", "",
             f"Machine: {m.get('host_cpu', '?')}, {m.get('cores', '?')} cores; calibration loop "
             f"{m.get('calibration_loop', '?')} iterations/s, memory latency {m.get('memory_latency', '?')} ns; "
             f"load average at the start {m.get('load_average', '?')} (the machine was shared).", ""]
    names = {"ls": "Lubachevsky-Stillinger (`granpack generate ls`, in-process run)",
             "voronoi": "Periodic Voronoi (`granpack voronoi`, whole process)",
             "cna": "Common neighbours (`granpack cna`: whole command, and the engine in-process against the obvious method)",
             "jt": "Jodrey-Tory (`granpack generate jt`, whole process)",
             "workflow": "The workflow's own cost per job (`tests/bench/bench_workflow.sh`: CPU s per job; the peer is "
                         "the baseline it is measured against)"}
    sec = {r["section"]: r for r in sections}
    for engine, rows in tables.items():
        if not rows:
            lines += [f"## {names[engine]}", "", f"Not in this record: run `make bench` (section `{engine}` alone: "
                      f"`tests/bench/run.sh build/bin/granpack` with the section name after it).", ""]
            continue
        s = sec.get(engine, {})
        lines += [f"## {names[engine]}", "",
                  f"Run at commit {s.get('commit', '?')}, {s.get('date', '?')}, load average "
                  f"{s.get('load_start', '?')} -> {s.get('load_end', '?')}; settings: {s.get('settings') or 'defaults'}.",
                  "",
                  "| case | N | CPU s | rate | peer | peer CPU s | speedup | load |", "|---|---:|---:|---:|---|---:|---:|---:|"]
        for r in rows:
            rate = f"{fmt(r['rate'])} {r['rate_unit']}" if r["rate"] is not None else "-"
            lines.append(f"| {r['case']} | {r['n']} | {fmt(r['cpu_seconds'])} | {rate} | {r['peer'] or '-'} | "
                         f"{fmt(r['peer_cpu_seconds']) if r['peer'] else '-'} | "
                         f"{fmt(r['speedup']) if r['peer'] else '-'} | {r['load_average']} |")
        exps = scaling(rows, engine)
        if exps:
            lines += ["", "Cost against N (CPU s ~ N^b, least squares over the sizes above): " +
                      "; ".join(f"{c}: b = {fmt(b)}" for c, b in sorted(exps.items()) if b is not None) + "."]
        lines.append("")
    return "\n".join(lines)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: tables.py BENCH_DIR OUT.md\n")
        return 2
    d, out_md = argv[1], argv[2]
    tables = {"ls": ls_rows(read_tsv(os.path.join(d, "ls.tsv"))),
              "voronoi": voronoi_rows(read_tsv(os.path.join(d, "voronoi.tsv"))),
              "cna": cna_rows(read_tsv(os.path.join(d, "cna.tsv"))),
              "jt": jt_rows(read_tsv(os.path.join(d, "jt.tsv"))),
              "workflow": workflow_rows(read_tsv(os.path.join(d, "workflow.tsv")))}
    with open(os.path.join(d, "summary.tsv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, SUMMARY_COLUMNS, delimiter="\t", lineterminator="\n")
        w.writeheader()
        for rows in tables.values():
            for r in rows:
                w.writerow({k: cell(k, r[k], r["peer"]) for k in SUMMARY_COLUMNS})
    os.replace(os.path.join(d, "summary.tsv.tmp"), os.path.join(d, "summary.tsv"))
    text = markdown(read_tsv(os.path.join(d, "machine.tsv")), read_tsv(os.path.join(d, "sections.tsv")), tables)
    with open(out_md + ".tmp", "w") as f:
        f.write(text)
    os.replace(out_md + ".tmp", out_md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
