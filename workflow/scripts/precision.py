"""Does each figure reach the precision its profile asks for? For every figure target (precision: in the
profile), the standard error of its quantity at each simulated point (relative or absolute as configured),
the worst and the median point, and the replicates the worst point would need to meet the target
(replicates x (achieved / target)^2: standard errors fall as 1/sqrt(replicates)). Experimental points are
single samples whose errors no run count can reduce: they are listed apart. This table is the sizing
arithmetic of docs/workflow.md ("Profiles and sizing"), recomputed on every run. Run by the precision rule.

With precision_above_rcp in the profile, simulated points denser than its `from` (polycrystalline: their
replicates differ in crystal content) are checked apart, in one more row per static figure: there the figure
shows the change from the RCP level (the mean over the simulated points whose rho lies in `level`), and a
point's error must be at most `se_of_change` of the figure's change, the median over its points above RCP of
|value - level|: error = sqrt(se^2 + se_level^2) / median change. (The figure's, not the point's own: a
quantity need not move the same way in every polycrystal, e.g. sigma_v, wider in a mixture of crystal and
glass, narrower in a nearly single crystal, so one point's change can be near zero.)"""
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402


def row(fig, quantity, relative, target, simulated, experimental, missing_se):
    worst = max(simulated) if simulated else (wf.NAN, "-", 0)
    need = math.ceil(worst[2] * (worst[0] / target) ** 2) if simulated else 0
    return dict(figure=fig, quantity=quantity, relative=relative, target=target,
                points=len(simulated), worst=worst[0], worst_point=worst[1],
                median=statistics.median(e for e, _, _ in simulated) if simulated else wf.NAN,
                replicates=worst[2], replicates_needed=need,
                met=bool(simulated) and worst[0] <= target and not missing_se,
                no_error_bar=", ".join(missing_se) or "-",
                experimental_worst=max(experimental)[0] if experimental else wf.NAN)


def rcp_level(rows, vcol, scol, level):
    """Mean of a quantity over the simulated points in the RCP interval, and the standard error of that mean."""
    vals = [(wf.to_float(r[vcol]), wf.to_float(r[scol])) for r in rows
            if r.get("series") != "experiment" and level[0] <= wf.to_float(r["rho"]) <= level[1]]
    vals = [(v, se) for v, se in vals if math.isfinite(v) and math.isfinite(se)]
    if not vals:
        return wf.NAN, wf.NAN
    return statistics.fmean(v for v, _ in vals), math.sqrt(sum(se * se for _, se in vals)) / len(vals)


def main(sm):
    wf.check(sm.input.sums)
    tables = {"points": wf.read_tsv(sm.input.points), "global": wf.read_tsv(sm.input["global"])}
    above = sm.params.above_rcp
    rows = []
    for fig, target in sm.params.precision.items():
        measure = sm.params.measures[fig]  # the figure's precision check in the registry
        table, pairs = measure["table"], [tuple(p) for p in measure["measures"]]
        split = above is not None and table == "points"
        kept = [r for r in tables[table]
                if r.get("status", "ok") == "ok" and r.get("series") not in measure["skip"]]
        levels = {vcol: rcp_level(kept, vcol, scol, above["level"]) for vcol, scol in pairs} if split else {}
        simulated, experimental, missing_se, dense, dense_missing = [], [], [], [], []
        scale = {}
        if split:
            for vcol, _ in pairs:
                changes = [abs(wf.to_float(r[vcol]) - levels[vcol][0]) for r in kept
                           if r.get("series") != "experiment" and wf.to_float(r["rho"]) > above["from"]
                           and math.isfinite(wf.to_float(r[vcol]))]
                scale[vcol] = statistics.median(changes) if changes else wf.NAN
        for r in kept:
            name = f"{r.get('series', 'global')}:{r.get('point', r.get('label', ''))}" if table == "points" \
                else f"N={r['n']}:G={r['rate']}"
            is_dense = split and r.get("series") != "experiment" and wf.to_float(r["rho"]) > above["from"]
            for vcol, scol in pairs:
                v, se = wf.to_float(r[vcol]), wf.to_float(r[scol])
                if not math.isfinite(v):
                    continue  # the quantity is undefined there (e.g. Delta without pairs of q = 2 or 4): no point
                reps = int(r.get("replicates") or r.get("runs") or 0)
                label = name + (f" {vcol}" if len(pairs) > 1 else "")
                if is_dense:
                    err = math.hypot(se, levels[vcol][1]) / scale[vcol] if scale[vcol] > 0 else wf.NAN
                    if math.isfinite(err):
                        dense.append((err, label, reps))
                    else:
                        dense_missing.append(name)
                    continue
                err = se / abs(v) if target["relative"] else se
                if not math.isfinite(err):
                    missing_se.append(name)
                    continue
                (experimental if r.get("series") == "experiment" else simulated).append((err, label, reps))
        rows.append(row(fig, target["quantity"], target["relative"], target["se"], simulated, experimental,
                        missing_se))
        if split:
            rows.append(row(f"{fig} above RCP", f"{target['quantity']}: error / change from RCP", True,
                            above["se_of_change"], dense, [], dense_missing))
    cols = [("figure", "-", "figure"), ("quantity", "-", "the quantity whose standard error is targeted"),
            ("relative", "1", "1: se / |value|; 0: se in the quantity's units"),
            ("target", "-", "the profile's target standard error"), ("points", "1", "simulated points checked"),
            ("worst", "-", "largest standard error among them"), ("worst_point", "-", "where"),
            ("median", "-", "median standard error"), ("replicates", "1", "replicates (or runs) at the worst point"),
            ("replicates_needed", "1", "replicates the worst point needs for the target: replicates (worst/target)^2"),
            ("met", "1", "1 if every simulated point meets the target and has an error bar"),
            ("no_error_bar", "-", "points without a finite standard error"),
            ("experimental_worst", "-", "largest within-sample error of an experimental point (not reducible)")]
    notes = [] if above is None else [
        f"rows '<figure> above RCP': points with rho > {above['from']} (polycrystalline), checked apart: error = "
        f"sqrt(se^2 + se_level^2) / (median over those points of |value - level|), level = mean over the simulated "
        f"points with rho in [{above['level'][0]}, {above['level'][1]}]; the other rows exclude those points"]
    wf.write_text(sm.output.table, wf.tsv(f"Precision reached against each figure's target (profile {sm.params.profile})",
                                          cols, rows, notes))
    wf.seal(sm.output.sidecar, [sm.output.table])
    for r in rows:
        if not r["met"]:
            print(f"precision: {r['figure']} misses its target {r['target']} ({r['quantity']}): worst "
                  f"{r['worst']:.3g} at {r['worst_point']}, which needs {r['replicates_needed']} replicates; "
                  f"points without an error bar: {r['no_error_bar']}", file=sys.stderr)


if __name__ == "__main__":
    main(wf.snakemake_args())
