# Shared by every stage file: the merged and validated configuration, the names of things (one path
# scheme for every packing, so a packing is one file whichever figure asks for it), seeds derived from those
# names, and the lists of targets each figure needs. Functions only: the rules live in the stage files.
import hashlib
import math
import json
import sys
from pathlib import Path

import yaml
from snakemake.logging import logger
from snakemake.utils import validate

if not Path("workflow", "Snakefile").is_file():
    sys.exit("granpack workflow: run snakemake from the repository root (where workflow/Snakefile is)")


# --- configuration: base <- profile <- command line ---------------------------------------------------------
def _merged(base, over):
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merged(out[key], value)
        else:
            out[key] = value
    return out


PROFILE = str(config.get("profile", "default"))
_profile_file = Path(workflow.basedir, "config", "profiles", f"{PROFILE}.yaml")
if not _profile_file.is_file():
    sys.exit(f"granpack workflow: unknown profile '{PROFILE}' (no {_profile_file})")
with open(_profile_file, encoding="utf-8") as _f:
    _profile = yaml.safe_load(_f) or {}
_all = _merged(_merged(dict(config), _profile), workflow.overwrite_config)
config.clear()
config.update(_all)
validate(config, "../schemas/config.schema.yaml")

GRANPACK = config["granpack"]
JOB = "workflow/scripts/job.sh"
PYTHON = sys.executable  # Debian's /usr/bin/python3 (snakemake's own), never the python3 on PATH
S = config["static"]
GL = config["global"]
SP = config["speed"]
ST = config["stability"]


def fmt(x):
    """The canonical text of a parameter in paths and on granpack's command line (shortest %g form)."""
    text = format(float(x), "g")
    if float(text) != float(x):
        sys.exit(f"granpack workflow: parameter {x!r} needs more than 6 significant digits")
    return text


def seed(identity):
    """A 63-bit seed from the base seed and a packing's identity (its path below results/packings)."""
    digest = hashlib.sha256(f"{config['seed']}/{identity}".encode()).digest()
    return int.from_bytes(digest[:8], "big") >> 1


def sums(kind, stem):
    """The sidecar of the job of KIND (packings, voronoi, cna, tables, ...) that made STEM's files."""
    return f"results/sha256/{kind}/{stem}.sha256"


def timing(kind, stem, ext="tsv"):
    return f"results/timing/{kind}/{stem}.{ext}"


# --- the packings: one name per packing ---------------------------------------------------------------------
def ls_stem(n, g, rep):
    return f"ls/n{n}/g{fmt(g)}/r{rep}"


def lsa_stem(n, g, phi, rep):
    return f"lsa/n{n}/g{fmt(g)}/phi{fmt(phi)}/r{rep}"


def jt_stem(n, c, rep, phi0=None):
    """JT from the generator's initial fraction (0.74), or annealed from a higher one (phi0)."""
    return f"jt/n{n}/c{fmt(c)}/r{rep}" if phi0 is None else f"jt/n{n}/f{fmt(phi0)}/c{fmt(c)}/r{rep}"


def poisson_stem(n, rep):
    return f"poisson/n{n}/r{rep}"


def exp_stem(name):
    return f"exp/{name}"


def reps(count):
    return range(1, count + 1)


def packing(stem):
    return f"results/packings/{stem}.h5"


def analysis(stem, what):
    return f"results/analysis/{stem}.{what}.json"


# --- experiments: present ones are used, missing ones reported ----------------------------------------------
EXPERIMENTS = {e["name"]: e for e in config["experiments"]}
PRESENT = [e["name"] for e in config["experiments"] if Path(e["path"]).is_file()]
MISSING = [e["name"] for e in config["experiments"] if e["name"] not in PRESENT]
if MISSING:
    logger.warning("granpack workflow: experimental samples missing (reported as missing in the figure tables, "
                   "not replaced): " + ", ".join(f"{m} ({EXPERIMENTS[m]['path']})" for m in MISSING))


