"""Does each figure reach the precision its profile asks for? For every figure target (precision: in the
profile), the standard error of its quantity at each simulated point (relative or absolute as configured),
the worst and the median point, and the replicates the worst point would need to meet the target
(replicates x (achieved / target)^2: standard errors fall as 1/sqrt(replicates)). Experimental points are
single samples whose errors no run count can reduce: they are listed apart. This table is the sizing
arithmetic of README ("Sizing"), recomputed on every run. Run by the precision rule."""
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402

# figure -> (table, series kept, [(value column, se column)])
QUANTITIES = {
    "fig1_pq": ("points", None, [("p2", "p2_se"), ("p3", "p3_se"), ("p4", "p4_se"), ("p5", "p5_se")]),
    "fig2_delta": ("points", None, [("delta", "delta_se")]),
    "fig3_sigma": ("points", None, [("sigma_v", "sigma_v_se")]),
    "fig4_k": ("points", None, [("k_moment", "k_moment_se")]),
    "fig5_chi": ("points", None, [("chi_moment", "chi_moment_se")]),
    "fig6_sigmaN": ("global", None, [("sigma_over_sqrt_n", "sigma_over_sqrt_n_se")]),
    "fig7_global": ("global", None, [("k_glob_per_grain", "k_glob_per_grain_se")]),
}
SKIP = {"fig1_pq": {"poisson"}, "fig2_delta": {"poisson"}, "fig3_sigma": {"poisson"}, "fig5_chi": {"poisson"}}


def main(sm):
    wf.check(sm.input.sums)
    tables = {"points": wf.read_tsv(sm.input.points), "global": wf.read_tsv(sm.input["global"])}
    rows = []
    for fig, target in sm.params.precision.items():
        table, _, pairs = QUANTITIES[fig]
        simulated, experimental, missing_se = [], [], []
        for r in tables[table]:
            if r.get("status", "ok") != "ok" or r.get("series") in SKIP.get(fig, set()):
                continue
            name = f"{r.get('series', 'global')}:{r.get('point', r.get('label', ''))}" if table == "points" \
                else f"N={r['n']}:G={r['rate']}"
            for vcol, scol in pairs:
                v, se = wf.to_float(r[vcol]), wf.to_float(r[scol])
                if not math.isfinite(v):
                    continue  # the quantity is undefined there (e.g. Delta without pairs of q = 2 or 4): no point
                err = se / abs(v) if target["relative"] else se
                if not math.isfinite(err):
                    missing_se.append(name)
                    continue
                reps = int(r.get("replicates") or r.get("runs") or 0)
                entry = (err, name + (f" {vcol}" if len(pairs) > 1 else ""), reps)
                (experimental if r.get("series") == "experiment" else simulated).append(entry)
        worst = max(simulated) if simulated else (wf.NAN, "-", 0)
        need = math.ceil(worst[2] * (worst[0] / target["se"]) ** 2) if simulated else 0
        rows.append(dict(figure=fig, quantity=target["quantity"], relative=target["relative"], target=target["se"],
                         points=len(simulated), worst=worst[0], worst_point=worst[1],
                         median=statistics.median(e for e, _, _ in simulated) if simulated else wf.NAN,
                         replicates=worst[2], replicates_needed=need,
                         met=bool(simulated) and worst[0] <= target["se"] and not missing_se,
                         no_error_bar=", ".join(missing_se) or "-",
                         experimental_worst=max(experimental)[0] if experimental else wf.NAN))
    cols = [("figure", "-", "figure"), ("quantity", "-", "the quantity whose standard error is targeted"),
            ("relative", "1", "1: se / |value|; 0: se in the quantity's units"),
            ("target", "-", "the profile's target standard error"), ("points", "1", "simulated points checked"),
            ("worst", "-", "largest standard error among them"), ("worst_point", "-", "where"),
            ("median", "-", "median standard error"), ("replicates", "1", "replicates (or runs) at the worst point"),
            ("replicates_needed", "1", "replicates the worst point needs for the target: replicates (worst/target)^2"),
            ("met", "1", "1 if every simulated point meets the target and has an error bar"),
            ("no_error_bar", "-", "points without a finite standard error"),
            ("experimental_worst", "-", "largest within-sample error of an experimental point (not reducible)")]
    wf.write_text(sm.output.table, wf.tsv(f"Precision reached against each figure's target (profile {sm.params.profile})",
                                          cols, rows))
    wf.seal(sm.output.sidecar, [sm.output.table])
    for r in rows:
        if not r["met"]:
            print(f"precision: {r['figure']} misses its target {r['target']} ({r['quantity']}): worst "
                  f"{r['worst']:.3g} at {r['worst_point']}, which needs {r['replicates_needed']} replicates; "
                  f"points without an error bar: {r['no_error_bar']}", file=sys.stderr)


if __name__ == "__main__":
    main(wf.snakemake_args())
