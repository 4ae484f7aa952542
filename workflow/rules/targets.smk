# The targets: which packings each figure needs (per point, per (N, rate), per speed setting), what the
# paper quotes about them, and how many rows each table must have. Functions of the configuration only.
import copy
import json

from snakemake.utils import update_config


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
            prof = copy.deepcopy(config)
            update_config(prof, yaml.safe_load(f) or {})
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


def granpack_sources():
    """What the granpack executable is built from: a change here rebuilds it (and reruns what it made)."""
    files = [p for p in Path("src").rglob("*") if p.is_file() and "__pycache__" not in p.parts]
    return sorted(str(p) for p in files) + ["CMakeLists.txt"]


def cna_cutoffs():
    """Every cutoff one granpack cna pass computes: the sweep, with the paper's cutoff in it."""
    return sorted(set(config["cna"]["sweep"]) | {config["cna"]["cutoff"]})


VOLUMES_DATASET = config["voronoi"]["volumes_dataset"]


def stability_sums():
    return ([sums("stability", f"{s}.voronoi") for s in fcc_stems()]
            + [sums("stability", f"{s}.voropp") for s in fcc_stems()]
            + [sums("stability", s) for s in stability_ls_stems() + stability_jt_stems()]
            + [sums("tables", "points"), sums("tables", "packings")])


# --- the figures (the registry, FIGS) ---------------------------------------------------------------------
def figure_table(fig):
    return FIGS[fig]["table"]


def figure_sums(fig):
    """The sidecar of a figure's table; none for a table of timings."""
    return [sums("figures", fig)] if FIGS[fig].get("checksummed", True) else []


def figure_outputs(rule_name):
    """A rule's figure tables as named outputs (the figure's id), and their sidecars, in registry order."""
    figs = figures_of(rule_name)
    return {f["id"]: f["table"] for f in figs}, [s for f in figs for s in figure_sums(f["id"])]


def figure_of(rule_name):
    """The registry entry of the one figure a rule writes."""
    figs = figures_of(rule_name)
    if len(figs) != 1:
        sys.exit(f"granpack workflow: rule {rule_name} writes {len(figs)} figures in the registry, not one")
    return figs[0]


def figure_params(rule_name):
    """What a rule's script needs of each figure it writes: the registry entry and its sidecar."""
    return [dict(f, sidecar=figure_sums(f["id"])[0] if figure_sums(f["id"]) else None) for f in figures_of(rule_name)]


PLOT_VARS = {
    "sizes": lambda: "sizes='" + " ".join(str(n) for n in GL["sizes"]) + "'",
    "panels": lambda: "panels='" + " ".join(d["selector"] for d in distribution_stems()) + "'",
    "cutoffs": lambda: "cutoffs='" + " ".join(fmt(c) for c in config["cna"]["sweep"]) + "'",
    "tolerances": lambda: "tol_base={base}; tol_voropp={voropp_printed}; tol_per_jitter={per_jitter}".format(
        **config["stability"]["fcc"]["tolerance"]),
}


def plot_vars(fig):
    """gnuplot variables a figure script needs beyond its table (the reference lines, the lists it loops over)."""
    v = [f"rlp={config['lines']['rlp']}", f"rcp={config['lines']['rcp']}"]
    v += [PLOT_VARS[name]() for name in FIGS[fig].get("plot_vars", [])]
    return "; ".join(v)


def packing_set(name):
    """The packings of a registry inputs group (figures.yaml: inputs)."""
    return {"static": all_static_stems, "with_cna": cna_stems, "global": all_global_stems,
            "ls_jammed": lambda: [s for p in static_points() if p["series"] == "ls_jammed" for s in p["stems"]],
            "distributions": lambda: [d["stem"] for d in distribution_stems()],
            "speed": lambda: sorted({s for x in speed_sets() for s in x["stems"]}),
            "speed_analysed": speed_analysed_stems,
            "stability": lambda: stability_ls_stems() + stability_jt_stems() + fcc_stems()}[name]()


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


def figure_rows(fig):
    """Rows a figure's table must have, from the configuration alone, by the view that makes it."""
    f = FIGS[fig]
    pts = static_points()
    n_global = len(GL["sizes"]) * len(GL["rates"])
    view = f["view"]
    if view == "points":
        return len([p for p in pts if p["series"] not in f["skip"]]) + len(MISSING)
    if view == "cutoffs":
        return len([p for p in pts if p["series"] != "poisson"]) * len(config["cna"]["sweep"]) + len(MISSING)
    if view in ("global_sigma", "global_k"):
        return n_global + len(S["ls_jammed"]["rates"])
    if view == "stability":
        return (2 * len(ST["fcc"]["jitters"]) + len(ST["ls_pressure"]["pressures"])
                + len(ST["jt_contraction"]["contractions"]))
    if view == "volumes":
        return f["bins"] * len(distribution_stems()) + len([m for m in MISSING if f"exp:{m}" in S["distributions"]])
    return None  # no fixed count (timings)


def expected_rows():
    """Rows each table must have (check_outputs), table by table in the order the rules make them."""
    tables = lambda rule_name: {f["table"]: figure_rows(f["id"]) for f in figures_of(rule_name)}
    rows = {"results/tables/packings.tsv": len(all_static_stems()),
            "results/tables/points.tsv": len(static_points()) + len(MISSING)}
    rows.update(tables("aggregate_static"))
    rows["results/tables/global.tsv"] = len(GL["sizes"]) * len(GL["rates"])
    rows.update(tables("aggregate_global"))
    rows.update(tables("aggregate_stability"))
    rows["results/tables/stability.tsv"] = figure_rows(figures_of("aggregate_stability")[0]["id"]) + len(PRESENT)
    # one more row per figure checked on the points table when the profile checks points above RCP apart
    rows["results/tables/precision.tsv"] = len(config["precision"]) + (
        len([f for f in config["precision"] if FIGS[f]["precision"]["table"] == "points"])
        if "precision_above_rcp" in config else 0)
    rows.update(tables("aggregate_volumes"))
    return rows
