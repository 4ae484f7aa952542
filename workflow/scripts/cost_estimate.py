"""A profile's estimated CPU time, job kind by job kind (the cost model, workflow/config/cost_model.yaml,
fitted by make bench): the arithmetic behind docs/workflow.md ("Profiles and sizing") and docs/cluster.md, and the SLURM limits. A timing
estimate: results/timing/, outside the manifest. Run by the cost_estimate rule."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402


def main(sm):
    rows = list(sm.params.rows)
    total = sum(r["cpu_seconds"] for r in rows)
    rows.append(dict(kind="total", setting="-", jobs=sum(r["jobs"] for r in rows), cpu_seconds=total))
    for r in rows:
        r["cpu_hours"] = r["cpu_seconds"] / 3600
        r["share"] = r["cpu_seconds"] / total if total > 0 else wf.NAN
    cols = [("kind", "-", "job kind"), ("setting", "-", "N and rate"), ("jobs", "1", "jobs"),
            ("cpu_seconds", "s", "estimated CPU time of those jobs"), ("cpu_hours", "h", "the same in hours"),
            ("share", "1", "fraction of the profile's total")]
    wf.write_text(sm.output.table, wf.tsv(f"Estimated CPU time of profile {sm.params.profile} (cost model)", cols, rows))
    print(f"cost_estimate: profile {sm.params.profile}: {total / 3600:.1f} CPU hours in {rows[-1]['jobs']} jobs",
          file=sys.stderr)


if __name__ == "__main__":
    main(wf.snakemake_args())