# --- per-point counts: a section's one count, or the count its *_at table gives a point ---------------------
def counts_at(table, known, what):
    """Check that every key of an override table (static.replicates_at, global.runs_at) names a point."""
    unknown = sorted(set(table) - set(known))
    if unknown:
        sys.exit(f"granpack workflow: {what} names {', '.join(unknown)}: not a point of profile {PROFILE}"
                 f" (its points: {', '.join(known)})")
    return table


def count_text(counts):
    """How the paper quotes a list of counts: "3", or the range "3--10" when points differ."""
    lo, hi = min(counts), max(counts)
    return str(lo) if lo == hi else f"{lo}--{hi}"


# --- the static series: per point, the packings that are its replicates -------------------------------------
def static_points():
    """[{series, point, stems}]: every point of figs 1-5 and the entropy figure. A point's replicates are its
    series' count, or what static.replicates_at gives it (keyed "series:point", as precision.tsv names it)."""
    n = S["n"]
    settings = [("ls_jammed", fmt(g), lambda r, g=g: ls_stem(n, g, r), S["ls_jammed"]["replicates"], None)
                for g in S["ls_jammed"]["rates"]]
    a = S["ls_arrested"]
    settings += [("ls_arrested", fmt(phi), lambda r, phi=phi: lsa_stem(n, a["rate"], phi, r), a["replicates"],
                  None) for phi in a["fractions"]]
    jt = S["jt"]
    settings += [("jt", fmt(c), lambda r, c=c: jt_stem(jt["n"], c, r), jt["replicates"], None)
                 for c in jt["contractions"]]
    if "annealed" in jt:
        f = jt["annealed"]["initial_fraction"]
        settings += [("jt", f"{fmt(c)}@{fmt(f)}", lambda r, c=c: jt_stem(jt["n"], c, r, f), jt["replicates"],
                      f"{fmt(c)}, phi0={fmt(f)}") for c in jt["annealed"]["contractions"]]
    at = counts_at(S.get("replicates_at", {}), [f"{s}:{p}" for s, p, _, _, _ in settings], "static.replicates_at")
    pts = []
    for series, point, stem, count, label in settings:
        pt = dict(series=series, point=point, stems=[stem(r) for r in reps(at.get(f"{series}:{point}", count))])
        if label:
            pt["label"] = label
        pts.append(pt)
    pts.append(dict(series="poisson", point="0",
                    stems=[poisson_stem(S["poisson"]["n"], r) for r in reps(S["poisson"]["replicates"])]))
    for name in PRESENT:
        pts.append(dict(series="experiment", point=name, stems=[exp_stem(name)]))
    return pts


def series_replicates(series):
    """The replicate counts of a series' points (the paper quotes them)."""
    return [len(p["stems"]) for p in static_points() if p["series"] == series]


def missing_points():
    return [dict(series="experiment", point=name, label=EXPERIMENTS[name]["label"],
                 path=EXPERIMENTS[name]["path"]) for name in MISSING]


def cna_stems():
    """Every static packing but Poisson points (p(q) and Delta have no finite rho -> 0 value)."""
    return [s for p in static_points() if p["series"] != "poisson" for s in p["stems"]]


def distribution_stems():
    """One packing (the first replicate) per selector 'series:point' of static.distributions."""
    out = []
    by_key = {(p["series"], p["point"]): p for p in static_points()}
    for sel in S["distributions"]:
        series, _, point = sel.partition(":")
        if series == "exp":
            if point in MISSING:
                continue  # reported as missing in the table
            series = "experiment"
        elif series == "poisson":
            point = "0"
        else:
            point = fmt(point)
        if (series, point) not in by_key:
            sys.exit(f"granpack workflow: static.distributions names {sel}, which is not a point of this profile")
        pt = by_key[(series, point)]
        label = {"poisson": "Poisson", "experiment": EXPERIMENTS.get(point, {}).get("label", point)}.get(
            series, f"{series.replace('_', ' ')} {point}")
        out.append(dict(selector=sel, series=series, point=point, stem=pt["stems"][0], label=label))
    return out


