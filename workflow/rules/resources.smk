# The resources of a job: the cost model (CPU seconds and memory of one job, fitted by make bench into
# workflow/config/cost_model.yaml; docs/cluster.md), the SLURM limits derived from it, a profile's estimated cost.
import sys

sys.path.insert(0, str(Path(workflow.basedir, "scripts")))
import cost_model  # noqa: E402

COST = cost_model.load(config["cost"])


def cpu_seconds(kind, n, param=None, phi=None):
    """CPU seconds of one job; phi: the arrest fraction (lsa) or the initial fraction (annealed jt)."""
    return cost_model.cpu_seconds(COST, kind, n, param, phi)


def runtime_min(kind, n, param=None, phi=None):
    return cost_model.runtime_min(COST, kind, n, param, phi)


def memory_mb(kind, n):
    return cost_model.memory_mb(COST, kind, n)


def cost_rows():
    """Estimated CPU seconds of every granpack job of this profile, by kind (the cost model above)."""
    rows = {}

    def add(kind, key, seconds):
        r = rows.setdefault((kind, key), dict(kind=kind, setting=key, jobs=0, cpu_seconds=0.0))
        r["jobs"] += 1
        r["cpu_seconds"] += seconds

    for stem in sorted(set(all_static_stems()) | set(all_global_stems()) | set(speed_analysed_stems())):
        f = identity.parse(stem)
        kind, n = f["kind"], grains(stem)
        if kind == "ls":
            add("generate ls (jammed)", f"N={n} G={f['rate']}", cpu_seconds("ls", n, float(f["rate"])))
        elif kind == "lsa":
            add("generate ls (arrested)", f"N={n} G={f['rate']}",
                cpu_seconds("lsa", n, float(f["rate"]), float(f["fraction"])))
        elif kind == "jt" and "initial_fraction" in f:
            add("generate jt (annealed)", f"N={n} C={f['contraction']} phi0={f['initial_fraction']}",
                cpu_seconds("jt", n, float(f["contraction"]), float(f["initial_fraction"])))
        elif kind == "jt":
            add("generate jt", f"N={n} C={f['contraction']}", cpu_seconds("jt", n, float(f["contraction"])))
    for stem in voronoi_stems():
        add("voronoi", f"N={grains(stem)}", cpu_seconds("voronoi", grains(stem)))
    for stem in cna_stems():
        add("cna", f"N={grains(stem)}", cpu_seconds("cna", grains(stem)))
    s = ST["ls_pressure"]
    for p in s["pressures"]:
        add("stability ls", f"N={s['n']}", cpu_seconds("ls", s["n"], s["rate"]))
    s = ST["jt_contraction"]
    for c in s["contractions"]:
        add("stability jt", f"N={s['n']}", cpu_seconds("jt", s["n"], c))
    return sorted(rows.values(), key=lambda r: (r["kind"], -r["cpu_seconds"]))
