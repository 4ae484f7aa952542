#!/usr/bin/python3
"""The SLURM limits against what a finished run's jobs used: for every job kind the cost model sizes, the
memory and time each job would request (cost_model.py, with the margins of workflow/config/config.yaml)
over what it used, from the run's own records (results/timing/rusage/: the command's CPU seconds and peak
resident memory) plus snakemake's own start inside a SLURM job (--overhead-s, --overhead-mb, measured).
Every ratio must lie in [1, 10]: 1 so that no job is killed, 10 so that no limit wastes a cluster's queue.
Also prints each kind's predicted against measured CPU time (docs/cluster.md). Exit 1 if any kind fails.
usage: check_limits.py RESULTS [--overhead-s S] [--overhead-mb MB] [--config workflow/config/config.yaml]"""
import argparse
import os
import sys
from collections import defaultdict

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cost_model  # noqa: E402


def job_kind(rel):
    """(kind label, cost-model kind, n, param, phi) of a rusage record's path, or None if not modelled."""
    parts = rel.split("/")
    if parts[0] in ("voronoi", "cna"):
        job = cost_model.job_of("/".join(parts[1:]))
        return (parts[0], parts[0], job[1], None, None) if job else None
    if parts[0] == "stability" and parts[1] in ("ls", "jt"):
        n = int(parts[2][1:])
        param = float(parts[3][1:]) if parts[1] == "ls" else float(parts[3][1:])
        return (f"stability {parts[1]}", parts[1], n, param, None)
    job = cost_model.job_of(rel)
    if not job:
        return None
    kind, n, param, phi = job
    label = {"ls": "generate ls", "lsa": "generate ls (arrested)", "poisson": "generate poisson",
             "jt": "generate jt (annealed)" if phi is not None else "generate jt"}[kind]
    return label, kind, n, param, phi


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("--config", default="workflow/config/config.yaml")
    ap.add_argument("--overhead-s", type=float, default=10.0, help="snakemake's wall seconds in a job")
    ap.add_argument("--overhead-mb", type=float, default=80.0, help="snakemake's resident MB in a job")
    a = ap.parse_args()
    with open(a.config, encoding="utf-8") as f:
        model = cost_model.load(yaml.safe_load(f)["cost"])
    base = os.path.join(a.results, "timing", "rusage")
    kinds = defaultdict(list)
    for d, _, names in os.walk(base):
        for name in names:
            rel = os.path.relpath(os.path.join(d, name), base)[:-4]
            k = job_kind(rel)
            if k is None:
                continue
            with open(os.path.join(d, name), encoding="utf-8") as f:
                wall, user, system, rss = f.read().split("\n")[1].split("\t")
            label, kind, n, param, phi = k
            cpu = float(user) + float(system)
            req_s = 60 * cost_model.runtime_min(model, kind, n, param, phi)
            req_mb = cost_model.memory_mb(model, kind, n)
            kinds[label].append(dict(cpu=cpu, wall=float(wall), mb=int(rss) / 1024,
                                     pred=cost_model.cpu_seconds(model, kind, n, param, phi),
                                     time_ratio=req_s / (cpu + a.overhead_s),
                                     mem_ratio=req_mb / (int(rss) / 1024 + a.overhead_mb)))
    if not kinds:
        sys.exit(f"granpack check_limits: no rusage records under {base}")
    # Per job, predicted/measured only where GNU time's 0.01 s resolution is under 2% of the measurement.
    print("kind\tjobs\tcpu_measured_s\tcpu_predicted_s\tpredicted/measured\tper_job_min\tper_job_max"
          "\ttime_ratio_min\ttime_ratio_max\tmem_ratio_min\tmem_ratio_max\tverdict")
    failed = []
    for label in sorted(kinds):
        js = kinds[label]
        meas, pred = sum(j["cpu"] for j in js), sum(j["pred"] for j in js)
        t = [j["time_ratio"] for j in js]
        m = [j["mem_ratio"] for j in js]
        per = [j["pred"] / j["cpu"] for j in js if j["cpu"] >= 0.5] or [float("nan")]
        ok = 1 <= min(t) and max(t) <= 10 and 1 <= min(m) and max(m) <= 10
        failed += [] if ok else [label]
        print(f"{label}\t{len(js)}\t{meas:.1f}\t{pred:.1f}\t{pred / meas if meas > 0 else float('nan'):.2f}"
              f"\t{min(per):.2f}\t{max(per):.2f}"
              f"\t{min(t):.2f}\t{max(t):.2f}\t{min(m):.2f}\t{max(m):.2f}\t{'ok' if ok else 'FAIL'}")
    if failed:
        print(f"check_limits: requested/used outside [1, 10] for: {', '.join(failed)}", file=sys.stderr)
        sys.exit(1)
    print(f"check_limits: every job kind requests between 1 and 10 times what it used", file=sys.stderr)


if __name__ == "__main__":
    main()