# --- global fluctuations: many independent jammed runs per (N, rate) -----------------------------------------
def global_runs(n, g):
    """Runs at (N, G): global.runs, or what global.runs_at gives it (keyed "N=200:G=0.001")."""
    at = counts_at(GL.get("runs_at", {}), [f"N={m}:G={fmt(h)}" for m in GL["sizes"] for h in GL["rates"]],
                   "global.runs_at")
    return at.get(f"N={n}:G={fmt(g)}", GL["runs"])


def global_points():
    return [dict(n=n, rate=fmt(g), stems=[ls_stem(n, g, r) for r in reps(global_runs(n, g))])
            for n in GL["sizes"] for g in GL["rates"]]


# --- the speed-against-accuracy choices ---------------------------------------------------------------------
def speed_sets():
    """[{choice, setting, stems, quantity}]: each setting of each choice the workflow makes, with the packings
    whose replicate scatter and CPU time give its error and cost."""
    out = []
    a = SP["arrest_rates"]
    for g in a["rates"]:
        out.append(dict(choice="growth_rate", setting=fmt(g), quantity="k_moment",
                        stems=[lsa_stem(S["n"], g, a["fraction"], r) for r in reps(a["replicates"])]))
    z = SP["sizes"]
    for n in z["sizes"]:
        stems = [ls_stem(n, z["rate"], r) for r in reps(z["replicates"])]
        out.append(dict(choice="n", setting=str(n), quantity="k_moment", stems=stems))
        out.append(dict(choice="estimator_moment", setting=str(n), quantity="k_moment", stems=stems))
        out.append(dict(choice="estimator_mle", setting=str(n), quantity="k_mle", stems=stems))
    r = SP["runs"]
    if max(r["counts"]) > global_runs(r["n"], r["rate"]):
        sys.exit("granpack workflow: speed.runs.counts exceeds the global runs at its (N, G)")
    for m in r["counts"]:
        out.append(dict(choice="runs", setting=str(m), quantity="sigma_n_over_sqrt_n",
                        stems=[ls_stem(r["n"], r["rate"], i) for i in reps(m)]))
    return out


def speed_analysed_stems():
    """Packings of the speed sets whose k is needed (not the global runs: their statistic is the box volume)."""
    return sorted({s for x in speed_sets() if x["choice"] != "runs" for s in x["stems"]})


def operating_points():
    """Each profile's setting of each choice (read from its profile file), for marking on the speed chart."""
    out = []
    for name in ("smoke", "default", "paper"):
        with open(Path(workflow.basedir, "config", "profiles", f"{name}.yaml"), encoding="utf-8") as f:
            prof = _merged(dict(config), yaml.safe_load(f) or {})
        st, gl = prof["static"], prof["global"]
        out += [dict(profile=name, choice="growth_rate", setting=fmt(st["ls_arrested"]["rate"]),
                     replicates=st["ls_arrested"]["replicates"]),
                dict(profile=name, choice="n", setting=str(st["n"]), replicates=st["ls_jammed"]["replicates"]),
                dict(profile=name, choice="estimator_moment", setting=str(st["n"]),
                     replicates=st["ls_jammed"]["replicates"]),
                dict(profile=name, choice="runs", setting=str(gl["runs"]), replicates=gl["runs"])]
    return out


# --- everything the figures need -----------------------------------------------------------------------------
def all_static_stems():
    return sorted({s for p in static_points() for s in p["stems"]})


def all_global_stems():
    return sorted({s for p in global_points() for s in p["stems"]})


def voronoi_stems():
    return sorted(set(all_static_stems()) | set(speed_analysed_stems()))


def json_param(obj):
    """A params value the aggregation scripts read back (rerun when it changes)."""
    return json.dumps(obj, sort_keys=True)


def granpack_sources():
    """What the granpack executable is built from: a change here rebuilds it (and reruns what it made)."""
    files = [p for p in Path("src").rglob("*") if p.is_file() and "__pycache__" not in p.parts]
    return sorted(str(p) for p in files) + ["CMakeLists.txt"]


