"""The speed-against-accuracy chart: for each choice the workflow makes, the CPU time spent against the
error it leaves, from this workflow's own timing records (GNU time around each granpack job: exact CPU
seconds; snakemake's benchmark: files give the wall time).
Choices: the growth rate of arrested packings (k at one fraction), the number of grains N of a static
packing (k of jammed packings at one rate), the estimator of k (moment or maximum likelihood, same
packings), and the number of independent runs M of a global-fluctuation point (sigma_v(N)/sqrt(N)).
Error of a setting = its standard error (bootstrap over its replicates) + |its bias|, the bias being the
difference from the reference setting (slowest rate, largest N, the moment k at the largest N, all M
runs), both relative to the reference value. Each profile's operating point is placed at its own
replicate count when this run measured its setting. Writes its figure's table (workflow/config/figures.yaml; timings:
outside the manifest). Run by the aggregate_speed rule."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import identity  # noqa: E402
import wf  # noqa: E402


def rusage_cpu(path):
    rows = wf.read_tsv(path)
    return wf.to_float(rows[0]["user_s"]) + wf.to_float(rows[0]["sys_s"])


def bench_wall(path):
    if not os.path.isfile(path):
        return wf.NAN
    rows = wf.read_tsv(path)  # snakemake's benchmark record: its first column, s, is the wall time
    return wf.to_float(rows[0]["s"]) if rows else wf.NAN


def sigma_over_sqrt_n(vtots, n):
    return wf.std(vtots) / math.sqrt(n)


def main(sm):
    boot, vmin = sm.params.bootstrap, sm.params.vmin
    wf.check(sm.input.sums)
    measured = []
    for s in sm.params.sets:
        cpu, wall, values = [], [], []
        for stem in s["stems"]:
            c = rusage_cpu(f"results/timing/rusage/{stem}.tsv")
            w = bench_wall(f"results/timing/benchmarks/packings/{stem}.tsv")
            if s["choice"] == "runs":
                n = identity.grains(stem)
                phi = float(wf.read_json(f"results/packings/{stem}.json")["packing_fraction"])
                values.append(n * math.pi / 6 / phi)
            else:
                c += rusage_cpu(f"results/timing/rusage/voronoi/{stem}.tsv")
                w += bench_wall(f"results/timing/benchmarks/voronoi/{stem}.tsv")
                v = wf.read_json(f"results/analysis/{stem}.voronoi.json").get(s["quantity"])
                values.append(wf.NAN if v is None else float(v))
            cpu.append(c)
            wall.append(w)
        rng = wf.rng_for(boot["seed"], f"speed/{s['choice']}/{s['setting']}")
        if s["choice"] == "runs":
            n = identity.grains(s["stems"][0])
            value = sigma_over_sqrt_n(values, n)
            se = wf.bootstrap(values, lambda xs: sigma_over_sqrt_n(xs, n), boot["resamples"], rng)
            scatter = wf.NAN
        else:
            value = wf.mean(values)
            se = wf.bootstrap(values, wf.mean, boot["resamples"], rng)
            scatter = wf.std(values)
        measured.append(dict(choice=s["choice"], setting=s["setting"], quantity=s["quantity"], kind="measured",
                             replicates=len(values), cpu_seconds=sum(cpu), cpu_per_replicate=sum(cpu) / len(cpu),
                             wall_seconds=sum(wall), value=value, se=se, scatter=scatter))

    def reference(choice):
        group = [m for m in measured if m["choice"] == choice]
        if choice == "growth_rate":
            return min(group, key=lambda m: float(m["setting"]))
        if choice in ("n", "estimator_moment", "estimator_mle"):
            base = [m for m in measured if m["choice"] in ("n", "estimator_moment")]
            return max(base, key=lambda m: int(m["setting"]))
        return max(group, key=lambda m: int(m["setting"]))

    for m in measured:
        ref = reference(m["choice"])
        m["reference_setting"], m["reference_value"] = ref["setting"], ref["value"]
        m["bias"] = m["value"] - ref["value"]
        m["rel_se"] = m["se"] / abs(ref["value"])
        m["rel_bias"] = m["bias"] / abs(ref["value"])
        m["rel_error"] = m["rel_se"] + abs(m["rel_bias"])
    rows = list(measured)
    for op in sm.params.operating:
        match = [m for m in measured if m["choice"] == op["choice"] and m["setting"] == op["setting"]]
        row = dict(choice=op["choice"], setting=op["setting"], kind=f"operating point: {op['profile']}",
                   replicates=op["replicates"])
        if not match:
            row["status"] = "setting not measured in this run"
            rows.append(row)
            continue
        m = match[0]
        r = op["replicates"]
        row.update(quantity=m["quantity"], reference_setting=m["reference_setting"],
                   reference_value=m["reference_value"], bias=m["bias"], rel_bias=m["rel_bias"])
        if m["choice"] == "runs":
            # sigma_v(N)/sqrt(N) from r runs: the measured setting is r itself (counts include it).
            row.update(cpu_seconds=m["cpu_seconds"], se=m["se"], rel_se=m["rel_se"], value=m["value"])
        else:
            row.update(cpu_seconds=m["cpu_per_replicate"] * r, value=m["value"],
                       se=m["scatter"] / math.sqrt(r), rel_se=m["scatter"] / math.sqrt(r) / abs(m["reference_value"]))
        row["rel_error"] = row["rel_se"] + abs(row["rel_bias"])
        rows.append(row)
    for r in rows:
        r.setdefault("status", "ok")
    cols = [("choice", "-", "growth_rate (arrested), n, estimator_moment, estimator_mle, runs (global M)"),
            ("setting", "-", "G, N, N, N, or M"), ("kind", "-", "measured, or a profile's operating point"),
            ("status", "-", "ok, or why there is no number"), ("quantity", "-", "the statistic whose error is shown"),
            ("replicates", "1", "packings (or runs) behind the estimate"),
            ("cpu_seconds", "s", "CPU time (user + system, GNU time) of the jobs making the estimate"),
            ("cpu_per_replicate", "s", "CPU time per packing"),
            ("wall_seconds", "s", "wall time of those jobs (snakemake benchmark:)"),
            ("value", "1 or d^3", "the estimate (mean over replicates, or sigma_v(N)/sqrt(N))"),
            ("se", "1 or d^3", "standard error by bootstrap over the replicates"),
            ("scatter", "1", "standard deviation of one packing's value"),
            ("reference_setting", "-", "slowest rate, largest N, or all runs"),
            ("reference_value", "1 or d^3", "the estimate at the reference setting"),
            ("bias", "1 or d^3", "value - reference_value (0 at the reference)"),
            ("rel_se", "1", "se / |reference_value|"), ("rel_bias", "1", "bias / |reference_value|"),
            ("rel_error", "1", "rel_se + |rel_bias|: the error the setting leaves")]
    wf.write_text(sm.output.table, wf.tsv(f"Speed against accuracy (profile {sm.params.profile}; timings of this "
                                          "machine: not in the manifest)", cols, rows))


if __name__ == "__main__":
    main(wf.snakemake_args())