WILDCARDS = dict(n=r"[0-9]+", rep=r"[0-9]+", cells=r"[0-9]+", g=r"[0-9.e+-]+", phi=r"[0-9.e+-]+", c=r"[0-9.e+-]+",
                 eps=r"[0-9.e+-]+", p=r"[0-9.e+-]+",
                 name=r"[a-z0-9_]+", stem=r"(ls|lsa|jt|poisson|exp|fcc)/[A-Za-z0-9_./+-]+")


def import_options(e):
    """granpack import's geometry options for an experimental sample."""
    opts = ["--bounded"] if e["boundary"] == "bounded" else ["--periodic", fmt(e["box"])]
    opts += ["--diameter", fmt(e["diameter"])]
    if "columns" in e:
        opts += ["--columns", e["columns"]]
    return " ".join(opts)


# --- the cost model: CPU seconds of one job (docs/cluster.md; SLURM time and memory) -----------------------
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


def margin_option(stem):
    """Bounded samples (the experiments) get the margin rule; periodic packings have no boundary."""
    return f"--margin {fmt(config['voronoi']['margin'])}" if stem.startswith("exp/") else ""


def grains(stem):
    """N of a packing from its name (experiments: a generous default for resources)."""
    part = stem.split("/")[1]
    if stem.startswith("fcc/"):
        return 4 * int(part[1:]) ** 3
    return int(part[1:]) if part.startswith("n") and part[1:].isdigit() else 200000


def plot_vars(fig):
    """gnuplot variables a figure script needs beyond its table (the reference lines, the lists it loops over)."""
    v = [f"rlp={config['lines']['rlp']}", f"rcp={config['lines']['rcp']}"]
    if fig in ("fig6_sigmaN", "fig7_global"):
        v.append("sizes='" + " ".join(str(n) for n in GL["sizes"]) + "'")
    if fig == "fig_volumes":
        v.append("panels='" + " ".join(d["selector"] for d in distribution_stems()) + "'")
    if fig == "fig_cutoffs":
        v.append("cutoffs='" + " ".join(fmt(c) for c in config["cna"]["sweep"]) + "'")
    return "; ".join(v)


# --- the stability jobs ------------------------------------------------------------------------------------
VOLUMES_DATASET = config["voronoi"]["volumes_dataset"]


def fcc_stems():
    return [f"fcc/c{ST['fcc']['cells']}/eps{fmt(e)}" for e in ST["fcc"]["jitters"]]


def stability_ls_stems():
    s = ST["ls_pressure"]
    return [f"ls/n{s['n']}/g{fmt(s['rate'])}/p{fmt(p)}" for p in s["pressures"]]


def stability_jt_stems():
    s = ST["jt_contraction"]
    return [f"jt/n{s['n']}/c{fmt(c)}" for c in s["contractions"]]


def stability_sums():
    return ([sums("stability", f"{s}.voronoi") for s in fcc_stems()]
            + [sums("stability", f"{s}.voropp") for s in fcc_stems()]
            + [sums("stability", s) for s in stability_ls_stems() + stability_jt_stems()]
            + [sums("tables", "points"), sums("tables", "packings")])


def paper_sizes():
    """The sizes of this profile, as the paper quotes them (numbers.tex)."""
    return {"static_n": S["n"], "jammed_rates": len(S["ls_jammed"]["rates"]),
            "jammed_replicates": count_text(series_replicates("ls_jammed")),
            "rate_fastest": fmt(max(S["ls_jammed"]["rates"])), "rate_slowest": fmt(min(S["ls_jammed"]["rates"])),
            "arrested_rate": fmt(S["ls_arrested"]["rate"]), "arrested_points": len(S["ls_arrested"]["fractions"]),
            "arrested_replicates": count_text(series_replicates("ls_arrested")), "jt_n": S["jt"]["n"],
            "jt_packings": sum(series_replicates("jt")), "poisson_n": S["poisson"]["n"],
            "poisson_samples": S["poisson"]["replicates"],
            "global_runs": count_text([len(p["stems"]) for p in global_points()]),
            "global_n_min": min(GL["sizes"]), "global_n_max": max(GL["sizes"]), "global_rates": len(GL["rates"]),
            "cutoff": fmt(config["cna"]["cutoff"]), "cutoff_min": fmt(min(config["cna"]["sweep"])),
            "cutoff_max": fmt(max(config["cna"]["sweep"])), "vmin": f"{config['vmin']:.6f}",
            "packings_total": len(set(all_static_stems()) | set(all_global_stems()) | set(speed_analysed_stems()))}


def figure_table(fig):
    """The table a figure is drawn from: its own, checksummed, except the speed chart's (timings)."""
    return "results/timing/fig_speed.tsv" if fig == "fig_speed" else f"figures/{fig}.tsv"


def cna_cutoffs():
    """Every cutoff one granpack cna pass computes: the sweep, with the paper's cutoff in it."""
    return sorted(set(config["cna"]["sweep"]) | {config["cna"]["cutoff"]})


def expected_rows():
    """Rows each table must have, from the configuration alone (check_outputs)."""
    pts = static_points()
    n_static = len(pts) + len(MISSING)
    n_cna = len([p for p in pts if p["series"] != "poisson"])
    local = len(S["ls_jammed"]["rates"])
    n_global = len(GL["sizes"]) * len(GL["rates"])
    stab = 2 * len(ST["fcc"]["jitters"]) + len(ST["ls_pressure"]["pressures"]) + len(ST["jt_contraction"]["contractions"])
    return {
        "results/tables/packings.tsv": len(all_static_stems()),
        "results/tables/points.tsv": n_static,
        "figures/fig1_pq.tsv": n_static - 1, "figures/fig2_delta.tsv": n_static - 1,
        "figures/fig3_sigma.tsv": n_static - 1, "figures/fig4_k.tsv": n_static,
        "figures/fig5_chi.tsv": n_static - 1, "figures/fig_entropy.tsv": n_static - 1,
        "figures/fig_cutoffs.tsv": n_cna * len(config["cna"]["sweep"]) + len(MISSING),
        "results/tables/global.tsv": n_global,
        "figures/fig6_sigmaN.tsv": n_global + local, "figures/fig7_global.tsv": n_global + local,
        "figures/fig_stability.tsv": stab,
        "results/tables/stability.tsv": stab + len(PRESENT),
        "results/tables/precision.tsv": len(config["precision"])
        + (5 if "precision_above_rcp" in config else 0),  # one more row per static figure (fig1..fig5)
        "figures/fig_volumes.tsv": 48 * len(distribution_stems())
        + len([m for m in MISSING if f"exp:{m}" in S["distributions"]]),
    }


def cost_rows():
    """Estimated CPU seconds of every granpack job of this profile, by kind (the cost model above)."""
    rows = {}

    def add(kind, key, seconds):
        r = rows.setdefault((kind, key), dict(kind=kind, setting=key, jobs=0, cpu_seconds=0.0))
        r["jobs"] += 1
        r["cpu_seconds"] += seconds

    for stem in sorted(set(all_static_stems()) | set(all_global_stems()) | set(speed_analysed_stems())):
        parts = stem.split("/")
        kind, n = parts[0], grains(stem)
        if kind == "ls":
            add("generate ls (jammed)", f"N={n} G={parts[2][1:]}", cpu_seconds("ls", n, float(parts[2][1:])))
        elif kind == "lsa":
            add("generate ls (arrested)", f"N={n} G={parts[2][1:]}",
                cpu_seconds("lsa", n, float(parts[2][1:]), float(parts[3][3:])))
        elif kind == "jt" and parts[2].startswith("f"):
            add("generate jt (annealed)", f"N={n} C={parts[3][1:]} phi0={parts[2][1:]}",
                cpu_seconds("jt", n, float(parts[3][1:]), float(parts[2][1:])))
        elif kind == "jt":
            add("generate jt", f"N={n} C={parts[2][1:]}", cpu_seconds("jt", n, float(parts[2][1:])))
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
